// The finite differences shared by ipopt (gradient of -ln f) and ceres (Jacobian of the residuals)
// (issue 5 acceptance 2): they match the analytic derivatives of the shifted sphere to 1e-6
// relative, run as one batch through the design context (counted, logged), and never ask for a
// point outside the box, also at an active bound.
#include <gtest/gtest.h>

#include <cmath>

#include "core/design/design_run.hpp"
#include "designers/common/finite_differences.hpp"
#include "designers/common/objective_values.hpp"
#include "tests/test_functions.hpp"

namespace ismc {
namespace {

const auto kNegLog = [](const Evaluation& e) { return designers::capped_neg_log_fitness(e); };

std::vector<double> sphere_gradient(const Point& x) {
  std::vector<double> g(x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    g[i] = 2 * (x[i] - test::sphere_centre(static_cast<int>(i)));
  return g;
}

double max_abs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

// |a - b|_inf <= tol * max(1, |b|_inf)
void expect_close(const std::vector<double>& a, const std::vector<double>& b, double tol,
                  const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  const double scale = std::max(1.0, max_abs(b));
  for (std::size_t i = 0; i < a.size(); ++i)
    EXPECT_LE(std::abs(a[i] - b[i]), tol * scale) << what << " component " << i;
}

void expect_inside(const DesignLog& log, const Objective& f) {
  for (const auto& r : log.records)
    for (int k = 0; k < f.dimension(); ++k) {
      EXPECT_GE(r.x[k], f.lower()[k]) << "evaluation " << r.index;
      EXPECT_LE(r.x[k], f.upper()[k]) << "evaluation " << r.index;
    }
}

struct Fd : ::testing::Test {
  test::TestFunction f = test::shifted_sphere(12, 2);
  DesignLog log{false};
  DesignContext ctx{f, Budget{100000, 0}, 1, &log};
  Point interior() const {
    Point x(12);
    for (int i = 0; i < 12; ++i) x[i] = -3.7 + 0.61 * i;
    return x;
  }
};

TEST_F(Fd, CentralGradientMatchesTheSphereInOneBatchOfTwoNPoints) {
  fd::Options o;  // central
  for (double step : {1e-4, 1e-3, 1e-2}) {
    o.step = step;
    const Point x = interior();
    const Evaluation at_x = ctx.evaluate_one(x, 0);
    const long before = ctx.used();
    const fd::Derivatives d = fd::gradient(ctx, x, &at_x, o, kNegLog, 7);
    expect_close(d.jacobian, sphere_gradient(x), 1e-6, "step " + std::to_string(step));
    EXPECT_EQ(ctx.used() - before, 24);  // x itself given: only x +- h e_i
    EXPECT_EQ(d.evaluations, 24);
    for (long i = before; i < ctx.used(); ++i) EXPECT_EQ(log.records[i].iteration, 7);
  }
  expect_inside(log, f);
}

TEST_F(Fd, CentralJacobianOfTheResidualsIsTheIdentity) {
  const Point x = interior();
  const fd::Derivatives d = fd::jacobian(
      ctx, x, nullptr, fd::Options{}, 12,
      [](const Evaluation& e) { return designers::bounded_residuals(e, 12); }, 0,
      /*want_centre=*/true);
  ASSERT_TRUE(d.has_centre);
  EXPECT_EQ(log.records.front().x, x);  // x itself first, in the same batch
  EXPECT_EQ(d.evaluations, 25);
  std::vector<double> identity(144, 0.0);
  for (int i = 0; i < 12; ++i) identity[i * 12 + i] = 1.0;
  expect_close(d.jacobian, identity, 1e-6, "Jacobian");
}

TEST_F(Fd, AtActiveBoundsTheStencilIsOneSidedAndStaysInTheBox) {
  // on the bounds, within one step of them, and inside
  Point x = interior();
  x[0] = -5;
  x[1] = 5;
  x[2] = -5 + 1e-4;
  x[3] = 5 - 1e-4;
  x[4] = -5 + 1e-300;
  x[5] = std::nextafter(5.0, 0.0);
  for (const std::string scheme : {"central", "forward"}) {
    for (double step : {1e-4, 1e-2, 0.25}) {
      fd::Options o;
      o.scheme = scheme;
      o.step = step;
      const auto stencil = fd::make_stencil(x, f.lower(), f.upper(), o);
      for (const auto& p : stencil.points)
        for (int k = 0; k < 12; ++k) {
          ASSERT_GE(p[k], f.lower()[k]) << scheme << " " << step;
          ASSERT_LE(p[k], f.upper()[k]) << scheme << " " << step;
        }
      const fd::Derivatives g = fd::gradient(ctx, x, nullptr, o, kNegLog, 0);
      // central (second-order one-sided at the bounds) is exact for a quadratic; forward is off
      // by h_i = step * range in each component
      expect_close(g.jacobian, sphere_gradient(x), scheme == "central" ? 1e-6 : 1.1 * step * 10,
                   scheme + " step " + std::to_string(step));
      const fd::Derivatives J = fd::jacobian(
          ctx, x, nullptr, o, 12,
          [](const Evaluation& e) { return designers::bounded_residuals(e, 12); }, 0);
      std::vector<double> identity(144, 0.0);
      for (int i = 0; i < 12; ++i) identity[i * 12 + i] = 1.0;
      expect_close(J.jacobian, identity, 1e-6, scheme + " Jacobian");
    }
  }
  expect_inside(log, f);
  for (const auto& r : log.records) EXPECT_TRUE(r.eval.ok()) << r.eval.reason;
}

TEST_F(Fd, ForwardDifferencesUseNPlusOnePoints) {
  fd::Options o;
  o.scheme = "forward";
  const fd::Derivatives d = fd::gradient(ctx, interior(), nullptr, o, kNegLog, 0);
  EXPECT_EQ(d.evaluations, 13);
  EXPECT_TRUE(d.has_centre);
}

TEST_F(Fd, FlatBoxDirectionHasZeroDerivativeAndNoPoint) {
  test::TestFunction flat(
      2, 1.0, 1.0,
      [](const Point& x) {
        return std::vector<double>{x[0], x[1]};
      },
      2);
  DesignContext c(flat, Budget{10, 0}, 1, nullptr);
  const auto d = fd::gradient(c, {1.0, 1.0}, nullptr, fd::Options{}, kNegLog, 0);
  EXPECT_EQ(d.jacobian, std::vector<double>(2, 0.0));
  EXPECT_EQ(c.used(), 0);
}

TEST(FdBudget, ABatchTheBudgetCannotCoverEndsTheRunWithinTheBudget) {
  const auto f = test::shifted_sphere();
  DesignLog log(false);
  DesignContext ctx(f, Budget{10, 0}, 1, &log);
  EXPECT_THROW(fd::gradient(ctx, Point(12, 0.0), nullptr, fd::Options{}, kNegLog, 0),
               BudgetExhausted);
  EXPECT_EQ(ctx.used(), 10);
  EXPECT_EQ(log.records.size(), 10u);
}

TEST(FdOptions, StepAndSchemeAreValidated) {
  const std::vector<double> lo(2, 0.0), hi(2, 1.0);
  fd::Options o;
  o.step = 0.3;
  EXPECT_THROW(fd::make_stencil({0.5, 0.5}, lo, hi, o), InputError);
  o.step = 1e-3;
  o.scheme = "backward";
  EXPECT_THROW(fd::make_stencil({0.5, 0.5}, lo, hi, o), InputError);
}

TEST(ObjectiveValues, PenalisedPointsGetTheCapAndLargeFiniteResiduals) {
  Evaluation bad;
  bad.reason = "run failed";
  bad.residuals = {0.0, 0.0};
  EXPECT_EQ(designers::capped_neg_log_fitness(bad), designers::kNegLogFitnessCap);
  const auto r = designers::bounded_residuals(bad, 2);
  EXPECT_NEAR(r[0] * r[0] + r[1] * r[1], designers::kNegLogFitnessCap, 1e-3);
  // far from the reference f underflows to 0, but -ln f = sum r^2 stays exact
  Evaluation far;
  far.fitness = 0.0;
  far.residuals = {30.0, 20.0};
  EXPECT_EQ(designers::capped_neg_log_fitness(far), 1300.0);
  EXPECT_EQ(designers::bounded_residuals(far, 2), far.residuals);
}

}  // namespace
}  // namespace ismc
