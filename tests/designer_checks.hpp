#pragma once
// Shared checks for the library-backed designer families (tests/design/test_nlopt.cpp,
// test_ipopt.cpp, test_ceres.cpp, test_pagmo.cpp; issue 5): running a designer on a test function
// with an evaluation log, the budget and bounds checks, the rank-sum comparison with `random` over
// fixed seeds, and the 1-thread / 2-thread comparison of the full evaluation sequence.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "core/design/design_run.hpp"
#include "core/design/designer_registry.hpp"
#include "tests/test_functions.hpp"

namespace ismc::test {

// Whether a family was built (an optional library may be missing).
inline bool family_built(const std::string& family) {
  for (const auto& d : DesignerRegistry::instance().list())
    if (d.name == family) return true;
  return false;
}

struct Run {
  DesignResult result;
  DesignLog log{false};
};

inline Run run_designer(const std::string& name, const Objective& f, long budget,
                        std::uint64_t seed, const std::string& options = "") {
  Run r;
  auto d = DesignerRegistry::instance().make(
      name, options.empty() ? YAML::Node() : YAML::Load(options), "test");
  r.result = d->design(f, Budget{budget, 0}, seed, &r.log);
  return r;
}

// Every evaluation logged, in order, none beyond the budget, every point inside the bounds.
inline void expect_budget_and_bounds(const Run& r, const Objective& f, long budget,
                                     const std::string& name) {
  EXPECT_LE(r.result.evaluations, budget) << name;
  EXPECT_EQ(static_cast<long>(r.log.records.size()), r.result.evaluations) << name;
  long outside = 0;
  for (std::size_t i = 0; i < r.log.records.size(); ++i) {
    EXPECT_EQ(r.log.records[i].index, static_cast<long>(i)) << name;
    for (int k = 0; k < f.dimension(); ++k)
      outside += !(r.log.records[i].x[k] >= f.lower()[k] && r.log.records[i].x[k] <= f.upper()[k]);
  }
  EXPECT_EQ(outside, 0) << name << ": coordinates outside the bounds";
}

// Seeds per designer in the comparison with random search.
constexpr int kComparisonSeeds = 20;

inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return 0.5 * (v[(v.size() - 1) / 2] + v[v.size() / 2]);
}

// Best -ln f over seeds 1..seeds at `budget`; checks budget and bounds of every run on the way.
inline std::vector<double> best_over_seeds(const std::string& name, const TestFunction& f,
                                           long budget, const std::string& options = "",
                                           int seeds = kComparisonSeeds) {
  std::vector<double> best;
  for (int seed = 1; seed <= seeds; ++seed) {
    const Run r = run_designer(name, f, budget, static_cast<std::uint64_t>(seed), options);
    expect_budget_and_bounds(r, f, budget, name + " seed " + std::to_string(seed));
    best.push_back(r.result.best_x.empty() ? INFINITY : f.value(r.result.best_x));
  }
  return best;
}

// `random` at the same budget, computed once per (function, budget).
inline const std::vector<double>& random_best(const std::string& fname, const TestFunction& f,
                                              long budget) {
  static std::map<std::pair<std::string, long>, std::vector<double>> cache;
  const auto key = std::make_pair(fname, budget);
  const auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  return cache[key] = best_over_seeds("random", f, budget);
}

// One-sided Mann-Whitney rank-sum test that `a` is stochastically smaller than `b`: the normal
// approximation's z of U = #{(i, j): a_i < b_j} + #ties / 2 (large when a is smaller), written
// here and not taken from the benchmark harness so that the check does not depend on the code the
// suites use. Ties are rare (continuous values) and left uncorrected, which only lowers z.
inline double rank_sum_z(const std::vector<double>& a, const std::vector<double>& b) {
  double u = 0;
  for (double x : a)
    for (double y : b) u += x < y ? 1.0 : (x == y ? 0.5 : 0.0);
  const double n = static_cast<double>(a.size()), m = static_cast<double>(b.size());
  return (u - n * m / 2) / std::sqrt(n * m * (n + m + 1) / 12);
}

// z above this: a beats b at the one-sided 1 % level.
constexpr double kOnePercentZ = 2.326;

// Compared with random search at equal budget on the shifted sphere and on the shifted Rastrigin
// over kComparisonSeeds seeds each. `expect` says, per function, whether the designer must beat
// random (rank-sum, one-sided 1 %) or, where it is not expected to, at least must not be beaten by
// it at that level. Random search's median best has a seed-to-seed spread (about 2 on the sphere,
// 4 on Rastrigin at 420 evaluations), so a bare comparison of medians proves nothing.
enum class Versus { beats, no_worse };
inline void expect_versus_random(const std::string& name, long budget, Versus on_sphere,
                                 Versus on_rastrigin, const std::string& options = "") {
  const auto sphere = shifted_sphere();
  const auto rastrigin = shifted_rastrigin();
  for (const auto& [fname, f, expect] : {std::tuple{"sphere", &sphere, on_sphere},
                                         std::tuple{"rastrigin", &rastrigin, on_rastrigin}}) {
    const std::vector<double> d = best_over_seeds(name, *f, budget, options);
    const std::vector<double>& rnd = random_best(fname, *f, budget);
    const double z = rank_sum_z(d, rnd);
    std::cout << name << " @" << budget << " on the shifted " << fname << ": median best "
              << median(d) << " (random " << median(rnd) << "), rank-sum z = " << z << "\n";
    if (expect == Versus::beats)
      EXPECT_GT(z, kOnePercentZ) << name << " does not beat random on the shifted " << fname;
    else
      EXPECT_GT(z, -kOnePercentZ) << name << " is beaten by random on the shifted " << fname;
  }
}

// A local or gradient-based designer reaches -ln f <= 1e-6 on the 12-D shifted sphere within
// 5000 evaluations, inside the bounds and the budget.
inline void expect_converges_on_sphere(const std::string& name, const std::string& options = "",
                                       long budget = 5000) {
  const auto f = shifted_sphere();
  const Run r = run_designer(name, f, budget, 1, options);
  expect_budget_and_bounds(r, f, budget, name);
  ASSERT_FALSE(r.result.best_x.empty()) << name;
  const double best = f.value(r.result.best_x);
  std::cout << name << ": sphere best " << best << " after " << r.result.evaluations
            << " evaluations (" << r.result.termination << ": " << r.result.message << ")\n";
  EXPECT_LE(best, 1e-6) << name << ": " << r.result.message;
}

// Same seed, same result with 1 and 2 threads: best point, fitness, evaluation count and the full
// sequence of evaluated points.
inline void expect_thread_independent(const std::string& name, bool rastrigin, long budget,
                                      std::uint64_t seed = 5, const std::string& options = "") {
  const auto f1 = rastrigin ? shifted_rastrigin(12, 1) : shifted_sphere(12, 1);
  const auto f2 = rastrigin ? shifted_rastrigin(12, 2) : shifted_sphere(12, 2);
  const Run a = run_designer(name, f1, budget, seed, options);
  const Run b = run_designer(name, f2, budget, seed, options);
  EXPECT_EQ(a.result.best_x, b.result.best_x) << name;
  EXPECT_EQ(a.result.best.fitness, b.result.best.fitness) << name;
  EXPECT_EQ(a.result.evaluations, b.result.evaluations) << name;
  EXPECT_EQ(a.result.termination, b.result.termination) << name;
  ASSERT_EQ(a.log.records.size(), b.log.records.size()) << name;
  EXPECT_GT(a.log.records.size(), 1u) << name;
  for (std::size_t i = 0; i < a.log.records.size(); ++i) {
    ASSERT_EQ(a.log.records[i].x, b.log.records[i].x) << name << " evaluation " << i;
    ASSERT_EQ(a.log.records[i].eval.fitness, b.log.records[i].eval.fitness) << name << " " << i;
    ASSERT_EQ(a.log.records[i].iteration, b.log.records[i].iteration) << name << " " << i;
  }
}

// Asking for an unknown sub-algorithm is an InputError listing the known ones.
inline void expect_unknown_algorithm_refused(const std::string& family,
                                             const std::vector<std::string>& some_known) {
  try {
    DesignerRegistry::instance().make(family + ":NO_SUCH_ALG", YAML::Node(), "test");
    ADD_FAILURE() << family << ": no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("NO_SUCH_ALG"), std::string::npos) << what;
    for (const auto& k : some_known) EXPECT_NE(what.find(k), std::string::npos) << what;
  }
  try {
    DesignerRegistry::instance().make(family, YAML::Node(), "test");
    ADD_FAILURE() << family << " without :ALG: no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    for (const auto& k : some_known) EXPECT_NE(what.find(k), std::string::npos) << what;
  }
}

}  // namespace ismc::test
