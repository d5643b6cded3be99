#pragma once
// Desired leg lengths, rates and accelerations from the desired task-space trajectory:
//   q_d = IK(X_d), q_dot_d = J_X(X_d) X_dot_d,
//   q_ddot_d,i = n_i . a_A,i + (|v_A,i|^2 - q_dot_d,i^2) / q_i   (second derivative of |l_i|)
#include "core/model/stewart_model.hpp"
#include "core/model/trajectory.hpp"

namespace ismc {

struct JointReference {
  PoseKinematics k;  // kinematics at X_d
  Vec6 q, qd, qdd;
};

inline void joint_reference(const StewartModel& model, const TrajectoryPoint& ref,
                            JointReference& out) {
  model.kinematics(ref.X, out.k);
  const PoseKinematics& k = out.k;
  const Vec3 pd = ref.Xd.head<3>(), pdd = ref.Xdd.head<3>();
  const Vec3 rate = ref.Xd.tail<3>();
  const Vec3 w = k.T * rate;
  const Vec3 wd = k.T * ref.Xdd.tail<3>() + euler_rate_map_derivative(k.euler, rate) * rate;
  out.q = k.q;
  for (int i = 0; i < kLegs; ++i) {
    const Vec3 vA = pd + w.cross(k.r[i]);
    const Vec3 aA = pdd + wd.cross(k.r[i]) + w.cross(w.cross(k.r[i]));
    out.qd[i] = k.n[i].dot(vA);
    out.qdd[i] = k.n[i].dot(aA) + (vA.squaredNorm() - out.qd[i] * out.qd[i]) / k.q[i];
  }
}

}  // namespace ismc
