// run_controller (core/sim/run_controller.hpp): what ismc simulate, ismc reproduce and the Python
// module run. Where the kernel serves the loop it runs the kernel's plain one-lane instantiation:
// its result must be a SIMD pack's lane bit for bit, and on a run that ends its metrics and every
// logged signal must agree with ClosedLoop::run (the reference implementation, with the C
// library's sine, cosine and tanh) to test::kScalarTolerance, for every control law, with and
// without sensor noise, on massless legs, with control held over several steps and with lagging
// legs. A failing run must fail on both. Where the kernel does not serve the loop it must say why
// and run ClosedLoop::run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/io/scenario.hpp"
#include "core/sim/lockstep.hpp"
#include "core/sim/run_controller.hpp"
#include "tests/evaluation_checks.hpp"

namespace ismc {
namespace {

using test::same_run;

// The first logged signal of `a` that is not `b`'s to the tolerance (relative to the signal's
// largest value), or that has other rows; empty if none.
std::string series_difference(const TimeSeries& a, const TimeSeries& b) {
  if (a.t != b.t) return "t";
  const std::pair<const char*, const TimeSeries::Signal TimeSeries::*> kSignals[] = {
      {"Xd", &TimeSeries::Xd}, {"X", &TimeSeries::X},     {"X_hat", &TimeSeries::X_hat},
      {"q", &TimeSeries::q},   {"tau", &TimeSeries::tau}, {"s", &TimeSeries::s},
      {"u1", &TimeSeries::u1}};
  for (const auto& [name, signal] : kSignals) {
    const TimeSeries::Signal &x = a.*signal, &y = b.*signal;
    if (x.size() != y.size()) return name;
    double scale = 0, diff = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      scale = std::max(scale, y[i].cwiseAbs().maxCoeff());
      diff = std::max(diff, (x[i] - y[i]).cwiseAbs().maxCoeff());
    }
    if (!(diff <= test::kScalarTolerance * scale)) return name;
  }
  return "";
}

// Every metric within the tolerance of `b`'s, relative to each.
bool metrics_agree(const SimulationResult& a, const SimulationResult& b) {
  bool agree = true;
  struct Compare {
    bool& agree;
    void operator()(const char*, bool, const Vec6& x, const Vec6& y) const {
      for (int i = 0; i < 6; ++i) (*this)("", false, x[i], y[i]);
    }
    void operator()(const char*, bool, double x, double y) const {
      agree = agree && std::abs(x - y) <= test::kScalarTolerance * std::abs(y) + 1e-300;
    }
    void operator()(const char*, bool, long x, long y) const { agree = agree && x == y; }
  };
  visit_metrics(Compare{agree}, a.metrics, b.metrics);
  return agree;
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
    {"exact measurement", [](Scenario& s) { s.measurement.exact = true; }},
    {"lagging, force-limited legs",
     [](Scenario& s) {
       s.plant.actuator.model = ActuatorModel::first_order;
       s.plant.actuator.bandwidth = 60;
       s.plant.actuator.force_limit = 4000;
     }},
};

TEST(RunController, TheOneLaneKernelIsAPacksLaneAndLogsClosedLoopRunsSeriesToToleranceForEveryLaw) {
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
      // the same implementation as a pack's lane
      const LockstepLoop packs(loop, controller);
      LaneParameters p;
      ASSERT_TRUE(packs.parameters(s.controllers.at(controller), {}, nullptr, p));
      EXPECT_TRUE(same_run(kernel, packs.run({p, p}, simd_set())[1]));
      // every third control sample up to the end of the run
      EXPECT_EQ(static_cast<long>(kernel.series.t.size()), (kernel.metrics.samples + 2) / 3);
      EXPECT_GE(kernel.series.t.size(), kernel.ok() ? 2u : 1u);
      const SimulationResult ref = closed_loop(loop, controller, opt);
      EXPECT_EQ(kernel.ok(), ref.ok()) << "'" << kernel.reason() << "' / '" << ref.reason() << "'";
      if (kernel.ok() && ref.ok()) {
        EXPECT_EQ(kernel.t_end, ref.t_end);
        EXPECT_TRUE(metrics_agree(kernel, ref));
        EXPECT_EQ(series_difference(kernel.series, ref.series), "");
      }
      failed += !ref.ok();
      ++runs;
    }
  EXPECT_EQ(runs, 30);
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
  EXPECT_EQ(kernel.t_end, ref.t_end);
  EXPECT_TRUE(metrics_agree(kernel, ref));
  EXPECT_EQ(series_difference(kernel.series, ref.series), "");
}

// The kernel's condition check asks the scalar loop's estimate only where its own bound cannot
// decide (lockstep_kernel.hpp, condition_bound): with limits from far above the trajectory's
// condition numbers to below them, the run must fail by condition where ClosedLoop::run (which
// asks the estimate every time) fails, at the same step, with its condition number to rounding.
// Between the limit and half of it the estimate decides; below half, the bound.
TEST(RunController, AConditionFailureIsClosedLoopRunsAtTheSameStepWithItsConditionNumber) {
  if (simd_set() == SimdSet::none) GTEST_SKIP() << "this build has no lock-step evaluator";
  int failed = 0, passed = 0;
  for (double limit = 1.5; limit < 300; limit *= 1.25) {
    SCOPED_TRACE("max_jacobian_condition " + std::to_string(limit));
    Scenario s = load_scenario("experiments/scenarios/quick.yaml");
    s.simulation.max_jacobian_condition = limit;
    const ClosedLoop loop(s);
    const SimulationResult kernel = run_controller(loop, "task-ismc", {});
    const SimulationResult ref = closed_loop(loop, "task-ismc", {});
    ASSERT_EQ(kernel.failure.kind, ref.failure.kind)
        << "'" << kernel.reason() << "' / '" << ref.reason() << "'";
    if (ref.failure.kind == FailureKind::condition) {
      EXPECT_EQ(kernel.failure.time, ref.failure.time);
      EXPECT_NEAR(kernel.failure.value, ref.failure.value, 1e-9 * ref.failure.value);
      ++failed;
    }
    passed += ref.ok();
  }
  EXPECT_GE(failed, 3);
  EXPECT_GE(passed, 3);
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
  const Disturbance push = [](double, const PlantState&) { return Vec6::Zero().eval(); };
  RunOptions pushed;
  pushed.disturbance = &push;
  run_controller(loop, "smc", pushed, &path);
  EXPECT_EQ(path, "ClosedLoop::run (the kernel has no disturbance input)");
}

}  // namespace
}  // namespace ismc
