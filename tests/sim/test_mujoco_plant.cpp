// The MuJoCo plant against the closed-form plant (issue 14): a second, independently built
// multibody model of the same platform (plants/mujoco/). Statics by MuJoCo's own equations of
// motion, an open-loop run under the same leg-force history, and the closed loop of every
// controller. Only built when the MuJoCo plant is (tests/CMakeLists.txt).
#include <gtest/gtest.h>

#include <iostream>
#include <sstream>

#include "core/control/controller_registry.hpp"
#include "core/io/scenario.hpp"
#include "core/sim/simulation.hpp"
#include "plants/mujoco/mujoco_plant.hpp"
#include "tests/cli_support.hpp"

namespace ismc {
namespace {

const Vec6 kHome = (Vec6() << 0, 0, 1.5, 0, 0, 0).finished();

// Equilibrium leg forces of MuJoCo's model at rest at X: with every acceleration zero the
// equations of motion are  qfrc_bias = moment^T tau + J_c^T f  (24 dofs; 6 leg forces and the
// 18 platform-joint constraint forces), solved exactly. Gravity, the bodies' layout and the
// constraint Jacobian all come from MuJoCo; none of the closed-form model is used.
Vec6 mujoco_static_forces(const mujoco::MujocoPlant& plant, const Vec6& X) {
  const mjModel* m = plant.model();
  std::unique_ptr<mjData, mujoco::DataDeleter> d(mj_makeData(m));
  plant.set_state(d.get(), {X, Vec6::Zero()});  // runs mj_forward
  const int nv = m->nv, nefc = d->nefc;
  EXPECT_EQ(nefc, 18);
  Eigen::MatrixXd A(nv, kLegs + nefc);
  Eigen::VectorXd b(nv);
  for (int r = 0; r < nv; ++r) {
    b[r] = d->qfrc_bias[r];
    for (int i = 0; i < kLegs; ++i) A(r, i) = d->actuator_moment[i * nv + r];
    for (int c = 0; c < nefc; ++c) A(r, kLegs + c) = d->efc_J[c * nv + r];
  }
  const Eigen::VectorXd x = A.fullPivLu().solve(b);
  EXPECT_LT((A * x - b).norm(), 1e-9) << "no exact equilibrium";
  return x.head<kLegs>();
}

TEST(MujocoPlant, StaticsSecondEngineLegForcesAtHome93138N) {
  const Scenario s = default_scenario({"perturbed_plant=false"});
  const mujoco::MujocoPlant plant(s);
  const Vec6 tau = mujoco_static_forces(plant, kHome);
  std::cout << "[ statics ] MuJoCo legs: " << tau.transpose() << "\n";
  for (int i = 0; i < kLegs; ++i) EXPECT_NEAR(tau[i], 93.138, 1e-3) << "leg " << i + 1;
}

TEST(MujocoPlant, StaticsSecondEngineMasslessLegs53666N) {
  const Scenario s = default_scenario({"perturbed_plant=false", "model.massless_legs=true"});
  const mujoco::MujocoPlant plant(s);
  const Vec6 tau = mujoco_static_forces(plant, kHome);
  std::cout << "[ statics ] MuJoCo massless legs: " << tau.transpose() << "\n";
  for (int i = 0; i < kLegs; ++i) EXPECT_NEAR(tau[i], 53.666, 1e-3) << "leg " << i + 1;
}

// Largest pose differences between the engines under the same leg forces: the closed-form
// inverse dynamics of the trajectory on the plant model, sampled and held every step.
struct OpenLoopGap {
  double position = 0, angle = 0, constraint = 0;
};
OpenLoopGap open_loop_gap(const Scenario& s, double duration) {
  const mujoco::MujocoPlant mj(s);
  const ClosedFormPlant cf(s.plant_params());
  const PaperTrajectory traj(s.trajectory);
  const double h = s.simulation.step;
  const TrajectoryPoint p0 = traj.at(0.0);
  auto a = cf.start({p0.X, p0.Xd});
  auto b = mj.start_mujoco({p0.X, p0.Xd});
  PoseKinematics ka, kb, kd;
  cf.model().kinematics(p0.X, ka);
  kb = ka;
  OpenLoopGap g;
  for (long n = 0; n < std::lround(duration / h); ++n) {
    const TrajectoryPoint ref = traj.at(n * h);
    cf.model().kinematics(ref.X, kd);
    const Vec6 tau = cf.model().inverse_dynamics(kd, ref.Xd, ref.Xdd);
    const PlantState& xa = a->step(tau, n * h, h, ka, nullptr);
    const PlantState& xb = b->step(tau, n * h, h, kb, nullptr);
    const Vec6 e = xa.X - xb.X;
    g.position = std::max(g.position, e.head<3>().cwiseAbs().maxCoeff());
    g.angle = std::max(g.angle, e.tail<3>().cwiseAbs().maxCoeff());
    g.constraint = std::max(g.constraint, b->constraint_violation());
  }
  return g;
}

TEST(MujocoPlant, OpenLoopSecondEngineSameLegForcesSamePoseOverHalfASecond) {
  const Scenario s = load_scenario("experiments/scenarios/paper.yaml");
  const OpenLoopGap g = open_loop_gap(s, 0.5);
  // The residual has two causes, each removed in turn:
  //  - leg spin: the universal joint lets a tilted leg spin about its axis (rate along the leg =
  //    hinge-1 rate times that axis' component along the leg), which the closed-form model
  //    neglects; with (almost) no axial inertia the spin carries no energy;
  //  - the Coulomb term: MuJoCo applies it as a force held over the step, RK4 evaluates it in
  //    every stage; at a leg-rate reversal the tanh (slope F_c / v_eps = 5000 N s/m) makes that
  //    an O(h) difference.
  // What remains with both removed bounds the constraint softness and the integrators.
  Scenario no_spin = s;
  no_spin.model.lower_leg.inertia_axial = no_spin.model.upper_leg.inertia_axial = 1e-9;
  const OpenLoopGap g_spin = open_loop_gap(no_spin, 0.5);
  Scenario neither = no_spin;
  neither.perturbation.friction.coulomb = 0.0;
  const OpenLoopGap g0 = open_loop_gap(neither, 0.5);
  std::cout << "[ open loop ] 0.5 s, max |dp| " << g.position << " m, max |dTheta| " << g.angle
            << " rad, max constraint violation " << g.constraint << " m\n"
            << "[ open loop ] no leg spin inertia: max |dp| " << g_spin.position
            << " m, max |dTheta| " << g_spin.angle << " rad\n"
            << "[ open loop ] no leg spin inertia, no Coulomb term: max |dp| " << g0.position
            << " m, max |dTheta| " << g0.angle << " rad\n";
  EXPECT_LT(g.position, 1e-4);
  EXPECT_LT(g.angle, 1e-4);
  EXPECT_LT(g.constraint, 1e-6);  // the platform joints hold below the leg-length quantum
  EXPECT_LT(g_spin.position, 0.5 * g.position);  // leg spin is most of the position gap
  EXPECT_LT(g0.position, 1e-6);                  // the two causes are all of it
  EXPECT_LT(g0.angle, 1e-6);
}

// Closed loop (1 s of the paper scenario, to keep the test quick; the 10 s numbers are in
// docs/plant_mujoco.md): per-axis RMSE on MuJoCo within 25 % of the closed-form value.
class MujocoClosedLoop : public ::testing::TestWithParam<std::string> {};
TEST_P(MujocoClosedLoop, SecondEngineRmseWithin25PercentOfClosedForm) {
  const std::string c = GetParam();
  double rmse[2][6];
  for (int e = 0; e < 2; ++e) {
    const Scenario s = load_scenario(
        "experiments/scenarios/paper.yaml",
        {std::string("plant.engine=") + (e ? "mujoco" : "closed-form"), "trajectory.duration=1"});
    const ClosedLoop loop(s);
    auto ctl = make_controller(s, loop.nominal(), c);
    const SimulationResult r = loop.run(*ctl);
    ASSERT_TRUE(r.ok()) << c << " on " << s.plant.engine << ": " << r.reason();
    for (int a = 0; a < 6; ++a) rmse[e][a] = r.metrics.rmse[a];
  }
  std::cout << "[ closed loop ] " << c << " RMSE closed-form / MuJoCo:";
  for (int a = 0; a < 6; ++a) {
    std::cout << " " << kAxisNames[a] << " " << rmse[0][a] << " / " << rmse[1][a];
    EXPECT_NEAR(rmse[1][a], rmse[0][a], 0.25 * rmse[0][a]) << c << " axis " << kAxisNames[a];
  }
  std::cout << "\n";
}
INSTANTIATE_TEST_SUITE_P(EveryController, MujocoClosedLoop,
                         ::testing::Values("pid", "ctc", "smc", "task-ismc", "hybrid-ismc"),
                         [](const ::testing::TestParamInfo<std::string>& i) {
                           std::string n = i.param;
                           for (char& ch : n)
                             if (ch == '-') ch = '_';
                           return n;
                         });

// A design on the MuJoCo plant: runs end to end, writes the MJCF beside its results, and gives
// the same result with 1 and 2 threads (each run owns its mjData; the mjModel is shared).
TEST(MujocoPlant, DesignOnMujocoSameResultWithOneAndTwoThreads) {
  test::TempDir dir;
  for (int threads : {1, 2}) {
    const auto r = test::run_cli(
        "design --scenario experiments/scenarios/quick.yaml --set plant.engine=mujoco"
        " --set trajectory.duration=0.25 --designer ga --budget 12 --seed 3 --quiet --threads " +
        std::to_string(threads) + " --out " + dir.file("t" + std::to_string(threads)));
    ASSERT_EQ(r.code, 0) << r.err;
  }
  auto result = [&](const char* t) {
    nlohmann::json j =
        nlohmann::json::parse(test::slurp(dir.file(std::string(t) + "/result.json")));
    j.erase("wall_time_s");
    j.erase("threads");
    return j;
  };
  EXPECT_EQ(result("t1"), result("t2"));
  // every evaluation, in order, without its last column (wall time)
  auto history = [&](const char* t) {
    std::vector<std::string> rows;
    std::istringstream in(test::slurp(dir.file(std::string(t) + "/history.csv")));
    for (std::string line; std::getline(in, line);) rows.push_back(line.substr(0, line.rfind(',')));
    return rows;
  };
  EXPECT_GT(history("t1").size(), 10u);
  EXPECT_EQ(history("t1"), history("t2"));
  EXPECT_GT(result("t1")["fitness"].get<double>(), 0.0);
  // the model written beside the results is one MuJoCo itself compiles: world, 12 leg bodies and
  // the platform; 6 connect constraints; 6 motors; 6 + 6 x 3 degrees of freedom
  char error[1000] = "";
  mjModel* m = mj_loadXML(dir.file("t1/plant.mjcf.xml").c_str(), nullptr, error, sizeof(error));
  ASSERT_NE(m, nullptr) << error;
  EXPECT_EQ(m->nbody, 14);
  EXPECT_EQ(m->neq, 6);
  EXPECT_EQ(m->nu, 6);
  EXPECT_EQ(m->nv, 24);
  mj_deleteModel(m);
  EXPECT_NE(test::slurp(dir.file("t1/scenario.yaml")).find("engine: mujoco"), std::string::npos);
}

}  // namespace
}  // namespace ismc
