// Micro-benchmark of one paper-scenario fitness evaluation (docs/benchmarks.md#performance-targets:
// <= 0.3 s).
#include <benchmark/benchmark.h>

#include "core/design/fitness.hpp"

namespace ismc {
namespace {

void BM_PaperFitnessEvaluation(benchmark::State& st) {
  const Scenario s = load_scenario("experiments/scenarios/paper.yaml");
  const FitnessEvaluator f(s, paper_box("task-ismc"));
  const Point x{150, 150, 150, 150, 150, 150, 8000, 8000, 8000, 8000, 8000, 8000};
  for (auto _ : st) benchmark::DoNotOptimize(f.evaluate(x));
}
BENCHMARK(BM_PaperFitnessEvaluation)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace ismc
