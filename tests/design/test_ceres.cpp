// ceres (issue 5): reaches the shifted sphere's optimum, stays inside the bounds (also when the
// optimum is on a bound, where the finite differences turn one-sided) and within the budget, stops
// cleanly when the budget runs out with the solver's report kept, and does not depend on the
// thread count.
#include <gtest/gtest.h>

#include <set>

#include "tests/designer_checks.hpp"

namespace ismc {
namespace {

class Ceres : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!test::family_built("ceres")) GTEST_SKIP() << "ceres family not built";
  }
};

TEST_F(Ceres, LevenbergMarquardtReachesTheSphereOptimumWithin5000Evaluations) {
  test::expect_converges_on_sphere("ceres");
}

TEST_F(Ceres, DoglegReachesTheSphereOptimumWithin5000Evaluations) {
  test::expect_converges_on_sphere("ceres", "{trust_region: dogleg}");
}

TEST_F(Ceres, OptimumOnTheBoundIsReachedWithoutLeavingTheBox) {
  const auto f = test::sphere_beyond_upper_bound();
  const auto r = test::run_designer("ceres", f, 2000, 1);
  test::expect_budget_and_bounds(r, f, 2000, "ceres");
  ASSERT_FALSE(r.result.best_x.empty());
  for (double v : r.result.best_x) EXPECT_NEAR(v, 5.0, 1e-6);
}

TEST_F(Ceres, StopsCleanlyWhenTheBudgetRunsOutAndKeepsTheReport) {
  const auto f = test::shifted_rastrigin();
  for (long budget : {1L, 30L, 100L}) {
    const auto r = test::run_designer("ceres", f, budget, 1);
    test::expect_budget_and_bounds(r, f, budget, "ceres");
    EXPECT_EQ(r.result.termination, Termination::budget) << r.result.message;
    EXPECT_FALSE(r.result.best_x.empty());
    ASSERT_TRUE(r.result.details.contains("ceres_report"));
    EXPECT_NE(r.result.details["ceres_report"].get<std::string>().find("Ceres Solver Report"),
              std::string::npos);
  }
}

// Every point is evaluated once: the value and the derivative at the same point share their
// evaluations, and a derivative asked for again at the same point is not recomputed.
TEST_F(Ceres, NoPointIsEvaluatedTwice) {
  const auto f = test::shifted_rastrigin();
  const auto r = test::run_designer("ceres", f, 600, 1);
  std::set<Point> points;
  for (const auto& rec : r.log.records) EXPECT_TRUE(points.insert(rec.x).second) << rec.index;
}

TEST_F(Ceres, SameResultWithOneAndTwoThreads) {
  test::expect_thread_independent("ceres", true, 150);
  test::expect_thread_independent("ceres", false, 150);
  test::expect_thread_independent("ceres", false, 150, 5, "{trust_region: dogleg}");
}

TEST_F(Ceres, OptionsAreValidated) {
  const auto f = test::shifted_sphere();
  EXPECT_THROW(test::run_designer("ceres", f, 10, 1, "{trust_region: newton}"), InputError);
  EXPECT_THROW(test::run_designer("ceres", f, 10, 1, "{start: [1, 2, 3]}"), InputError);
}

}  // namespace
}  // namespace ismc
