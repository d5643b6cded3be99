// The landscape around a design (issue 11 items 2 and 6, core/design/landscape.hpp): term fits
// recover a known model exactly, slices and the scale map pass through the design itself, and
// neither depends on the thread count.
#include <gtest/gtest.h>

#include <cmath>

#include "core/design/landscape.hpp"
#include "core/io/scenario.hpp"
#include "core/util/rng.hpp"

namespace ismc {
namespace {

std::size_t term_index(const std::string& name) {
  const auto& names = fitness_term_names();
  return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
}

// c_s = 3 + 0.002 C1_1 + 5000 / K_1 exactly: the reciprocal model fits it with R^2 = 1 and its
// own coefficients, the linear one cannot (R^2 < 0.999), and a term that never varies is left out.
TEST(Landscape, TermFitsRecoverAnExactReciprocalModelAndTellItFromALinearOne) {
  DesignSpace space;
  space.variables = {parse_variable("C1_1", 0, 400), parse_variable("K_1", 5000, 15000)};
  Rng rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<EvaluationRecord> history;
  for (int k = 0; k < 60; ++k) {
    EvaluationRecord h;
    h.x = {400 * u(rng), 5000 + 10000 * u(rng)};
    h.eval.terms.assign(fitness_term_names().size(), 1.0);
    h.eval.terms[term_index("c_s")] = 3 + 0.002 * h.x[0] + 5000 / h.x[1];
    h.eval.fitness = 0.5;
    history.push_back(h);
  }
  const auto fits = term_fits(history, space, {"c_s", "unmatched"});
  ASSERT_EQ(fits.size(), 2u);  // unmatched is constant: no fit
  const TermFit& lin = fits[0];
  const TermFit& rec = fits[1];
  EXPECT_EQ(lin.model, "linear");
  EXPECT_EQ(rec.model, "linear+reciprocal");
  EXPECT_LT(lin.r2, 0.999);
  EXPECT_GT(rec.r2, 1 - 1e-10);
  ASSERT_EQ(rec.features, (std::vector<std::string>{"1", "C1_1", "K_1", "1/K_1"}));
  EXPECT_NEAR(rec.coefficients[0], 3.0, 1e-8);
  EXPECT_NEAR(rec.coefficients[1], 0.002, 1e-10);
  EXPECT_NEAR(rec.coefficients[2], 0.0, 1e-10);
  EXPECT_NEAR(rec.coefficients[3], 5000.0, 1e-5);
  EXPECT_EQ(rec.rows, 60);
}

// On the quick scenario at the paper box's vertex: every slice holds the design's own value and
// its evaluation is the design's; the map's (1, 1) cell is the design; the map's scales span the
// box along the ray (C1 from its lower bound x1 to x4, K from x1/3 to its upper bound); and one
// or two threads give the same numbers.
TEST(Landscape, SlicesAndMapPassThroughTheDesignAndDoNotDependOnThreads) {
  const Scenario s = load_scenario("experiments/scenarios/quick.yaml");
  const FitnessEvaluator f(s, paper_box("task-ismc"));
  Point x(12);
  for (int i = 0; i < 6; ++i) {
    x[i] = 100;
    x[6 + i] = 15000;
  }
  const Evaluation at = f.evaluate(x);
  ASSERT_TRUE(at.ok()) << at.reason;
  const auto one = slices_through(f, x, 3, 1), two = slices_through(f, x, 3, 2);
  ASSERT_EQ(one.size(), 12u);
  for (std::size_t v = 0; v < one.size(); ++v) {
    EXPECT_EQ(one[v].values.size(), 3u) << one[v].variable;  // the vertex value is a grid end
    EXPECT_EQ(one[v].values[one[v].at], x[v]);
    EXPECT_EQ(one[v].evaluations[one[v].at].fitness, at.fitness);
    ASSERT_EQ(one[v].values, two[v].values);
    for (std::size_t k = 0; k < one[v].values.size(); ++k)
      EXPECT_EQ(one[v].evaluations[k].fitness, two[v].evaluations[k].fitness);
    EXPECT_EQ(one[v].argmax, two[v].argmax);
    EXPECT_EQ(one[v].interior_max, two[v].interior_max);
  }
  const ScaleMap m = scale_map(f, x, "C1", "K", 3, 2);
  ASSERT_TRUE(m.note.empty()) << m.note;
  EXPECT_EQ(m.row_scales.front(), 1.0);
  EXPECT_EQ(m.row_scales.back(), 4.0);
  EXPECT_NEAR(m.column_scales.front(), 1.0 / 3.0, 1e-15);
  EXPECT_EQ(m.column_scales.back(), 1.0);
  EXPECT_EQ(m.evaluations[m.row_at][m.column_at].fitness, at.fitness);
  const ScaleMap m1 = scale_map(f, x, "C1", "K", 3, 1);
  for (std::size_t r = 0; r < m.row_scales.size(); ++r)
    for (std::size_t c = 0; c < m.column_scales.size(); ++c)
      EXPECT_EQ(m.evaluations[r][c].fitness, m1.evaluations[r][c].fitness);
  EXPECT_FALSE(scale_map(f, x, "C1", "phi", 3, 1).note.empty());  // no phi in the paper box
}

}  // namespace
}  // namespace ismc
