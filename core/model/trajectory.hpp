#pragma once
// The desired trajectory, with analytic first and second derivatives (docs/model.md#trajectory):
// the paper's (eq. 39; heave offset h0 replaces the printed "3", docs/deviations.md#heave-offset;
// gamma0 is not given by the paper), and two manoeuvres for held-out validation:
//   step-hold: from the rest pose (0, 0, h0, 0, 0, 0), a sequence of steps, each a quintic
//     (minimum-jerk) blend over `rise` seconds, so rate and acceleration are continuous and zero
//     at both ends, then held for `hold` seconds; the steps visit x, y, z, beta, gamma offsets
//     (0.1 m, 0.1 m, 0.05 m, 0.1 rad, 0.2 rad, times `scale`) and return to rest, cyclically;
//   random: a band-limited trajectory drawn from `seed`: on each of x, y, z, beta, gamma, the sum
//     of `components` sinusoids with frequencies uniform in (0, bandwidth] Hz, random phases and
//     random amplitudes that sum to the paper's amplitude on that axis (times `scale`), so the
//     excursion stays within the paper's range, ramped in by the paper's (1 - exp(-pi t)).
#include <cstdint>
#include <vector>

#include "core/util/schema.hpp"
#include "core/util/types.hpp"

namespace ismc {

enum class TrajectoryKind { paper, step_hold, random };
inline const Choices<TrajectoryKind>& trajectory_kind_choices() {
  static const Choices<TrajectoryKind> c{{TrajectoryKind::paper, "paper"},
                                         {TrajectoryKind::step_hold, "step-hold"},
                                         {TrajectoryKind::random, "random"}};
  return c;
}

struct TrajectoryParams {
  TrajectoryKind kind = TrajectoryKind::paper;
  double h0 = 1.5;         // m, heave offset
  double gamma0 = 0.5;     // rad, yaw amplitude
  double duration = 10.0;  // s
  // Variants of the paper's trajectory, e.g. as held-out instances (docs/model.md#trajectory):
  // every amplitude (x, y, beta, gamma and the heave oscillation) times `scale`, and `phase` (rad)
  // added to the x, y, beta and gamma oscillations. Defaults: the paper's trajectory.
  double scale = 1.0;
  double phase = 0.0;
  // step-hold
  double rise = 0.5;  // s, each step's blend
  double hold = 1.0;  // s, each step's hold after its blend
  // random
  std::uint64_t seed = 1;
  double bandwidth = 1.0;  // Hz, the highest component frequency
  int components = 5;      // sinusoids per axis
};

struct TrajectoryPoint {
  Vec6 X, Xd, Xdd;  // pose, rate, acceleration
};

// The trajectory the parameters name (the class keeps its historical name: the paper's is the
// default kind).
class PaperTrajectory {
 public:
  explicit PaperTrajectory(const TrajectoryParams& p);
  TrajectoryPoint at(double t) const;
  const TrajectoryParams& params() const { return p_; }

 private:
  TrajectoryPoint paper(double t) const;
  TrajectoryPoint step_hold(double t) const;
  TrajectoryPoint random(double t) const;
  TrajectoryParams p_;
  // random: per axis (x, y, z, beta, gamma) and component, amplitude, angular frequency, phase
  struct Component {
    int axis;
    double a, w, phase;
  };
  std::vector<Component> components_;
};

}  // namespace ismc
