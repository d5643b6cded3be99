#pragma once
// Task-space helpers shared by the task-space controllers.
#include "core/model/stewart_model.hpp"

namespace ismc {

// Nominal computed-torque wrench at the estimate: M_N (X_ddot_d + Kp e + Kd e_dot) + V_N X_dot + G_N.
inline Vec6 computed_torque_wrench(const StewartModel& nominal, const PoseKinematics& k_hat,
                                   const Vec6& Xd_hat, const Vec6& accel_cmd) {
  return nominal.mass_matrix(k_hat) * accel_cmd + nominal.bias(k_hat, Xd_hat);
}

// Leg forces that exert the generalised force w: solve J_X^T tau = w.
// (The SPEC's and paper's "J^T" in the control laws is this task-to-leg map.)
inline Vec6 leg_forces_for(const PoseKinematics& k, const Vec6& w) {
  return k.JX.transpose().partialPivLu().solve(w);
}

}  // namespace ismc
