#include "core/model/stewart_model.hpp"

#include <cmath>

namespace ismc {
namespace {

Mat3 skew(const Vec3& v) {
  Mat3 S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

// Solve M x = b for a symmetric positive definite 6x6 M by an unrolled Cholesky factorisation
// (M = L L^T); several times faster than the general-size Eigen path for this fixed size.
Vec6 solve_spd(const Mat6& M, const Vec6& b) {
  double L[6][6];
  for (int j = 0; j < 6; ++j) {
    double d = M(j, j);
    for (int p = 0; p < j; ++p) d -= L[j][p] * L[j][p];
    const double ljj = std::sqrt(d);
    L[j][j] = ljj;
    const double inv = 1.0 / ljj;
    for (int i = j + 1; i < 6; ++i) {
      double v = M(i, j);
      for (int p = 0; p < j; ++p) v -= L[i][p] * L[j][p];
      L[i][j] = v * inv;
    }
  }
  double y[6];
  for (int i = 0; i < 6; ++i) {
    double v = b[i];
    for (int p = 0; p < i; ++p) v -= L[i][p] * y[p];
    y[i] = v / L[i][i];
  }
  Vec6 x;
  for (int i = 5; i >= 0; --i) {
    double v = y[i];
    for (int p = i + 1; p < 6; ++p) v -= L[p][i] * x[p];
    x[i] = v / L[i][i];
  }
  return x;
}

}  // namespace

StewartModel::StewartModel(const ModelParams& params)
    : params_(params), gravity_(0.0, 0.0, -params.gravity) {
  for (int i = 0; i < kLegs; ++i) {
    const double tb = params.base_angles_deg[i] * kPi / 180.0;
    const double tp = params.platform_angles_deg[i] * kPi / 180.0;
    geometry_.base[i] =
        Vec3(params.base_radius * std::cos(tb), params.base_radius * std::sin(tb), 0);
    geometry_.platform[i] =
        Vec3(params.platform_radius * std::cos(tp), params.platform_radius * std::sin(tp), 0);
  }
}

namespace {

// Leg kinetic energy is 1/2 v_A^T Mleg v_A with v_A the platform-joint velocity and
//   Mleg = alpha (I - n n^T) + m2 n n^T = alpha I + beta n n^T,  beta = m2 - alpha,
//   alpha = (m1 c1^2 + I1t + I2t) / q^2 + m2 (1 - c2/q)^2.
// With v_A = [I, -[r]x] nu and u = r x n, the leg adds to the twist-space inertia
//   [[alpha I + beta n n^T,          -alpha [r]x + beta n u^T      ],
//    [alpha [r]x + beta u n^T,        alpha (|r|^2 I - r r^T) + beta u u^T]].
struct LegInertia {
  double alpha, beta;
};
LegInertia leg_inertia(const ModelParams& P, double q) {
  const double m1 = P.lower_leg.mass, c1 = P.lower_leg.com_offset;
  const double m2 = P.upper_leg.mass, c2 = P.upper_leg.com_offset;
  const double It = P.lower_leg.inertia_transverse + P.upper_leg.inertia_transverse;
  const double alpha = (m1 * c1 * c1 + It) / (q * q) + m2 * (1.0 - c2 / q) * (1.0 - c2 / q);
  return {alpha, m2 - alpha};
}

}  // namespace

Mat6 StewartModel::mass_matrix(const PoseKinematics& k) const {
  const ModelParams& P = params_;
  // twist-space blocks [[TL, TR], [TR^T, BR]]
  Mat3 TL = Mat3::Zero();
  Mat3 TR = Mat3::Zero();
  Mat3 BR = k.R * P.platform_inertia.asDiagonal() * k.R.transpose();
  double sum_alpha = 0.0;
  if (!P.massless_legs) {
    Vec3 alpha_r = Vec3::Zero();
    for (int i = 0; i < kLegs; ++i) {
      const LegInertia L = leg_inertia(P, k.q[i]);
      const Vec3& n = k.n[i];
      const Vec3& r = k.r[i];
      const Vec3 u = r.cross(n);
      const Vec3 bn = L.beta * n;
      sum_alpha += L.alpha;
      alpha_r += L.alpha * r;
      TL.noalias() += bn * n.transpose();
      TR.noalias() += bn * u.transpose();
      BR.noalias() += (L.beta * u) * u.transpose() - (L.alpha * r) * r.transpose();
      BR.diagonal().array() += L.alpha * r.squaredNorm();
    }
    TR -= skew(alpha_r);
  }
  TL.diagonal().array() += P.platform_mass + sum_alpha;
  // Euler-rate coordinates: M = B^T Mn B, B = blkdiag(I, T)
  Mat6 M;
  M.topLeftCorner<3, 3>() = TL;
  M.topRightCorner<3, 3>().noalias() = TR * k.T;
  M.bottomLeftCorner<3, 3>() = M.topRightCorner<3, 3>().transpose();
  M.bottomRightCorner<3, 3>().noalias() = k.T.transpose() * BR * k.T;
  return M;
}

void StewartModel::mass_and_bias(const PoseKinematics& k, const Vec6& Xd, Mat6& M, Vec6& h) const {
  M = mass_matrix(k);
  h = bias(k, Xd);
}

Vec6 StewartModel::generalized_force(const PoseKinematics& k, const Vec6& Xd,
                                     const Vec6& Xdd) const {
  const ModelParams& P = params_;
  const Vec3 pd = Xd.head<3>(), pdd = Xdd.head<3>();
  const Vec3 euler_rate = Xd.tail<3>();
  const Vec3 omega = k.T * euler_rate;
  // omega_dot = T Theta_ddot + T_dot Theta_dot
  const Vec3 omegad =
      k.T * Xdd.tail<3>() + euler_rate_map_derivative(k.euler, euler_rate) * euler_rate;

  // platform: F = m (a - g), N = I_w omega_dot + omega x I_w omega
  const Mat3 Iw = k.R * P.platform_inertia.asDiagonal() * k.R.transpose();
  Vec3 force = P.platform_mass * (pdd - gravity_);
  Vec3 torque = Iw * omegad + omega.cross(Iw * omega);

  if (!P.massless_legs) {
    const double m1 = P.lower_leg.mass, c1 = P.lower_leg.com_offset;
    const double m2 = P.upper_leg.mass, c2 = P.upper_leg.com_offset;
    const double It = P.lower_leg.inertia_transverse + P.upper_leg.inertia_transverse;
    for (int i = 0; i < kLegs; ++i) {
      const Vec3& r = k.r[i];
      const Vec3& n = k.n[i];
      const double q = k.q[i];
      // platform-joint velocity and acceleration
      const Vec3 vA = pd + omega.cross(r);
      const Vec3 aA = pdd + omegad.cross(r) + omega.cross(omega.cross(r));
      // leg rotation (spin about its axis neglected): omega_L = n x v_A / q
      const double qd = n.dot(vA);
      const Vec3 wL = n.cross(vA) / q;
      const Vec3 wLd = (n.cross(aA) - 2.0 * qd * wL) / q;
      const Vec3 nd = wL.cross(n);
      const Vec3 ndd = wLd.cross(n) + wL.cross(nd);
      // centre-of-mass accelerations: lower at b + c1 n, upper at A - c2 n
      const Vec3 a1 = c1 * ndd;
      const Vec3 a2 = aA - c2 * ndd;
      const Vec3 F1 = m1 * (a1 - gravity_);
      const Vec3 F2 = m2 * (a2 - gravity_);
      // virtual work pulled back to the platform joint A:
      //   dv1/dvA = (c1/q) P, dv2/dvA = I - (c2/q) P, dwL/dvA = [n]x / q, P = I - n n^T
      const Vec3 F1p = F1 - n * n.dot(F1);
      const Vec3 F2p = F2 - n * n.dot(F2);
      const Vec3 fA = (c1 / q) * F1p + F2 - (c2 / q) * F2p + (It * wLd).cross(n) / q;
      force += fA;
      torque += r.cross(fA);
    }
  }
  Vec6 Q;
  Q.head<3>() = force;
  Q.tail<3>() = k.T.transpose() * torque;
  return Q;
}

Vec6 StewartModel::friction(const Vec6& qd) const {
  const FrictionParams& f = params_.friction;
  Vec6 ff = f.viscous * qd;
  if (f.coulomb != 0.0) {
    for (int i = 0; i < kLegs; ++i) {
      // tanh(x) rounds to +-1 in double precision for |x| > 19.1; skip the call there
      const double x = qd[i] / f.coulomb_velocity;
      ff[i] += f.coulomb * (std::abs(x) > 19.1 ? std::copysign(1.0, x) : std::tanh(x));
    }
  }
  return ff;
}

Vec6 StewartModel::inverse_dynamics(const PoseKinematics& k, const Vec6& Xd,
                                    const Vec6& Xdd) const {
  const Vec6 Q = generalized_force(k, Xd, Xdd);
  const Vec6 tau = k.JX.transpose().partialPivLu().solve(Q);
  return tau + friction(k.JX * Xd);
}

Vec6 StewartModel::forward_dynamics(const PoseKinematics& k, const Vec6& Xd, const Vec6& tau,
                                    const Vec6& w_ext) const {
  Mat6 M;
  Vec6 h;
  mass_and_bias(k, Xd, M, h);
  const Vec6 qd = k.JX * Xd;
  const Vec6 rhs = k.JX.transpose() * (tau - friction(qd)) + w_ext - h;
  return solve_spd(M, rhs);
}

}  // namespace ismc
