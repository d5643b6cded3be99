#pragma once
// Task-space helpers shared by the task-space controllers.
#include "core/control/controller.hpp"
#include "core/model/stewart_model.hpp"

namespace ismc {

// Nominal computed-torque wrench at the estimate: M_N (X_ddot_d + Kp e + Kd e_dot) + V_N X_dot +
// G_N.
inline Vec6 computed_torque_wrench(const StewartModel& nominal, const PoseKinematics& k_hat,
                                   const Vec6& Xd_hat, const Vec6& accel_cmd) {
  return nominal.mass_matrix(k_hat) * accel_cmd + nominal.bias(k_hat, Xd_hat);
}

// Model terms for a command held over [t_k, t_k + dt] (zero-order hold): evaluated at the
// predicted mid-interval state, so the mean acceleration over the hold equals the command to
// O(dt^2) instead of O(dt). dt = 0 evaluates at the sample itself (the textbook law).
struct HeldModelTerms {
  PoseKinematics k;  // kinematics where the model is evaluated
  Vec6 wrench;       // M_N a_cmd + V_N X_dot + G_N there
};
inline void held_computed_torque(const StewartModel& nominal, const PoseKinematics& k_hat,
                                 const Vec6& X_hat, const Vec6& Xd_hat, const Vec6& a_cmd,
                                 double dt, HeldModelTerms& out) {
  if (dt <= 0) {
    out.k = k_hat;
    out.wrench = computed_torque_wrench(nominal, k_hat, Xd_hat, a_cmd);
    return;
  }
  const Vec6 X_mid = X_hat + 0.5 * dt * Xd_hat + 0.125 * dt * dt * a_cmd;
  const Vec6 Xd_mid = Xd_hat + 0.5 * dt * a_cmd;
  nominal.kinematics(X_mid, out.k);
  out.wrench = computed_torque_wrench(nominal, out.k, Xd_mid, a_cmd);
}

// The task-space control law shared by ctc, smc and task-ismc: nominal wrench for a_cmd at the
// (held) model terms, plus a switching wrench w1; both mapped to leg forces through one
// factorisation of J_X^T. Returns u0 + u1 and leaves u0, u1 in `sig`.
inline Vec6 task_space_law(const StewartModel& nominal, const Measurement& m, const Vec6& a_cmd,
                           const Vec6& w1, double hold, HeldModelTerms& held, ControlSignals& sig) {
  held_computed_torque(nominal, m.k_hat, m.X_hat, m.Xd_hat, a_cmd, hold, held);
  const Eigen::PartialPivLU<Mat6> lu(held.k.JX.transpose());
  sig.u0 = lu.solve(held.wrench);
  sig.u1 = lu.solve(w1);
  return sig.u0 + sig.u1;
}

// Leg forces that exert the generalised force w: solve J_X^T tau = w.
// (The paper's "J^T" in the control laws is this task-to-leg map,
// docs/deviations.md#control-law-notation.)
inline Vec6 leg_forces_for(const PoseKinematics& k, const Vec6& w) {
  return k.JX.transpose().partialPivLu().solve(w);
}

}  // namespace ismc
