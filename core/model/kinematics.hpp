#pragma once
// Pose kinematics of the 6-6 Stewart platform (docs/model.md#kinematics).
//   X = [p; Theta], R = Rz(gamma) Ry(beta) Rx(alpha), omega = T(Theta) Theta_dot.
//   leg i: l_i = p + R a_i - b_i, q_i = |l_i|, n_i = l_i / q_i.
//   twist Jacobian row i = [n_i^T, (R a_i x n_i)^T], q_dot = J [p_dot; omega];
//   task Jacobian J_X = J blkdiag(I, T), q_dot = J_X X_dot.
#include <array>

#include "core/util/types.hpp"

namespace ismc {

Mat3 rotation(const Vec3& euler);        // R = Rz(g) Ry(b) Rx(a)
Mat3 euler_rate_map(const Vec3& euler);  // T(Theta): omega = T Theta_dot
// d/dt T(Theta) for the given Euler rates.
Mat3 euler_rate_map_derivative(const Vec3& euler, const Vec3& euler_rate);

struct JointGeometry {
  std::array<Vec3, kLegs> base;      // b_i, world frame, m
  std::array<Vec3, kLegs> platform;  // a_i, platform frame, m
};

// Everything about one pose that dynamics and control need; filled by compute_kinematics.
struct PoseKinematics {
  Vec3 p;
  Vec3 euler;  // Theta = (alpha, beta, gamma)
  Mat3 R;
  Mat3 T;
  std::array<Vec3, kLegs> r;  // R a_i, world frame
  std::array<Vec3, kLegs> n;  // unit leg vectors
  Vec6 q;                     // leg lengths, m
  Mat6 J;                     // twist Jacobian
  Mat6 JX;                    // task Jacobian (Euler-rate coordinates)
};

void compute_kinematics(const JointGeometry& g, const Vec6& X, PoseKinematics& k);
Vec6 leg_lengths(const JointGeometry& g, const Vec6& X);

// Newton-Raphson forward kinematics: solve q(X) = q_target starting from X (warm start).
struct FkReport {
  bool converged = false;
  int iterations = 0;
  double residual = 0.0;  // max |q(X) - q_target| at the returned pose, m
};
FkReport forward_kinematics(const JointGeometry& g, const Vec6& q_target, Vec6& X,
                            int max_iterations, double tolerance);
// Same, with the caller's workspace: on return `k` holds the kinematics at the returned X.
// `k_ready`: k already holds the kinematics at the start X (a warm start from the last solve).
FkReport forward_kinematics(const JointGeometry& g, const Vec6& q_target, Vec6& X,
                            int max_iterations, double tolerance, PoseKinematics& k,
                            bool k_ready = false);

}  // namespace ismc
