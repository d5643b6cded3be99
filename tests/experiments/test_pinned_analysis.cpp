// The reproduction's analyses pinned to values known without the code under test (issue 25
// item 7; experiments/reproduction/analysis.cpp, printed in REPORT.md): the paper box's vertex,
// the eq. 21 bound where it must vanish or scale exactly, and the phi study's rows, each the
// closed loop of its own controller and boundary layer.
#include <gtest/gtest.h>

#include "core/control/gains.hpp"
#include "core/io/scenario.hpp"
#include "core/sim/run_controller.hpp"
#include "experiments/reproduction/analysis.hpp"

namespace ismc::repro {
namespace {

// Every C1 at the paper box's lower bound 100, every K at its upper bound 15000, in the box's
// variable order C1_1..C1_6, K_1..K_6.
TEST(PinnedAnalysis, ThePaperBoxVertexIsC1AtOneHundredAndKAtFifteenThousand) {
  EXPECT_EQ(paper_box_vertex(),
            (Point{100, 100, 100, 100, 100, 100, 15000, 15000, 15000, 15000, 15000, 15000}));
}

// Eq. 21's lumped perturbation d = w_plant - w_nominal + J^T f_friction along the trajectory:
//   plant = nominal (perturbed_plant false, no friction): d = 0 at every sample
//   masses nominal, friction viscous only (c_v q_dot): d = J^T c_v J Xd is linear in c_v, so
//     c_v = 40 gives exactly twice the bound of c_v = 20 (and a non-zero one)
//   friction none, platform mass and inertia x (1 + a): d = a w_platform is linear in a, so
//     a = 0.5 gives twice the bound of a = 0.25
TEST(PinnedAnalysis, TheEq21BoundVanishesForTheNominalPlantAndScalesWithEachPerturbation) {
  Scenario s = load_scenario("experiments/scenarios/quick.yaml");
  s.perturbed_plant = false;
  const Eq21Bound none = eq21_bound(s, 200);
  EXPECT_EQ(none.max_norm, 0.0);
  EXPECT_EQ(none.max_abs, Vec6::Zero());

  s.perturbed_plant = true;
  s.perturbation.platform_mass_factor = 1;
  s.perturbation.platform_inertia_factor = 1;
  s.perturbation.leg_mass_factor = 1;
  s.perturbation.friction = {20.0, 0.0, 1e-3};
  const Eq21Bound v20 = eq21_bound(s, 200);
  s.perturbation.friction.viscous = 40.0;
  const Eq21Bound v40 = eq21_bound(s, 200);
  EXPECT_GT(v20.max_norm, 0.0);
  EXPECT_NEAR(v40.max_norm, 2 * v20.max_norm, 1e-9 * v20.max_norm);
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(v40.max_abs[i], 2 * v20.max_abs[i], 1e-9 * v20.max_norm) << "axis " << i;

  s.perturbation.friction = {0.0, 0.0, 1e-3};
  s.perturbation.platform_mass_factor = s.perturbation.platform_inertia_factor = 1.25;
  const Eq21Bound a25 = eq21_bound(s, 200);
  s.perturbation.platform_mass_factor = s.perturbation.platform_inertia_factor = 1.5;
  const Eq21Bound a50 = eq21_bound(s, 200);
  EXPECT_GT(a25.max_norm, 0.0);
  EXPECT_NEAR(a50.max_norm, 2 * a25.max_norm, 1e-9 * a25.max_norm);
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(a50.max_abs[i], 2 * a25.max_abs[i], 1e-9 * a25.max_norm) << "axis " << i;
}

// The phi study: task-ismc at every phi, then hybrid-ismc at every phi, each row the closed loop
// of that controller at the paper's gains with that boundary layer, run on its own here.
TEST(PinnedAnalysis, EachPhiStudyRowIsItsOwnControllerAndBoundaryLayer) {
  const Scenario s = load_scenario("experiments/scenarios/quick.yaml");
  const std::vector<double> phis{0.0, 2.0};
  const auto rows = phi_study(s, phis, 1);
  ASSERT_EQ(rows.size(), 4u);
  const char* controller[] = {"task-ismc", "task-ismc", "hybrid-ismc", "hybrid-ismc"};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(rows[i].controller, controller[i]);
    EXPECT_EQ(rows[i].phi, phis[i % 2]);
    Scenario own = s;
    YAML::Node gains(YAML::NodeType::Map);
    for (int k = 0; k < 6; ++k) {
      gains["C1"].push_back(paper_C1()[k]);
      gains["K"].push_back(paper_K()[k]);
    }
    gains["phi"] = phis[i % 2];
    own.controllers.parse(controller[i], gains, s.source);
    const ClosedLoop loop(own);
    const SimulationResult r = run_controller(loop, controller[i], {});
    EXPECT_EQ(rows[i].ok, r.ok()) << i;
    EXPECT_EQ(rows[i].m.c_s, r.metrics.c_s) << controller[i] << " phi " << phis[i % 2];
    EXPECT_EQ(rows[i].m.tv_u1, r.metrics.tv_u1) << controller[i] << " phi " << phis[i % 2];
  }
  EXPECT_NE(rows[0].m.tv_u1, rows[1].m.tv_u1);  // the sign law chatters more than phi = 2
  EXPECT_NE(rows[0].m.c_s, rows[2].m.c_s);      // the two controllers differ
}

}  // namespace
}  // namespace ismc::repro
