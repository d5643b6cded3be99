// Kinematics of the 6-6 Stewart platform (docs/model.md#kinematics): inverse/forward kinematics,
// J_X, R, T, T_dot. Every test checks the code against an independent computation (round trip,
// finite differences, orthonormality identities); the test name says which.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

#include "core/model/kinematics.hpp"
#include "core/model/stewart_model.hpp"
#include "core/model/trajectory.hpp"
#include "tests/reference_bodies.hpp"
#include "tests/test_support.hpp"

namespace ismc {
namespace {

using test::max_abs_diff;
using test::random_pose;

Mat3 skew(const Vec3& v) {
  Mat3 S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

const StewartModel& model() {
  static const StewartModel m{ModelParams{}};
  return m;
}

TEST(Kinematics, HomePoseLegLengthsMatchDocumentedValue) {
  const Vec6 X = (Vec6() << 0, 0, 1.5, 0, 0, 0).finished();
  const Vec6 q = leg_lengths(model().geometry(), X);
  for (int i = 0; i < kLegs; ++i) EXPECT_NEAR(q[i], 1.538590, 1e-6) << "leg " << i + 1;
}

TEST(Kinematics, LegLengthsMatchIndependentReferenceGeometry) {
  // reference_bodies.hpp builds the joints from ModelParams itself
  std::mt19937_64 rng(11);
  for (int n = 0; n < 100; ++n) {
    const Vec6 X = random_pose(rng);
    EXPECT_LT(max_abs_diff(leg_lengths(model().geometry(), X), ref::leg_lengths(ModelParams{}, X)),
              1e-14);
    PoseKinematics k;
    compute_kinematics(model().geometry(), X, k);
    EXPECT_LT(max_abs_diff(k.q, leg_lengths(model().geometry(), X)), 1e-14);
  }
}

TEST(Kinematics, InverseThenForwardRoundTripAt1000RandomPoses) {
  std::mt19937_64 rng(20240601);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  const JointGeometry& g = model().geometry();
  int failures = 0;
  double worst = 0.0;
  for (int n = 0; n < 1000; ++n) {
    const Vec6 X_true = random_pose(rng);
    const Vec6 q = leg_lengths(g, X_true);  // inverse kinematics
    Vec6 X = X_true;
    for (int i = 0; i < 6; ++i) X[i] += u(rng);  // warm start up to 0.05 m / 0.05 rad away
    const FkReport rep = forward_kinematics(g, q, X, 50, 1e-12);
    const double err = max_abs_diff(X, X_true);
    worst = std::max(worst, err);
    if (!rep.converged || !(err < 1e-10)) {
      ++failures;
      ADD_FAILURE() << "pose " << n << ": converged=" << rep.converged
                    << " iterations=" << rep.iterations << " residual=" << rep.residual
                    << " |X - X_true|_inf=" << err << "\nX_true=" << X_true.transpose();
      if (failures > 10) break;
    }
    EXPECT_LE(rep.residual, 1e-12);
    EXPECT_NEAR(rep.residual, max_abs_diff(leg_lengths(g, X), q), 1e-15)
        << "reported residual must be the residual at the returned pose";
  }
  std::cout << "[ fk ] worst |X - X_true|_inf over 1000 poses: " << worst << "\n";
}

// The report must say "not converged" and its residual must be the true residual of the returned
// pose (so a wrong pose is never passed off as a solution).
void expect_not_converged(const Vec6& q, const char* what) {
  const JointGeometry& g = model().geometry();
  Vec6 X = (Vec6() << 0, 0, 1.5, 0, 0, 0).finished();
  const FkReport rep = forward_kinematics(g, q, X, 50, 1e-12);
  EXPECT_FALSE(rep.converged) << what << ": returned X = " << X.transpose() << ", residual "
                              << rep.residual;
  EXPECT_FALSE(rep.residual <= 1e-12) << what;
  if (X.allFinite() && std::isfinite(rep.residual)) {
    EXPECT_NEAR(rep.residual, max_abs_diff(leg_lengths(g, X), q), 1e-9) << what;
  }
}

TEST(Kinematics, ForwardReportsNonConvergenceForOneLegMuchLongerThanItsNeighbour) {
  // Unreachable by the triangle inequality: |A1 - b1| <= |A1 - A2| + |A2 - b2| + |b2 - b1|
  // = 0.707 + 1.5 + 0.8 = 3.01 m < 10 m.
  Vec6 q = Vec6::Constant(1.5);
  q[0] = 10.0;
  expect_not_converged(q, "leg 1 = 10 m, others 1.5 m");
}

TEST(Kinematics, ForwardReportsNonConvergenceForAllLegsTooShort) {
  // Unreachable: |A1 - A4| >= |b1 - b4| - q1 - q4 = 1.6 - 0.2 = 1.4 m, but |a1 - a4| = 0.966 m.
  expect_not_converged(Vec6::Constant(0.1), "all legs 0.1 m");
}

TEST(Kinematics, ForwardReportsNonConvergenceForOneLegTooShort) {
  // Brief's case: leg 1 = 0.1 m, the others 1.5 m. Unreachable as far as a numerical search can
  // tell: Levenberg-Marquardt from 20000 random starts leaves a least-squares residual of at best
  // sum (q - q_target)^2 = 0.19 m^2; see also ForwardFindsNoPoseForOneShortLegFromAnyStart.
  Vec6 q = Vec6::Constant(1.5);
  q[0] = 0.1;
  expect_not_converged(q, "leg 1 = 0.1 m, others 1.5 m");
}

TEST(Kinematics, ForwardFindsNoPoseForOneShortLegFromAnyStart) {
  Vec6 q = Vec6::Constant(1.5);
  q[0] = 0.1;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n = 0; n < 300; ++n) {
    Vec6 X;
    X << u(rng), u(rng), 1.5 * u(rng), 1.5 * u(rng), 1.5 * u(rng), 3.0 * u(rng);
    const Vec6 X0 = X;
    const FkReport rep = forward_kinematics(model().geometry(), q, X, 200, 1e-12);
    EXPECT_FALSE(rep.converged) << "start " << X0.transpose() << " converged to " << X.transpose();
    if (rep.converged) {
      EXPECT_LT(max_abs_diff(leg_lengths(model().geometry(), X), q), 1e-12);
      break;
    }
  }
}

TEST(Kinematics, ForwardSolvesAllLegsTenMetresWhichIsReachable) {
  // All legs 10 m IS reachable: p = (0, 0, sqrt(100 - d^2)), R = I with d^2 = 1.538590^2 - 1.5^2.
  const JointGeometry& g = model().geometry();
  const double d2 = (g.platform[0] - g.base[0]).squaredNorm();
  const Vec6 X_true = (Vec6() << 0, 0, std::sqrt(100.0 - d2), 0, 0, 0).finished();
  ASSERT_LT(max_abs_diff(leg_lengths(g, X_true), Vec6::Constant(10.0)), 1e-12);
  Vec6 X = X_true + (Vec6() << 0.05, -0.05, -0.05, 0.05, 0.05, -0.05).finished();
  const FkReport rep = forward_kinematics(g, Vec6::Constant(10.0), X, 50, 1e-12);
  EXPECT_TRUE(rep.converged) << "residual " << rep.residual;
  EXPECT_LT(max_abs_diff(X, X_true), 1e-9);
}

TEST(Kinematics, TaskJacobianMatchesCentralDifferencesOfLegLengths) {
  std::mt19937_64 rng(77);
  const JointGeometry& g = model().geometry();
  const double h = 1e-6;
  for (int n = 0; n < 100; ++n) {
    const Vec6 X = random_pose(rng);
    PoseKinematics k;
    compute_kinematics(g, X, k);
    Mat6 Jfd;
    for (int j = 0; j < 6; ++j)
      Jfd.col(j) =
          (leg_lengths(g, X + h * Vec6::Unit(j)) - leg_lengths(g, X - h * Vec6::Unit(j))) / (2 * h);
    const double scale = k.JX.cwiseAbs().maxCoeff();
    EXPECT_LT(max_abs_diff(k.JX, Jfd) / scale, 1e-6) << "X = " << X.transpose() << "\nJX=\n"
                                                     << k.JX << "\nFD=\n"
                                                     << Jfd;
  }
}

TEST(Kinematics, TwistJacobianTimesBlockDiagEqualsTaskJacobian) {
  std::mt19937_64 rng(78);
  for (int n = 0; n < 50; ++n) {
    const Vec6 X = random_pose(rng);
    PoseKinematics k;
    compute_kinematics(model().geometry(), X, k);
    Mat6 B = Mat6::Identity();
    B.bottomRightCorner<3, 3>() = euler_rate_map(X.tail<3>());
    EXPECT_LT(max_abs_diff(k.J * B, k.JX), 1e-14);
  }
}

TEST(Kinematics, RotationIsOrthonormalWithUnitDeterminant) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-kPi, kPi);
  for (int n = 0; n < 200; ++n) {
    const Vec3 e(u(rng), 0.5 * u(rng), u(rng));
    const Mat3 R = rotation(e);
    EXPECT_LT(max_abs_diff(R.transpose() * R, Mat3::Identity()), 1e-14);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-14);
  }
}

TEST(Kinematics, RotationIsZYXProductOfElementaryRotations) {
  const Vec3 e(0.3, -0.4, 1.1);
  const Mat3 R = (Eigen::AngleAxisd(e[2], Vec3::UnitZ()) * Eigen::AngleAxisd(e[1], Vec3::UnitY()) *
                  Eigen::AngleAxisd(e[0], Vec3::UnitX()))
                     .toRotationMatrix();
  EXPECT_LT(max_abs_diff(rotation(e), R), 1e-15);
}

TEST(Kinematics, EulerRateMapGivesOmegaFromFiniteDifferencesOfRotation) {
  // [omega]x = Rdot R^T with Rdot by central differences of rotation(): independent check of T.
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double h = 1e-6;
  for (int n = 0; n < 200; ++n) {
    const Vec3 e(kPi * u(rng), 1.2 * u(rng), kPi * u(rng));
    const Vec3 ed(u(rng), u(rng), u(rng));
    const Mat3 Rd = (rotation(e + h * ed) - rotation(e - h * ed)) / (2 * h);
    const Mat3 W = Rd * rotation(e).transpose();
    const Vec3 omega = euler_rate_map(e) * ed;
    EXPECT_LT(max_abs_diff(W, skew(omega)), 1e-8)
        << "e=" << e.transpose() << " ed=" << ed.transpose();
  }
}

TEST(Kinematics, EulerRateMapDerivativeMatchesFiniteDifferencesAlongTrajectory) {
  const PaperTrajectory traj{TrajectoryParams{}};
  const double h = 1e-6;
  for (double t = 0.0; t <= 10.0 + 1e-12; t += 0.05) {
    const TrajectoryPoint p = traj.at(t);
    const Mat3 Tfd =
        (euler_rate_map(traj.at(t + h).X.tail<3>()) - euler_rate_map(traj.at(t - h).X.tail<3>())) /
        (2 * h);
    const Mat3 Td = euler_rate_map_derivative(p.X.tail<3>(), p.Xd.tail<3>());
    const double scale = std::max(1.0, Td.cwiseAbs().maxCoeff());
    EXPECT_LT(max_abs_diff(Td, Tfd) / scale, 1e-7) << "t=" << t << "\nTd=\n"
                                                   << Td << "\nFD=\n"
                                                   << Tfd;
  }
}

}  // namespace
}  // namespace ismc
