// The lock-step kernel's model functions against the Eigen reference model (StewartModel and
// plant.cpp's rk4_step, which share no code with the kernel) on 100 random states of the
// workspace, for the full model with Coulomb friction (both sides of the tanh shortcut) and the
// massless-leg model: the mass matrix, the bias V X_dot + G, the forward dynamics and one RK4
// step, to a stated tolerance.
//
// The tolerance, derived: the kernel computes its sines, cosines and tanh itself, within 2 ulp of
// the C library's that the reference calls (LaneMath test), so R, T and the friction term start
// from values that differ by at most 4.4e-16 relative; the rest is IEEE operations in either order.
// M, the bias and X_ddot come from R and T through J_X and a 6x6 solve: a relative input change
// d gives a change of at most cond(M) d in X_ddot and (a few) d in M and the bias. Over these
// states cond(M) stays below 1e4 (checked), so 4.4e-16 x 1e4 = 4.4e-12 of each quantity's largest
// entry bounds the difference, with a factor 2 for the summation orders: 1e-11 of the largest
// entry (of M, of the bias, of X_ddot, of X and of X_dot) is the tolerance. One RK4 step of 1e-4 s
// adds h^2 X_ddot's difference to X and h X_ddot's to X_dot, far below it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/model/plant.hpp"
#include "core/model/stewart_model.hpp"
#include "core/sim/lockstep.hpp"

namespace ismc {
namespace {

std::vector<lockstep::ProbeState> random_states(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto u = [&](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  std::vector<lockstep::ProbeState> states(100);
  for (auto& s : states) {
    const double X[6] = {u(-0.15, 0.15), u(-0.15, 0.15), u(1.35, 1.65),
                         u(-0.2, 0.2),   u(-0.2, 0.2),   u(-0.3, 0.3)};
    for (int i = 0; i < 6; ++i) {
      s.X[i] = X[i];
      s.Xd[i] = u(-0.6, 0.6);
      s.tau[i] = u(-8000, 8000);
    }
  }
  return states;
}

void expect_model_agrees(const ModelParams& params, SimdSet set) {
  const StewartModel model(params);
  const double h = 1e-4;
  const auto states = random_states(20261216);
  const auto kernel = probe_model(model, h, states, set);
  int rows = 0;
  double worst = 0;  // the largest difference relative to its quantity's largest entry
  for (std::size_t n = 0; n < states.size(); ++n) {
    SCOPED_TRACE("state " + std::to_string(n) + " on " + to_string(set));
    PlantState s;
    Vec6 tau;
    for (int i = 0; i < 6; ++i) {
      s.X[i] = states[n].X[i];
      s.Xd[i] = states[n].Xd[i];
      tau[i] = states[n].tau[i];
    }
    PoseKinematics k;
    model.kinematics(s.X, k);
    const Mat6 M = model.mass_matrix(k);
    const Vec6 bias = model.bias(k, s.Xd);
    const Vec6 Xdd = model.forward_dynamics(k, s.Xd, tau);
    const PlantState next = rk4_step(model, s, tau, 0.0, h, k);
    const lockstep::ProbeResult& r = kernel[n];
    EXPECT_LT(1.0 / Eigen::PartialPivLU<Mat6>(M).rcond(), 1e4);  // cond(M), as the tolerance says
    const auto scale = [](auto&& v) { return 1e-11 * v.cwiseAbs().maxCoeff(); };
    const double tol_M = scale(M), tol_bias = scale(bias), tol_Xdd = scale(Xdd);
    const double tol_X = scale(next.X), tol_Xd = scale(next.Xd);
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j)
        EXPECT_NEAR(r.M[i][j], M(i, j), tol_M) << "M(" << i << ", " << j << ")";
      EXPECT_NEAR(r.bias[i], bias[i], tol_bias) << "bias " << i;
      EXPECT_NEAR(r.Xdd[i], Xdd[i], tol_Xdd) << "X_ddot " << i;
      EXPECT_NEAR(r.X1[i], next.X[i], tol_X) << "RK4 X " << i;
      EXPECT_NEAR(r.Xd1[i], next.Xd[i], tol_Xd) << "RK4 X_dot " << i;
      worst = std::max({worst, std::abs(r.Xdd[i] - Xdd[i]) / tol_Xdd * 1e-11,
                        std::abs(r.bias[i] - bias[i]) / tol_bias * 1e-11});
      for (int j = 0; j < 6; ++j)
        worst = std::max(worst, std::abs(r.M[i][j] - M(i, j)) / tol_M * 1e-11);
    }
    ++rows;
  }
  EXPECT_EQ(rows, 100);
  std::cout << "largest difference on " << to_string(set) << ": " << worst
            << " of the quantity's largest entry\n";
}

ModelParams with_friction(bool massless) {
  ModelParams p;
  p.massless_legs = massless;
  p.friction.viscous = 40.0;
  p.friction.coulomb = 15.0;
  p.friction.coulomb_velocity = 0.01;  // |q_dot| above 0.191 m/s takes the sign, below the tanh
  return p;
}

TEST(
    LockstepModel,
    FullModelWithCoulombFrictionAgreesWithTheReferenceModelToItsDerivedToleranceOn100RandomStates) {
  for (SimdSet set : {SimdSet::sse2, SimdSet::avx2, SimdSet::avx512}) {
    if (static_cast<int>(set) > static_cast<int>(simd_set())) {
      std::cout << "[ skipped  ] " << to_string(set) << ": not on this machine or build\n";
      continue;
    }
    expect_model_agrees(with_friction(false), set);
  }
}

TEST(LockstepModel,
     MasslessLegModelAgreesWithTheReferenceModelToItsDerivedToleranceOn100RandomStates) {
  if (simd_set() == SimdSet::none) GTEST_SKIP() << "this build has no lock-step evaluator";
  expect_model_agrees(with_friction(true), simd_set());
}

}  // namespace
}  // namespace ismc
