#include "core/design/landscape.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "core/design/batch.hpp"
#include "core/design/bound_diagnostics.hpp"

namespace ismc {

std::vector<double> factor_terms(const FitnessEvaluator& f, const Evaluation& e) {
  const auto& names = fitness_term_names();
  std::vector<double> out;
  for (const auto& name : f.config().factors) {
    const auto t =
        static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
    out.push_back(t < e.terms.size() ? e.terms[t] : 0.0);
  }
  return out;
}

std::vector<LandscapeSlice> slices_through(const FitnessEvaluator& f, const Point& x, int n,
                                           int threads) {
  const DesignSpace& space = f.space();
  const BatchEvaluator batch(f, threads);
  std::vector<LandscapeSlice> out;
  std::vector<Point> points;
  for (int v = 0; v < space.dimension(); ++v) {
    const DesignVariable& var = space.variables[v];
    LandscapeSlice s;
    s.variable = var.name;
    for (int k = 0; k < n; ++k)
      s.values.push_back(var.lower + (var.upper - var.lower) * k / std::max(1, n - 1));
    if (std::find(s.values.begin(), s.values.end(), x[v]) == s.values.end())
      s.values.push_back(x[v]);
    std::sort(s.values.begin(), s.values.end());
    s.at = static_cast<int>(std::find(s.values.begin(), s.values.end(), x[v]) - s.values.begin());
    for (double value : s.values) {
      Point y = x;
      y[v] = value;
      points.push_back(y);
    }
    out.push_back(s);
  }
  // one batch for every slice, so the threads stay busy
  const std::vector<Evaluation> ev = batch.evaluate_batch(points);
  std::size_t next = 0;
  for (std::size_t v = 0; v < out.size(); ++v) {
    LandscapeSlice& s = out[v];
    s.evaluations.assign(ev.begin() + next, ev.begin() + next + s.values.size());
    next += s.values.size();
    for (std::size_t k = 1; k < s.evaluations.size(); ++k)
      if (s.evaluations[k].fitness > s.evaluations[s.argmax].fitness)
        s.argmax = static_cast<int>(k);
    // inside: farther from both bounds than active_bounds' tolerance (bound_diagnostics.hpp)
    const DesignVariable& var = space.variables[v];
    const double tol = kBoundTolerance * (var.upper - var.lower);
    auto inside = [&](int k) {
      return s.values[k] - var.lower > tol && var.upper - s.values[k] > tol;
    };
    const double best = s.evaluations[s.argmax].fitness;
    s.interior_max =
        best > 0 && (inside(s.argmax) || (inside(s.at) && s.evaluations[s.at].fitness == best));
  }
  return out;
}

namespace {

// The block's variables and its scale range along the ray through x.
struct Block {
  std::vector<int> index;
  double lo = 0, hi = 0;
};

Block block_of(const DesignSpace& space, const Point& x, const std::string& parameter) {
  Block b;
  b.lo = 0;
  b.hi = INFINITY;
  for (int i = 0; i < space.dimension(); ++i) {
    const DesignVariable& v = space.variables[i];
    if (v.parameter != parameter) continue;
    b.index.push_back(i);
    if (x[i] > 0) {
      b.lo = std::max(b.lo, v.lower / x[i]);
      b.hi = std::min(b.hi, v.upper / x[i]);
    }
  }
  return b;
}

std::vector<double> scales(const Block& b, int n, int* at) {
  std::vector<double> s;
  for (int k = 0; k < n; ++k) {
    double v = b.lo + (b.hi - b.lo) * k / std::max(1, n - 1);
    if (std::abs(v - 1.0) < 1e-12) v = 1.0;  // a range ending at the design itself
    s.push_back(v);
  }
  if (std::find(s.begin(), s.end(), 1.0) == s.end()) s.push_back(1.0);
  std::sort(s.begin(), s.end());
  *at = static_cast<int>(std::find(s.begin(), s.end(), 1.0) - s.begin());
  return s;
}

}  // namespace

ScaleMap scale_map(const FitnessEvaluator& f, const Point& x, const std::string& row_parameter,
                   const std::string& column_parameter, int n, int threads) {
  const DesignSpace& space = f.space();
  ScaleMap m;
  m.row_parameter = row_parameter;
  m.column_parameter = column_parameter;
  const Block rb = block_of(space, x, row_parameter), cb = block_of(space, x, column_parameter);
  if (rb.index.empty() || cb.index.empty()) {
    m.note = "the design space has no variable of parameter '" +
             (rb.index.empty() ? row_parameter : column_parameter) + "'";
    return m;
  }
  if (!std::isfinite(rb.hi) || !std::isfinite(cb.hi) || rb.lo > rb.hi || cb.lo > cb.hi) {
    m.note = "the point has no non-zero value in a block, so no ray through it spans the box";
    return m;
  }
  m.row_scales = scales(rb, n, &m.row_at);
  m.column_scales = scales(cb, n, &m.column_at);
  std::vector<Point> points;
  for (double a : m.row_scales)
    for (double c : m.column_scales) {
      Point y = x;
      for (int i : rb.index) y[i] = x[i] * a;
      for (int i : cb.index) y[i] = x[i] * c;
      points.push_back(space.clip(y));  // a scale at the end of the range may round an ulp out
    }
  const std::vector<Evaluation> ev = BatchEvaluator(f, threads).evaluate_batch(points);
  const std::size_t cols = m.column_scales.size();
  for (std::size_t r = 0; r < m.row_scales.size(); ++r)
    m.evaluations.emplace_back(ev.begin() + r * cols, ev.begin() + (r + 1) * cols);
  return m;
}

std::vector<TermFit> term_fits(const std::vector<EvaluationRecord>& history,
                               const DesignSpace& space, const std::vector<std::string>& terms) {
  const auto& names = fitness_term_names();
  std::vector<const EvaluationRecord*> rows;
  for (const auto& h : history)
    if (h.eval.ok() && static_cast<int>(h.x.size()) == space.dimension()) rows.push_back(&h);
  std::vector<TermFit> out;
  for (const std::string& term : terms) {
    const auto it = std::find(names.begin(), names.end(), term);
    if (it == names.end()) continue;
    const std::size_t t = static_cast<std::size_t>(it - names.begin());
    for (const char* model : {"linear", "linear+reciprocal"}) {
      TermFit fit;
      fit.term = term;
      fit.model = model;
      fit.features.push_back("1");
      std::vector<int> reciprocal;
      for (int i = 0; i < space.dimension(); ++i) fit.features.push_back(space.variables[i].name);
      if (fit.model == "linear+reciprocal") {
        for (int i = 0; i < space.dimension(); ++i)
          if (space.variables[i].lower > 0) {
            reciprocal.push_back(i);
            fit.features.push_back("1/" + space.variables[i].name);
          }
        if (reciprocal.empty()) continue;
      }
      const long m = static_cast<long>(rows.size());
      const long p = static_cast<long>(fit.features.size());
      if (m <= p) continue;
      Eigen::MatrixXd A(m, p);
      Eigen::VectorXd y(m);
      for (long r = 0; r < m; ++r) {
        const EvaluationRecord& h = *rows[r];
        long c = 0;
        A(r, c++) = 1.0;
        for (int i = 0; i < space.dimension(); ++i) A(r, c++) = h.x[i];
        for (int i : reciprocal) A(r, c++) = 1.0 / h.x[i];
        y(r) = t < h.eval.terms.size() ? h.eval.terms[t] : 0.0;
      }
      const double mean = y.mean();
      const double ss_tot = (y.array() - mean).square().sum();
      if (!(ss_tot > 0) || !std::isfinite(ss_tot)) continue;
      // columns scaled to unit norm for the conditioning of the solve, coefficients scaled back
      Eigen::VectorXd scale = A.colwise().norm().transpose();
      for (long c = 0; c < p; ++c)
        if (!(scale(c) > 0)) scale(c) = 1.0;
      const Eigen::MatrixXd As = A * scale.cwiseInverse().asDiagonal();
      const Eigen::VectorXd b = As.colPivHouseholderQr().solve(y);
      const Eigen::VectorXd coef = b.cwiseQuotient(scale);
      const double ss_res = (A * coef - y).squaredNorm();
      fit.coefficients.assign(coef.data(), coef.data() + p);
      fit.r2 = 1.0 - ss_res / ss_tot;
      fit.rows = m;
      out.push_back(fit);
    }
  }
  return out;
}

}  // namespace ismc
