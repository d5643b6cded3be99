// nlopt:ALG (issue 5): local algorithms converge on the shifted sphere; global ones beat random
// search at equal budget on the sphere and on Rastrigin where expected (see below) and are never
// beaten by it; every run stays inside the bounds and the budget, and the results do not depend
// on the thread count.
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

// Which global algorithms are expected to beat random search at 420 evaluations in 12-D, and why
// (rank-sum z over 20 seeds measured, beating needs z > 2.33):
//  - GN_DIRECT_L, GN_ESCH, G_MLSL_LDS beat it on both (z >= 5.2): they refine from the start.
//  - GN_CRS2_LM beats it on the sphere (z = 5.2) but not on Rastrigin (z = 0.9): its default
//    initial population of 10 (n + 1) = 130 random points leaves ~290 evaluations of local
//    controlled random search, which the Rastrigin landscape's local minima absorb.
//  - GN_ISRES beats it on neither (z = 1.8, 1.1): its default population 20 (n + 1) = 260 means
//    420 evaluations are its random initial population and less than one generation.
// Where not expected to beat random, it must at least not be beaten by it.
struct Expectation {
  test::Versus sphere, rastrigin;
};
Expectation expected_versus_random(const std::string& alg) {
  using test::Versus;
  if (alg == "GN_CRS2_LM") return {Versus::beats, Versus::no_worse};
  if (alg == "GN_ISRES") return {Versus::no_worse, Versus::no_worse};
  return {Versus::beats, Versus::beats};
}

class NloptGlobal : public NloptTest {};
TEST_P(NloptGlobal, BeatsRandomSearchAtEqualBudget) {
  const Expectation e = expected_versus_random(GetParam());
  test::expect_versus_random(name(), kComparisonBudget, e.sphere, e.rastrigin);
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
    EXPECT_EQ(r.result.termination, Termination::budget);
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
