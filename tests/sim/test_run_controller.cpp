// run_controller (core/sim/run_controller.hpp): what ismc simulate, ismc reproduce and the Python
// module run. Where the kernel serves the loop it runs the kernel's plain one-lane instantiation,
// and its result and its logged time series must be ClosedLoop::run's bit for bit, for every
// control law, with and without sensor noise, on massless legs, with control held over several
// steps and with lagging legs; failing runs included. Where the kernel does not serve the loop it
// must say why and run ClosedLoop::run.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "core/io/scenario.hpp"
#include "core/sim/lockstep.hpp"
#include "core/sim/run_controller.hpp"
#include "tests/evaluation_checks.hpp"

namespace ismc {
namespace {

using test::same_run;

bool same_rows(const std::vector<Vec6>& a, const std::vector<Vec6>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::memcmp(a[i].data(), b[i].data(), sizeof(double) * 6) != 0) return false;
  return true;
}

// Every logged signal, the same rows with the same bits; the first that differs, if one does.
std::string series_difference(const TimeSeries& a, const TimeSeries& b) {
  if (a.t != b.t) return "t";
  const std::pair<const char*, const std::vector<Vec6> TimeSeries::*> kSignals[] = {
      {"Xd", &TimeSeries::Xd}, {"X", &TimeSeries::X},     {"X_hat", &TimeSeries::X_hat},
      {"q", &TimeSeries::q},   {"tau", &TimeSeries::tau}, {"s", &TimeSeries::s},
      {"u1", &TimeSeries::u1}};
  for (const auto& [name, signal] : kSignals)
    if (!same_rows(a.*signal, b.*signal)) return name;
  return "";
}

SimulationResult closed_loop(const ClosedLoop& loop, const std::string& controller,
                             const RunOptions& opt) {
  const auto c = make_controller(loop.scenario(), loop.nominal(), controller);
  return loop.run(*c, opt);
}

struct Variant {
  const char* name;
  void (*apply)(Scenario&);
};
const Variant kVariants[] = {
    {"no noise", [](Scenario&) {}},
    {"noise",
     [](Scenario& s) {
       s.measurement.length_noise = 3e-7;
       s.measurement.rate_noise = 2e-5;
       s.measurement.seed = 23;
     }},
    {"massless legs, quantised lengths",
     [](Scenario& s) {
       s.model.massless_legs = true;
       s.measurement.length_quantization = 1e-6;
     }},
    {"control every 4 steps without hold compensation",
     [](Scenario& s) {
       s.simulation.control_every = 4;
       s.simulation.hold_compensation = false;
     }},
    {"lagging, force-limited legs",
     [](Scenario& s) {
       s.plant.actuator.model = ActuatorModel::first_order;
       s.plant.actuator.bandwidth = 60;
       s.plant.actuator.force_limit = 4000;
     }},
};

TEST(RunController, TheOneLaneKernelLogsClosedLoopRunsSeriesBitForBitForEveryLawAndVariant) {
  if (simd_set() == SimdSet::none) GTEST_SKIP() << "this build has no lock-step evaluator";
  int runs = 0, failed = 0;
  for (const char* controller : {"task-ismc", "smc", "ctc", "hybrid-ismc", "pid"})
    for (const Variant& v : kVariants) {
      SCOPED_TRACE(std::string(controller) + ", " + v.name);
      Scenario s = load_scenario("experiments/scenarios/quick.yaml");
      s.simulation.log_every = 3;
      v.apply(s);
      const ClosedLoop loop(s);
      RunOptions opt;
      opt.log = true;
      std::string path;
      const SimulationResult kernel = run_controller(loop, controller, opt, &path);
      EXPECT_EQ(path, "one-lane kernel");
      const SimulationResult ref = closed_loop(loop, controller, opt);
      EXPECT_TRUE(same_run(kernel, ref))
          << "'" << kernel.reason() << "' / '" << ref.reason() << "'";
      EXPECT_EQ(series_difference(kernel.series, ref.series), "");
      // every third control sample up to the end of the run
      EXPECT_EQ(static_cast<long>(ref.series.t.size()), (ref.metrics.samples + 2) / 3);
      EXPECT_GE(ref.series.t.size(), ref.ok() ? 2u : 1u);
      failed += !ref.ok();
      ++runs;
    }
  EXPECT_EQ(runs, 25);
  // pid's scenario gains are unstable at quick.yaml's 1 ms sample, so its runs fail part-way:
  // the series of a failing run are compared too
  EXPECT_GE(failed, 1);
}

TEST(RunController, AShorterDurationEndsTheKernelsRunWhereClosedLoopRunEndsIt) {
  if (simd_set() == SimdSet::none) GTEST_SKIP() << "this build has no lock-step evaluator";
  const Scenario s = load_scenario("experiments/scenarios/quick.yaml");
  const ClosedLoop loop(s);
  RunOptions opt;
  opt.duration = 0.1;
  opt.log = true;
  const SimulationResult kernel = run_controller(loop, "hybrid-ismc", opt);
  const SimulationResult ref = closed_loop(loop, "hybrid-ismc", opt);
  ASSERT_TRUE(ref.ok()) << ref.reason();
  EXPECT_NEAR(kernel.t_end, 0.1, 1e-12);
  EXPECT_TRUE(same_run(kernel, ref));
  EXPECT_EQ(series_difference(kernel.series, ref.series), "");
}

TEST(RunController, WhereTheKernelDoesNotServeTheLoopItRunsClosedLoopRunAndSaysWhy) {
  Scenario s = load_scenario("experiments/scenarios/quick.yaml");
  std::string path;
  RunOptions truth;
  truth.true_perturbation = true;
  const ClosedLoop loop(s);
  const SimulationResult r = run_controller(loop, "task-ismc", truth, &path);
  EXPECT_EQ(path, "ClosedLoop::run (the kernel does not compute unmatched_true)");
  EXPECT_GT(r.metrics.unmatched_true, 0.0);  // only ClosedLoop::run computes it
  s.measurement.exact = true;
  const ClosedLoop exact(s);
  run_controller(exact, "smc", {}, &path);
  EXPECT_EQ(path.rfind("ClosedLoop::run (", 0), 0u) << path;
  EXPECT_NE(path.find("measurement.exact"), std::string::npos) << path;
}

}  // namespace
}  // namespace ismc
