// Closed-loop behaviour of the paper's controllers (issue 3 acceptance 1-5).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <map>
#include <tuple>

#include "core/control/controller_registry.hpp"
#include "core/control/gains.hpp"
#include "core/control/sliding_surface.hpp"
#include "core/io/scenario.hpp"
#include "core/sim/simulation.hpp"
#include "tests/cli_support.hpp"

namespace ismc {
namespace {

SimulationResult simulate(const Scenario& s, const std::string& controller, bool log = false,
                          const Disturbance* d = nullptr) {
  const ClosedLoop loop(s);
  auto c = make_controller(s, loop.nominal(), controller);
  RunOptions opt;
  opt.log = log;
  opt.disturbance = d;
  return loop.run(*c, opt);
}

double max_norm(const TimeSeries::Signal& v) {
  double m = 0;
  for (const auto& x : v) m = std::max(m, x.norm());
  return m;
}

// Nominal plant + exact measurement: every perturbation is absent, so the ISM surface stays at
// zero and the switching part does nothing: task-ismc tracks exactly like its nominal part (ctc).
TEST(ClosedLoop, NominalExactTaskIsmcStaysOnSurfaceAndEqualsCtc) {
  Scenario s =
      load_scenario("experiments/scenarios/paper.yaml",
                    {"perturbed_plant=false", "measurement.exact=true", "simulation.log_every=1"});
  const SimulationResult ismc = simulate(s, "task-ismc", true);
  const SimulationResult ctc = simulate(s, "ctc", true);
  ASSERT_TRUE(ismc.ok()) << ismc.reason();
  ASSERT_TRUE(ctc.ok()) << ctc.reason();
  EXPECT_NEAR(ismc.t_end, 10.0, 1e-9);
  EXPECT_LT(max_norm(ismc.series.s), 1e-6);
  std::cout << "max |s| = " << max_norm(ismc.series.s) << "\n";
  ASSERT_EQ(ismc.series.X.size(), ctc.series.X.size());
  // The two runs differ only by the switching wrench w1 = K s/(|s| + phi), the acceleration
  // da = M^-1 w1 it adds. The computed-torque loop makes every axis e'' + Kd e' + Kp e = -da_i,
  // critically damped (Kd^2 = 4 Kp), whose impulse response t exp(-sqrt(Kp) t) is positive with
  // integral 1/Kp: so |X_task-ismc,i - X_ctc,i| <= max_t |da_i| / Kp_i on every axis. Here w1 is
  // nearly constant, so the difference comes within 1 % of the bound (the step response has no
  // overshoot); the 2 % allowance covers what the continuous, linear picture leaves out (the
  // 1e-4 s sampling, omega dt = 0.02, and M varying along the path).
  const IsmcGains g;
  const ClosedLoop nominal_loop(s);
  const StewartModel& model = nominal_loop.nominal();
  Vec6 diff = Vec6::Zero(), bound = Vec6::Zero();
  for (std::size_t i = 0; i < ismc.series.X.size(); ++i) {
    diff = diff.cwiseMax((ismc.series.X[i] - ctc.series.X[i]).cwiseAbs());
    PoseKinematics k;
    model.kinematics(ismc.series.X[i], k);
    const Vec6 w1 = g.K.cwiseProduct(switching(ismc.series.s[i], g.phi));
    bound = bound.cwiseMax(model.mass_matrix(k).ldlt().solve(w1).cwiseAbs().cwiseQuotient(g.pd.Kp));
  }
  std::cout << "max |X_task-ismc - X_ctc| per axis = " << diff.transpose()
            << "\nbound max |M^-1 w1| / Kp per axis  = " << bound.transpose() << "\n";
  EXPECT_GT(diff.maxCoeff(), 0.0);  // the switching part acts, however little
  for (int a = 0; a < 6; ++a) EXPECT_LE(diff[a], 1.02 * bound[a]) << "axis " << kAxisNames[a];
}

// Paper scenario (perturbed plant, quantised legs, 2-iteration FK): the switching part must buy
// something over the nominal controller in every axis. Shorter horizon than the paper's 10 s.
// Every run must reach the end (a run that fails early reports metrics of the part it ran, and a
// controller that blows up at once would "win" with a tiny RMSE). Measured RMSE ratios over 2 s:
// ctc / task-ismc 19-222 (y smallest), pid / hybrid-ismc 6.4-10 (z smallest); checked: a factor
// of 10 and 5 in every axis. A hybrid switching gain cut to a fifth leaves a ratio of 3.6 (z):
// below the margin, as a real loss of the switching part's benefit must be.
TEST(ClosedLoop, PaperScenarioIsmcBeatsItsBaselinesInEveryAxis) {
  Scenario s = load_scenario("experiments/scenarios/paper.yaml", {"trajectory.duration=2"});
  std::map<std::string, Metrics> m;
  for (const char* c : {"task-ismc", "ctc", "hybrid-ismc", "pid"}) {
    const SimulationResult r = simulate(s, c);
    ASSERT_TRUE(r.ok()) << c << ": " << r.reason();
    ASSERT_NEAR(r.t_end, 2.0, 1e-9) << c;
    m[c] = r.metrics;
  }
  for (const auto& [better, baseline, margin] :
       {std::tuple{"task-ismc", "ctc", 10.0}, std::tuple{"hybrid-ismc", "pid", 5.0}})
    for (int a = 0; a < 6; ++a) {
      const double ratio = m[baseline].rmse[a] / m[better].rmse[a];
      std::cout << baseline << " / " << better << " RMSE, axis " << kAxisNames[a] << ": " << ratio
                << "\n";
      EXPECT_GT(ratio, margin) << better << " vs " << baseline << ", axis " << kAxisNames[a];
    }
}

// Started off the trajectory, simple SMC has to reach its surface s = e_dot + Lambda e; the ISM
// surfaces subtract their initial values and start at s(0) = 0.
TEST(ClosedLoop, SmcHasReachingPhaseIsmHasNone) {
  Scenario s = load_scenario("experiments/scenarios/quick.yaml",
                             {"simulation.initial_offset=[0.002, -0.002, 0.001, 0, 0.002, 0]"});
  const SimulationResult smc = simulate(s, "smc", true);
  ASSERT_TRUE(smc.ok()) << smc.reason();
  const double s0 = smc.series.s.front().norm();
  EXPECT_GT(s0, 0.1);
  // |s| decreases from its initial value: down by 10x within 0.1 s
  const std::size_t k = static_cast<std::size_t>(0.1 / s.simulation.step);
  EXPECT_LT(smc.series.s.at(k).norm(), 0.1 * s0);
  for (const char* c : {"task-ismc", "hybrid-ismc"}) {
    const SimulationResult r = simulate(s, c, true);
    ASSERT_TRUE(r.ok()) << c << ": " << r.reason();
    EXPECT_LT(r.series.s.front().norm(), 1e-12) << c;
    EXPECT_LT(r.metrics.s0_norm, 1e-12) << c;
  }
}

// A matched disturbance wrench w(t) with |w| <= W acts on the nominal plant. In the boundary
// layer s/(|s| + phi) the switching balances it at |sigma| = |K^-1 w|: a gain of 3 W keeps
// |s| <= phi/2 (inside the layer); a gain of W/10 cannot balance it and |s| leaves the layer.
TEST(ClosedLoop, SwitchingGainAboveDisturbanceBoundKeepsSlidingVariableInsideBoundaryLayer) {
  const double W = 300.0;  // N (and N m): bound on every component and on the norm
  const Disturbance d = [W](double t, const PlantState&) {
    Vec6 w;
    for (int i = 0; i < 6; ++i) w[i] = std::sin(2.0 * t + i) / std::sqrt(6.0);
    return Vec6(W * w / std::max(1.0, w.norm()));
  };
  auto run_with_gain = [&](double K) {
    Scenario s = load_scenario(
        "experiments/scenarios/quick.yaml",
        {"perturbed_plant=false", "measurement.exact=true", "simulation.step=1e-4",
         "controllers.task-ismc.K=" + std::to_string(K), "controllers.task-ismc.phi=0.05"});
    return simulate(s, "task-ismc", true, &d);
  };
  const SimulationResult strong = run_with_gain(3.0 * W);
  const SimulationResult weak = run_with_gain(0.1 * W);
  ASSERT_TRUE(strong.ok()) << strong.reason();
  EXPECT_LT(max_norm(strong.series.s), 0.05);
  EXPECT_GT(max_norm(weak.series.s), 0.05);
}

class NanController : public Controller {
 public:
  void reset(const Measurement&, const TrajectoryPoint&) override {}
  Vec6 control(double t, const Measurement&, const TrajectoryPoint&) override {
    return t > 0.05 ? Vec6::Constant(std::nan("")) : Vec6::Constant(93.0);
  }
};

TEST(ClosedLoop, NonFiniteControlEndsRunWithReason) {
  const Scenario s = load_scenario("experiments/scenarios/quick.yaml");
  const ClosedLoop loop(s);
  NanController c;
  const SimulationResult r = loop.run(c);
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.reason().find("non-finite leg force"), std::string::npos) << r.reason();
  EXPECT_LT(r.t_end, 0.1);
}

TEST(ClosedLoop, LegPastItsLimitEndsRunAndSimulateStillWritesOutputs) {
  test::TempDir dir;
  const auto r = test::run_cli(
      "simulate --scenario experiments/scenarios/quick.yaml --controller task-ismc "
      "--set simulation.leg_length_max=1.6 --out " +
      dir.path.string() + " --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto metrics = nlohmann::json::parse(test::slurp(dir.file("metrics.json")));
  EXPECT_EQ(metrics["status"], "failed");
  EXPECT_NE(metrics["reason"].get<std::string>().find("outside [1, 1.6] m"), std::string::npos)
      << metrics["reason"];
  EXPECT_TRUE(std::filesystem::file_size(dir.file("timeseries.csv")) > 100);
  EXPECT_TRUE(std::filesystem::exists(dir.file("scenario.yaml")));
}

// A failure while running (here: an output file cannot be written, a directory is in its way) is
// exit code 1 with a message naming the file; bad input would be 2.
TEST(ClosedLoop, SimulateThatCannotWriteItsOutputExits1NamingTheFile) {
  test::TempDir dir;
  std::filesystem::create_directories(dir.file("o/timeseries.csv.tmp"));
  const auto r = test::run_cli(
      "simulate --scenario experiments/scenarios/quick.yaml "
      "--controller task-ismc --out " +
      dir.file("o") + " --quiet");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("failure"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(dir.file("o/timeseries.csv.tmp")), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("o/metrics.json")));
}

TEST(ClosedLoop, SimulateWritesMetricsKeyedByAxis) {
  test::TempDir dir;
  const auto r = test::run_cli(
      "simulate --scenario experiments/scenarios/quick.yaml "
      "--controller hybrid-ismc --out " +
      dir.path.string() + " --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto m = nlohmann::json::parse(test::slurp(dir.file("metrics.json")));
  EXPECT_EQ(m["status"], "ok");
  for (const char* key : {"rmse", "mse", "max_abs_error"})
    for (const char* axis : kAxisNames) EXPECT_TRUE(m[key].contains(axis)) << key << " " << axis;
  // the resolved scenario can be run again as it is
  const auto again = test::run_cli("simulate --scenario " + dir.file("scenario.yaml") + " --out " +
                                   dir.file("again") + " --quiet");
  ASSERT_EQ(again.code, 0) << again.err;
  const auto m2 = nlohmann::json::parse(test::slurp(dir.file("again/metrics.json")));
  EXPECT_EQ(m2["rmse"], m["rmse"]);
}

}  // namespace
}  // namespace ismc
