// The per-run metrics and fitness terms (core/sim/metrics.cpp) on hand-built series, and the
// unmatched projection P_C = I - g (C g)^-1 C formed numerically for a random invertible input
// matrix against the closed form the accumulator uses (issue 16).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <new>
#include <random>
#include <string>
#include <vector>

#include "core/sim/metrics.hpp"

namespace ismc {
namespace {

Vec6 v6(double a, double b = 0, double c = 0, double d = 0, double e = 0, double f = 0) {
  return (Vec6() << a, b, c, d, e, f).finished();
}

MetricsAccumulator::Sample sample(double t, const Vec6& error, const Vec6& tau, const Vec6& u1,
                                  const Vec6& qd, const Vec6& s, const Vec6& e, const Vec6& ed) {
  return {t, error, tau, u1, qd, s, true, e, ed, Vec6::Constant(2.0), Vec6::Constant(4.0)};
}

// Three samples, dt = 0.5, small integers: every metric below is worked out by hand in its comment.
TEST(Metrics, EveryTermOfAThreeSampleSeriesMatchesItsHandValue) {
  MetricsAccumulator acc(0.5);
  acc.add(sample(0.0, v6(1), v6(3, 4), v6(1), v6(1, 1), v6(3, 4), v6(0), v6(1)));
  acc.add(sample(0.5, v6(-2, 0, 0, 0, 0, 1), v6(0, 0, 0, 0, 0, -6), v6(-1), v6(0, 0, 0, 0, 0, 2),
                 v6(0), v6(1), v6(0)));
  acc.add(sample(1.0, v6(3), Vec6::Ones(), v6(-1, 0, 0, 0, 0, 2), v6(-1), v6(0, 0, 1), v6(1, 1),
                 v6(0)));
  const Metrics m = acc.finish();
  EXPECT_EQ(m.samples, 3);
  // tracking: x errors 1, -2, 3; gamma errors 0, 1, 0
  EXPECT_DOUBLE_EQ(m.mse[0], 14.0 / 3.0);  // (1 + 4 + 9) / 3
  EXPECT_DOUBLE_EQ(m.mse[5], 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(m.mse[1], 0.0);
  EXPECT_DOUBLE_EQ(m.rmse[0], std::sqrt(14.0 / 3.0));
  EXPECT_DOUBLE_EQ(m.max_abs_error[0], 3.0);
  EXPECT_DOUBLE_EQ(m.iae[0], 3.0);   // 0.5 (1 + 2 + 3)
  EXPECT_DOUBLE_EQ(m.itae[0], 2.0);  // 0.5 (0 * 1 + 0.5 * 2 + 1 * 3)
  EXPECT_DOUBLE_EQ(m.deviation, 0.5 * (1.0 + std::sqrt(5.0) + 3.0));
  // leg forces: |tau|^2 = 25, 36, 6
  EXPECT_DOUBLE_EQ(m.force_rms, std::sqrt(67.0 / 18.0));  // mean over 3 samples x 6 legs
  EXPECT_DOUBLE_EQ(m.force_peak, 6.0);
  EXPECT_DOUBLE_EQ(m.control_energy, 33.5);   // 0.5 * 67
  EXPECT_DOUBLE_EQ(m.mechanical_work, 10.0);  // 0.5 (3 + 4 + 12 + 1)
  // total variation: |tau_1 - tau_0|_1 = 3 + 4 + 6, |tau_2 - tau_1|_1 = 5 + 7
  EXPECT_DOUBLE_EQ(m.tv_tau, 25.0);
  EXPECT_DOUBLE_EQ(m.tv_u1, 4.0);   // 2 + 2
  EXPECT_DOUBLE_EQ(m.effort, 3.5);  // 0.5 (1 + 1 + 5)
  // sliding variable: |s| = 5, 0, 1
  EXPECT_DOUBLE_EQ(m.c_s, 3.0);  // 0.5 (5 + 0 + 1)
  EXPECT_DOUBLE_EQ(m.s0_norm, 5.0);
  // unmatched, C1 = 2, C2 = 4: d1 = (e_k - e_k-1)/dt - e_dot_k-1, d2 = -(C1/C2) d1
  //   k = 1: d1 = (2, 0, ..) - (1, 0, ..) = (1, 0, ..), d2 = (-1/2, 0, ..): sqrt(1.25)
  //   k = 2: d1 = (0, 2, ..) - 0 = (0, 2, ..), d2 = (0, -1, ..): sqrt(5)
  EXPECT_DOUBLE_EQ(m.unmatched, 0.5 * (std::sqrt(1.25) + std::sqrt(5.0)));
}

// A single sample has no rate: no total variation and no unmatched term.
TEST(Metrics, SingleSampleHasNoVariationAndNoUnmatchedTerm) {
  MetricsAccumulator acc(0.1);
  acc.add(sample(0.0, v6(2), v6(5), v6(7), v6(1), v6(0, 3), v6(4), v6(9)));
  const Metrics m = acc.finish();
  EXPECT_DOUBLE_EQ(m.mse[0], 4.0);
  EXPECT_DOUBLE_EQ(m.c_s, 0.3);
  EXPECT_EQ(m.tv_tau, 0.0);
  EXPECT_EQ(m.tv_u1, 0.0);
  EXPECT_EQ(m.unmatched, 0.0);
}

// x = [e; e_dot], x_dot = f_N(x) + g_N u + d with f_N = [e_dot; f2(x)], g_N = [0; -B]: the
// projection P_C = I - g (C g)^-1 C onto the unmatched part, formed numerically for a random
// invertible B, equals [[I, 0], [-C2^-1 C1, 0]] (the closed form in core/sim/metrics.cpp).
TEST(Metrics, UnmatchedProjectionFormedNumericallyEqualsClosedFormForRandomInputMatrix) {
  std::mt19937_64 rng(16);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    Mat6 B;
    for (int i = 0; i < 36; ++i) B(i) = u(rng);
    B += 3.0 * Mat6::Identity();  // well conditioned, not symmetric
    Vec6 C1, C2;
    for (int i = 0; i < 6; ++i) {
      C1[i] = 200.0 * (u(rng) + 1.0);
      C2[i] = 0.5 + (u(rng) + 1.0);
    }
    Eigen::Matrix<double, 12, 6> g = Eigen::Matrix<double, 12, 6>::Zero();
    g.bottomRows<6>() = -B;
    Eigen::Matrix<double, 6, 12> C;
    C << Mat6(C1.asDiagonal()), Mat6(C2.asDiagonal());
    const Eigen::Matrix<double, 12, 12> P =
        Eigen::Matrix<double, 12, 12>::Identity() - g * (C * g).inverse() * C;
    Eigen::Matrix<double, 12, 12> closed = Eigen::Matrix<double, 12, 12>::Zero();
    closed.topLeftCorner<6, 6>() = Mat6::Identity();
    closed.bottomLeftCorner<6, 6>() = -Mat6(C1.cwiseQuotient(C2).asDiagonal());
    EXPECT_LT((P - closed).cwiseAbs().maxCoeff(), 1e-10 * closed.cwiseAbs().maxCoeff());
    EXPECT_LT((P * g).cwiseAbs().maxCoeff(), 1e-10);  // matched inputs are removed
  }
}

// The accumulator's unmatched term on a synthetic error signal equals sum dt |P_C d_hat| with
// P_C formed numerically and d_hat = (x_k+1 - x_k)/dt - (f_N + g_N u) built with arbitrary model
// terms f2, B, u: the model terms must drop out.
TEST(Metrics, UnmatchedTermEqualsNumericalProjectionOfTheLumpedPerturbation) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double dt = 1e-3;
  Vec6 C1, C2;
  C1 << 117, 113, 87, 155, 157, 150;
  C2 << 1, 2, 0.5, 1, 3, 1;
  Mat6 B;
  for (int i = 0; i < 36; ++i) B(i) = u(rng);
  B += 3.0 * Mat6::Identity();
  Eigen::Matrix<double, 12, 6> g = Eigen::Matrix<double, 12, 6>::Zero();
  g.bottomRows<6>() = -B;
  Eigen::Matrix<double, 6, 12> C;
  C << Mat6(C1.asDiagonal()), Mat6(C2.asDiagonal());
  const Eigen::Matrix<double, 12, 12> P =
      Eigen::Matrix<double, 12, 12>::Identity() - g * (C * g).inverse() * C;

  // e(t) = 1e-3 sin(w t + i), e_dot a noisy estimate of its derivative (so d1 is not zero)
  const int n = 200;
  std::vector<Vec6> e(n), ed(n);
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < 6; ++i) {
      const double t = k * dt, w = 5.0 + i;
      e[k][i] = 1e-3 * std::sin(w * t + i);
      ed[k][i] = 1e-3 * w * std::cos(w * t + i) + 1e-4 * u(rng);
    }
  MetricsAccumulator acc(dt);
  double expected = 0;
  for (int k = 0; k < n; ++k) {
    acc.add({k * dt, Vec6::Zero(), Vec6::Zero(), Vec6::Zero(), Vec6::Zero(), Vec6::Zero(), true,
             e[k], ed[k], C1, C2});
    if (k == 0) continue;
    Vec6 f2, uk;
    for (int i = 0; i < 6; ++i) {
      f2[i] = 50.0 * u(rng);
      uk[i] = 100.0 * u(rng);
    }
    Vec12 x0, x1, fN;
    x0 << e[k - 1], ed[k - 1];
    x1 << e[k], ed[k];
    fN << ed[k - 1], f2;
    const Vec12 d_hat = (x1 - x0) / dt - (fN + g * uk);
    expected += dt * (P * d_hat).norm();
  }
  const Metrics m = acc.finish();
  EXPECT_GT(expected, 1e-4);  // not vacuous
  EXPECT_NEAR(m.unmatched, expected, 1e-9 * expected);
}

// metrics.json through visit_metrics: every field once, the fitness terms under "terms" (with
// chattering, the total variation of u1), per-axis fields by axis name, inf written as null.
TEST(Metrics, JsonHoldsEveryFieldOnceWithTheFitnessTermsUnderTerms) {
  Metrics m;
  m.rmse = v6(0, 0, 3);
  m.force_rms = 4;
  m.tv_u1 = 5;
  m.c_s = 6;
  m.s0_norm = 7;
  m.samples = 8;
  m.max_abs_s_over_phi = v6(INFINITY, 0.5);
  const nlohmann::json j = to_json(m);
  std::vector<std::string> keys, terms;
  for (const auto& [k, v] : j.items()) keys.push_back(k);
  for (const auto& [k, v] : j["terms"].items()) terms.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"control_energy", "force_peak", "force_rms", "iae",
                                            "itae", "max_abs_error", "max_abs_s_over_phi",
                                            "mechanical_work", "mse", "rmse", "samples", "terms",
                                            "time_outside_layer", "tv_tau", "tv_u1"}));
  EXPECT_EQ(terms, (std::vector<std::string>{"c_s", "chattering", "deviation", "effort", "s0_norm",
                                             "unmatched"}));
  EXPECT_EQ(j["rmse"]["z"], 3.0);
  EXPECT_EQ(j["rmse"]["gamma"], 0.0);
  EXPECT_EQ(j["force_rms"], 4.0);
  EXPECT_EQ(j["tv_u1"], 5.0);
  EXPECT_EQ(j["terms"]["chattering"], 5.0);
  EXPECT_EQ(j["terms"]["c_s"], 6.0);
  EXPECT_EQ(j["terms"]["s0_norm"], 7.0);
  EXPECT_EQ(j["samples"], 8);
  EXPECT_TRUE(nlohmann::json::parse(j.dump())["max_abs_s_over_phi"]["x"].is_null());
  EXPECT_EQ(j["max_abs_s_over_phi"]["y"], 0.5);
}

}  // namespace
}  // namespace ismc

namespace ismc {
namespace {

// Metrics and the kernel's LaneResult share their fields (core/sim/metrics_fields.hpp), so the
// per-axis fields have no initialiser of their own: Metrics() must zero every one. Built over
// memory filled with 0xff bytes (NaN in every double), so a field it missed is seen.
TEST(Metrics, ANewRunStartsAtZeroInEveryField) {
  alignas(Metrics) unsigned char memory[sizeof(Metrics)];
  std::memset(memory, 0xff, sizeof memory);
  const Metrics* m = new (memory) Metrics();
  int fields = 0;
  struct IsZero {
    int& fields;
    void operator()(const char* name, bool, const Vec6& v) const {
      EXPECT_EQ(v, Vec6::Zero()) << name;
      ++fields;
    }
    void operator()(const char* name, bool, double v) const {
      EXPECT_EQ(v, 0.0) << name;
      ++fields;
    }
    void operator()(const char* name, bool, long v) const {
      EXPECT_EQ(v, 0) << name;
      ++fields;
    }
  };
  visit_metrics(IsZero{fields}, *m);
  EXPECT_EQ(m->perturbation_true, 0.0);
  EXPECT_EQ(m->unmatched_true, 0.0);
  EXPECT_EQ(fields, 19);
  m->~Metrics();
}

}  // namespace
}  // namespace ismc
