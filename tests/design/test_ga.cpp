// The GA's operators against MATLAB R2010 ga's definitions, and the GA against random search
// (issue 4 acceptance 2 and 3).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numeric>

#include "core/design/design_run.hpp"
#include "core/design/designer_registry.hpp"
#include "designers/ga/ga_operators.hpp"
#include "tests/designer_checks.hpp"
#include "tests/test_functions.hpp"

namespace ismc {
namespace {

TEST(GaOperators, RankScalingIsInverseSqrtRankAndSumsToParents) {
  const std::vector<double> fit{0.3, 0.9, 0.1, 0.5};  // ranks 3, 1, 4, 2
  const auto e = ga::scale_rank(fit, 32);
  EXPECT_NEAR(std::accumulate(e.begin(), e.end(), 0.0), 32.0, 1e-12);
  EXPECT_NEAR(e[1] / e[3], std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(e[1] / e[0], std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(e[1] / e[2], 2.0, 1e-12);
}

TEST(GaOperators, StochasticUniformGivesFloorOrCeilingOfExpectedCount) {
  Rng rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<double> fit(20);
    for (double& f : fit) f = u(rng);
    const auto e = ga::scale_rank(fit, 32);
    const auto parents = ga::select_stochastic_uniform(e, 32, rng);
    ASSERT_EQ(parents.size(), 32u);
    for (int i = 0; i < 20; ++i) {
      const long count = std::count(parents.begin(), parents.end(), i);
      EXPECT_GE(count, static_cast<long>(std::floor(e[i] - 1e-9))) << "individual " << i;
      EXPECT_LE(count, static_cast<long>(std::ceil(e[i] + 1e-9))) << "individual " << i;
    }
  }
}

TEST(GaOperators, ScatteredCrossoverTakesEachGeneFromOneParent) {
  Rng rng(3);
  const Point a{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  const Point b{-1, -2, -3, -4, -5, -6, -7, -8, -9, -10, -11, -12};
  int from_a = 0, total = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const Point c = ga::crossover_scattered(a, b, rng);
    for (std::size_t i = 0; i < c.size(); ++i) {
      ASSERT_TRUE(c[i] == a[i] || c[i] == b[i]);
      from_a += c[i] == a[i];
      ++total;
    }
  }
  EXPECT_NEAR(static_cast<double>(from_a) / total, 0.5, 0.03);  // a fair coin per gene
}

TEST(GaOperators, UniformMutationRateIsOnePercentWithinSamplingError) {
  Rng rng(11);
  const std::vector<double> lo(12, 0.0), hi(12, 1.0);
  const Point x(12, 2.0);  // outside [0, 1], so every mutated gene is visible
  long mutated = 0, genes = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const Point c = ga::mutate_uniform(x, 0.01, lo, hi, rng);
    for (std::size_t i = 0; i < c.size(); ++i) {
      if (c[i] != 2.0) {
        ++mutated;
        EXPECT_GE(c[i], 0.0);
        EXPECT_LE(c[i], 1.0);
      }
      ++genes;
    }
  }
  const double rate = static_cast<double>(mutated) / genes;
  const double sigma = std::sqrt(0.01 * 0.99 / genes);
  EXPECT_NEAR(rate, 0.01, 4 * sigma);
}

TEST(GaOperators, PaperGenerationHasTwoElitesFourteenCrossoverFourMutation) {
  const auto p = ga::plan_generation(20, 2, 0.8);
  EXPECT_EQ(p.elite, 2);
  EXPECT_EQ(p.crossover, 14);
  EXPECT_EQ(p.mutation, 4);
  EXPECT_EQ(p.parents(), 32);
}

TEST(GaOperators, GaussianAndAdaptiveMutationStayInBounds) {
  Rng rng(5);
  const std::vector<double> lo(12, -1.0), hi(12, 1.0);
  for (int t = 0; t < 1000; ++t) {
    const Point x(12, 0.9);
    for (const Point& c : {ga::mutate_gaussian(x, 1.0, 1.0, 3, 20, lo, hi, rng),
                           ga::mutate_adaptive_feasible(x, 0.5, lo, hi, rng)})
      for (double v : c) {
        EXPECT_GE(v, -1.0);
        EXPECT_LE(v, 1.0);
      }
  }
}

TEST(Ga, PaperSettingsUseExactly420Evaluations) {
  const auto f = test::shifted_sphere();
  auto ga = DesignerRegistry::instance().make("ga", YAML::Node(), "test");
  const DesignResult r = ga->design(f, Budget{100000, 0}, 1);
  EXPECT_EQ(r.evaluations, 420);
  EXPECT_EQ(r.termination, Termination::max_generations);
}

// Against random search at the GA's budget of 420 evaluations over 20 fixed seeds: a one-sided
// rank-sum test at the 1 % level (tests/designer_checks.hpp), since random search's median best
// itself varies from seed set to seed set.
TEST(Ga, BeatsRandomSearchOnShiftedSphereAndRastriginAtEqualBudget) {
  test::expect_versus_random("ga", 420, test::Versus::beats, test::Versus::beats);
}

TEST(Ga, UnknownOptionAndInvalidValuesAreRefused) {
  EXPECT_THROW(DesignerRegistry::instance().make("ga", YAML::Load("{popsize: 10}"), "f.yaml"),
               InputError);
  try {
    DesignerRegistry::instance().make("ga", YAML::Load("{mutation: cauchy}"), "f.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("design.ga.mutation"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("adaptive_feasible"), std::string::npos) << e.what();
  }
  EXPECT_THROW(DesignerRegistry::instance().make("ga", YAML::Load("{elite: 30}"), "f.yaml"),
               InputError);
}

// ---------------------------------------------------------------- one generation, assembled

// MATLAB's ga (stepGA, documented in "How the Genetic Algorithm Works"): the next generation is
// [elites; crossover children; mutation children]. The EliteCount fittest pass unchanged; then
// round(CrossoverFraction (N - EliteCount)) children, each from two selected parents, and the rest
// by mutating one selected parent; 2 x crossover + mutation parents are selected at once (here
// stochastic uniform on rank scaling). With the paper's settings (N = 20, 2 elites, 0.8): 2
// elites, 14 crossover children, 4 mutation children, 32 parents. Worked by hand: rank scaling
// gives rank r the expectation 32 / (sqrt(r) S), S = sum_{r=1..20} r^-1/2 = 7.5953, i.e.
// 4.213, 2.979, 2.432, 2.107, 1.884, ... 0.942; stochastic uniform selects each individual
// floor or ceil of that many times (the fittest 4 or 5 times, the last three 0 or 1 times).
// The children of generation 1 are traced back to their parents in the uniform random initial
// population gene by gene (scattered crossover takes each gene from one of its two parents;
// uniform mutation at rate 0.01 changes a gene or two). Later generations share genes between
// individuals, so a child's parents can no longer be told apart.
struct Traced {
  int self_crossed =
      0;  // crossover children equal to one parent: taken as a parent paired with itself
};

bool gene_wise_from(const Point& child, const Point& a, const Point& b) {
  for (std::size_t i = 0; i < child.size(); ++i)
    if (child[i] != a[i] && child[i] != b[i]) return false;
  return true;
}
int genes_differing(const Point& a, const Point& b) {
  int n = 0;
  for (std::size_t i = 0; i < a.size(); ++i) n += a[i] != b[i];
  return n;
}

// Individuals that are the same point (elites and unmutated children reappear) are one parent
// group; a group's parent count is bounded by the sums of its members' floors and ceilings.
Traced trace_generation(const std::vector<EvaluationRecord>& parents,
                        const std::vector<EvaluationRecord>& children, const std::string& where) {
  const int n = static_cast<int>(parents.size());
  Traced t;
  std::vector<int> order(n);  // by fitness, best first
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return parents[a].eval.fitness > parents[b].eval.fitness; });
  std::vector<int> reps;  // one index per distinct point
  std::vector<int> group(n);
  for (int a = 0; a < n; ++a) {
    group[a] = -1;
    for (int r : reps)
      if (parents[r].x == parents[a].x) group[a] = r;
    if (group[a] < 0) reps.push_back(group[a] = a);
  }
  std::vector<int> uses(n, 0);  // per group representative
  // elites: the two fittest, best first, unchanged (point and fitness)
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(children[k].x, parents[order[k]].x) << where << ": elite " << k;
    EXPECT_EQ(children[k].eval.fitness, parents[order[k]].eval.fitness) << where;
  }
  // 14 crossover children: every gene from one of two distinct parents, and no other pair
  for (int k = 2; k < 16; ++k) {
    const Point& c = children[k].x;
    std::vector<std::pair<int, int>> pairs;
    int copy = -1;
    for (std::size_t i = 0; i < reps.size(); ++i) {
      if (c == parents[reps[i]].x) copy = reps[i];
      for (std::size_t j = i + 1; j < reps.size(); ++j)
        if (gene_wise_from(c, parents[reps[i]].x, parents[reps[j]].x))
          pairs.emplace_back(reps[i], reps[j]);
    }
    // a parent paired with itself (a few per cent per child: the fittest is picked 4 or 5 times
    // in 32); all 12 genes from one of two different parents would have probability 2^-11
    if (copy >= 0) {
      ++t.self_crossed;
      uses[copy] += 2;
      continue;
    }
    EXPECT_EQ(pairs.size(), 1u) << where << ": child " << k << " is not a crossover of two parents";
    if (pairs.size() != 1) continue;
    ++uses[pairs[0].first];
    ++uses[pairs[0].second];
  }
  // 4 mutation children: one parent with at most 3 genes redrawn
  for (int k = 16; k < 20; ++k) {
    int best = -1, fewest = 1 << 30;
    for (int r : reps) {
      const int d = genes_differing(children[k].x, parents[r].x);
      if (d < fewest) fewest = d, best = r;
    }
    EXPECT_LE(fewest, 3) << where << ": child " << k << " is not a mutation of one parent";
    ++uses[best];
  }
  // selection counts against the hand-worked expectations
  double S = 0;
  for (int r = 1; r <= n; ++r) S += 1.0 / std::sqrt(r);
  std::vector<int> lo(n, 0), hi(n, 0);
  for (int r = 1; r <= n; ++r) {
    const double expected = 32.0 / (std::sqrt(r) * S);
    lo[group[order[r - 1]]] += static_cast<int>(std::floor(expected));
    hi[group[order[r - 1]]] += static_cast<int>(std::ceil(expected));
  }
  for (int r : reps) {
    EXPECT_LE(uses[r], hi[r]) << where << ": individual " << r;
    EXPECT_GE(uses[r], lo[r]) << where << ": individual " << r;
  }
  return t;
}

TEST(Ga, GenerationIsElitesThenCrossoverThenMutationChildrenOfSelectedParents) {
  EXPECT_NEAR(32.0 / 7.5953, 4.213, 1e-3);  // the hand-worked expectation of the fittest
  const auto f = test::shifted_sphere();
  int self_crossed = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    auto ga = DesignerRegistry::instance().make("ga", YAML::Node(), "test");
    DesignLog log(false);
    ga->design(f, Budget{40, 0}, seed, &log);
    ASSERT_EQ(log.records.size(), 40u);
    for (int i = 0; i < 40; ++i) ASSERT_EQ(log.records[i].iteration, i / 20);
    const std::vector<EvaluationRecord> parents(log.records.begin(), log.records.begin() + 20);
    const std::vector<EvaluationRecord> children(log.records.begin() + 20, log.records.end());
    const Traced t = trace_generation(parents, children, "seed " + std::to_string(seed));
    self_crossed += t.self_crossed;
  }
  std::cout << "crossover children of a parent paired with itself: " << self_crossed << " of 140\n";
}

// The evaluation cache (issue 25 item 4): with the same seed, the cached GA draws the same
// populations (evaluating consumes no random numbers), so its log must be exactly the uncached
// log's designs at their first occurrence, in that order. On the paper settings uniform mutation
// at rate 0.01 leaves most mutation children and every elite a copy, so the uncached GA repeats
// many designs: if the cache kept a repeat, or dropped a new design, the sequences would differ.
TEST(Ga, CacheEvaluatesEachDesignOnceAndOtherwiseRunsTheSameGa) {
  const auto f = test::shifted_sphere();
  auto plain = DesignerRegistry::instance().make("ga", YAML::Node(), "test");
  auto cached = DesignerRegistry::instance().make("ga", YAML::Load("{cache: true}"), "test");
  DesignLog a(false), b(false);
  const DesignResult ra = plain->design(f, Budget{420, 0}, 3, &a);
  const DesignResult rb = cached->design(f, Budget{420, 0}, 3, &b);
  std::vector<Point> first;  // the uncached log's designs at their first occurrence
  for (const auto& r : a.records)
    if (std::find(first.begin(), first.end(), r.x) == first.end()) first.push_back(r.x);
  ASSERT_LT(first.size(), a.records.size()) << "the uncached GA repeated no design";
  ASSERT_EQ(b.records.size(), first.size());
  for (std::size_t i = 0; i < first.size(); ++i) {
    EXPECT_EQ(b.records[i].x, first[i]) << i;
    EXPECT_EQ(b.records[i].eval.fitness, f.evaluate_batch({first[i]})[0].fitness) << i;
  }
  EXPECT_EQ(rb.evaluations, static_cast<long>(first.size()));
  EXPECT_EQ(rb.best.fitness, ra.best.fitness);  // the same designs: the same best
  EXPECT_EQ(rb.termination, Termination::max_generations);
  // with the generation limit raised, the cache spends the whole budget on distinct designs
  auto longer = DesignerRegistry::instance().make(
      "ga", YAML::Load("{cache: true, generations: 1000, stall_generations: 1000}"), "test");
  DesignLog c(false);
  const DesignResult rc = longer->design(f, Budget{420, 0}, 3, &c);
  EXPECT_EQ(rc.evaluations, 420);
  std::vector<Point> seen;
  for (const auto& r : c.records) {
    EXPECT_EQ(std::find(seen.begin(), seen.end(), r.x), seen.end()) << "a repeat";
    seen.push_back(r.x);
  }
}

}  // namespace
}  // namespace ismc
