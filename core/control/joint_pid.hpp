#pragma once
// The per-leg gains of `pid` (docs/control.md#pid): leg i gets kp_i = D_ii Kp_i, kd_i = D_ii Kd_i,
// ki_i = ki_ratio kp_i, with D_ii the i-th diagonal entry of the nominal joint-space inertia
// D_N = J_X^-T M_N J_X^-1 at the home pose (0, 0, h0, 0, 0, 0). One derivation for the
// controller and the lock-step evaluator.
#include "core/control/gains.hpp"
#include "core/model/stewart_model.hpp"

namespace ismc {

struct JointPidGains {
  Vec6 kp, kd, ki;
};

JointPidGains joint_pid_gains(const PidGains& g, const StewartModel& nominal, double home_heave);

}  // namespace ismc
