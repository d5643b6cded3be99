// Task-space dynamics of the Stewart platform (docs/model.md#dynamics, paper eq. 7):
//   M(X) Xdd + V(X, Xd) Xd + G(X) = J_X^T (tau - f_f(qd)).
// Checked against: the platform's rigid-body inertia (massless legs), the static leg forces of
// docs/model.md#dynamics,
// the two internal derivations against each other, an independent Lagrangian reference built only
// from body poses (tests/reference_bodies.hpp), and the power balance of a simulated motion.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <iostream>
#include <random>

#include "core/model/plant.hpp"
#include "core/model/stewart_model.hpp"
#include "core/model/trajectory.hpp"
#include "tests/reference_bodies.hpp"
#include "tests/test_support.hpp"

namespace ismc {
namespace {

using test::max_abs_diff;
using test::random_pose;
using test::random_vec;

const Vec6 kHome = (Vec6() << 0, 0, 1.5, 0, 0, 0).finished();

ModelParams massless() {
  ModelParams p;
  p.massless_legs = true;
  return p;
}

ModelParams with_friction() {
  ModelParams p;
  p.friction = FrictionParams{20.0, 5.0, 1e-3};
  return p;
}

double rel(const Eigen::MatrixXd& a, const Eigen::MatrixXd& ref) {
  const double scale = ref.cwiseAbs().maxCoeff();
  return (a - ref).cwiseAbs().maxCoeff() / (scale > 0 ? scale : 1.0);
}

// ---------------------------------------------------------------- mass matrix

TEST(Dynamics, MassMatrixSymmetricPositiveDefiniteAlongDefaultTrajectory) {
  for (const ModelParams& P : {ModelParams{}, massless()}) {
    const StewartModel model(P);
    const PaperTrajectory traj{TrajectoryParams{}};
    double min_eig = INFINITY, max_asym = 0.0;
    for (int n = 0; n <= 1000; ++n) {
      const double t = 0.01 * n;
      PoseKinematics k;
      model.kinematics(traj.at(t).X, k);
      const Mat6 M = model.mass_matrix(k);
      ASSERT_TRUE(M.allFinite()) << "t=" << t;
      const double asym = max_abs_diff(M, M.transpose()) / M.cwiseAbs().maxCoeff();
      max_asym = std::max(max_asym, asym);
      EXPECT_LT(asym, 1e-12) << "t=" << t;
      Eigen::SelfAdjointEigenSolver<Mat6> es(0.5 * (M + M.transpose()));
      min_eig = std::min(min_eig, es.eigenvalues()[0]);
      EXPECT_GT(es.eigenvalues()[0], 0.0) << "t=" << t << "\nM=\n" << M;
      EXPECT_EQ(M.llt().info(), Eigen::Success) << "t=" << t;
    }
    std::cout << "[ M ] massless_legs=" << P.massless_legs << " min eigenvalue " << min_eig
              << ", max relative asymmetry " << max_asym << "\n";
  }
}

TEST(Dynamics, MasslessLegsMassMatrixIsPlatformRigidBodyInertia) {
  // [[m I, 0], [0, T^T R I_p R^T T]] in Euler-rate coordinates
  const ModelParams P = massless();
  const StewartModel model(P);
  std::mt19937_64 rng(101);
  for (int n = 0; n < 100; ++n) {
    const Vec6 X = random_pose(rng);
    PoseKinematics k;
    model.kinematics(X, k);
    const Mat3 R = rotation(X.tail<3>());
    const Mat3 T = euler_rate_map(X.tail<3>());
    Mat6 expected = Mat6::Zero();
    expected.topLeftCorner<3, 3>() = P.platform_mass * Mat3::Identity();
    expected.bottomRightCorner<3, 3>() =
        T.transpose() * R * P.platform_inertia.asDiagonal() * R.transpose() * T;
    EXPECT_LT(rel(model.mass_matrix(k), expected), 1e-12) << "X=" << X.transpose();
  }
}

// ---------------------------------------------------------------- statics

TEST(Dynamics, StaticLegForcesAtHomeMatchDocumentedValueWithLegs) {
  const StewartModel model{ModelParams{}};
  PoseKinematics k;
  model.kinematics(kHome, k);
  const Vec6 tau = model.inverse_dynamics(k, Vec6::Zero(), Vec6::Zero());
  std::cout << "[ static ] legs: " << tau.transpose() << "\n";
  for (int i = 0; i < kLegs; ++i) EXPECT_NEAR(tau[i], 93.138, 1e-3) << "leg " << i + 1;
}

TEST(Dynamics, StaticLegForcesAtHomeMatchDocumentedValueMasslessLegs) {
  const StewartModel model{massless()};
  PoseKinematics k;
  model.kinematics(kHome, k);
  const Vec6 tau = model.inverse_dynamics(k, Vec6::Zero(), Vec6::Zero());
  std::cout << "[ static ] massless: " << tau.transpose() << "\n";
  for (int i = 0; i < kLegs; ++i) EXPECT_NEAR(tau[i], 53.666, 1e-3) << "leg " << i + 1;
}

TEST(Dynamics, StaticMasslessLegForcesBalancePlatformWeight) {
  // independent statics: sum_i tau_i n_i = m g e_z and sum_i r_i x tau_i n_i = 0
  const ModelParams P = massless();
  const StewartModel model(P);
  std::mt19937_64 rng(102);
  for (int n = 0; n < 20; ++n) {
    const Vec6 X = random_pose(rng);
    PoseKinematics k;
    model.kinematics(X, k);
    const Vec6 tau = model.inverse_dynamics(k, Vec6::Zero(), Vec6::Zero());
    const ref::Geometry g = ref::geometry(P);
    const ref::Bodies B = ref::bodies(P, g, X);
    Vec3 F = Vec3::Zero(), N = Vec3::Zero();
    for (int i = 0; i < kLegs; ++i) {
      F += tau[i] * B.axis[i];
      N += (B.platform_R * g.a[i]).cross(tau[i] * B.axis[i]);
    }
    EXPECT_LT((F - Vec3(0, 0, P.platform_mass * P.gravity)).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT(N.cwiseAbs().maxCoeff(), 1e-9);
  }
}

// ---------------------------------------------------------------- two derivations agree

// Two code paths of the model against each other (eq. 7 restated). The quantities are checked
// independently elsewhere: M and G by the Lagrangian reference, V X_dot by the Lagrangian
// Coriolis tests, the static inverse dynamics by the documented leg forces and by statics.
TEST(Dynamics, GeneralizedForceEqualsMassMatrixTimesAccelerationPlusBias) {
  for (const ModelParams& P : {ModelParams{}, massless()}) {
    const StewartModel model(P);
    std::mt19937_64 rng(103);
    for (int n = 0; n < 100; ++n) {
      const Vec6 X = random_pose(rng);
      const Vec6 Xd = random_vec(rng, 1.0, 1.0);
      const Vec6 Xdd = random_vec(rng, 10.0, 10.0);
      PoseKinematics k;
      model.kinematics(X, k);
      const Vec6 Q = model.generalized_force(k, Xd, Xdd);
      const Vec6 Q2 = model.mass_matrix(k) * Xdd + model.bias(k, Xd);
      EXPECT_LT(rel(Q, Q2), 1e-8) << "massless=" << P.massless_legs << " X=" << X.transpose()
                                  << "\nQ  =" << Q.transpose() << "\nMa+h=" << Q2.transpose();
      // inverse dynamics (friction off) is J_X^-T of that
      const Vec6 tau = model.inverse_dynamics(k, Xd, Xdd);
      const Vec6 tau2 = k.JX.transpose().fullPivLu().solve(Q2);
      EXPECT_LT(rel(tau, tau2), 1e-8) << "X=" << X.transpose();
      EXPECT_LT(rel(k.JX.transpose() * tau, Q2), 1e-8);
    }
  }
}

// ---------------------------------------------------------------- Lagrangian reference

TEST(Dynamics, LagrangianReferenceMassMatrixAndGravityByPolarisation) {
  for (const ModelParams& P : {ModelParams{}, massless()}) {
    const StewartModel model(P);
    std::mt19937_64 rng(104);
    for (int n = 0; n < 20; ++n) {
      const Vec6 X = random_pose(rng);
      PoseKinematics k;
      model.kinematics(X, k);
      const Mat6 Mref = ref::mass_matrix(P, X);
      const Vec6 Gref = ref::gravity(P, X);
      EXPECT_LT(rel(model.mass_matrix(k), Mref), 1e-5)
          << "massless=" << P.massless_legs << " X=" << X.transpose() << "\nmodel M=\n"
          << model.mass_matrix(k) << "\nreference M=\n"
          << Mref;
      EXPECT_LT(rel(model.gravity(k), Gref), 1e-5)
          << "massless=" << P.massless_legs << " X=" << X.transpose()
          << "\nmodel G=" << model.gravity(k).transpose() << "\nref   G=" << Gref.transpose();
    }
  }
}

TEST(Dynamics, LagrangianCoriolisFromModelMassMatrixFiniteDifferences) {
  // V Xd = dM/dt Xd - 1/2 d/dX (Xd^T M Xd), finite differences of the model's own M(X)
  for (const ModelParams& P : {ModelParams{}, massless()}) {
    const StewartModel model(P);
    auto M_at = [&](const Vec6& X) {
      PoseKinematics k;
      model.kinematics(X, k);
      return Mat6(model.mass_matrix(k));
    };
    std::mt19937_64 rng(105);
    const double h = 1e-5;
    for (int n = 0; n < 20; ++n) {
      const Vec6 X = random_pose(rng);
      const Vec6 Xd = random_vec(rng, 1.0, 1.0);
      const Mat6 Mdot = (M_at(X + h * Xd) - M_at(X - h * Xd)) / (2 * h);
      Vec6 grad;
      for (int i = 0; i < 6; ++i)
        grad[i] =
            (Xd.dot(M_at(X + h * Vec6::Unit(i)) * Xd) - Xd.dot(M_at(X - h * Vec6::Unit(i)) * Xd)) /
            (2 * h);
      const Vec6 Vxd = Mdot * Xd - 0.5 * grad;
      PoseKinematics k;
      model.kinematics(X, k);
      const Vec6 c = model.bias(k, Xd) - model.gravity(k);
      EXPECT_LT(rel(c, Vxd), 1e-5)
          << "massless=" << P.massless_legs << " X=" << X.transpose()
          << "\nmodel V Xd=" << c.transpose() << "\nLagrange  =" << Vxd.transpose();
    }
  }
}

TEST(Dynamics, LagrangianCoriolisFromReferenceKineticEnergyOnly) {
  for (const ModelParams& P : {ModelParams{}, massless()}) {
    const StewartModel model(P);
    std::mt19937_64 rng(106);
    for (int n = 0; n < 20; ++n) {
      const Vec6 X = random_pose(rng);
      const Vec6 Xd = random_vec(rng, 1.0, 1.0);
      const Vec6 Vxd = ref::coriolis(P, X, Xd);
      PoseKinematics k;
      model.kinematics(X, k);
      const Vec6 c = model.bias(k, Xd) - model.gravity(k);
      EXPECT_LT(rel(c, Vxd), 1e-5)
          << "massless=" << P.massless_legs << " X=" << X.transpose()
          << "\nmodel V Xd=" << c.transpose() << "\nreference =" << Vxd.transpose();
    }
  }
}

TEST(Dynamics, ReferenceKineticEnergyEqualsHalfXdMXd) {
  // consistency of the reference with the model's M for a general velocity (not just unit vectors)
  const ModelParams P;
  const StewartModel model(P);
  std::mt19937_64 rng(107);
  for (int n = 0; n < 20; ++n) {
    const Vec6 X = random_pose(rng);
    const Vec6 Xd = random_vec(rng, 1.0, 1.0);
    PoseKinematics k;
    model.kinematics(X, k);
    const double T = 0.5 * Xd.dot(model.mass_matrix(k) * Xd);
    EXPECT_NEAR(ref::kinetic_energy(P, X, Xd), T, 1e-6 * T);
  }
}

// ---------------------------------------------------------------- power balance

TEST(Dynamics, PowerBalanceEnergyChangeEqualsLegWorkUnderConstantForces) {
  for (const ModelParams& P : {ModelParams{}, massless()}) {
    const StewartModel model(P);  // friction off (ModelParams default)
    ASSERT_EQ(P.friction.viscous, 0.0);
    ASSERT_EQ(P.friction.coulomb, 0.0);
    PoseKinematics k;
    model.kinematics(kHome, k);
    const Vec6 tau = 1.02 * model.inverse_dynamics(k, Vec6::Zero(), Vec6::Zero());
    PlantState s;
    s.X = kHome;
    s.Xd << 0.05, -0.03, 0.02, 0.1, -0.05, 0.08;
    const Vec6 q0 = ref::leg_lengths(P, s.X);
    const double E0 = ref::total_energy(P, s.X, s.Xd);
    const double h = 1e-4;
    for (int n = 0; n < 10000; ++n) s = rk4_step(model, s, tau, n * h, h, k);
    ASSERT_TRUE(s.X.allFinite() && s.Xd.allFinite());
    const Vec6 q1 = ref::leg_lengths(P, s.X);
    const double E1 = ref::total_energy(P, s.X, s.Xd);
    const double work = tau.dot(q1 - q0);
    const double dE = E1 - E0;
    const double scale = std::max(std::abs(work), std::abs(dE));
    std::cout << "[ power ] massless=" << P.massless_legs << " work " << work << " J, dE " << dE
              << " J, relative mismatch " << std::abs(dE - work) / scale
              << ", X(1s)=" << s.X.transpose() << "\n";
    EXPECT_GT(std::abs(work), 1.0);  // the test is not vacuous
    EXPECT_LT(std::abs(dE - work) / scale, 1e-6)
        << "massless=" << P.massless_legs << " work=" << work << " dE=" << dE;
  }
}

// With actuator friction on and a constant external generalised force w, the energy of the
// reference bodies changes by the leg work tau . dq plus w . dX (w is conjugate to X) minus the
// friction's dissipation, sum_n h f(v_n) . v_n with v_n the mean leg rate over step n from the
// reference leg lengths and f = c_v v + F_c tanh(v / v_eps) written out here: the friction and
// the external force inside the forward dynamics are checked against energy, independently of the
// model's formulas.
TEST(Dynamics, PowerBalanceWithFrictionEnergyChangeEqualsWorkMinusDissipation) {
  const ModelParams P = with_friction();
  const StewartModel model(P);
  const double cv = 20.0, Fc = 5.0, ve = 1e-3;
  PoseKinematics k;
  model.kinematics(kHome, k);
  const Vec6 tau = 1.02 * model.inverse_dynamics(k, Vec6::Zero(), Vec6::Zero());
  PlantState s;
  s.X = kHome;
  s.Xd << 0.05, -0.03, 0.02, 0.1, -0.05, 0.08;
  const Vec6 w = (Vec6() << 20, -10, 30, 2, -3, 1).finished();
  const Disturbance external = [&w](double, const PlantState&) { return w; };
  const Vec6 X0 = s.X;
  const double E0 = ref::total_energy(P, s.X, s.Xd);
  const double h = 1e-4;
  Vec6 q = ref::leg_lengths(P, s.X);
  const Vec6 q0 = q;
  double dissipated = 0;
  for (int n = 0; n < 10000; ++n) {
    s = rk4_step(model, s, tau, n * h, h, k, &external);
    const Vec6 q1 = ref::leg_lengths(P, s.X);
    for (int i = 0; i < kLegs; ++i) {
      const double v = (q1[i] - q[i]) / h;
      dissipated += h * (cv * v + Fc * std::tanh(v / ve)) * v;
    }
    q = q1;
  }
  ASSERT_TRUE(s.X.allFinite() && s.Xd.allFinite());
  const double work = tau.dot(q - q0) + w.dot(s.X - X0);
  const double dE = ref::total_energy(P, s.X, s.Xd) - E0;
  EXPECT_GT(std::abs(w.dot(s.X - X0)), 0.1);  // the external force does work
  std::cout << "[ power ] friction: work " << work << " J, dissipated " << dissipated << " J, dE "
            << dE << " J\n";
  EXPECT_GT(dissipated, 0.1);  // the friction matters
  EXPECT_LT(std::abs(dE - (work - dissipated)), 1e-3 * dissipated);
}

// ---------------------------------------------------------------- friction

// The friction law as docs/model.md#friction defines it (restated), with hand values: zero at rest,
// F_c tanh 1 at v_eps, saturation at F_c. Its effect on the motion is checked independently by the
// energy it dissipates (PowerBalanceWithFriction...).
TEST(Dynamics, FrictionIsViscousPlusCoulombTanhAndOdd) {
  const ModelParams P = with_friction();
  const StewartModel model(P);
  const double cv = 20.0, Fc = 5.0, ve = 1e-3;
  Vec6 qd;
  qd << 0.0, 1e-4, -5e-4, 1e-3, -0.02, 0.7;
  const Vec6 f = model.friction(qd);
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(f[i], cv * qd[i] + Fc * std::tanh(qd[i] / ve), 1e-12) << "qd=" << qd[i];
  EXPECT_EQ(f[0], 0.0);
  // odd
  EXPECT_LT(max_abs_diff(model.friction(-qd), -f), 1e-15);
  // far above v_eps: Coulomb saturates at F_c
  EXPECT_NEAR(model.friction(Vec6::Constant(0.5))[0], cv * 0.5 + Fc, 1e-9);
  // at qd = v_eps the Coulomb part is F_c tanh(1)
  EXPECT_NEAR(model.friction(Vec6::Constant(ve))[0], cv * ve + Fc * std::tanh(1.0), 1e-12);
  // nominal model: no friction
  EXPECT_EQ(StewartModel(ModelParams{}).friction(qd).cwiseAbs().maxCoeff(), 0.0);
}

// Restates how friction enters the inverse dynamics; independently covered by the power balance
// with friction (forward dynamics) and the round trip ForwardDynamicsInvertsInverseDynamics...
TEST(Dynamics, InverseDynamicsAddsFrictionOfLegRates) {
  const StewartModel with(with_friction()), without{ModelParams{}};
  std::mt19937_64 rng(108);
  for (int n = 0; n < 20; ++n) {
    const Vec6 X = random_pose(rng), Xd = random_vec(rng, 1.0, 1.0), Xdd = random_vec(rng, 10, 10);
    PoseKinematics k;
    with.kinematics(X, k);
    const Vec6 d = with.inverse_dynamics(k, Xd, Xdd) - without.inverse_dynamics(k, Xd, Xdd);
    EXPECT_LT(max_abs_diff(d, with.friction(k.JX * Xd)), 1e-9);
  }
}

// ---------------------------------------------------------------- forward dynamics

TEST(Dynamics, ForwardDynamicsInvertsInverseDynamicsWithFriction) {
  const StewartModel model(with_friction());
  std::mt19937_64 rng(109);
  double worst = 0.0;
  for (int n = 0; n < 100; ++n) {
    const Vec6 X = random_pose(rng);
    const Vec6 Xd = random_vec(rng, 1.0, 1.0);
    const Vec6 Xdd = random_vec(rng, 10.0, 10.0);
    PoseKinematics k;
    model.kinematics(X, k);
    const Vec6 tau = model.inverse_dynamics(k, Xd, Xdd);
    const Vec6 back = model.forward_dynamics(k, Xd, tau);
    const double err = max_abs_diff(back, Xdd);
    worst = std::max(worst, err);
    EXPECT_LT(err, 1e-9) << "X=" << X.transpose() << "\nXdd=" << Xdd.transpose()
                         << "\nback=" << back.transpose();
  }
  std::cout << "[ fd ] worst |FD(ID(Xdd)) - Xdd|_inf = " << worst << "\n";
}

// Eq. 7 restated with the model's own M, V X_dot, G (each checked against the Lagrangian
// reference); the friction and the external force are covered independently by the power balance
// with friction and a constant external force.
TEST(Dynamics, ForwardDynamicsSatisfiesEquationOfMotionWithExternalForce) {
  const StewartModel model(with_friction());
  std::mt19937_64 rng(110);
  for (int n = 0; n < 20; ++n) {
    const Vec6 X = random_pose(rng), Xd = random_vec(rng, 1.0, 1.0);
    const Vec6 tau = random_vec(rng, 200.0, 200.0), w = random_vec(rng, 30.0, 10.0);
    PoseKinematics k;
    model.kinematics(X, k);
    const Vec6 Xdd = model.forward_dynamics(k, Xd, tau, w);
    const Vec6 lhs = model.mass_matrix(k) * Xdd + model.bias(k, Xd);
    const Vec6 rhs = k.JX.transpose() * (tau - model.friction(k.JX * Xd)) + w;
    EXPECT_LT(rel(lhs, rhs), 1e-10);
  }
}

}  // namespace
}  // namespace ismc
