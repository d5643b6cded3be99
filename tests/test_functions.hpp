#pragma once
// Bounded test problems for designers, as Objectives: fitness = exp(-f(x)), so -ln f = f and the
// residuals r (with f = sum r^2) are what least-squares designers see.
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "core/design/batch.hpp"

namespace ismc::test {

class TestFunction : public Objective {
 public:
  using Fn = std::function<std::vector<double>(const Point&)>;  // residuals
  TestFunction(int dim, double lo, double hi, Fn residuals, int n_residuals, int threads = 1)
      : lower_(dim, lo),
        upper_(dim, hi),
        residuals_(std::move(residuals)),
        n_residuals_(n_residuals),
        threads_(threads) {
    for (int i = 0; i < dim; ++i) names_.push_back("x_" + std::to_string(i + 1));
  }
  int dimension() const override { return static_cast<int>(lower_.size()); }
  const std::vector<std::string>& variable_names() const override { return names_; }
  const std::vector<double>& lower() const override { return lower_; }
  const std::vector<double>& upper() const override { return upper_; }
  const std::vector<std::string>& term_names() const override { return terms_; }
  int residual_count() const override { return n_residuals_; }
  int threads() const override { return threads_; }
  std::vector<Evaluation> evaluate_batch(const std::vector<Point>& pts) const override {
    std::vector<Evaluation> out(pts.size());
    parallel_for(static_cast<int>(pts.size()), threads_, [&](int k) {
      Evaluation& e = out[k];
      for (std::size_t i = 0; i < pts[k].size(); ++i)
        if (!(pts[k][i] >= lower_[i] && pts[k][i] <= upper_[i])) e.reason = "out of bounds";
      if (!e.reason.empty()) {
        e.terms = {INFINITY};
        e.residuals.assign(n_residuals_, 0.0);
        return;
      }
      e.residuals = residuals_(pts[k]);
      double f = 0;
      for (double r : e.residuals) f += r * r;
      e.terms = {f};
      e.fitness = std::exp(-f);
    });
    return out;
  }
  // f(x) = -ln fitness
  double value(const Point& x) const {
    double f = 0;
    for (double r : residuals_(x)) f += r * r;
    return f;
  }

 private:
  std::vector<std::string> names_;
  std::vector<std::string> terms_{"f"};
  std::vector<double> lower_, upper_;
  Fn residuals_;
  int n_residuals_;
  int threads_;
};

// Shifted sphere in [-5, 5]^d with its optimum inside the box at c_i = 1 + 0.25 i (mod 4) - 2.
inline double sphere_centre(int i) { return -1.5 + 0.75 * (i % 5); }
inline TestFunction shifted_sphere(int dim = 12, int threads = 1) {
  return TestFunction(
      dim, -5.0, 5.0,
      [](const Point& x) {
        std::vector<double> r(x.size());
        for (std::size_t i = 0; i < x.size(); ++i) r[i] = x[i] - sphere_centre(static_cast<int>(i));
        return r;
      },
      dim, threads);
}

// Shifted Rastrigin in [-5.12, 5.12]^d: f = 10 d + sum (y^2 - 10 cos 2 pi y), y = x - c; one
// residual sqrt(f).
inline TestFunction shifted_rastrigin(int dim = 12, int threads = 1) {
  return TestFunction(
      dim, -5.12, 5.12,
      [](const Point& x) {
        double f = 10.0 * x.size();
        for (std::size_t i = 0; i < x.size(); ++i) {
          const double y = x[i] - 0.5 * sphere_centre(static_cast<int>(i));
          f += y * y - 10.0 * std::cos(2.0 * M_PI * y);
        }
        return std::vector<double>{std::sqrt(std::max(0.0, f))};
      },
      1, threads);
}

// A 12-D sphere whose optimum (x_i = 6) lies outside [-5, 5]: the solution is the corner x = 5,
// where finite differences must turn one-sided.
inline TestFunction sphere_beyond_upper_bound() {
  return TestFunction(
      12, -5.0, 5.0,
      [](const Point& x) {
        std::vector<double> r(x.size());
        for (std::size_t i = 0; i < x.size(); ++i) r[i] = x[i] - 6.0;
        return r;
      },
      12);
}

}  // namespace ismc::test
