// The paper's desired trajectory (eq. 39, docs/model.md#trajectory): analytic derivatives against
// central finite differences, the printed formulas, the h0/gamma0 parameters, and the workspace it
// sweeps.
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>
#include <iostream>

#include "core/io/scenario.hpp"
#include "core/model/stewart_model.hpp"
#include "core/model/trajectory.hpp"
#include "tests/test_support.hpp"

namespace ismc {
namespace {

using test::max_abs_diff;

// eq. 39 written out independently (with z's offset h0 instead of the printed 3,
// docs/deviations.md#heave-offset)
Vec6 eq39(double t, double h0, double gamma0) {
  const double pi = std::acos(-1.0);
  const double ramp = 1.0 - std::exp(-pi * t);
  Vec6 X;
  X[0] = 0.5 * ramp * std::cos(1.88 * pi * t);
  X[1] = 0.5 * ramp * std::sin(1.88 * pi * t);
  X[2] = h0 + 0.02 / (1.0 + 0.9 * t) * std::sin(2.0 * pi * t * (0.1 + 5.9 * t) / 10.5 + pi / 24.0);
  X[3] = 0.0;
  X[4] = 0.5 * ramp * std::sin(0.86 * pi * t);
  X[5] = gamma0 * ramp * std::sin(0.74 * pi * t);
  return X;
}

TEST(Trajectory, PositionMatchesPrintedEquation39) {
  const PaperTrajectory traj{TrajectoryParams{}};
  for (double t = 0.0; t <= 10.0 + 1e-12; t += 0.01)
    EXPECT_LT(max_abs_diff(traj.at(t).X, eq39(t, 1.5, 0.5)), 1e-14) << "t=" << t;
}

TEST(Trajectory, VelocityAndAccelerationMatchCentralFiniteDifferences) {
  const PaperTrajectory traj{TrajectoryParams{}};
  const double h = 1e-5;
  double worst_v = 0.0, worst_a = 0.0;
  for (int n = 0; n <= 1000; ++n) {
    const double t = 0.01 * n;
    const TrajectoryPoint p = traj.at(t), pp = traj.at(t + h), pm = traj.at(t - h);
    const Vec6 vfd = (pp.X - pm.X) / (2 * h);
    const Vec6 afd = (pp.Xd - pm.Xd) / (2 * h);
    const Vec6 afd2 = (pp.X - 2.0 * p.X + pm.X) / (h * h);  // from positions only (looser)
    const double ev = max_abs_diff(p.Xd, vfd) / std::max(1.0, p.Xd.cwiseAbs().maxCoeff());
    const double ea = max_abs_diff(p.Xdd, afd) / std::max(1.0, p.Xdd.cwiseAbs().maxCoeff());
    worst_v = std::max(worst_v, ev);
    worst_a = std::max(worst_a, ea);
    EXPECT_LT(ev, 1e-6) << "t=" << t << "\nXd=" << p.Xd.transpose() << "\nFD=" << vfd.transpose();
    EXPECT_LT(ea, 1e-6) << "t=" << t << "\nXdd=" << p.Xdd.transpose() << "\nFD=" << afd.transpose();
    EXPECT_LT(max_abs_diff(p.Xdd, afd2) / std::max(1.0, p.Xdd.cwiseAbs().maxCoeff()), 1e-3)
        << "t=" << t;
  }
  std::cout << "[ traj ] worst relative FD mismatch: velocity " << worst_v << ", acceleration "
            << worst_a << "\n";
}

TEST(Trajectory, InitialHeightIsH0PlusPhaseTerm) {
  const PaperTrajectory traj{TrajectoryParams{}};
  EXPECT_NEAR(traj.at(0.0).X[2], 1.5 + 0.02 * std::sin(kPi / 24.0), 1e-15);
  // x, y, alpha, beta, gamma start at 0 (the ramp 1 - exp(-pi t) is 0 at t = 0)
  const Vec6 X0 = traj.at(0.0).X;
  for (int i : {0, 1, 3, 4, 5}) EXPECT_EQ(X0[i], 0.0) << kAxisNames[i];
}

TEST(Trajectory, H0AndGamma0ParametersTakeEffect) {
  TrajectoryParams p;
  p.h0 = 1.62;
  p.gamma0 = 0.3;
  const PaperTrajectory traj(p), base{TrajectoryParams{}};
  EXPECT_NEAR(traj.at(0.0).X[2], 1.62 + 0.02 * std::sin(kPi / 24.0), 1e-15);
  for (double t = 0.0; t <= 10.0 + 1e-12; t += 0.1) {
    const TrajectoryPoint a = traj.at(t), b = base.at(t);
    EXPECT_LT(max_abs_diff(a.X, eq39(t, 1.62, 0.3)), 1e-14) << "t=" << t;
    EXPECT_NEAR(a.X[2] - b.X[2], 0.12, 1e-14);  // h0 shifts z only
    EXPECT_NEAR(a.Xd[2], b.Xd[2], 1e-14);
    EXPECT_NEAR(a.X[5], b.X[5] * 0.3 / 0.5, 1e-14);  // gamma scales with gamma0
    EXPECT_NEAR(a.Xd[5], b.Xd[5] * 0.3 / 0.5, 1e-13);
    EXPECT_NEAR(a.Xdd[5], b.Xdd[5] * 0.3 / 0.5, 1e-12);
    for (int i : {0, 1, 3, 4}) EXPECT_EQ(a.X[i], b.X[i]) << kAxisNames[i];
  }
  EXPECT_GT(std::abs(traj.at(3.0).X[5]), 0.01);  // gamma actually moves
}

TEST(Trajectory, DefaultTrajectoryStaysInsideDefaultScenarioLimits) {
  const Scenario s = default_scenario();
  const StewartModel model(s.model);
  const PaperTrajectory traj(s.trajectory);
  ASSERT_DOUBLE_EQ(s.trajectory.duration, 10.0);
  double qmin = INFINITY, qmax = -INFINITY, cmax = 0.0, t_cmax = 0.0;
  for (int n = 0; n <= 10000; ++n) {
    const double t = 1e-3 * n;
    PoseKinematics k;
    model.kinematics(traj.at(t).X, k);
    qmin = std::min(qmin, k.q.minCoeff());
    qmax = std::max(qmax, k.q.maxCoeff());
    Eigen::JacobiSVD<Mat6> svd(k.JX);
    const double cond = svd.singularValues()[0] / svd.singularValues()[5];
    if (cond > cmax) {
      cmax = cond;
      t_cmax = t;
    }
  }
  std::cout << "[ traj ] leg length range over 10 s: [" << qmin << ", " << qmax << "] m (limits ["
            << s.simulation.leg_length_min << ", " << s.simulation.leg_length_max
            << "]); max cond(J_X) " << cmax << " at t=" << t_cmax << " s (limit "
            << s.simulation.max_jacobian_condition << ")\n";
  EXPECT_GE(qmin, s.simulation.leg_length_min);
  EXPECT_LE(qmax, s.simulation.leg_length_max);
  EXPECT_LT(cmax, s.simulation.max_jacobian_condition);
}

}  // namespace
}  // namespace ismc
