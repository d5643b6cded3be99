// The landscape tool pinned to hand-worked values (issue 25 item 7; `ismc landscape` and the
// reproduction's slices, scale map and factor fits): the grid each slice and the map are made of,
// where the design sits in it, which cell holds which point, which term is which factor, and the
// R^2 and coefficients of a fit worked out by hand. Each case sits where a one-line slip (an
// off-by-one in a grid, max for min, a row for a column, < for <=) changes a number a user reads.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/design/landscape.hpp"
#include "core/io/scenario.hpp"

namespace ismc {
namespace {

std::size_t term_index(const std::string& name) {
  const auto& names = fitness_term_names();
  return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
}

EvaluationRecord record(Point x, double c_s, bool ok = true) {
  EvaluationRecord h;
  h.x = std::move(x);
  h.eval.terms.assign(fitness_term_names().size(), 1.0);
  h.eval.terms[term_index("c_s")] = c_s;
  h.eval.fitness = 0.5;
  if (!ok) h.eval.reason = "run failed";
  return h;
}

// c_s = K^2 at K = 1, 2, 3, 4 (and one failed row, left out):
//   linear, features 1, K: slope = sum (K - 2.5)(c_s - 7.5) / sum (K - 2.5)^2 = 25 / 5 = 5,
//     intercept 7.5 - 5 x 2.5 = -5; residuals 1, -1, -1, 1: ss_res = 4, ss_tot = 129,
//     R^2 = 1 - 4/129 = 125/129.
//   linear+reciprocal, features 1, K, 1/K (K's lower bound 1 > 0): the normal equations give
//     (-1010, 480, 600) / 67, ss_res = 18/67, R^2 = 1 - 18/(67 x 129) = 2875/2881.
TEST(PinnedLandscape, TermFitsOfASquareMatchTheirHandWorkedCoefficientsAndR2) {
  DesignSpace space;
  space.variables = {parse_variable("K_1", 1, 10)};
  std::vector<EvaluationRecord> history;
  for (double k : {1.0, 2.0, 3.0}) history.push_back(record({k}, k * k));
  history.push_back(record({2.0}, 1000.0, false));  // a failed run: not a row
  history.push_back(record({4.0}, 16.0));
  const auto fits = term_fits(history, space, {"c_s"});
  ASSERT_EQ(fits.size(), 2u);
  const TermFit& lin = fits[0];
  EXPECT_EQ(lin.model, "linear");
  EXPECT_EQ(lin.rows, 4);
  ASSERT_EQ(lin.features, (std::vector<std::string>{"1", "K_1"}));
  EXPECT_NEAR(lin.coefficients[0], -5.0, 1e-12);
  EXPECT_NEAR(lin.coefficients[1], 5.0, 1e-12);
  EXPECT_NEAR(lin.r2, 125.0 / 129.0, 1e-12);
  const TermFit& rec = fits[1];
  EXPECT_EQ(rec.model, "linear+reciprocal");
  ASSERT_EQ(rec.features, (std::vector<std::string>{"1", "K_1", "1/K_1"}));
  EXPECT_NEAR(rec.coefficients[0], -1010.0 / 67, 1e-10);
  EXPECT_NEAR(rec.coefficients[1], 480.0 / 67, 1e-10);
  EXPECT_NEAR(rec.coefficients[2], 600.0 / 67, 1e-10);
  EXPECT_NEAR(rec.r2, 2875.0 / 2881.0, 1e-12);
}

// A fit needs more rows than features: 3 rows fit the linear model (2 features) but not the
// reciprocal one (3 features, which 3 rows would fit exactly with R^2 = 1). A variable whose
// lower bound is 0 has no reciprocal term, so on [0, 10] there is only the linear model.
TEST(PinnedLandscape, AFitNeedsMoreRowsThanFeaturesAndNoReciprocalOfAVariableThatMayBeZero) {
  DesignSpace space;
  space.variables = {parse_variable("K_1", 1, 10)};
  std::vector<EvaluationRecord> history;
  for (double k : {1.0, 2.0, 3.0}) history.push_back(record({k}, k * k));
  auto fits = term_fits(history, space, {"c_s"});
  ASSERT_EQ(fits.size(), 1u);
  EXPECT_EQ(fits[0].model, "linear");
  EXPECT_EQ(fits[0].rows, 3);
  // 3 rows on a line through (1, 1), (2, 4), (3, 9): slope 4, intercept -10/3, R^2 = 1 - (2/3)/
  // (98/3) = 48/49
  EXPECT_NEAR(fits[0].r2, 48.0 / 49.0, 1e-12);
  space.variables = {parse_variable("C1_1", 0, 10)};
  history.push_back(record({4.0}, 16.0));
  fits = term_fits(history, space, {"c_s"});
  ASSERT_EQ(fits.size(), 1u);
  EXPECT_EQ(fits[0].model, "linear");
}

// The fitness factors of an evaluation in factor order, each the term of its own name: with
// factors [unmatched, rmse_z, c_s] and term k = k + 0.5, they are terms 1, 8 and 0.
TEST(PinnedLandscape, FactorTermsAreTheTermsOfTheFactorNamesInFactorOrder) {
  Scenario s = load_scenario("experiments/scenarios/quick.yaml");
  s.fitness = fitness_config_from(YAML::Load("{factors: [unmatched, rmse_z, c_s]}"), s);
  const FitnessEvaluator f(s, paper_box("task-ismc"));
  ASSERT_EQ(fitness_term_names()[8], "rmse_z");
  Evaluation e;
  for (std::size_t k = 0; k < fitness_term_names().size(); ++k) e.terms.push_back(k + 0.5);
  EXPECT_EQ(factor_terms(f, e), (std::vector<double>{1.5, 8.5, 0.5}));
  e.terms.resize(2);  // a short evaluation: a missing term is 0
  EXPECT_EQ(factor_terms(f, e), (std::vector<double>{1.5, 0.0, 0.5}));
}

struct PinnedLandscapeOnQuick : ::testing::Test {
  Scenario s = load_scenario("experiments/scenarios/quick.yaml");
  std::unique_ptr<FitnessEvaluator> f;
  void use(const std::string& space) {
    s.design = design_section_from(YAML::Load(space), s.source);
    f = std::make_unique<FitnessEvaluator>(s, design_space_of(s.design, "task-ismc"));
  }
};

// Slices through x = (C1_1 150, K_1 15000) with n = 4 on C1_1 [100, 400], K_1 [5000, 15000]:
//   C1_1: 100 + 300 k/3 = 100, 200, 300, 400, and 150 inserted: [100, 150, 200, 300, 400], at 1
//   K_1:  5000 + 10000 k/3 = 5000, 8333.3, 11666.7, 15000 (x is the last): 4 values, at 3
// and the k-th evaluation is the design with that one value changed, in that order.
TEST_F(PinnedLandscapeOnQuick, SlicesAreTheHandWorkedGridWithTheDesignInsertedAndEvaluatedInOrder) {
  use("{space: [{name: C1_1, lower: 100, upper: 400}, {name: K_1, lower: 5000, upper: 15000}]}");
  const Point x{150, 15000};
  const auto sl = slices_through(*f, x, 4, 1);
  ASSERT_EQ(sl.size(), 2u);
  EXPECT_EQ(sl[0].variable, "C1_1");
  EXPECT_EQ(sl[0].values, (std::vector<double>{100, 150, 200, 300, 400}));
  EXPECT_EQ(sl[0].at, 1);
  EXPECT_EQ(sl[1].variable, "K_1");
  ASSERT_EQ(sl[1].values.size(), 4u);
  EXPECT_EQ(sl[1].values[0], 5000.0);
  EXPECT_DOUBLE_EQ(sl[1].values[1], 5000 + 10000.0 / 3);
  EXPECT_DOUBLE_EQ(sl[1].values[2], 5000 + 20000.0 / 3);
  EXPECT_EQ(sl[1].values[3], 15000.0);
  EXPECT_EQ(sl[1].at, 3);
  for (int v = 0; v < 2; ++v) {
    ASSERT_EQ(sl[v].evaluations.size(), sl[v].values.size());
    int first_best = 0;
    for (std::size_t k = 0; k < sl[v].values.size(); ++k) {
      Point y = x;
      y[v] = sl[v].values[k];
      const Evaluation e = f->evaluate(y);
      ASSERT_TRUE(e.ok()) << e.reason;
      EXPECT_EQ(sl[v].evaluations[k].fitness, e.fitness) << sl[v].variable << " value " << y[v];
      if (e.fitness > sl[v].evaluations[first_best].fitness) first_best = static_cast<int>(k);
    }
    EXPECT_EQ(sl[v].argmax, first_best) << sl[v].variable;
  }
  EXPECT_EQ(sl[0].evaluations[sl[0].at].fitness, sl[1].evaluations[sl[1].at].fitness);  // both x
}

// On the quick problem with C1_1 and K_1 free (the other gains the paper's), the fitness rises
// towards C1_1's lower bound; along K_1 it peaks inside the box at C1_1 = 150 (the third of the
// values 5000, 8333, 11667, 15000) but at the upper bound at C1_1 = 100. A largest value on a
// bound is no interior maximum, even when it is the design's own value; one inside is.
TEST_F(PinnedLandscapeOnQuick, AMaximumOnABoundIsNotInteriorAndOneInsideIs) {
  use("{space: [{name: C1_1, lower: 100, upper: 400}, {name: K_1, lower: 5000, upper: 15000}]}");
  const auto vertex = slices_through(*f, {100, 15000}, 4, 1);
  EXPECT_EQ(vertex[0].argmax, 0);
  EXPECT_EQ(vertex[0].at, 0);
  EXPECT_FALSE(vertex[0].interior_max);
  EXPECT_EQ(vertex[1].argmax, 3);
  EXPECT_EQ(vertex[1].at, 3);
  EXPECT_FALSE(vertex[1].interior_max);
  const auto inside = slices_through(*f, {150, 15000}, 4, 1);
  EXPECT_EQ(inside[0].argmax, 0);
  EXPECT_FALSE(inside[0].interior_max);
  EXPECT_EQ(inside[1].argmax, 2);
  EXPECT_EQ(inside[1].at, 3);
  EXPECT_TRUE(inside[1].interior_max);
}

// The scale map of x = (C1_1 200, C1_2 100, K_1 10000) on C1 in [100, 400], K in [5000, 15000]:
//   C1 scales: lowest max(100/200, 100/100) = 1, highest min(400/200, 400/100) = 2; n = 2: [1, 2]
//     (1 is a grid end: row_at 0)
//   K scales: 5000/10000 = 0.5 to 15000/10000 = 1.5; n = 2: 0.5, 1.5 and 1 inserted: [0.5, 1,
//     1.5], column_at 1
// A 2 x 3 map whose cell [r][c] is the design with C1 scaled by row r and K by column c.
TEST_F(PinnedLandscapeOnQuick, TheScaleMapSpansTheBoxAlongTheRayAndCellRowColumnIsThatPoint) {
  use("{space: [{name: C1_1, lower: 100, upper: 400}, {name: C1_2, lower: 100, upper: 400}, "
      "{name: K_1, lower: 5000, upper: 15000}]}");
  const Point x{200, 100, 10000};
  const ScaleMap m = scale_map(*f, x, "C1", "K", 2, 1);
  ASSERT_TRUE(m.note.empty()) << m.note;
  EXPECT_EQ(m.row_parameter, "C1");
  EXPECT_EQ(m.column_parameter, "K");
  EXPECT_EQ(m.row_scales, (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(m.row_at, 0);
  EXPECT_EQ(m.column_scales, (std::vector<double>{0.5, 1.0, 1.5}));
  EXPECT_EQ(m.column_at, 1);
  ASSERT_EQ(m.evaluations.size(), 2u);
  for (int r = 0; r < 2; ++r) {
    ASSERT_EQ(m.evaluations[r].size(), 3u);
    for (int c = 0; c < 3; ++c) {
      const double a = m.row_scales[r], k = m.column_scales[c];
      const Evaluation e = f->evaluate({200 * a, 100 * a, 10000 * k});
      ASSERT_TRUE(e.ok()) << e.reason;
      EXPECT_EQ(m.evaluations[r][c].fitness, e.fitness) << "row " << r << " column " << c;
    }
  }
  EXPECT_NE(m.evaluations[0][0].fitness, m.evaluations[1][0].fitness);  // rows differ
  EXPECT_NE(m.evaluations[0][0].fitness, m.evaluations[0][2].fitness);  // columns differ
  // a parameter the space lacks, and a block with no non-zero value, give an empty map saying why
  EXPECT_EQ(scale_map(*f, x, "C1", "phi", 2, 1).note,
            "the design space has no variable of parameter 'phi'");
}

TEST_F(PinnedLandscapeOnQuick, ABlockWithoutANonZeroValueHasNoRayAndSaysSo) {
  use("{space: [{name: C1_1, lower: 0, upper: 400}, {name: K_1, lower: 5000, upper: 15000}]}");
  const ScaleMap m = scale_map(*f, {0, 10000}, "C1", "K", 2, 1);
  EXPECT_EQ(m.note,
            "the point has no non-zero value in a block, so no ray through it spans the box");
  EXPECT_TRUE(m.evaluations.empty());
}

}  // namespace
}  // namespace ismc
