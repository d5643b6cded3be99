#pragma once
// An INDEPENDENT reference for the Stewart platform's energies, used to check StewartModel.
//
// It never calls StewartModel (nor compute_kinematics): it builds the joint geometry from
// ModelParams itself, places every rigid body for a pose X, and obtains velocities only by central
// finite differences of those body poses along X +/- h Xdot. Energies are then textbook formulas:
//   translational 1/2 m |v|^2 for every body,
//   platform rotational 1/2 w^T (R I_p R^T) w, with [w]x = (R(+) - R(-)) / (2h) R^T,
//   leg rotational 1/2 I_transverse |n x ndot|^2 (spin about the leg axis is neglected,
//   docs/model.md#legs),
//   potential m g z_com.
// With massless_legs the leg bodies contribute nothing.
#include <array>
#include <cmath>

#include "core/model/kinematics.hpp"  // rotation() only
#include "core/model/model_params.hpp"
#include "core/util/types.hpp"

namespace ismc::ref {

struct Geometry {
  std::array<Vec3, kLegs> b;  // base joints, world
  std::array<Vec3, kLegs> a;  // platform joints, platform frame
};

inline Geometry geometry(const ModelParams& P) {
  Geometry g;
  const double pi = std::acos(-1.0);
  for (int i = 0; i < kLegs; ++i) {
    const double tb = P.base_angles_deg[i] * pi / 180.0;
    const double tp = P.platform_angles_deg[i] * pi / 180.0;
    g.b[i] = Vec3(P.base_radius * std::cos(tb), P.base_radius * std::sin(tb), 0.0);
    g.a[i] = Vec3(P.platform_radius * std::cos(tp), P.platform_radius * std::sin(tp), 0.0);
  }
  return g;
}

// Positions and orientations of all 13 bodies at one pose.
struct Bodies {
  Vec3 platform_com;                  // = p
  Mat3 platform_R;                    // = R
  std::array<Vec3, kLegs> lower_com;  // b_i + c1 n_i
  std::array<Vec3, kLegs> upper_com;  // A_i - c2 n_i, A_i = p + R a_i
  std::array<Vec3, kLegs> axis;       // n_i (both leg bodies point along it)
  std::array<double, kLegs> length;   // |A_i - b_i|
};

inline Bodies bodies(const ModelParams& P, const Geometry& g, const Vec6& X) {
  Bodies B;
  const Vec3 p = X.head<3>();
  const Mat3 R = rotation(X.tail<3>());
  B.platform_com = p;
  B.platform_R = R;
  for (int i = 0; i < kLegs; ++i) {
    const Vec3 A = p + R * g.a[i];
    const Vec3 l = A - g.b[i];
    const double len = l.norm();
    const Vec3 n = l / len;
    B.axis[i] = n;
    B.length[i] = len;
    B.lower_com[i] = g.b[i] + P.lower_leg.com_offset * n;
    B.upper_com[i] = A - P.upper_leg.com_offset * n;
  }
  return B;
}

inline Vec3 unskew(const Mat3& S) {
  // the antisymmetric part's axial vector (averaging both halves)
  return 0.5 * Vec3(S(2, 1) - S(1, 2), S(0, 2) - S(2, 0), S(1, 0) - S(0, 1));
}

// Kinetic energy at (X, Xd), body velocities by central differences along X +/- h Xd.
inline double kinetic_energy(const ModelParams& P, const Vec6& X, const Vec6& Xd, double h = 1e-6) {
  const Geometry g = geometry(P);
  const Bodies Bp = bodies(P, g, X + h * Xd);
  const Bodies Bm = bodies(P, g, X - h * Xd);
  const Bodies B0 = bodies(P, g, X);
  const double inv2h = 1.0 / (2.0 * h);

  double T = 0.0;
  // platform
  const Vec3 v = (Bp.platform_com - Bm.platform_com) * inv2h;
  T += 0.5 * P.platform_mass * v.squaredNorm();
  const Mat3 Rd = (Bp.platform_R - Bm.platform_R) * inv2h;
  const Vec3 w = unskew(Rd * B0.platform_R.transpose());
  const Mat3 Iw = B0.platform_R * P.platform_inertia.asDiagonal() * B0.platform_R.transpose();
  T += 0.5 * w.dot(Iw * w);

  if (P.massless_legs) return T;
  for (int i = 0; i < kLegs; ++i) {
    const Vec3 v1 = (Bp.lower_com[i] - Bm.lower_com[i]) * inv2h;
    const Vec3 v2 = (Bp.upper_com[i] - Bm.upper_com[i]) * inv2h;
    const Vec3 nd = (Bp.axis[i] - Bm.axis[i]) * inv2h;
    const Vec3 wl = B0.axis[i].cross(nd);  // leg angular velocity, perpendicular to the leg
    T += 0.5 * P.lower_leg.mass * v1.squaredNorm() + 0.5 * P.upper_leg.mass * v2.squaredNorm();
    T += 0.5 * (P.lower_leg.inertia_transverse + P.upper_leg.inertia_transverse) * wl.squaredNorm();
  }
  return T;
}

// Potential energy m g z_com summed over the bodies (gravity along -z).
inline double potential_energy(const ModelParams& P, const Vec6& X) {
  const Geometry g = geometry(P);
  const Bodies B = bodies(P, g, X);
  double V = P.platform_mass * P.gravity * B.platform_com.z();
  if (P.massless_legs) return V;
  for (int i = 0; i < kLegs; ++i) {
    V += P.lower_leg.mass * P.gravity * B.lower_com[i].z();
    V += P.upper_leg.mass * P.gravity * B.upper_com[i].z();
  }
  return V;
}

inline double total_energy(const ModelParams& P, const Vec6& X, const Vec6& Xd) {
  return kinetic_energy(P, X, Xd) + potential_energy(P, X);
}

// Leg lengths from the reference geometry (independent of leg_lengths()).
inline Vec6 leg_lengths(const ModelParams& P, const Vec6& X) {
  const Geometry g = geometry(P);
  const Bodies B = bodies(P, g, X);
  Vec6 q;
  for (int i = 0; i < kLegs; ++i) q[i] = B.length[i];
  return q;
}

// Mass matrix by polarisation of the kinetic energy:
//   M_ii = 2 T(e_i), M_ij = T(e_i + e_j) - T(e_i) - T(e_j).
inline Mat6 mass_matrix(const ModelParams& P, const Vec6& X, double h = 1e-6) {
  Mat6 M;
  Vec6 Te;
  for (int i = 0; i < 6; ++i) Te[i] = kinetic_energy(P, X, Vec6::Unit(i), h);
  for (int i = 0; i < 6; ++i) {
    M(i, i) = 2.0 * Te[i];
    for (int j = i + 1; j < 6; ++j) {
      M(i, j) = kinetic_energy(P, X, Vec6::Unit(i) + Vec6::Unit(j), h) - Te[i] - Te[j];
      M(j, i) = M(i, j);
    }
  }
  return M;
}

// Generalised gravity G_i = dPE/dX_i by central differences.
inline Vec6 gravity(const ModelParams& P, const Vec6& X, double h = 1e-5) {
  Vec6 G;
  for (int i = 0; i < 6; ++i)
    G[i] =
        (potential_energy(P, X + h * Vec6::Unit(i)) - potential_energy(P, X - h * Vec6::Unit(i))) /
        (2.0 * h);
  return G;
}

// Coriolis/centrifugal generalised force V(X, Xd) Xd from the Lagrangian, reference energies only:
//   V Xd = d/dt (M Xd) - 1/2 d/dX (Xd^T M Xd)   along X(t) with dX/dt = Xd.
// (M Xd)_i = T(Xd + e_i) - T(Xd) - T(e_i) (polarisation), 1/2 Xd^T M Xd = T(Xd).
// `hv` is the inner (velocity) step, `hx` the outer (pose) step.
inline Vec6 coriolis(const ModelParams& P, const Vec6& X, const Vec6& Xd, double hv = 1e-4,
                     double hx = 1e-4) {
  auto momentum = [&](const Vec6& Y) {
    Vec6 m;
    const double T0 = kinetic_energy(P, Y, Xd, hv);
    for (int i = 0; i < 6; ++i)
      m[i] = kinetic_energy(P, Y, Xd + Vec6::Unit(i), hv) - T0 -
             kinetic_energy(P, Y, Vec6::Unit(i), hv);
    return m;
  };
  const Vec6 dmom = (momentum(X + hx * Xd) - momentum(X - hx * Xd)) / (2.0 * hx);
  Vec6 dT;
  for (int i = 0; i < 6; ++i)
    dT[i] = (kinetic_energy(P, X + hx * Vec6::Unit(i), Xd, hv) -
             kinetic_energy(P, X - hx * Vec6::Unit(i), Xd, hv)) /
            (2.0 * hx);
  return dmom - dT;
}

}  // namespace ismc::ref
