// The lock-step kernel's model functions against the Eigen reference model (StewartModel and
// plant.cpp's rk4_step, which share no code with the kernel) on 100 random states of the
// workspace, for the full model with Coulomb friction (both sides of the tanh shortcut) and the
// massless-leg model: the mass matrix, the bias V X_dot + G, the forward dynamics and one RK4
// step. The tolerance is zero: the kernel does the reference's IEEE operations in the reference's
// order (docs/performance.md#lock-step-evaluation), with no contraction into fused multiply-adds,
// so each result is the same double; any reordering would show as a difference of an ulp or more.
#include <gtest/gtest.h>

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
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) EXPECT_EQ(r.M[i][j], M(i, j)) << "M(" << i << ", " << j << ")";
      EXPECT_EQ(r.bias[i], bias[i]) << "bias " << i;
      EXPECT_EQ(r.Xdd[i], Xdd[i]) << "X_ddot " << i;
      EXPECT_EQ(r.X1[i], next.X[i]) << "RK4 X " << i;
      EXPECT_EQ(r.Xd1[i], next.Xd[i]) << "RK4 X_dot " << i;
    }
    ++rows;
  }
  EXPECT_EQ(rows, 100);
}

ModelParams with_friction(bool massless) {
  ModelParams p;
  p.massless_legs = massless;
  p.friction.viscous = 40.0;
  p.friction.coulomb = 15.0;
  p.friction.coulomb_velocity = 0.01;  // |q_dot| above 0.191 m/s takes the sign, below the tanh
  return p;
}

TEST(LockstepModel, FullModelWithCoulombFrictionIsTheReferenceModelsBitsOn100RandomStates) {
  for (SimdSet set : {SimdSet::sse2, SimdSet::avx2, SimdSet::avx512}) {
    if (static_cast<int>(set) > static_cast<int>(simd_set())) {
      std::cout << "[ skipped  ] " << to_string(set) << ": not on this machine or build\n";
      continue;
    }
    expect_model_agrees(with_friction(false), set);
  }
}

TEST(LockstepModel, MasslessLegModelIsTheReferenceModelsBitsOn100RandomStates) {
  if (simd_set() == SimdSet::none) GTEST_SKIP() << "this build has no lock-step evaluator";
  expect_model_agrees(with_friction(true), simd_set());
}

}  // namespace
}  // namespace ismc
