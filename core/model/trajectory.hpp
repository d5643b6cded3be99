#pragma once
// The paper's desired trajectory (eq. 39), with analytic first and second derivatives.
// Heave offset h0 replaces the printed "3" (docs/deviations.md#heave-offset); gamma0 is not given
// by the paper.
#include "core/util/types.hpp"

namespace ismc {

struct TrajectoryParams {
  double h0 = 1.5;         // m, heave offset
  double gamma0 = 0.5;     // rad, yaw amplitude
  double duration = 10.0;  // s
};

struct TrajectoryPoint {
  Vec6 X, Xd, Xdd;  // pose, rate, acceleration
};

class PaperTrajectory {
 public:
  explicit PaperTrajectory(const TrajectoryParams& p) : p_(p) {}
  TrajectoryPoint at(double t) const;
  const TrajectoryParams& params() const { return p_; }

 private:
  TrajectoryParams p_;
};

}  // namespace ismc
