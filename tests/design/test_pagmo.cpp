// pagmo:ALG (issue 5): every algorithm beats random search at equal budget on the shifted sphere
// and on Rastrigin, stays inside the bounds and within the budget, evaluates each generation as
// one batch, and does not depend on the thread count.
#include <gtest/gtest.h>

#include <set>

#include "tests/designer_checks.hpp"

namespace ismc {
namespace {

const std::vector<std::string> kAlgorithms{"sga",  "de",  "sade",    "de1220",    "cmaes",
                                           "xnes", "pso", "pso_gen", "bee_colony"};
constexpr long kComparisonBudget = 420;

class Pagmo : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    if (!test::family_built("pagmo")) GTEST_SKIP() << "pagmo family not built";
  }
  std::string name() const { return "pagmo:" + GetParam(); }
};
std::string param_name(const ::testing::TestParamInfo<std::string>& i) { return i.param; }

// Every pagmo algorithm is expected to beat random search on both functions: each evolves a
// population (at most 20 here) from its first generation on. Measured rank-sum z over 20 seeds:
// >= 5.2 for all but bee_colony (3.1 on the sphere, 4.7 on Rastrigin); beating needs z > 2.33.
TEST_P(Pagmo, BeatsRandomSearchAtEqualBudget) {
  test::expect_versus_random(name(), kComparisonBudget, test::Versus::beats, test::Versus::beats);
}

TEST_P(Pagmo, SameResultWithOneAndTwoThreads) {
  test::expect_thread_independent(name(), true, 200);
}

// Each generation is one batch: the evaluations of one iteration are consecutive records; no
// point is evaluated that the run does not ask for (pso and bee_colony, whose points may depend on
// earlier points of the same generation, evaluate one point at a time by default). The budget is
// used up to less than one generation.
TEST_P(Pagmo, UsesTheBudgetInOneBatchPerGeneration) {
  const auto f = test::shifted_rastrigin();
  const auto r = test::run_designer(name(), f, 420, 3);
  std::cout << name() << ": " << r.result.message << "\n";
  test::expect_budget_and_bounds(r, f, 420, name());
  EXPECT_GT(r.result.evaluations, 420 - 2 * 20) << r.result.message;
  EXPECT_EQ(r.result.termination, Termination::budget) << r.result.message;
  std::set<int> seen;
  for (std::size_t i = 0; i < r.log.records.size(); ++i) {
    const int it = r.log.records[i].iteration;
    if (i > 0 && it == r.log.records[i - 1].iteration) continue;
    EXPECT_TRUE(seen.insert(it).second) << name() << ": iteration " << it << " split";
  }
  EXPECT_EQ(r.result.details.value("speculative_unused", -1L), 0L) << r.result.message;
  const bool asynchronous = GetParam() == "pso" || GetParam() == "bee_colony";
  if (!asynchronous) {
    EXPECT_EQ(static_cast<long>(seen.size()), r.result.details.value("batches", -1L));
  } else {
    EXPECT_EQ(r.result.evaluations, r.result.details.value("batches", -1L));
  }
}

INSTANTIATE_TEST_SUITE_P(Pagmo, Pagmo, ::testing::ValuesIn(kAlgorithms), param_name);

TEST(PagmoFamily, UnknownAlgorithmListsTheKnownOnes) {
  if (!test::family_built("pagmo")) GTEST_SKIP();
  test::expect_unknown_algorithm_refused("pagmo", {"sga", "de", "cmaes", "bee_colony"});
}

// With `speculative`, pso's generations are batches too; the points the true run never asks for
// are evaluated, logged and counted, and reported.
TEST(PagmoFamily, SpeculativeBatchesOfPsoCountAgainstTheBudget) {
  if (!test::family_built("pagmo")) GTEST_SKIP();
  const auto f = test::shifted_rastrigin();
  const auto r = test::run_designer("pagmo:pso", f, 420, 3, "{speculative: true}");
  test::expect_budget_and_bounds(r, f, 420, "pagmo:pso");
  EXPECT_EQ(r.result.details.value("batch", ""), "generation");
  EXPECT_LT(r.result.details.value("batches", 1000L), 100L);
  EXPECT_GT(r.result.details.value("speculative_unused", -1L), 0L) << r.result.message;
  test::expect_thread_independent("pagmo:pso", true, 200, 5, "{speculative: true}");
}

TEST(PagmoFamily, SmallBudgetsAreRespected) {
  if (!test::family_built("pagmo")) GTEST_SKIP();
  const auto f = test::shifted_sphere();
  for (long budget : {1L, 15L, 37L}) {
    const auto r = test::run_designer("pagmo:de", f, budget, 2);
    test::expect_budget_and_bounds(r, f, budget, "pagmo:de");
    EXPECT_EQ(r.result.termination, Termination::budget) << r.result.message;
    EXPECT_FALSE(r.result.best_x.empty());
  }
}

TEST(PagmoFamily, GenerationsOptionAndInvalidSettings) {
  if (!test::family_built("pagmo")) GTEST_SKIP();
  const auto f = test::shifted_sphere();
  // 10 initial points and 3 generations of at most 10 (sga may ask again for a parent)
  const auto r = test::run_designer("pagmo:sga", f, 10000, 2, "{population: 10, generations: 3}");
  EXPECT_LE(r.result.evaluations, 40);
  EXPECT_GT(r.result.evaluations, 10);
  EXPECT_EQ(r.result.termination, Termination::max_generations);
  // pagmo's own check: CMA-ES needs at least 5 individuals
  EXPECT_THROW(test::run_designer("pagmo:cmaes", f, 100, 1, "{population: 3}"), InputError);
  EXPECT_THROW(test::run_designer("pagmo:de", f, 100, 1, "{de: {F: 2}}"), InputError);
}

}  // namespace
}  // namespace ismc
