#include "benchmarks/harness/scaling.hpp"

#include <algorithm>
#include <chrono>
#include <iostream>
#include <sstream>

#include "core/design/batch.hpp"
#include "core/util/rng.hpp"
#include "core/util/version.hpp"

namespace ismc::bench {
namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return 0.5 * (v[(v.size() - 1) / 2] + v[v.size() / 2]);
}

std::vector<Point> random_points(const DesignSpace& space, int n, std::uint64_t seed) {
  Rng rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Point> pts(n, Point(space.dimension()));
  for (auto& x : pts)
    for (int i = 0; i < space.dimension(); ++i)
      x[i] =
          space.variables[i].lower + u(rng) * (space.variables[i].upper - space.variables[i].lower);
  return pts;
}

double seconds_of(const std::function<void()>& fn) {
  const auto t0 = std::chrono::steady_clock::now();
  fn();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The problem every rank measures: the paper box of task-space ISMC on the scenario.
DesignSpace scaling_space() { return paper_box("task-ismc"); }

}  // namespace

void serve_scaling(const Scenario& s, const ScalingOptions& o,
                   const std::function<void(const BatchEvaluator&)>& serve) {
  // the same evaluators in the same order as run_scaling
  const FitnessEvaluator scalar(s, scaling_space(), SimdSet::none);
  const FitnessEvaluator f(s, scaling_space());
  for (const FitnessEvaluator* fe : {&scalar, &f})
    for (int t = 1; t <= o.max_threads; ++t) serve(BatchEvaluator(*fe, t));
}

nlohmann::json run_scaling(const Scenario& s, const ScalingOptions& o) {
  nlohmann::json out;
  out["scenario"] = s.name;
  out["version"] = kVersion;
  out["batch"] = o.batch;
  out["repeats"] = o.repeats;
  const DesignSpace space = scaling_space();
  // the scalar reference path and the fast path side by side (docs/performance.md)
  const FitnessEvaluator scalar(s, space, SimdSet::none);
  const FitnessEvaluator f(s, space);
  const std::vector<Point> pts = random_points(space, o.batch, 1);
  out["evaluator"] = f.evaluator();

  // evaluations per second for 1..N threads, on this process and then on every rank; speed-up
  // and efficiency against the same path on 1 thread, `vs_scalar` against the scalar path on 1
  std::vector<Evaluation> reference;
  double rate1 = 0, scalar1 = 0;
  bool identical = true;
  const auto same = [&](const std::vector<Evaluation>& ev) {
    for (std::size_t i = 0; i < ev.size(); ++i)
      identical =
          identical && ev[i].fitness == reference[i].fitness && ev[i].terms == reference[i].terms;
  };
  const auto row = [&](const std::string& path, int ranks, int t,
                       const std::vector<double>& times) {
    const double rate = o.batch / median(times);
    if (ranks == 1 && t == 1) rate1 = rate;
    if (path == "scalar" && ranks == 1 && t == 1) scalar1 = rate;
    nlohmann::json r{{"evaluator", path},
                     {"ranks", ranks},
                     {"threads", t},
                     {"median_batch_s", median(times)},
                     {"evaluations_per_s", rate},
                     {"speedup", rate / rate1},
                     {"efficiency", rate / (ranks * t * rate1)},
                     {"vs_scalar", rate / scalar1}};
    if (o.progress)
      std::cerr << "scaling: " << path << ", " << ranks << " rank(s) x " << t
                << " thread(s): " << rate << " evaluations/s\n";
    return r;
  };
  for (const FitnessEvaluator* fe : {&scalar, &f}) {
    const std::string path = fe == &scalar ? "scalar" : "fast";
    // each path against its own 1-thread result (the two paths differ in the last bits since
    // evaluator version 2: docs/performance.md)
    reference.clear();
    nlohmann::json ranked = nlohmann::json::array();
    for (int t = 1; t <= o.max_threads; ++t) {
      const BatchEvaluator batch(*fe, t);
      std::vector<double> times;
      std::vector<Evaluation> ev;
      for (int r = 0; r < o.repeats; ++r)
        times.push_back(seconds_of([&] { ev = batch.evaluate_batch(pts); }));
      if (reference.empty()) reference = ev;
      same(ev);
      out["threads"].push_back(row(path, 1, t, times));
      if (o.ranks > 1) {
        std::unique_ptr<Objective> spread = o.distribute(batch);
        times.clear();
        for (int r = 0; r < o.repeats; ++r)
          times.push_back(seconds_of([&] { ev = spread->evaluate_batch(pts); }));
        same(ev);
        ranked.push_back(row(path, o.ranks, t, times));
      }
    }
    // rows in order: every thread count at 1 rank, then at N
    for (const auto& r : ranked) out["threads"].push_back(r);
  }
  out["identical_across_threads"] = identical;

  // one evaluation against trajectory duration (single thread)
  for (double d : o.durations) {
    Scenario sd = s;
    sd.trajectory.duration = d;
    const FitnessEvaluator fd(sd, space);
    std::vector<double> times;
    for (int r = 0; r < o.repeats; ++r) times.push_back(seconds_of([&] { fd.evaluate(pts[0]); }));
    out["duration"].push_back({{"duration_s", d}, {"median_evaluation_s", median(times)}});
    if (o.progress) std::cerr << "scaling: duration " << d << " s: " << median(times) << " s\n";
  }

  // one GA generation (a batch of the population) against population size, all threads
  const BatchEvaluator batch(f, o.max_threads);
  for (int n : o.populations) {
    const std::vector<Point> gen = random_points(space, n, 2);
    std::vector<double> times;
    for (int r = 0; r < std::max(1, o.repeats / 2); ++r)
      times.push_back(seconds_of([&] { batch.evaluate_batch(gen); }));
    out["population"].push_back(
        {{"population", n}, {"threads", o.max_threads}, {"median_generation_s", median(times)}});
    if (o.progress) std::cerr << "scaling: population " << n << ": " << median(times) << " s\n";
  }
  return out;
}

std::string scaling_markdown(const nlohmann::json& j) {
  std::ostringstream os;
  os.precision(4);
  os << "Evaluators: `scalar` is the reference path, `fast` is " << j.value("evaluator", "?")
     << ".\n\n| evaluator | ranks | threads | median batch (s) | evaluations/s | speed-up | "
        "efficiency | vs scalar on 1 thread |\n|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : j["threads"])
    os << "| " << r.value("evaluator", "scalar") << " | " << r.value("ranks", 1) << " | "
       << r["threads"].get<int>() << " | " << r["median_batch_s"].get<double>() << " | "
       << r["evaluations_per_s"].get<double>() << " | " << r["speedup"].get<double>() << " | "
       << 100 * r["efficiency"].get<double>() << " % | " << r.value("vs_scalar", 1.0) << " |\n";
  os << "\nResults identical at every rank and thread count: "
     << (j["identical_across_threads"].get<bool>() ? "yes" : "NO") << "\n\n";
  os << "| trajectory duration (s) | median evaluation (s, 1 thread) |\n|---|---|\n";
  for (const auto& r : j["duration"])
    os << "| " << r["duration_s"].get<double>() << " | " << r["median_evaluation_s"].get<double>()
       << " |\n";
  os << "\n| population | threads | median generation (s) |\n|---|---|---|\n";
  for (const auto& r : j["population"])
    os << "| " << r["population"].get<int>() << " | " << r["threads"].get<int>() << " | "
       << r["median_generation_s"].get<double>() << " |\n";
  return os.str();
}

}  // namespace ismc::bench
