// Micro-benchmarks of the model (docs/benchmarks.md#micro-benchmarks): IK, Jacobian, FK, M/V/G, one
// RK4 plant step, one plant step of each engine.
#include <benchmark/benchmark.h>

#include "core/io/scenario.hpp"
#include "core/model/trajectory.hpp"
#include "core/sim/plant_engine.hpp"

namespace ismc {
namespace {

const StewartModel& model() {
  static const StewartModel m{perturbed(ModelParams{}, Perturbation{})};
  return m;
}
const TrajectoryPoint& state() {
  static const TrajectoryPoint p = PaperTrajectory(TrajectoryParams{}).at(1.3);
  return p;
}

void BM_InverseKinematics(benchmark::State& st) {
  Vec6 X = state().X;
  for (auto _ : st) {
    benchmark::DoNotOptimize(leg_lengths(model().geometry(), X));
    X[0] += 1e-12;
  }
}
BENCHMARK(BM_InverseKinematics);

void BM_KinematicsAndJacobian(benchmark::State& st) {
  PoseKinematics k;
  Vec6 X = state().X;
  for (auto _ : st) {
    model().kinematics(X, k);
    benchmark::DoNotOptimize(k.JX);
    X[0] += 1e-12;
  }
}
BENCHMARK(BM_KinematicsAndJacobian);

// Warm-started FK from a pose 1e-4 away, 2 Newton iterations (the in-loop setting).
void BM_ForwardKinematics2Iter(benchmark::State& st) {
  const Vec6 q = leg_lengths(model().geometry(), state().X);
  PoseKinematics k;
  for (auto _ : st) {
    Vec6 X = state().X + Vec6::Constant(1e-4);
    benchmark::DoNotOptimize(forward_kinematics(model().geometry(), q, X, 2, 1e-12, k));
  }
}
BENCHMARK(BM_ForwardKinematics2Iter);

void BM_MassMatrix(benchmark::State& st) {
  PoseKinematics k;
  model().kinematics(state().X, k);
  for (auto _ : st) benchmark::DoNotOptimize(model().mass_matrix(k));
}
BENCHMARK(BM_MassMatrix);

void BM_BiasVXdPlusG(benchmark::State& st) {
  PoseKinematics k;
  model().kinematics(state().X, k);
  for (auto _ : st) benchmark::DoNotOptimize(model().bias(k, state().Xd));
}
BENCHMARK(BM_BiasVXdPlusG);

void BM_ForwardDynamics(benchmark::State& st) {
  PoseKinematics k;
  model().kinematics(state().X, k);
  const Vec6 tau = Vec6::Constant(300);
  for (auto _ : st) benchmark::DoNotOptimize(model().forward_dynamics(k, state().Xd, tau));
}
BENCHMARK(BM_ForwardDynamics);

void BM_Rk4PlantStepWithLegs(benchmark::State& st) {
  PoseKinematics k;
  PlantState x{state().X, state().Xd};
  const PlantState x0 = x;
  const Vec6 tau = model().inverse_dynamics((model().kinematics(x.X, k), k), x.Xd, state().Xdd);
  long n = 0;
  for (auto _ : st) {
    x = rk4_step(model(), x, tau, 0.0, 1e-4, k);
    if (++n % 1000 == 0) {  // stay near the trajectory
      x = x0;
      model().kinematics(x.X, k);
    }
    benchmark::DoNotOptimize(x);
  }
}
BENCHMARK(BM_Rk4PlantStepWithLegs);

// One plant step of each engine (plant.engine) on the paper platform, through the interface the
// closed loop uses (the step, its state read-back and the kinematics of the new pose), so
// `ismc bench micro` can put them side by side with their ratio.
void BM_PlantStep(benchmark::State& st, const std::string& engine) {
  Scenario s;
  try {
    s = default_scenario({"plant.engine=" + engine});
  } catch (const std::exception& e) {  // an engine this build does not have
    st.SkipWithError(e.what());
    return;
  }
  const auto plant = make_plant_engine(s);
  PoseKinematics k;
  const StewartModel& m = model();
  m.kinematics(state().X, k);
  const Vec6 tau = m.inverse_dynamics(k, state().Xd, state().Xdd);
  auto run = plant->start({state().X, state().Xd});
  long n = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(run->step(tau, 0.0, s.simulation.step, k, nullptr));
    if (++n % 1000 == 0) {  // stay near the trajectory
      st.PauseTiming();
      run = plant->start({state().X, state().Xd});
      m.kinematics(state().X, k);
      st.ResumeTiming();
    }
  }
}
BENCHMARK_CAPTURE(BM_PlantStep, closed_form, std::string("closed-form"));
BENCHMARK_CAPTURE(BM_PlantStep, mujoco, std::string("mujoco"));

}  // namespace
}  // namespace ismc
