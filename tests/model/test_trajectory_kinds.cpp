// The held-out manoeuvres of docs/model.md#trajectory (issue 23 item 2): step-hold and the seeded
// band-limited random trajectory. Their analytic rates and accelerations against central finite
// differences of the positions and rates; the step-hold's poses at the end of each hold against
// the offsets written out here, and its continuity across segments; the random trajectory's
// excursion bound, its seed, and that both stay inside the default scenario's leg limits.
#include <gtest/gtest.h>

#include <cmath>

#include "core/io/scenario.hpp"
#include "core/model/stewart_model.hpp"
#include "core/model/trajectory.hpp"
#include "tests/test_support.hpp"

namespace ismc {
namespace {

using test::max_abs_diff;

TrajectoryParams kind(TrajectoryKind k) {
  TrajectoryParams p;
  p.kind = k;
  return p;
}

void expect_derivatives_match_finite_differences(const PaperTrajectory& traj) {
  const double h = 1e-6;
  for (int n = 1; n < 1000; ++n) {
    const double t = 0.01 * n + 0.0037;  // off the step-hold's segment boundaries
    const TrajectoryPoint p = traj.at(t), pp = traj.at(t + h), pm = traj.at(t - h);
    const Vec6 vfd = (pp.X - pm.X) / (2 * h), afd = (pp.Xd - pm.Xd) / (2 * h);
    EXPECT_LT(max_abs_diff(p.Xd, vfd) / std::max(1.0, p.Xd.cwiseAbs().maxCoeff()), 1e-6)
        << "t=" << t;
    EXPECT_LT(max_abs_diff(p.Xdd, afd) / std::max(1.0, p.Xdd.cwiseAbs().maxCoeff()), 1e-5)
        << "t=" << t;
  }
}

TEST(TrajectoryKinds, StepHoldAndRandomDerivativesMatchCentralFiniteDifferences) {
  expect_derivatives_match_finite_differences(PaperTrajectory(kind(TrajectoryKind::step_hold)));
  expect_derivatives_match_finite_differences(PaperTrajectory(kind(TrajectoryKind::random)));
}

TEST(TrajectoryKinds, StepHoldVisitsTheOffsetsAndIsContinuousAcrossSegments) {
  TrajectoryParams p = kind(TrajectoryKind::step_hold);
  p.scale = 0.5;
  const PaperTrajectory traj(p);
  // x, rest, y, rest, z, rest, beta, rest, gamma, rest: the end of each hold (period 1.5 s)
  const double offsets[][6] = {{0.1, 0, 0, 0, 0, 0}, {0, 0, 0, 0, 0, 0},    {0, 0.1, 0, 0, 0, 0},
                               {0, 0, 0, 0, 0, 0},   {0, 0, 0.05, 0, 0, 0}, {0, 0, 0, 0, 0, 0},
                               {0, 0, 0, 0, 0.1, 0}, {0, 0, 0, 0, 0, 0},    {0, 0, 0, 0, 0, 0.2},
                               {0, 0, 0, 0, 0, 0}};
  for (int k = 0; k < 12; ++k) {
    const TrajectoryPoint end = traj.at(1.5 * k + 1.4);
    Vec6 want;
    for (int i = 0; i < 6; ++i) want[i] = 0.5 * offsets[k % 10][i];
    want[2] += 1.5;
    EXPECT_LT(max_abs_diff(end.X, want), 1e-15) << "step " << k;
    EXPECT_EQ(end.Xd.cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ(end.Xdd.cwiseAbs().maxCoeff(), 0.0);
  }
  // at rest at t = 0, and no jump in pose, rate or acceleration where segments meet
  EXPECT_LT(max_abs_diff(traj.at(0).X, (Vec6() << 0, 0, 1.5, 0, 0, 0).finished()), 1e-15);
  for (int k = 1; k < 12; ++k) {
    const double t = 1.5 * k, e = 1e-9;
    EXPECT_LT(max_abs_diff(traj.at(t - e).X, traj.at(t + e).X), 1e-9) << t;
    EXPECT_LT(max_abs_diff(traj.at(t - e).Xd, traj.at(t + e).Xd), 1e-6) << t;
    EXPECT_LT(max_abs_diff(traj.at(t - e).Xdd, traj.at(t + e).Xdd), 1e-5) << t;
  }
}

TEST(TrajectoryKinds, RandomIsSeededAndStaysWithinThePapersExcursionPerAxis) {
  TrajectoryParams p = kind(TrajectoryKind::random);
  const PaperTrajectory a(p), again(p);
  p.seed = 2;
  const PaperTrajectory other(p);
  const double bound[6] = {0.5, 0.5, 0.02, 0.0, 0.5, 0.5};  // the paper's amplitudes, gamma0
  double differs = 0, largest_x = 0;
  for (int n = 0; n <= 10000; ++n) {
    const double t = 1e-3 * n;
    const TrajectoryPoint x = a.at(t);
    EXPECT_EQ(max_abs_diff(x.X, again.at(t).X), 0.0);
    differs = std::max(differs, max_abs_diff(x.X, other.at(t).X));
    for (int i = 0; i < 6; ++i)
      EXPECT_LE(std::abs(x.X[i] - (i == 2 ? 1.5 : 0.0)), bound[i] + 1e-15) << i << " t=" << t;
    largest_x = std::max(largest_x, std::abs(x.X[0]));
  }
  EXPECT_GT(differs, 0.05);      // another seed, another trajectory
  EXPECT_GT(largest_x, 0.1);     // and not a trajectory that stays near rest
  EXPECT_EQ(a.at(0).X[3], 0.0);  // no roll, as the paper's
}

TEST(TrajectoryKinds, BothStayInsideTheDefaultScenariosLegLimits) {
  const Scenario s = default_scenario();
  const StewartModel model(s.model);
  for (const TrajectoryKind k : {TrajectoryKind::step_hold, TrajectoryKind::random}) {
    TrajectoryParams p = s.trajectory;
    p.kind = k;
    const PaperTrajectory traj(p);
    for (int n = 0; n <= 10000; ++n) {
      PoseKinematics kin;
      model.kinematics(traj.at(1e-3 * n).X, kin);
      EXPECT_GE(kin.q.minCoeff(), s.simulation.leg_length_min);
      EXPECT_LE(kin.q.maxCoeff(), s.simulation.leg_length_max);
    }
  }
}

TEST(TrajectoryKinds, ThePapersResolvedScenarioHasNoneOfTheNewKeys) {
  const YAML::Node r = resolved_yaml(default_scenario());
  for (const char* k : {"kind", "rise", "hold", "seed", "bandwidth", "components"})
    EXPECT_FALSE(r["trajectory"][k].IsDefined()) << k;
  Scenario s = default_scenario();
  s.trajectory.kind = TrajectoryKind::random;
  const YAML::Node random = resolved_yaml(s);
  EXPECT_EQ(random["trajectory"]["kind"].as<std::string>(), "random");
  EXPECT_TRUE(random["trajectory"]["seed"].IsDefined());
  EXPECT_FALSE(random["trajectory"]["rise"].IsDefined());
}

}  // namespace
}  // namespace ismc
