// The landscape around a design (issue 11: where the optimum lies, term by term): 1-D slices of
// the fitness and every term through a point, a 2-D map over two blocks of variables scaled
// together (the common C1 scale and the common K scale), and least-squares fits of each term
// against the variables over logged evaluations, with R^2.
#pragma once

#include <string>
#include <vector>

#include "core/design/designer.hpp"
#include "core/design/fitness.hpp"

namespace ismc {

struct LandscapeSlice {
  std::string variable;
  std::vector<double> values;  // evenly over the box, with the point's own value among them
  std::vector<Evaluation> evaluations;
  int at = 0;      // index of the point's own value in `values`
  int argmax = 0;  // index of the largest fitness (the first of equal ones)
  // the largest fitness lies inside the box (farther from both bounds than active_bounds'
  // tolerance), or the point's own value is inside and ties it: a maximum inside along this
  // variable
  bool interior_max = false;
};

// The terms of an evaluation that are the evaluator's fitness factors, in factor order.
std::vector<double> factor_terms(const FitnessEvaluator& f, const Evaluation& e);

// `n` >= 2 values per variable, evaluated on `threads` threads (bit-identical for any count).
std::vector<LandscapeSlice> slices_through(const FitnessEvaluator& f, const Point& x, int n,
                                           int threads);

// The point with every variable of a block (the variables of one controller parameter, e.g. C1)
// multiplied by one scale, on a grid of scales spanning the box along that ray (lowest scale
// max lower/x, highest min upper/x, over the block's non-zero values) with 1 among them.
struct ScaleMap {
  std::string row_parameter, column_parameter;
  std::vector<double> row_scales, column_scales;
  std::vector<std::vector<Evaluation>> evaluations;  // [row][column]
  int row_at = 0, column_at = 0;                     // the point itself (both scales 1)
  std::string note;                                  // why the map is empty, if it is
};

ScaleMap scale_map(const FitnessEvaluator& f, const Point& x, const std::string& row_parameter,
                   const std::string& column_parameter, int n, int threads);

// A least-squares fit of one term over the successful evaluations of a history.
struct TermFit {
  std::string term;
  std::string model;  // "linear": 1, x_i; "linear+reciprocal": also 1/x_i where lower_i > 0
  std::vector<std::string> features;
  std::vector<double> coefficients;  // in the variables' own units
  double r2 = 0;
  long rows = 0;
};

// Both models for each named term (a name of fitness_term_names()); a fit needs more rows than
// features and a term that varies, otherwise it is left out.
std::vector<TermFit> term_fits(const std::vector<EvaluationRecord>& history,
                               const DesignSpace& space, const std::vector<std::string>& terms);

}  // namespace ismc
