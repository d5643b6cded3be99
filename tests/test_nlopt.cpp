// nlopt:ALG (issue 5): local algorithms converge on the shifted sphere, global ones beat random
// search at equal budget on the sphere and on Rastrigin, every run stays inside the bounds and the
// budget, and the results do not depend on the thread count.
#include <gtest/gtest.h>

#include "tests/designer_checks.hpp"

namespace ismc {
namespace {

const std::vector<std::string> kLocal{"LN_BOBYQA", "LN_COBYLA", "LN_SBPLX", "LN_NELDERMEAD"};
const std::vector<std::string> kGlobal{"GN_CRS2_LM", "GN_ISRES", "GN_DIRECT_L", "GN_ESCH",
                                       "G_MLSL_LDS"};
constexpr long kComparisonBudget = 420;

class NloptTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    if (!test::family_built("nlopt")) GTEST_SKIP() << "nlopt family not built";
  }
  std::string name() const { return "nlopt:" + GetParam(); }
};
std::string param_name(const ::testing::TestParamInfo<std::string>& i) { return i.param; }

class NloptLocal : public NloptTest {};
TEST_P(NloptLocal, ReachesTheSphereOptimumWithin5000Evaluations) {
  test::expect_converges_on_sphere(name());
}
TEST_P(NloptLocal, SameResultWithOneAndTwoThreads) {
  test::expect_thread_independent(name(), false, 200);
}
INSTANTIATE_TEST_SUITE_P(Nlopt, NloptLocal, ::testing::ValuesIn(kLocal), param_name);

class NloptGlobal : public NloptTest {};
TEST_P(NloptGlobal, BeatsRandomSearchAtEqualBudget) {
  test::expect_versus_random(name(), kComparisonBudget, test::Versus::beats, test::Versus::beats);
}
TEST_P(NloptGlobal, SameResultWithOneAndTwoThreads) {
  test::expect_thread_independent(name(), true, 200);
}
INSTANTIATE_TEST_SUITE_P(Nlopt, NloptGlobal, ::testing::ValuesIn(kGlobal), param_name);

TEST(Nlopt, UnknownAlgorithmListsTheKnownOnes) {
  if (!test::family_built("nlopt")) GTEST_SKIP();
  test::expect_unknown_algorithm_refused("nlopt", {"LN_BOBYQA", "GN_DIRECT_L", "G_MLSL_LDS"});
}

TEST(Nlopt, BudgetStopsTheRunAndNloptResultIsReported) {
  if (!test::family_built("nlopt")) GTEST_SKIP();
  const auto f = test::shifted_rastrigin();
  for (long budget : {1L, 37L}) {
    const auto r = test::run_designer("nlopt:GN_CRS2_LM", f, budget, 2);
    test::expect_budget_and_bounds(r, f, budget, "GN_CRS2_LM");
    EXPECT_EQ(r.result.evaluations, budget);
    EXPECT_EQ(r.result.termination, "budget");
    EXPECT_NE(r.result.message.find("MAXEVAL_REACHED"), std::string::npos) << r.result.message;
    EXPECT_EQ(r.result.details.value("nlopt_result", ""), "MAXEVAL_REACHED");
  }
}

TEST(Nlopt, StartPointOptionIsUsedAndValidated) {
  if (!test::family_built("nlopt")) GTEST_SKIP();
  const auto f = test::shifted_sphere();
  const auto r = test::run_designer("nlopt:LN_BOBYQA", f, 3, 1,
                                    "{start: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1]}");
  ASSERT_FALSE(r.log.records.empty());
  EXPECT_EQ(r.log.records[0].x, Point(12, 1.0));
  EXPECT_THROW(test::run_designer("nlopt:LN_BOBYQA", f, 3, 1, "{start: [1, 2]}"), InputError);
  EXPECT_THROW(test::run_designer("nlopt:LN_BOBYQA", f, 3, 1,
                                  "{start: [9, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1]}"),
               InputError);
  EXPECT_THROW(test::run_designer("nlopt:G_MLSL_LDS", f, 3, 1, "{local_algorithm: GN_ISRES}"),
               InputError);
}

}  // namespace
}  // namespace ismc
