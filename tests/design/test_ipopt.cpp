// ipopt (issue 5): reaches the shifted sphere's optimum, stays inside the bounds (also when the
// optimum is on a bound, where the finite differences turn one-sided) and within the budget, stops
// cleanly when the budget runs out, and does not depend on the thread count.
#include <gtest/gtest.h>

#include <set>

#include "tests/designer_checks.hpp"

namespace ismc {
namespace {

class Ipopt : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!test::family_built("ipopt")) GTEST_SKIP() << "ipopt family not built";
  }
};

TEST_F(Ipopt, ReachesTheSphereOptimumWithin5000Evaluations) {
  test::expect_converges_on_sphere("ipopt");
}

TEST_F(Ipopt, ForwardDifferencesAlsoConverge) {
  // forward differences are biased by O(h): a smaller step than the default for 1e-6
  test::expect_converges_on_sphere("ipopt", "{fd_scheme: forward, fd_step: 1.0e-6}");
}

TEST_F(Ipopt, OptimumOnTheBoundIsReachedWithoutLeavingTheBox) {
  const auto f = test::sphere_beyond_upper_bound();
  const auto r = test::run_designer("ipopt", f, 2000, 1);
  test::expect_budget_and_bounds(r, f, 2000, "ipopt");
  ASSERT_FALSE(r.result.best_x.empty());
  for (double v : r.result.best_x) EXPECT_NEAR(v, 5.0, 1e-3);
}

TEST_F(Ipopt, StopsCleanlyWhenTheBudgetRunsOut) {
  const auto f = test::shifted_rastrigin();
  for (long budget : {1L, 30L, 100L}) {
    const auto r = test::run_designer("ipopt", f, budget, 1);
    test::expect_budget_and_bounds(r, f, budget, "ipopt");
    EXPECT_EQ(r.result.termination, Termination::budget) << r.result.message;
    EXPECT_FALSE(r.result.best_x.empty());
    EXPECT_TRUE(r.result.details.contains("ipopt_status"));
  }
}

// Every point is evaluated once: the value and the derivative at the same point share their
// evaluations, and a derivative asked for again at the same point is not recomputed.
TEST_F(Ipopt, NoPointIsEvaluatedTwice) {
  const auto f = test::shifted_rastrigin();
  const auto r = test::run_designer("ipopt", f, 600, 1);
  std::set<Point> points;
  for (const auto& rec : r.log.records) EXPECT_TRUE(points.insert(rec.x).second) << rec.index;
}

TEST_F(Ipopt, SameResultWithOneAndTwoThreads) {
  test::expect_thread_independent("ipopt", true, 150);
  test::expect_thread_independent("ipopt", false, 150);
}

TEST_F(Ipopt, DerivativeCheckerRunsAsAnOption) {
  const auto f = test::shifted_sphere();
  const auto r = test::run_designer("ipopt", f, 300, 1, "{derivative_test: first-order}");
  test::expect_budget_and_bounds(r, f, 300, "ipopt");
  EXPECT_LE(f.value(r.result.best_x), 1e-6) << r.result.message;
}

TEST_F(Ipopt, StartPointIsValidated) {
  const auto f = test::shifted_sphere();
  EXPECT_THROW(test::run_designer("ipopt", f, 10, 1, "{start: [0]}"), InputError);
  EXPECT_THROW(test::run_designer("ipopt", f, 10, 1, "{fd_step: 0.5}"), InputError);
}

}  // namespace
}  // namespace ismc
