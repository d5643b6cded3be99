#pragma once
// Finite-difference derivatives for the gradient-based designers (ipopt, ceres), computed as ONE
// batch through DesignContext::evaluate: the stencil points run in parallel on the batch
// evaluator and count against the budget like every other evaluation
// (docs/designers.md#finite-differences).
//
// Step along variable i: h_i = step * (hi_i - lo_i) (relative to the box, so variables of very
// different ranges are handled alike). Schemes:
// - central (default): (v(x + h e_i) - v(x - h e_i)) / 2h, second order. Where one side would leave
//   the box (an active or nearly active bound), the second-order one-sided formula on the other
//   side, (-3 v(x) + 4 v(x + h) - v(x + 2h)) / 2h (or its mirror), so no point is ever outside the
//   box and the accuracy order is kept (both are exact for quadratics).
// - forward: (v(x + h e_i) - v(x)) / h, first order, n + 1 points; backward at the upper bound.
// `step` is at most 0.25, so the one-sided stencil always fits in the box. Divisors use the
// actually representable steps ((x + h) - x), not h.
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "core/design/designer.hpp"

namespace ismc::fd {

struct Options {
  std::string scheme = "central";  // central | forward
  double step = 1e-3;              // relative to each variable's range, in (0, 0.25]
};

// One derivative: d v / d x_i = sum_j weight_j * v(point_j), point -1 meaning x itself.
struct Axis {
  std::vector<std::pair<int, double>> terms;
};

struct Stencil {
  Point x;
  std::vector<Point> points;  // to evaluate, in this order (x itself is not among them)
  std::vector<Axis> axes;     // one per variable
  bool uses_centre = false;   // some axis needs v(x)
};

// The stencil at x in the box [lo, hi] (x must lie in the box).
Stencil make_stencil(const Point& x, const std::vector<double>& lo, const std::vector<double>& hi,
                     const Options& o);

// The m x n Jacobian (row-major: J[k * n + i] = d v_k / d x_i) from the values at the stencil
// points (values[j], m each) and at x (centre; used only if s.uses_centre).
std::vector<double> combine(const Stencil& s, const std::vector<std::vector<double>>& values,
                            const std::vector<double>& centre, int m);

using ValueFn = std::function<std::vector<double>(const Evaluation&)>;

struct Derivatives {
  bool has_centre = false;  // centre holds the evaluation at x (given, or evaluated in the batch)
  Evaluation centre;
  std::vector<double> jacobian;  // m x n row-major
  long evaluations = 0;          // evaluations this call used
};

// The Jacobian of the m values `value(e)` at x, as one batch through ctx (iteration `iteration`):
// the stencil points, plus x itself first if its value is needed (by the stencil, or because
// `want_centre`) and `at_x` is null. Throws BudgetExhausted if the budget cannot cover the batch
// (the points that could be evaluated were, and are logged; the wrapper keeps the best point).
Derivatives jacobian(DesignContext& ctx, const Point& x, const Evaluation* at_x, const Options& o,
                     int m, const ValueFn& value, int iteration, bool want_centre = false);

// The gradient of one value (m = 1).
Derivatives gradient(DesignContext& ctx, const Point& x, const Evaluation* at_x, const Options& o,
                     const std::function<double(const Evaluation&)>& value, int iteration,
                     bool want_centre = false);

}  // namespace ismc::fd
