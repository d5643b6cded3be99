// The GA's operators against MATLAB R2010 ga's definitions, and the GA against random search
// (issue 4 acceptance 2 and 3).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/design/designer_registry.hpp"
#include "designers/ga/ga_operators.hpp"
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
  EXPECT_EQ(r.termination, "max_generations");
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return 0.5 * (v[(v.size() - 1) / 2] + v[v.size() / 2]);
}

// Median best -ln f over 15 fixed seeds at the GA's budget of 420 evaluations.
double median_best(const std::string& designer, const test::TestFunction& f) {
  std::vector<double> best;
  for (std::uint64_t seed = 1; seed <= 15; ++seed) {
    auto d = DesignerRegistry::instance().make(designer, YAML::Node(), "test");
    best.push_back(f.value(d->design(f, Budget{420, 0}, seed).best_x));
  }
  return median(best);
}

TEST(Ga, BeatsRandomSearchOnShiftedSphereAtEqualBudget) {
  const auto f = test::shifted_sphere();
  const double ga = median_best("ga", f), rnd = median_best("random", f);
  std::cout << "sphere median best: ga " << ga << ", random " << rnd << "\n";
  EXPECT_LT(ga, rnd);
}

TEST(Ga, BeatsRandomSearchOnShiftedRastriginAtEqualBudget) {
  const auto f = test::shifted_rastrigin();
  const double ga = median_best("ga", f), rnd = median_best("random", f);
  std::cout << "rastrigin median best: ga " << ga << ", random " << rnd << "\n";
  EXPECT_LT(ga, rnd);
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

}  // namespace
}  // namespace ismc
