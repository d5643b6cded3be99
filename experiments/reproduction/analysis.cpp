#include "experiments/reproduction/analysis.hpp"

#include <algorithm>
#include <chrono>

#include "benchmarks/harness/stats.hpp"
#include "core/control/controller_registry.hpp"
#include "core/control/gains.hpp"
#include "core/design/batch.hpp"
#include "core/sim/run_controller.hpp"

namespace ismc::repro {
namespace {

YAML::Node paper_gains(double phi) {
  YAML::Node n(YAML::NodeType::Map);
  const Vec6 c = paper_C1(), k = paper_K();
  for (int i = 0; i < 6; ++i) {
    n["C1"].push_back(c[i]);
    n["K"].push_back(k[i]);
  }
  n["phi"] = phi;
  return n;
}

using Clock = std::chrono::steady_clock;
double us_since(Clock::time_point t0, long n) {
  return std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / std::max(1L, n);
}

}  // namespace

std::vector<PhiRow> phi_study(const Scenario& s, const std::vector<double>& phis, int threads) {
  std::vector<PhiRow> rows;
  for (const char* c : {"task-ismc", "hybrid-ismc"})
    for (double phi : phis) rows.push_back({c, phi, true, "", {}});
  std::vector<Scenario> per(rows.size(), s);  // prepared before the parallel region
  for (std::size_t i = 0; i < rows.size(); ++i)
    per[i].controllers.parse(rows[i].controller, paper_gains(rows[i].phi), s.source);
  parallel_for(static_cast<int>(rows.size()), threads, [&](int i) {
    const ClosedLoop loop(per[i]);
    const SimulationResult r = run_controller(loop, rows[i].controller, {});
    rows[i].ok = r.ok();
    rows[i].reason = r.reason();
    rows[i].m = r.metrics;
  });
  return rows;
}

StepTiming time_control_steps(const Scenario& s, long samples, int repeats) {
  StepTiming t;
  t.samples = samples;
  t.repeats = repeats;
  const ClosedLoop loop(s);
  const PaperTrajectory traj(s.trajectory);
  Scenario sp = s;
  sp.controllers.parse("task-ismc", paper_gains(1.0), s.source);
  sp.controllers.parse("hybrid-ismc", paper_gains(1.0), s.source);
  auto task = make_controller(sp, loop.nominal(), "task-ismc");
  auto hybrid = make_controller(sp, loop.nominal(), "hybrid-ismc");
  // the measurements along the exact trajectory, prepared first (the same for both laws)
  const double dt = s.trajectory.duration / samples;
  std::vector<TrajectoryPoint> refs;
  std::vector<Measurement> meas;
  MeasurementChain sensors(loop.plant().geometry(), s.measurement);
  sensors.reset(traj.at(0).X);
  PoseKinematics k;
  for (long n = 0; n < samples; ++n) {
    refs.push_back(traj.at(n * dt));
    loop.plant().kinematics(refs.back().X, k);
    meas.push_back(sensors.sample(n * dt, {refs.back().X, refs.back().Xd}, k));
  }
  // the three timings interleaved in every repetition, so a slow spell of the machine hits all
  std::vector<double> fk, law_task, law_hybrid, task_fk;
  Vec6 sink = Vec6::Zero();
  for (int rep = 0; rep < repeats; ++rep) {
    {  // forward kinematics as the measurement chain runs it: warm-started Newton
      Vec6 X = refs.front().X;
      PoseKinematics kk;
      loop.plant().kinematics(X, kk);
      const auto t0 = Clock::now();
      for (long n = 0; n < samples; ++n)
        forward_kinematics(loop.plant().geometry(), meas[n].q, X, s.measurement.fk_iterations,
                           s.measurement.fk_tolerance, kk, true);
      fk.push_back(us_since(t0, samples));
      sink[0] += X[0];
    }
    for (auto* c : {task.get(), hybrid.get()}) {
      c->reset(meas.front(), refs.front());
      const auto t0 = Clock::now();
      for (long n = 0; n < samples; ++n) sink += c->control(n * dt, meas[n], refs[n]);
      (c == task.get() ? law_task : law_hybrid).push_back(us_since(t0, samples));
    }
    task_fk.push_back(law_task.back() + fk.back());
  }
  auto median_iqr = [](const std::vector<double>& v, double& med, StepTiming::Spread& iqr) {
    med = bench::quantile(v, 0.5);
    iqr = {bench::quantile(v, 0.25), bench::quantile(v, 0.75)};
  };
  median_iqr(fk, t.fk_us, t.fk_iqr);
  median_iqr(law_task, t.task_us, t.task_iqr);
  median_iqr(law_hybrid, t.hybrid_us, t.hybrid_iqr);
  median_iqr(task_fk, t.task_fk_us, t.task_fk_iqr);
  t.fk_us += 0 * sink[0];  // keep the loops' results alive
  return t;
}

Eq21Bound eq21_bound(const Scenario& s, long samples) {
  Eq21Bound b;
  const StewartModel nominal(s.model), plant(s.plant_params());
  const PaperTrajectory traj(s.trajectory);
  PoseKinematics kn, kp;
  for (long n = 0; n <= samples; ++n) {
    const TrajectoryPoint r = traj.at(s.trajectory.duration * n / samples);
    nominal.kinematics(r.X, kn);
    plant.kinematics(r.X, kp);
    const Vec6 friction = kp.JX.transpose() * plant.friction(kp.JX * r.Xd);
    const Vec6 d = plant.generalized_force(kp, r.Xd, r.Xdd) -
                   nominal.generalized_force(kn, r.Xd, r.Xdd) + friction;
    b.max_abs = b.max_abs.cwiseMax(d.cwiseAbs());
    b.max_norm = std::max(b.max_norm, d.norm());
  }
  return b;
}

Point paper_box_vertex() {
  Point x;
  for (const auto& var : paper_box("task-ismc").variables)
    x.push_back(var.parameter == "C1" ? var.lower : var.upper);
  return x;
}

VertexCheck vertex_check(const Scenario& ds, int threads) {
  VertexCheck v;
  const DesignSpace space = paper_box("task-ismc");
  const FitnessEvaluator f(ds, space);
  const BatchEvaluator batch(f, threads);
  v.x = paper_box_vertex();
  v.eval = batch.evaluate_batch({v.x})[0];
  v.bounds = diagnose_bounds(batch, v.x, v.eval.fitness, true);
  return v;
}

}  // namespace ismc::repro
