// Micro-benchmarks of the closed loop (docs/benchmarks.md#micro-benchmarks): one control step of
// each controller, and one 10 s paper-scenario task-ismc run (1e5 RK4 steps at 1e-4 s).
#include <benchmark/benchmark.h>

#include "core/control/controller_registry.hpp"
#include "core/io/scenario.hpp"
#include "core/sim/simulation.hpp"

namespace ismc {
namespace {

const Scenario& paper() {
  static const Scenario s = load_scenario("experiments/scenarios/paper.yaml");
  return s;
}

void BM_ControlStep(benchmark::State& st, const std::string& name) {
  const ClosedLoop loop(paper());
  auto c = make_controller(paper(), loop.nominal(), name);
  const PaperTrajectory traj(paper().trajectory);
  MeasurementChain sensors(loop.plant().geometry(), paper().measurement);
  const TrajectoryPoint ref = traj.at(1.0);
  PlantState x{ref.X + Vec6::Constant(1e-5), ref.Xd};
  PoseKinematics k;
  loop.plant().kinematics(x.X, k);
  sensors.reset(ref.X);
  const Measurement& m = sensors.sample(1.0, x, k);
  c->reset(m, ref);
  for (auto _ : st) benchmark::DoNotOptimize(c->control(1.0, m, ref));
}
BENCHMARK_CAPTURE(BM_ControlStep, pid, std::string("pid"));
BENCHMARK_CAPTURE(BM_ControlStep, ctc, std::string("ctc"));
BENCHMARK_CAPTURE(BM_ControlStep, smc, std::string("smc"));
BENCHMARK_CAPTURE(BM_ControlStep, task_ismc, std::string("task-ismc"));
BENCHMARK_CAPTURE(BM_ControlStep, hybrid_ismc, std::string("hybrid-ismc"));

void BM_MeasurementSample(benchmark::State& st) {
  const ClosedLoop loop(paper());
  MeasurementChain sensors(loop.plant().geometry(), paper().measurement);
  const TrajectoryPoint ref = PaperTrajectory(paper().trajectory).at(1.0);
  PlantState x{ref.X, ref.Xd};
  PoseKinematics k;
  loop.plant().kinematics(x.X, k);
  sensors.reset(ref.X);
  for (auto _ : st) benchmark::DoNotOptimize(sensors.sample(1.0, x, k));
}
BENCHMARK(BM_MeasurementSample);

void BM_PaperRunTaskIsmc10s(benchmark::State& st) {
  const ClosedLoop loop(paper());
  for (auto _ : st) {
    auto c = make_controller(paper(), loop.nominal(), "task-ismc");
    benchmark::DoNotOptimize(loop.run(*c));
  }
}
BENCHMARK(BM_PaperRunTaskIsmc10s)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace ismc
