// Micro-benchmark of one paper-scenario fitness evaluation (docs/benchmarks.md#performance-targets:
// <= 0.3 s).
#include <benchmark/benchmark.h>

#include <string>

#include "core/control/controller_registry.hpp"
#include "core/design/fitness.hpp"
#include "core/io/scenario.hpp"
#include "core/sim/lockstep.hpp"

namespace ismc {
namespace {

void BM_PaperFitnessEvaluation(benchmark::State& st) {
  const Scenario s = load_scenario("experiments/scenarios/paper.yaml");
  const FitnessEvaluator f(s, paper_box("task-ismc"));
  const Point x{150, 150, 150, 150, 150, 150, 8000, 8000, 8000, 8000, 8000, 8000};
  for (auto _ : st) benchmark::DoNotOptimize(f.evaluate(x));
}
BENCHMARK(BM_PaperFitnessEvaluation)->Unit(benchmark::kMillisecond)->Iterations(3);

// The same work per evaluation on both paths, side by side in one run: 8 different candidates of
// the paper box on one thread, one by one on the scalar path and as one pack on the lock-step
// path (its widest instruction set here). Time is per batch of 8; `ismc bench micro` reports the
// ratio (docs/performance.md#lock-step-evaluation).
std::vector<Point> paper_batch() {
  std::vector<Point> xs;
  for (int i = 0; i < 8; ++i) {
    Point x;
    for (int j = 0; j < 6; ++j) x.push_back(110 + 30 * ((i + j) % 5));
    for (int j = 0; j < 6; ++j) x.push_back(6000 + 1500 * ((i * 3 + j) % 7));
    xs.push_back(x);
  }
  return xs;
}
void run_batch_of_8(benchmark::State& st, const Scenario& s, const std::string& controller) {
  const bool lockstep = st.range(0) == 1;
  // the scalar arm: ClosedLoop::run (single evaluations of a lock-step evaluator run the kernel)
  const FitnessEvaluator f(s, paper_box(controller), lockstep ? simd_set() : SimdSet::none);
  const std::vector<Point> xs = paper_batch();
  if (lockstep && f.evaluator().rfind("lock-step", 0) != 0) {
    st.SkipWithError(f.evaluator().c_str());
    return;
  }
  for (auto _ : st) {
    if (lockstep) {
      benchmark::DoNotOptimize(f.evaluate_batch(xs, 1));
    } else {
      for (const Point& x : xs) benchmark::DoNotOptimize(f.evaluate(x));
    }
  }
  st.SetLabel(lockstep ? f.evaluator() : "scalar");
}
void BM_PaperBatchOf8(benchmark::State& st) {
  run_batch_of_8(st, load_scenario("experiments/scenarios/paper.yaml"), "task-ismc");
}
BENCHMARK(BM_PaperBatchOf8)
    ->ArgName("lockstep")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2);
// The configurations the lock-step path serves since it runs every law: the hybrid ISMC on the
// paper scenario, and the task-space ISMC with sensor noise on lengths and rates.
void BM_HybridBatchOf8(benchmark::State& st) {
  run_batch_of_8(st, load_scenario("experiments/scenarios/paper.yaml"), "hybrid-ismc");
}
BENCHMARK(BM_HybridBatchOf8)
    ->ArgName("lockstep")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2);
void BM_NoisyTaskBatchOf8(benchmark::State& st) {
  Scenario s = load_scenario("experiments/scenarios/paper.yaml");
  s.measurement.length_noise = 1e-7;
  s.measurement.rate_noise = 1e-5;
  run_batch_of_8(st, s, "task-ismc");
}
BENCHMARK(BM_NoisyTaskBatchOf8)
    ->ArgName("lockstep")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2);

// Single evaluations, one by one, of the same 8 candidates: on the scalar ClosedLoop::run
// (onelane:0) and on the kernel's plain one-lane instantiation (onelane:1), which single
// evaluations run wherever the kernel serves the problem. Time per 8 evaluations.
void BM_PaperOneLane(benchmark::State& st) {
  const Scenario s = load_scenario("experiments/scenarios/paper.yaml");
  const bool one_lane = st.range(0) == 1;
  const FitnessEvaluator f(s, paper_box("task-ismc"), one_lane ? simd_set() : SimdSet::none);
  if (one_lane && f.evaluator().rfind("lock-step", 0) != 0) {
    st.SkipWithError(f.evaluator().c_str());
    return;
  }
  const std::vector<Point> xs = paper_batch();
  for (auto _ : st)
    for (const Point& x : xs) benchmark::DoNotOptimize(f.evaluate(x));
  st.SetLabel(one_lane ? "one-lane kernel" : "scalar");
}
BENCHMARK(BM_PaperOneLane)
    ->ArgName("onelane")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2);

// The roofline figures of results/scaling (docs/performance.md#floating-point-work): the 8
// candidates of BM_PaperBatchOf8 counted on the one-lane kernel (core/sim/one_lane.hpp), then
// timed as one batch on the widest instruction set. Counters: the floating-point operations
// (additions, multiplications, divisions, square roots) and the divisions of one lane's control
// step, the kernel's own sine, cosine and tanh evaluations of a step (core/sim/lane_math.hpp,
// whose operations are among the others: evaluator version 2 calls no C library function per
// lane), and the achieved rate (FLOPS).
void BM_PaperKernelRoofline(benchmark::State& st) {
  const Scenario s = load_scenario("experiments/scenarios/paper.yaml");
  const DesignSpace space = paper_box("task-ismc");
  const FitnessEvaluator f(s, space);
  if (f.evaluator().rfind("lock-step", 0) != 0) {
    st.SkipWithError(f.evaluator().c_str());
    return;
  }
  const ClosedLoop loop(s);
  const LockstepLoop packs(loop, "task-ismc");
  const auto proto = s.controllers.share("task-ismc");
  const std::vector<int> bound = proto->bind(space.names(), "task-ismc", "", "design.space");
  const std::vector<Point> xs = paper_batch();
  lockstep::OperationCount n;
  for (const Point& x : xs) {
    LaneParameters p;
    if (!packs.parameters(*proto, bound, x.data(), p)) {
      st.SkipWithError("a candidate outside its parameter's range");
      return;
    }
    n += packs.count_operations(p, nullptr);
  }
  for (auto _ : st) benchmark::DoNotOptimize(f.evaluate_batch(xs, 1));
  // a fused multiply-add is two floating-point operations (one instruction)
  const double flops = static_cast<double>(n.add + n.mul + 2 * n.fma + n.div + n.sqrt);
  const double steps = static_cast<double>(n.steps);
  st.counters["flop_per_lane_step"] = flops / steps;
  st.counters["add_per_lane_step"] = static_cast<double>(n.add) / steps;
  st.counters["mul_per_lane_step"] = static_cast<double>(n.mul) / steps;
  st.counters["fma_per_lane_step"] = static_cast<double>(n.fma) / steps;
  st.counters["div_per_lane_step"] = static_cast<double>(n.div) / steps;
  st.counters["sqrt_per_lane_step"] = static_cast<double>(n.sqrt) / steps;
  st.counters["other_per_lane_step"] = static_cast<double>(n.other) / steps;
  st.counters["lane_math_per_lane_step"] = static_cast<double>(n.sin + n.cos + n.tanh) / steps;
  st.counters["FLOPS"] = benchmark::Counter(flops, benchmark::Counter::kIsIterationInvariantRate);
  st.SetLabel(f.evaluator());
}
BENCHMARK(BM_PaperKernelRoofline)->Unit(benchmark::kMillisecond)->Iterations(2);

// Candidate to controller, the per-evaluation overhead outside the simulation: the typed path
// (copy the parsed parameters, write the bound doubles) against the YAML round trip it replaced
// (parse the parameters' YAML text, write the variables into the tree, validate and build).
struct CandidateSetup {
  Scenario s = load_scenario("experiments/scenarios/paper.yaml");
  DesignSpace space = paper_box("task-ismc");
  const ControllerEntry& entry = ControllerRegistry::instance().get("task-ismc");
  StewartModel nominal{s.model};
  ControlContext ctx = control_context(s);
  Point x{150, 150, 150, 150, 150, 150, 8000, 8000, 8000, 8000, 8000, 8000};
};

void BM_CandidateToControllerTyped(benchmark::State& st) {
  CandidateSetup c;
  const auto proto = c.s.controllers.share("task-ismc");
  const std::vector<int> bound = proto->bind(c.space.names(), "task-ismc", "", "design.space");
  for (auto _ : st)
    benchmark::DoNotOptimize(proto->make(bound, c.x.data(), c.nominal, c.ctx, nullptr));
}
BENCHMARK(BM_CandidateToControllerTyped)->Unit(benchmark::kNanosecond);

void BM_CandidateToControllerYamlRoundTrip(benchmark::State& st) {
  CandidateSetup c;
  const std::string text = to_yaml(c.s.controllers.at("task-ismc").yaml());
  for (auto _ : st) {
    YAML::Node params = YAML::Load(text);
    c.space.apply(c.x, params);
    benchmark::DoNotOptimize(
        c.entry.prototype(params, "design candidate", "controllers.task-ismc.")
            ->make(c.nominal, c.ctx));
  }
}
BENCHMARK(BM_CandidateToControllerYamlRoundTrip)->Unit(benchmark::kNanosecond);

}  // namespace
}  // namespace ismc
