#include "core/model/kinematics.hpp"

#include <cmath>

namespace ismc {

Mat3 rotation(const Vec3& e) {
  const double ca = std::cos(e[0]), sa = std::sin(e[0]);
  const double cb = std::cos(e[1]), sb = std::sin(e[1]);
  const double cg = std::cos(e[2]), sg = std::sin(e[2]);
  Mat3 R;
  R << cg * cb, cg * sb * sa - sg * ca, cg * sb * ca + sg * sa, sg * cb, sg * sb * sa + cg * ca,
      sg * sb * ca - cg * sa, -sb, cb * sa, cb * ca;
  return R;
}

Mat3 euler_rate_map(const Vec3& e) {
  const double cb = std::cos(e[1]), sb = std::sin(e[1]);
  const double cg = std::cos(e[2]), sg = std::sin(e[2]);
  Mat3 T;
  T << cb * cg, -sg, 0.0, cb * sg, cg, 0.0, -sb, 0.0, 1.0;
  return T;
}

Mat3 euler_rate_map_derivative(const Vec3& e, const Vec3& ed) {
  const double cb = std::cos(e[1]), sb = std::sin(e[1]);
  const double cg = std::cos(e[2]), sg = std::sin(e[2]);
  const double db = ed[1], dg = ed[2];
  Mat3 Td;
  Td << -sb * db * cg - cb * sg * dg, -cg * dg, 0.0, -sb * db * sg + cb * cg * dg, -sg * dg, 0.0,
      -cb * db, 0.0, 0.0;
  return Td;
}

void compute_kinematics(const JointGeometry& g, const Vec6& X, PoseKinematics& k) {
  const Vec3 euler = X.tail<3>();
  k.p = X.head<3>();
  k.euler = euler;
  // R and T share their sines and cosines
  const double ca = std::cos(euler[0]), sa = std::sin(euler[0]);
  const double cb = std::cos(euler[1]), sb = std::sin(euler[1]);
  const double cg = std::cos(euler[2]), sg = std::sin(euler[2]);
  k.R << cg * cb, cg * sb * sa - sg * ca, cg * sb * ca + sg * sa, sg * cb, sg * sb * sa + cg * ca,
      sg * sb * ca - cg * sa, -sb, cb * sa, cb * ca;
  k.T << cb * cg, -sg, 0.0, cb * sg, cg, 0.0, -sb, 0.0, 1.0;
  for (int i = 0; i < kLegs; ++i) {
    k.r[i] = k.R * g.platform[i];
    const Vec3 l = k.p + k.r[i] - g.base[i];
    k.q[i] = l.norm();
    k.n[i] = l / k.q[i];
    k.J.row(i).head<3>() = k.n[i].transpose();
    k.J.row(i).tail<3>() = k.r[i].cross(k.n[i]).transpose();
  }
  // J_X = J blkdiag(I, T)
  k.JX.leftCols<3>() = k.J.leftCols<3>();
  k.JX.rightCols<3>() = k.J.rightCols<3>() * k.T;
}

Vec6 leg_lengths(const JointGeometry& g, const Vec6& X) {
  const Mat3 R = rotation(X.tail<3>());
  Vec6 q;
  for (int i = 0; i < kLegs; ++i) q[i] = (X.head<3>() + R * g.platform[i] - g.base[i]).norm();
  return q;
}

FkReport forward_kinematics(const JointGeometry& g, const Vec6& q_target, Vec6& X,
                            int max_iterations, double tolerance) {
  PoseKinematics k;
  return forward_kinematics(g, q_target, X, max_iterations, tolerance, k);
}

FkReport forward_kinematics(const JointGeometry& g, const Vec6& q_target, Vec6& X,
                            int max_iterations, double tolerance, PoseKinematics& k, bool k_ready) {
  FkReport rep;
  if (!k_ready) compute_kinematics(g, X, k);
  rep.residual = (k.q - q_target).cwiseAbs().maxCoeff();
  while (rep.residual > tolerance && rep.iterations < max_iterations) {
    // Newton step on q(X) = q_target; a singular J_X ends the search unconverged.
    Eigen::PartialPivLU<Mat6> lu(k.JX);
    const Vec6 dX = lu.solve(q_target - k.q);
    if (!dX.allFinite()) break;
    X += dX;
    ++rep.iterations;
    compute_kinematics(g, X, k);
    rep.residual = (k.q - q_target).cwiseAbs().maxCoeff();
    if (!std::isfinite(rep.residual)) break;
  }
  rep.converged = std::isfinite(rep.residual) && rep.residual <= tolerance;
  return rep;
}

}  // namespace ismc
