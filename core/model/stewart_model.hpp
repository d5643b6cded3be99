#pragma once
// Task-space rigid-body dynamics of the Stewart platform with two-body legs
// (docs/model.md#dynamics, eq. 7):
//   M(X) X_ddot + V(X, X_dot) X_dot + G(X) = J_X^T (tau - f_f(q_dot)) + w_ext
// The model object is immutable; every function is const and allocation-free, so one model is
// shared by all threads (each thread keeps its own PoseKinematics as workspace).
#include "core/model/kinematics.hpp"
#include "core/model/model_params.hpp"

namespace ismc {

class StewartModel {
 public:
  explicit StewartModel(const ModelParams& params);

  const ModelParams& params() const { return params_; }
  const JointGeometry& geometry() const { return geometry_; }

  void kinematics(const Vec6& X, PoseKinematics& k) const { compute_kinematics(geometry_, X, k); }

  // M(X), 6x6 symmetric positive definite, Euler-rate coordinates.
  Mat6 mass_matrix(const PoseKinematics& k) const;
  // Generalised force of the bodies' motion by virtual work (Newton-Euler per body):
  //   returns M X_ddot + V X_dot + G. With X_ddot = 0 this is the bias V X_dot + G.
  Vec6 generalized_force(const PoseKinematics& k, const Vec6& Xd, const Vec6& Xdd) const;
  Vec6 bias(const PoseKinematics& k, const Vec6& Xd) const {
    return generalized_force(k, Xd, Vec6::Zero());
  }
  Vec6 gravity(const PoseKinematics& k) const {
    return generalized_force(k, Vec6::Zero(), Vec6::Zero());
  }

  // M and the bias V X_dot + G in one pass (what forward dynamics needs).
  void mass_and_bias(const PoseKinematics& k, const Vec6& Xd, Mat6& M, Vec6& h) const;

  // Actuator friction f_f(q_dot) = c_v q_dot + F_c tanh(q_dot / v_eps), N.
  Vec6 friction(const Vec6& qd) const;

  // Leg forces (N) that produce X_ddot at (X, X_dot): tau = J_X^-T (M X_ddot + V X_dot + G) + f_f.
  Vec6 inverse_dynamics(const PoseKinematics& k, const Vec6& Xd, const Vec6& Xdd) const;

  // X_ddot for leg forces tau (and an optional external generalised force w_ext).
  Vec6 forward_dynamics(const PoseKinematics& k, const Vec6& Xd, const Vec6& tau,
                        const Vec6& w_ext = Vec6::Zero()) const;

 private:
  ModelParams params_;
  JointGeometry geometry_;
  Vec3 gravity_;
};

}  // namespace ismc
