#pragma once
// The closed loop of core/sim/simulation.cpp for a pack of candidates in lock-step: one SIMD lane
// per candidate (docs/performance.md#lock-step-evaluation), for every control law of
// core/control (task-ismc, smc, ctc, hybrid-ismc, pid) and the measurement chain with its seeded
// sensor noise. Every step is the same for every candidate (same trajectory, same step count, a
// fixed number of Newton iterations, one law per pack), so only values differ between lanes;
// where the scalar code branches on a value (pivots, converged Newton iterations, failed runs)
// the lanes are masked.
//
// Included by one translation unit per instruction set, which defines ISMC_LOCKSTEP_ARCH (an
// xsimd architecture) and ISMC_LOCKSTEP_NS (a namespace of its own, so that no function here is
// shared between instruction sets), and by core/sim/lockstep_one_lane.cpp,
// lockstep_one_lane_fma.cpp and lockstep_counted.cpp, which define ISMC_LOCKSTEP_LANE instead (a
// one-lane type of core/sim/one_lane.hpp). Operations are IEEE additions, multiplications, fused
// multiply-adds (mul_add, each rounded once), divisions and square roots in a fixed order, compiled
// with -ffp-contract=off, so a lane's result does not depend on the lane, the pack width or the
// instruction set. Sines, cosines and tanh are the kernel's own (core/sim/lane_math.hpp), built
// from those operations; the normal draws of the sensor noise come from each lane's own engine
// (Setup::draw).
#include <math.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <xsimd/xsimd.hpp>

#include "core/sim/lane_math.hpp"

// The compiler of the unit that includes this header: the kernel's units may be built by another
// compiler than the rest of ismc (cmake/IsmcKernelCompiler.cmake); `ismc --version` names it.
#define ISMC_LOCKSTEP_STR2(x) #x
#define ISMC_LOCKSTEP_STR(x) ISMC_LOCKSTEP_STR2(x)
#if defined(__clang__)
#define ISMC_LOCKSTEP_COMPILER                                       \
  "Clang " ISMC_LOCKSTEP_STR(__clang_major__) "." ISMC_LOCKSTEP_STR( \
      __clang_minor__) "." ISMC_LOCKSTEP_STR(__clang_patchlevel__)
#elif defined(__GNUC__)
#define ISMC_LOCKSTEP_COMPILER                                                                    \
  "GCC " ISMC_LOCKSTEP_STR(__GNUC__) "." ISMC_LOCKSTEP_STR(__GNUC_MINOR__) "." ISMC_LOCKSTEP_STR( \
      __GNUC_PATCHLEVEL__)
#else
#define ISMC_LOCKSTEP_COMPILER "an unknown compiler"
#endif
#include "core/sim/lockstep_abi.hpp"

namespace ismc::lockstep::ISMC_LOCKSTEP_NS {

// The lane type: an xsimd batch of the instruction set, or the type ISMC_LOCKSTEP_LANE names
// (core/sim/one_lane.hpp). Lane operations are called unqualified, found by argument-dependent
// lookup in the lane type's namespace.
#ifdef ISMC_LOCKSTEP_ARCH
using B = xsimd::batch<double, xsimd::ISMC_LOCKSTEP_ARCH>;
using Mask = xsimd::batch_bool<double, xsimd::ISMC_LOCKSTEP_ARCH>;
// Kind 0: a b + c, 1: a b - c, 2: c - a b. Intrinsics, not xsimd::fma: for the plain avx2
// architecture (not fma3<avx2>) xsimd computes a b + c with two roundings.
template <int Kind, class T>
inline T fused(const T& a, const T& b, const T& c) {
  using Arch = typename T::arch_type;
  if constexpr (std::is_same_v<Arch, xsimd::avx512f>) {
    if constexpr (Kind == 0) return _mm512_fmadd_pd(a, b, c);
    if constexpr (Kind == 1) return _mm512_fmsub_pd(a, b, c);
    if constexpr (Kind == 2) return _mm512_fnmadd_pd(a, b, c);
  } else if constexpr (std::is_same_v<Arch, xsimd::avx2>) {
    if constexpr (Kind == 0) return _mm256_fmadd_pd(a, b, c);
    if constexpr (Kind == 1) return _mm256_fmsub_pd(a, b, c);
    if constexpr (Kind == 2) return _mm256_fnmadd_pd(a, b, c);
  } else {
    alignas(64) double x[T::size], y[T::size], z[T::size];
    a.store_aligned(x);
    b.store_aligned(y);
    c.store_aligned(z);
    for (std::size_t i = 0; i < T::size; ++i)
      x[i] = Kind == 0   ? std::fma(x[i], y[i], z[i])
             : Kind == 1 ? std::fma(x[i], y[i], -z[i])
                         : std::fma(-x[i], y[i], z[i]);
    return T::load_aligned(x);
  }
}
#else
using B = ISMC_LOCKSTEP_LANE;
using Mask = decltype(B() < B());
#endif
constexpr int W = static_cast<int>(B::size);
}  // namespace ismc::lockstep::ISMC_LOCKSTEP_NS

// Fused multiply-adds, each rounded once on every lane: the instruction set's (the kernel runs on
// AVX2 and AVX-512 only where the processor has FMA), the C library's fma per lane on SSE2, the
// one-lane type's on one lane. Every fused operation of the kernel is written out (mul_add,
// mul_sub, neg_mul_add); the compiler fuses nothing else (-ffp-contract=off).
template <>
struct ismc::lockstep::lane_math::FusedOps<ismc::lockstep::ISMC_LOCKSTEP_NS::B> {
  using B = ismc::lockstep::ISMC_LOCKSTEP_NS::B;
#ifdef ISMC_LOCKSTEP_ARCH
  static B mul_add(const B& a, const B& b, const B& c) {
    return ismc::lockstep::ISMC_LOCKSTEP_NS::fused<0>(a, b, c);
  }
  static B mul_sub(const B& a, const B& b, const B& c) {
    return ismc::lockstep::ISMC_LOCKSTEP_NS::fused<1>(a, b, c);
  }
  static B neg_mul_add(const B& a, const B& b, const B& c) {
    return ismc::lockstep::ISMC_LOCKSTEP_NS::fused<2>(a, b, c);
  }
#else
  static B mul_add(const B& a, const B& b, const B& c) { return fused_mul_add(a, b, c); }
  static B mul_sub(const B& a, const B& b, const B& c) { return fused_mul_sub(a, b, c); }
  static B neg_mul_add(const B& a, const B& b, const B& c) { return fused_neg_mul_add(a, b, c); }
#endif
};

namespace ismc::lockstep::ISMC_LOCKSTEP_NS {
using lane_math::mul_add;
using lane_math::mul_sub;
using lane_math::neg_mul_add;
// calls made per lane, counted on the counted lane only
template <class T, class A>
inline void note_calls(const xsimd::batch<T, A>&, long OperationCount::*, long) {}

struct V3 {
  B x, y, z;
};
inline V3 operator+(const V3& a, const V3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline V3 operator-(const V3& a, const V3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline V3 operator*(const B& s, const V3& a) { return {s * a.x, s * a.y, s * a.z}; }
// a / s as a times one reciprocal of s
inline V3 operator/(const V3& a, const B& s) {
  const B r = B(1.0) / s;
  return {a.x * r, a.y * r, a.z * r};
}
// s a + c and c - s a
inline V3 mul_add(const B& s, const V3& a, const V3& c) {
  return {mul_add(s, a.x, c.x), mul_add(s, a.y, c.y), mul_add(s, a.z, c.z)};
}
inline V3 neg_mul_add(const B& s, const V3& a, const V3& c) {
  return {neg_mul_add(s, a.x, c.x), neg_mul_add(s, a.y, c.y), neg_mul_add(s, a.z, c.z)};
}
// a0 b0 + a1 b1 + a2 b2, fused from the left
inline B dot3(const B& a0, const B& b0, const B& a1, const B& b1, const B& a2, const B& b2) {
  return mul_add(a2, b2, mul_add(a1, b1, a0 * b0));
}
inline B dot(const V3& a, const V3& b) { return dot3(a.x, b.x, a.y, b.y, a.z, b.z); }
// a b - c d
inline B diff_of_products(const B& a, const B& b, const B& c, const B& d) {
  return mul_sub(a, b, c * d);
}
inline V3 cross(const V3& a, const V3& b) {
  return {diff_of_products(a.y, b.z, a.z, b.y), diff_of_products(a.z, b.x, a.x, b.z),
          diff_of_products(a.x, b.y, a.y, b.x)};
}
// c + a x b, two fused steps per component
inline V3 cross_add(const V3& a, const V3& b, const V3& c) {
  return {mul_add(a.y, b.z, neg_mul_add(a.z, b.y, c.x)),
          mul_add(a.z, b.x, neg_mul_add(a.x, b.z, c.y)),
          mul_add(a.x, b.y, neg_mul_add(a.y, b.x, c.z))};
}
inline B norm(const V3& a) { return sqrt(dot(a, a)); }
// Sums left to right, the kernel's one order (no other implementation's order is copied).
inline B sum6(const B (&x)[6]) { return x[0] + x[1] + x[2] + x[3] + x[4] + x[5]; }
inline V3 mul(const B (&m)[3][3], const V3& v) {
  return {dot3(m[0][0], v.x, m[0][1], v.y, m[0][2], v.z),
          dot3(m[1][0], v.x, m[1][1], v.y, m[1][2], v.z),
          dot3(m[2][0], v.x, m[2][1], v.y, m[2][2], v.z)};
}
// The Euler-rate matrix T (kinematics) is [[T00, T01, 0], [T10, T11, 0], [T20, 0, 1]] and its rate
// T_dot [[., ., 0], [., ., 0], [., 0, 0]]: their products skip the structural zeros and ones.
inline V3 mul_T(const B (&T)[3][3], const V3& v) {
  return {mul_add(T[0][1], v.y, T[0][0] * v.x), mul_add(T[1][1], v.y, T[1][0] * v.x),
          mul_add(T[2][0], v.x, v.z)};
}
inline V3 mul_T_dot(const B (&Td)[3][3], const V3& v) {
  return {mul_add(Td[0][1], v.y, Td[0][0] * v.x), mul_add(Td[1][1], v.y, Td[1][0] * v.x),
          Td[2][0] * v.x};
}
// T^T v
inline V3 mul_T_transposed(const B (&T)[3][3], const V3& v) {
  return {dot3(T[0][0], v.x, T[1][0], v.y, T[2][0], v.z), mul_add(T[1][1], v.y, T[0][1] * v.x),
          v.z};
}
inline V3 constant(const double (&v)[3]) { return {B(v[0]), B(v[1]), B(v[2])}; }
inline Mask finite(const B& x) { return abs(x) <= B(std::numeric_limits<double>::max()); }

// The kernel's own sine, cosine and tanh (core/sim/lane_math.hpp), the same on every lane type;
// counted as evaluations on the counted lane (their operations are in its other counts too).
inline void sincos_lanes(const B& x, B& s, B& c) {
  note_calls(x, &OperationCount::sin, W);
  note_calls(x, &OperationCount::cos, W);
  lane_math::sincos(x, s, c);
}
inline B tanh_lanes(const B& x) {
  note_calls(x, &OperationCount::tanh, W);
  return lane_math::tanh(x);
}

// PoseKinematics (core/model/kinematics.hpp), with the sines and cosines kept for T_dot.
struct Kin {
  V3 p;
  B sa, ca, sb, cb, sg, cg;
  B R[3][3], T[3][3];
  V3 r[6], n[6];
  B q[6];
  B JX[6][6];
};

inline void kinematics(const BodyModel& g, const B (&X)[6], Kin& k) {
  k.p = {X[0], X[1], X[2]};
  sincos_lanes(X[3], k.sa, k.ca);
  sincos_lanes(X[4], k.sb, k.cb);
  sincos_lanes(X[5], k.sg, k.cg);
  const B &ca = k.ca, &sa = k.sa, &cb = k.cb, &sb = k.sb, &cg = k.cg, &sg = k.sg;
  k.R[0][0] = cg * cb;
  const B cgsb = cg * sb, sgsb = sg * sb;
  k.R[0][1] = diff_of_products(cgsb, sa, sg, ca);
  k.R[0][2] = mul_add(cgsb, ca, sg * sa);
  k.R[1][0] = sg * cb;
  k.R[1][1] = mul_add(sgsb, sa, cg * ca);
  k.R[1][2] = diff_of_products(sgsb, ca, cg, sa);
  k.R[2][0] = -sb;
  k.R[2][1] = cb * sa;
  k.R[2][2] = cb * ca;
  k.T[0][0] = cb * cg;
  k.T[0][1] = -sg;
  k.T[0][2] = B(0.0);
  k.T[1][0] = cb * sg;
  k.T[1][1] = cg;
  k.T[1][2] = B(0.0);
  k.T[2][0] = -sb;
  k.T[2][1] = B(0.0);
  k.T[2][2] = B(1.0);
  for (int i = 0; i < 6; ++i) {
    k.r[i] = mul(k.R, constant(g.platform[i]));
    const V3 l = k.p + k.r[i] - constant(g.base[i]);
    k.q[i] = norm(l);
    k.n[i] = l / k.q[i];
    const V3 m = cross(k.r[i], k.n[i]);
    // J_X = J blkdiag(I, T): row i = [n_i^T, (r_i x n_i)^T T]
    k.JX[i][0] = k.n[i].x;
    k.JX[i][1] = k.n[i].y;
    k.JX[i][2] = k.n[i].z;
    const V3 mt = mul_T_transposed(k.T, m);
    k.JX[i][3] = mt.x;
    k.JX[i][4] = mt.y;
    k.JX[i][5] = mt.z;
  }
}

// Iw = R diag(I) R^T, the upper triangle mirrored
inline void world_inertia(const BodyModel& P, const Kin& k, B (&Iw)[3][3]) {
  for (int a = 0; a < 3; ++a) {
    const B RI[3] = {k.R[a][0] * P.platform_inertia[0], k.R[a][1] * P.platform_inertia[1],
                     k.R[a][2] * P.platform_inertia[2]};
    for (int b = a; b < 3; ++b)
      Iw[b][a] = Iw[a][b] = dot3(RI[0], k.R[b][0], RI[1], k.R[b][1], RI[2], k.R[b][2]);
  }
}

// StewartModel::mass_matrix; Iw is world_inertia(P, k), which the bias needs too
inline void mass_matrix(const BodyModel& P, const Kin& k, const B (&Iw)[3][3], B (&M)[6][6]) {
  B TL[3][3], TR[3][3], BR[3][3];
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      TL[a][b] = TR[a][b] = B(0.0);
      BR[a][b] = Iw[a][b];
    }
  B sum_alpha(0.0);
  if (!P.massless_legs) {
    V3 alpha_r{B(0.0), B(0.0), B(0.0)};
    const double m1c1 = P.m1 * P.c1 * P.c1 + P.inertia_transverse;
    for (int i = 0; i < 6; ++i) {
      const B q = k.q[i];
      const B iq = B(1.0) / q;
      const B w = neg_mul_add(B(P.c2), iq, B(1.0));
      const B alpha = mul_add(B(P.m2) * w, w, B(m1c1) * (iq * iq));
      const B beta = B(P.m2) - alpha;
      const V3& n = k.n[i];
      const V3& r = k.r[i];
      const V3 u = cross(r, n);
      const V3 bn = beta * n;
      const V3 bu = beta * u;
      const V3 ar = alpha * r;
      sum_alpha = sum_alpha + alpha;
      alpha_r = alpha_r + ar;
      const B nv[3] = {n.x, n.y, n.z}, uv[3] = {u.x, u.y, u.z}, rv[3] = {r.x, r.y, r.z};
      const B bnv[3] = {bn.x, bn.y, bn.z}, buv[3] = {bu.x, bu.y, bu.z}, arv[3] = {ar.x, ar.y, ar.z};
      const B rr = dot(r, r);
      // TL and BR are symmetric: their upper triangles, mirrored below
      for (int a = 0; a < 3; ++a) {
        for (int b = 0; b < 3; ++b) TR[a][b] = mul_add(bnv[a], uv[b], TR[a][b]);
        for (int b = a; b < 3; ++b) {
          TL[a][b] = mul_add(bnv[a], nv[b], TL[a][b]);
          BR[a][b] = mul_add(buv[a], uv[b], neg_mul_add(arv[a], rv[b], BR[a][b]));
        }
        BR[a][a] = mul_add(alpha, rr, BR[a][a]);
      }
    }
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < a; ++b) {
        TL[a][b] = TL[b][a];
        BR[a][b] = BR[b][a];
      }
    // TR -= [alpha_r]x
    TR[0][1] = TR[0][1] + alpha_r.z;
    TR[0][2] = TR[0][2] - alpha_r.y;
    TR[1][0] = TR[1][0] - alpha_r.z;
    TR[1][2] = TR[1][2] + alpha_r.x;
    TR[2][0] = TR[2][0] + alpha_r.y;
    TR[2][1] = TR[2][1] - alpha_r.x;
  }
  const B mass = B(P.platform_mass) + sum_alpha;
  for (int a = 0; a < 3; ++a) TL[a][a] = TL[a][a] + mass;
  // Euler-rate coordinates: M = B^T Mn B, B = blkdiag(I, T)
  // with T's structural zeros and ones (mul_T): column b of A T is A's rows times column b of T
  const B(&T)[3][3] = k.T;
  for (int a = 0; a < 3; ++a) {
    const B trt[3] = {dot3(TR[a][0], T[0][0], TR[a][1], T[1][0], TR[a][2], T[2][0]),
                      mul_add(TR[a][1], T[1][1], TR[a][0] * T[0][1]), TR[a][2]};
    for (int b = 0; b < 3; ++b) {
      M[a][b] = TL[a][b];
      M[a][3 + b] = trt[b];
      M[3 + b][a] = trt[b];
    }
  }
  B TtBR[3][3];  // T^T BR
  for (int b = 0; b < 3; ++b) {
    TtBR[0][b] = dot3(T[0][0], BR[0][b], T[1][0], BR[1][b], T[2][0], BR[2][b]);
    TtBR[1][b] = mul_add(T[1][1], BR[1][b], T[0][1] * BR[0][b]);
    TtBR[2][b] = BR[2][b];
  }
  // T^T BR T is symmetric: its upper triangle, mirrored
  M[3][3] = dot3(TtBR[0][0], T[0][0], TtBR[0][1], T[1][0], TtBR[0][2], T[2][0]);
  M[3][4] = mul_add(TtBR[0][1], T[1][1], TtBR[0][0] * T[0][1]);
  M[4][4] = mul_add(TtBR[1][1], T[1][1], TtBR[1][0] * T[0][1]);
  M[3][5] = TtBR[0][2];
  M[4][5] = TtBR[1][2];
  M[5][5] = TtBR[2][2];
  M[4][3] = M[3][4];
  M[5][3] = M[3][5];
  M[5][4] = M[4][5];
}

// StewartModel::generalized_force: M X_ddot + V X_dot + G; Xdd null is X_ddot = 0 (the bias).
inline void generalized_force(const BodyModel& P, const Kin& k, const B (&Iw)[3][3],
                              const B (&Xd)[6], const B* Xdd, B (&Q)[6]) {
  const V3 pd{Xd[0], Xd[1], Xd[2]};
  const V3 er{Xd[3], Xd[4], Xd[5]};
  const V3 omega = mul_T(k.T, er);
  // omega_dot = T Theta_ddot + T_dot Theta_dot
  const B db = er.y, dg = er.z;
  B Td[3][3];
  Td[0][0] = -k.sb * db * k.cg - k.cb * k.sg * dg;
  Td[0][1] = -k.cg * dg;
  Td[0][2] = B(0.0);
  Td[1][0] = -k.sb * db * k.sg + k.cb * k.cg * dg;
  Td[1][1] = -k.sg * dg;
  Td[1][2] = B(0.0);
  Td[2][0] = -k.cb * db;
  Td[2][1] = B(0.0);
  Td[2][2] = B(0.0);
  const V3 zero3{B(0.0), B(0.0), B(0.0)};
  const V3 pdd = Xdd ? V3{Xdd[0], Xdd[1], Xdd[2]} : zero3;
  const V3 omegad =
      Xdd ? mul_T(k.T, V3{Xdd[3], Xdd[4], Xdd[5]}) + mul_T_dot(Td, er) : mul_T_dot(Td, er);
  const V3 g{B(0.0), B(0.0), B(-P.gravity)};
  V3 force = B(P.platform_mass) * (pdd - g);
  V3 torque = cross_add(omega, mul(Iw, omega), mul(Iw, omegad));
  if (!P.massless_legs) {
    const B m1(P.m1), c1(P.c1), m2(P.m2), c2(P.c2), It(P.inertia_transverse), two(2.0);
    for (int i = 0; i < 6; ++i) {
      const V3& r = k.r[i];
      const V3& n = k.n[i];
      const B q = k.q[i];
      const V3 wr = cross(omega, r);
      const V3 vA = pd + wr;
      const V3 aA = cross_add(omega, wr, Xdd ? cross_add(omegad, r, pdd) : cross(omegad, r));
      const B qd = dot(n, vA);
      const B iq = B(1.0) / q;
      const V3 wL = iq * cross(n, vA);
      const V3 wLd = iq * neg_mul_add(two * qd, wL, cross(n, aA));
      const V3 nd = cross(wL, n);
      const V3 ndd = cross_add(wL, nd, cross(wLd, n));
      const V3 a1 = c1 * ndd;
      const V3 a2 = neg_mul_add(c2, ndd, aA);
      const V3 F1 = m1 * (a1 - g);
      const V3 F2 = m2 * (a2 - g);
      const V3 F1p = neg_mul_add(dot(n, F1), n, F1);
      const V3 F2p = neg_mul_add(dot(n, F2), n, F2);
      const V3 fA =
          mul_add(iq, cross(It * wLd, n), neg_mul_add(c2 * iq, F2p, mul_add(c1 * iq, F1p, F2)));
      force = force + fA;
      torque = cross_add(r, fA, torque);
    }
  }
  const V3 tt = mul_T_transposed(k.T, torque);
  Q[0] = force.x;
  Q[1] = force.y;
  Q[2] = force.z;
  Q[3] = tt.x;
  Q[4] = tt.y;
  Q[5] = tt.z;
}
inline void bias(const BodyModel& P, const Kin& k, const B (&Iw)[3][3], const B (&Xd)[6],
                 B (&Q)[6]) {
  generalized_force(P, k, Iw, Xd, nullptr, Q);
}

inline void matvec(const B (&A)[6][6], const B (&x)[6], B (&y)[6]) {
  for (int i = 0; i < 6; ++i) {
    y[i] = A[i][0] * x[0];
    for (int j = 1; j < 6; ++j) y[i] = mul_add(A[i][j], x[j], y[i]);
  }
}
// A^T x
inline void matvec_transposed(const B (&A)[6][6], const B (&x)[6], B (&y)[6]) {
  for (int i = 0; i < 6; ++i) {
    y[i] = A[0][i] * x[0];
    for (int j = 1; j < 6; ++j) y[i] = mul_add(A[j][i], x[j], y[i]);
  }
}

// Actuator friction c_v q_dot + F_c tanh(q_dot / v_eps); tanh only on the lanes that need it.
inline void friction(const BodyModel& P, const B (&qd)[6], const Mask& live, B (&ff)[6]) {
  for (int i = 0; i < 6; ++i) {
    ff[i] = B(P.viscous) * qd[i];
    if (P.coulomb == 0.0) continue;
    const B x = qd[i] / B(P.coulomb_velocity);
    const Mask saturated = abs(x) > B(19.1);
    B t = copysign(B(1.0), x);
    if (any(live & !saturated)) t = select(saturated, t, tanh_lanes(x));
    ff[i] = mul_add(B(P.coulomb), t, ff[i]);
  }
}

// M x = b for symmetric positive definite M (the scalar path's unrolled Cholesky).
inline void solve_spd(const B (&M)[6][6], const B (&b)[6], B (&x)[6]) {
  B L[6][6], inv_diag[6];
  for (int j = 0; j < 6; ++j) {
    B d = M[j][j];
    for (int p = 0; p < j; ++p) d = neg_mul_add(L[j][p], L[j][p], d);
    const B ljj = sqrt(d);
    L[j][j] = ljj;
    const B inv = B(1.0) / ljj;
    inv_diag[j] = inv;
    for (int i = j + 1; i < 6; ++i) {
      B v = M[i][j];
      for (int p = 0; p < j; ++p) v = neg_mul_add(L[i][p], L[j][p], v);
      L[i][j] = v * inv;
    }
  }
  B y[6];
  for (int i = 0; i < 6; ++i) {
    B v = b[i];
    for (int p = 0; p < i; ++p) v = neg_mul_add(L[i][p], y[p], v);
    y[i] = v * inv_diag[i];
  }
  for (int i = 5; i >= 0; --i) {
    B v = y[i];
    for (int p = i + 1; p < 6; ++p) v = neg_mul_add(L[p][i], x[p], v);
    x[i] = v * inv_diag[i];
  }
}

// LU with partial pivoting, the pivot chosen per lane (the first largest |a_ik|).
struct Lu {
  B a[6][6];
  B pivot[6];  // row swapped with row k, per lane
  B inv_diag[6];
};
inline void lu_factor(const B (&A)[6][6], bool transpose, Lu& lu) {
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) lu.a[i][j] = transpose ? A[j][i] : A[i][j];
  for (int k = 0; k < 6; ++k) {
    B best = abs(lu.a[k][k]);
    B p = B(static_cast<double>(k));
    for (int i = k + 1; i < 6; ++i) {
      const B v = abs(lu.a[i][k]);
      const Mask bigger = v > best;
      best = select(bigger, v, best);
      p = select(bigger, B(static_cast<double>(i)), p);
    }
    lu.pivot[k] = p;
    for (int i = k + 1; i < 6; ++i) {
      const Mask swap = p == B(static_cast<double>(i));
      if (!any(swap)) continue;
      for (int j = 0; j < 6; ++j) {
        const B t = lu.a[k][j];
        lu.a[k][j] = select(swap, lu.a[i][j], t);
        lu.a[i][j] = select(swap, t, lu.a[i][j]);
      }
    }
    const B inv_pivot = B(1.0) / lu.a[k][k];
    lu.inv_diag[k] = inv_pivot;
    for (int i = k + 1; i < 6; ++i) {
      lu.a[i][k] = lu.a[i][k] * inv_pivot;
      for (int j = k + 1; j < 6; ++j) lu.a[i][j] = neg_mul_add(lu.a[i][k], lu.a[k][j], lu.a[i][j]);
    }
  }
}
// The solve of an LU factorisation: the row swaps, then forward and back substitution.
inline void lu_solve(const Lu& lu, const B (&b)[6], B (&x)[6]) {
  for (int i = 0; i < 6; ++i) x[i] = b[i];
  for (int k = 0; k < 6; ++k)
    for (int i = k + 1; i < 6; ++i) {
      const Mask swap = lu.pivot[k] == B(static_cast<double>(i));
      const B t = x[k];
      x[k] = select(swap, x[i], t);
      x[i] = select(swap, t, x[i]);
    }
  // substitutions: x_i -= a_ij x_j, one fused step per j
  for (int i = 1; i < 6; ++i)
    for (int j = 0; j < i; ++j) x[i] = neg_mul_add(lu.a[i][j], x[j], x[i]);
  for (int i = 5; i >= 0; --i) {
    for (int j = i + 1; j < 6; ++j) x[i] = neg_mul_add(lu.a[i][j], x[j], x[i]);
    x[i] = x[i] * lu.inv_diag[i];
  }
}

// An upper bound, to rounding, of the 1-norm condition number ||A||_1 ||A^-1||_1 of each lane's
// A: the largest column sum of |A| times that of the inverse, from the kernel's LU.
inline B condition_bound(const B (&A)[6][6]) {
  B norm(0.0), inverse_norm(0.0);
  for (int c = 0; c < 6; ++c) {
    B column[6];
    for (int r = 0; r < 6; ++r) column[r] = abs(A[r][c]);
    norm = max(norm, sum6(column));
  }
  Lu lu;
  lu_factor(A, false, lu);
  for (int c = 0; c < 6; ++c) {
    B e[6], x[6];
    for (int r = 0; r < 6; ++r) e[r] = B(r == c ? 1.0 : 0.0);
    lu_solve(lu, e, x);
    for (int r = 0; r < 6; ++r) x[r] = abs(x[r]);
    inverse_norm = max(inverse_norm, sum6(x));
  }
  return norm * inverse_norm;
}

struct State {
  B X[6], Xd[6];
};

// StewartModel::forward_dynamics (no external force).
inline void forward_dynamics(const BodyModel& P, const Kin& k, const B (&Xd)[6], const B (&tau)[6],
                             const Mask& live, B (&Xdd)[6]) {
  B Iw[3][3], M[6][6], h[6], qd[6], ff[6], net[6], rhs[6];
  world_inertia(P, k, Iw);
  mass_matrix(P, k, Iw, M);
  bias(P, k, Iw, Xd, h);
  matvec(k.JX, Xd, qd);
  friction(P, qd, live, ff);
  for (int i = 0; i < 6; ++i) net[i] = tau[i] - ff[i];
  matvec_transposed(k.JX, net, rhs);
  for (int i = 0; i < 6; ++i) rhs[i] = rhs[i] - h[i];
  solve_spd(M, rhs, Xdd);
}

// s + step * (rate of X, rate of X_dot), as plant.cpp's advance()
inline State advance(const State& s, const B (&dX)[6], const B (&dXd)[6], const B& step) {
  State out;
  for (int i = 0; i < 6; ++i) {
    out.X[i] = mul_add(step, dX[i], s.X[i]);
    out.Xd[i] = mul_add(step, dXd[i], s.Xd[i]);
  }
  return out;
}

// One RK4 step with tau held (core/model/plant.cpp); k holds the kinematics of s on entry and of
// the new state on return.
inline void rk4_step(const BodyModel& P, State& s, const B (&tau)[6], const B& h, Kin& k,
                     const Mask& live) {
  const B half = B(0.5) * h, sixth = h / B(6.0), two(2.0);
  B d1[6], d2[6], d3[6], d4[6];
  forward_dynamics(P, k, s.Xd, tau, live, d1);
  const State s2 = advance(s, s.Xd, d1, half);
  kinematics(P, s2.X, k);
  forward_dynamics(P, k, s2.Xd, tau, live, d2);
  const State s3 = advance(s, s2.Xd, d2, half);
  kinematics(P, s3.X, k);
  forward_dynamics(P, k, s3.Xd, tau, live, d3);
  const State s4 = advance(s, s3.Xd, d3, h);
  kinematics(P, s4.X, k);
  forward_dynamics(P, k, s4.Xd, tau, live, d4);
  for (int i = 0; i < 6; ++i) {
    s.X[i] =
        mul_add(sixth, mul_add(two, s3.Xd[i], mul_add(two, s2.Xd[i], s.Xd[i])) + s4.Xd[i], s.X[i]);
    s.Xd[i] = mul_add(sixth, mul_add(two, d3[i], mul_add(two, d2[i], d1[i])) + d4[i], s.Xd[i]);
  }
  kinematics(P, s.X, k);
}

// MetricsAccumulator (core/sim/metrics.cpp), per lane.
struct Accumulator {
  B sq_sum[6], max_abs_error[6], iae[6], itae[6], max_s_phi[6];
  B force_sq_sum, force_peak, control_energy, mechanical_work, tv_tau, tv_u1;
  B c_s, unmatched, effort, deviation, s0_norm, outside;
  B prev_tau[6], prev_u1[6], prev_e[6], prev_ed[6];
  long samples = 0;
  Accumulator() {
    for (int i = 0; i < 6; ++i)
      sq_sum[i] = max_abs_error[i] = iae[i] = itae[i] = max_s_phi[i] = 0.0;
    force_sq_sum = force_peak = control_energy = mechanical_work = tv_tau = tv_u1 = 0.0;
    c_s = unmatched = effort = deviation = s0_norm = outside = 0.0;
  }
};

inline B squared_norm(const B (&v)[6]) {
  B r = v[0] * v[0];
  for (int i = 1; i < 6; ++i) r = mul_add(v[i], v[i], r);
  return r;
}

inline void accumulate(Accumulator& m, const B& dt, double t, const B (&err)[6], const B (&tau)[6],
                       const B (&u1)[6], const B (&qd)[6], const B (&s)[6], const B (&e)[6],
                       const B (&ed)[6], const B (&C1)[6], const B (&C2)[6], const B& phi,
                       bool has_surface) {
  B ae[6], as[6];
  for (int i = 0; i < 6; ++i) {
    ae[i] = abs(err[i]);
    as[i] = abs(s[i]);
    m.sq_sum[i] = mul_add(err[i], err[i], m.sq_sum[i]);
    m.max_abs_error[i] = max(m.max_abs_error[i], ae[i]);
    m.iae[i] = mul_add(dt, ae[i], m.iae[i]);
    m.itae[i] = mul_add(dt * B(t), ae[i], m.itae[i]);
  }
  const B tau2 = squared_norm(tau);
  m.force_sq_sum = m.force_sq_sum + tau2 / B(6.0);
  B peak = abs(tau[0]);
  for (int i = 1; i < 6; ++i) peak = max(peak, abs(tau[i]));
  m.force_peak = max(m.force_peak, peak);
  m.control_energy = mul_add(dt, tau2, m.control_energy);
  B work[6];
  for (int i = 0; i < 6; ++i) work[i] = abs(tau[i] * qd[i]);
  m.mechanical_work = mul_add(dt, sum6(work), m.mechanical_work);
  m.effort = mul_add(dt, squared_norm(u1), m.effort);
  m.deviation = mul_add(dt, sqrt(squared_norm(err)), m.deviation);
  const B s_norm = sqrt(squared_norm(s));
  m.c_s = mul_add(dt, s_norm, m.c_s);
  if (m.samples == 0) m.s0_norm = s_norm;
  if (has_surface) {
    const B inf(std::numeric_limits<double>::infinity());
    B as_max = as[0];
    for (int i = 0; i < 6; ++i) {
      const B ratio = select(phi > B(0.0), as[i] / phi, inf);
      m.max_s_phi[i] = select(as[i] > B(0.0), max(m.max_s_phi[i], ratio), m.max_s_phi[i]);
      if (i > 0) as_max = max(as_max, as[i]);
    }
    m.outside = m.outside + select(as_max > phi, B(1.0), B(0.0));
  }
  if (m.samples > 0) {
    B tv_tau[6], tv_u1[6];
    for (int i = 0; i < 6; ++i) {
      tv_tau[i] = abs(tau[i] - m.prev_tau[i]);
      tv_u1[i] = abs(u1[i] - m.prev_u1[i]);
    }
    m.tv_tau = m.tv_tau + sum6(tv_tau);
    m.tv_u1 = m.tv_u1 + sum6(tv_u1);
    // P_C d_hat = [d1; -C2^-1 C1 d1], d1 = (e_{k+1} - e_k)/dt - e_dot_k (docs/fitness.md)
    B d1[6], d2[6];
    for (int i = 0; i < 6; ++i) {
      d1[i] = (e[i] - m.prev_e[i]) / dt - m.prev_ed[i];
      d2[i] = -(C1[i] / C2[i]) * d1[i];
    }
    m.unmatched = mul_add(dt, sqrt(squared_norm(d1) + squared_norm(d2)), m.unmatched);
  }
  for (int i = 0; i < 6; ++i) {
    m.prev_tau[i] = tau[i];
    m.prev_u1[i] = u1[i];
    m.prev_e[i] = e[i];
    m.prev_ed[i] = ed[i];
  }
  ++m.samples;
}

inline double lane(const B& v, int i) {
  alignas(64) double a[W];
  v.store_aligned(a);
  return a[i];
}

// MetricsAccumulator::finish for one lane.
inline void finish(const Accumulator& m, int i, LaneResult& out) {
  const double n = static_cast<double>(m.samples);
  for (int a = 0; a < 6; ++a) {
    out.mse[a] = m.samples > 0 ? lane(m.sq_sum[a], i) / n : 0.0;
    out.rmse[a] = std::sqrt(out.mse[a]);
    out.max_abs_error[a] = lane(m.max_abs_error[a], i);
    out.iae[a] = lane(m.iae[a], i);
    out.itae[a] = lane(m.itae[a], i);
    out.max_abs_s_over_phi[a] = lane(m.max_s_phi[a], i);
  }
  out.force_rms = m.samples > 0 ? std::sqrt(lane(m.force_sq_sum, i) / n) : 0.0;
  out.force_peak = lane(m.force_peak, i);
  out.control_energy = lane(m.control_energy, i);
  out.mechanical_work = lane(m.mechanical_work, i);
  out.tv_tau = lane(m.tv_tau, i);
  out.tv_u1 = lane(m.tv_u1, i);
  out.c_s = lane(m.c_s, i);
  out.unmatched = lane(m.unmatched, i);
  out.effort = lane(m.effort, i);
  out.deviation = lane(m.deviation, i);
  out.s0_norm = lane(m.s0_norm, i);
  out.time_outside_layer = m.samples > 0 ? lane(m.outside, i) / n : 0.0;
  out.samples = m.samples;
}

inline B gather(const Gains* g, int lanes, const double Gains::*field) {
  alignas(64) double a[W];
  for (int i = 0; i < W; ++i) a[i] = g[i < lanes ? i : lanes - 1].*field;
  return B::load_aligned(a);
}
inline void gather(const Gains* g, int lanes, const double (Gains::*field)[6], B (&out)[6]) {
  alignas(64) double a[W];
  for (int c = 0; c < 6; ++c) {
    for (int i = 0; i < W; ++i) a[i] = (g[i < lanes ? i : lanes - 1].*field)[c];
    out[c] = B::load_aligned(a);
  }
}

inline Mask all_finite(const B (&v)[6]) {
  Mask m = finite(v[0]);
  for (int i = 1; i < 6; ++i) m = m & finite(v[i]);
  return m;
}
inline B max_abs_diff(const B (&a)[6], const B (&b)[6]) {
  B m = abs(a[0] - b[0]);
  for (int i = 1; i < 6; ++i) m = max(m, abs(a[i] - b[i]));
  return m;
}

// The model functions on given states (lockstep_abi.hpp's ProbeState): padding lanes repeat the
// last state.
inline void probe(const BodyModel& P, double step, const ProbeState* in, int lanes,
                  ProbeResult* out) {
  const auto load = [&](const double(ProbeState::*field)[6], B(&v)[6]) {
    alignas(64) double a[W];
    for (int c = 0; c < 6; ++c) {
      for (int l = 0; l < W; ++l) a[l] = (in[l < lanes ? l : lanes - 1].*field)[c];
      v[c] = B::load_aligned(a);
    }
  };
  State x;
  B tau[6];
  load(&ProbeState::X, x.X);
  load(&ProbeState::Xd, x.Xd);
  load(&ProbeState::tau, tau);
  Kin k;
  kinematics(P, x.X, k);
  B Iw[3][3], M[6][6], hv[6], Xdd[6];
  world_inertia(P, k, Iw);
  mass_matrix(P, k, Iw, M);
  bias(P, k, Iw, x.Xd, hv);
  const Mask live = B(0.0) == B(0.0);
  forward_dynamics(P, k, x.Xd, tau, live, Xdd);
  rk4_step(P, x, tau, B(step), k, live);
  for (int l = 0; l < lanes; ++l) {
    for (int r = 0; r < 6; ++r) {
      for (int c = 0; c < 6; ++c) out[l].M[r][c] = lane(M[r][c], l);
      out[l].bias[r] = lane(hv[r], l);
      out[l].Xdd[r] = lane(Xdd[r], l);
      out[l].X1[r] = lane(x.X[r], l);
      out[l].Xd1[r] = lane(x.Xd[r], l);
    }
  }
}

// LegActuators (core/model/actuator.hpp): the command clipped to the force limit, the exact lag
// over one step with the command held, the rate limit; returns the step's mean force.
inline void saturate(const Setup& S, const B (&u)[6], B (&out)[6]) {
  for (int i = 0; i < 6; ++i)
    out[i] = S.force_limit > 0 ? min(max(u[i], B(-S.force_limit)), B(S.force_limit)) : u[i];
}
inline void actuator_step(const Setup& S, B (&F)[6], const B (&u)[6], B (&mean)[6]) {
  B target[6];
  saturate(S, u, target);
  for (int i = 0; i < 6; ++i) {
    B next = target[i] + (F[i] - target[i]) * B(S.actuator_decay);
    mean[i] =
        target[i] + ((F[i] - target[i]) * B(S.actuator_T_over_h)) * B(S.actuator_one_minus_decay);
    if (S.rate_change_limit > 0) {
      const B change = next - F[i];
      const Mask limited = abs(change) > B(S.rate_change_limit);
      const B ramp = copysign(B(S.rate_change_limit), change);
      next = select(limited, F[i] + ramp, next);
      mean[i] = select(limited, F[i] + B(0.5) * ramp, mean[i]);
    }
    F[i] = next;
  }
}

// IntegralSlidingSurface (core/control/sliding_surface.hpp): left-endpoint integrals.
struct Surface {
  B e0[6], ed0[6], I1[6], I2[6], prev_f1[6], prev_f2[6];
  Surface() {
    for (int i = 0; i < 6; ++i) e0[i] = ed0[i] = I1[i] = I2[i] = prev_f1[i] = prev_f2[i] = 0.0;
  }
  void reset(const B (&Kp)[6], const B (&Kd)[6], const B (&e)[6], const B (&ed)[6]) {
    for (int i = 0; i < 6; ++i) {
      e0[i] = e[i];
      ed0[i] = ed[i];
      I1[i] = I2[i] = B(0.0);
      prev_f1[i] = ed[i];
      prev_f2[i] = Kp[i] * e[i] + Kd[i] * ed[i];
    }
  }
  void update(const B (&Kp)[6], const B (&Kd)[6], const B (&C1)[6], const B (&C2)[6],
              const B (&e)[6], const B (&ed)[6], const B& dt, B (&s)[6]) {
    for (int i = 0; i < 6; ++i) {
      const B f2 = Kp[i] * e[i] + Kd[i] * ed[i];
      I1[i] = I1[i] + dt * prev_f1[i];
      I2[i] = I2[i] + dt * prev_f2[i];
      prev_f1[i] = ed[i];
      prev_f2[i] = f2;
      s[i] = C1[i] * (e[i] - e0[i] - I1[i]) + C2[i] * (ed[i] - ed0[i] + I2[i]);
    }
  }
};

// K times the boundary-layer switching s / (|s| + phi) (zero where |s| + phi = 0).
inline void switching(const B (&K)[6], const B (&s)[6], const B& phi, B (&out)[6]) {
  const B d = sqrt(squared_norm(s)) + phi;
  const B zero(0.0);
  for (int i = 0; i < 6; ++i) out[i] = K[i] * select(d > zero, s[i] / d, zero);
}

// joint_reference (core/control/joint_reference.hpp): kinematics at X_d and q_dot_d = J_X X_dot_d.
inline void joint_reference(const BodyModel& g, const B (&X)[6], const B (&Xd)[6], Kin& k,
                            B (&qd)[6]) {
  kinematics(g, X, k);
  const V3 pd{Xd[0], Xd[1], Xd[2]};
  const V3 w = mul_T(k.T, V3{Xd[3], Xd[4], Xd[5]});
  for (int i = 0; i < 6; ++i) qd[i] = dot(k.n[i], cross_add(w, k.r[i], pd));
}

// task_space_law (core/control/task_space.hpp): the nominal wrench for a_cmd at the model terms
// of the predicted mid-hold state, and w1, both mapped to leg forces by one LU of J_X^T.
inline void task_space_law(const Setup& S, const B (&X_hat)[6], const B (&Xd_hat)[6],
                           const Kin& k_hat, const B (&a)[6], const B (&w1)[6], const B& hold,
                           Kin& k_mid, Lu& lu, B (&u0)[6], B (&u1)[6]) {
  B wrench[6], Ma[6], hN[6], Xd_mid[6];
  const Kin* km = &k_hat;
  if (S.hold > 0) {
    B X_mid[6];
    const B c1 = B(0.5) * hold, c2 = B(0.125) * hold * hold;
    for (int i = 0; i < 6; ++i) {
      X_mid[i] = X_hat[i] + c1 * Xd_hat[i] + c2 * a[i];
      Xd_mid[i] = Xd_hat[i] + c1 * a[i];
    }
    kinematics(S.nominal, X_mid, k_mid);
    km = &k_mid;
  } else {
    for (int i = 0; i < 6; ++i) Xd_mid[i] = Xd_hat[i];
  }
  B IwN[3][3], MN[6][6];
  world_inertia(S.nominal, *km, IwN);
  mass_matrix(S.nominal, *km, IwN, MN);
  matvec(MN, a, Ma);
  bias(S.nominal, *km, IwN, Xd_mid, hN);
  for (int i = 0; i < 6; ++i) wrench[i] = Ma[i] + hN[i];
  lu_factor(km->JX, true, lu);
  lu_solve(lu, wrench, u0);
  lu_solve(lu, w1, u1);
}

// Lane 0's control sample for an observer.
inline void log_sample(const Observer& o, double t, const B (&Xd)[6], const B (&X)[6],
                       const B (&X_hat)[6], const B (&q)[6], const B (&tau)[6], const B (&s)[6],
                       const B (&u1)[6]) {
  SampleLog l;
  l.t = t;
  for (int i = 0; i < 6; ++i) {
    l.Xd[i] = lane(Xd[i], 0);
    l.X[i] = lane(X[i], 0);
    l.X_hat[i] = lane(X_hat[i], 0);
    l.q[i] = lane(q[i], 0);
    l.tau[i] = lane(tau[i], 0);
    l.s[i] = lane(s[i], 0);
    l.u1[i] = lane(u1[i], 0);
  }
  o.log(o.context, l);
}

// The kernel's sine, cosine and tanh of x[0..n), `W` at a time (tests against the C library).
inline void probe_math(const double* x, int n, double* sin, double* cos, double* tanh) {
  for (int at = 0; at < n; at += W) {
    alignas(64) double in[W], s[W], c[W], t[W];
    for (int i = 0; i < W; ++i) in[i] = x[at + (at + i < n ? i : 0)];
    B sb, cb;
    sincos_lanes(B::load_aligned(in), sb, cb);
    sb.store_aligned(s);
    cb.store_aligned(c);
    tanh_lanes(B::load_aligned(in)).store_aligned(t);
    for (int i = 0; i < W && at + i < n; ++i) {
      sin[at + i] = s[i];
      cos[at + i] = c[i];
      tanh[at + i] = t[i];
    }
  }
}

// The closed loop of ClosedLoop::run with the law S.law, `lanes` candidates (padding lanes repeat
// the last one and are not reported); `observer`, if given, gets lane 0's time series.
inline void run(const Setup& S, const Gains* gains, void* const* noise, int lanes, LaneResult* out,
                const Observer* observer = nullptr) {
  B Kp[6], Kd[6], C1[6], C2[6], K[6];
  gather(gains, lanes, &Gains::Kp, Kp);
  gather(gains, lanes, &Gains::Kd, Kd);
  gather(gains, lanes, &Gains::C1, C1);
  gather(gains, lanes, &Gains::C2, C2);
  gather(gains, lanes, &Gains::K, K);
  const B phi = gather(gains, lanes, &Gains::phi);
  B Lambda[6], kp[6], kd[6], ki[6];
  gather(gains, lanes, &Gains::Lambda, Lambda);
  gather(gains, lanes, &Gains::kp, kp);
  gather(gains, lanes, &Gains::kd, kd);
  gather(gains, lanes, &Gains::ki, ki);
  // the surface matrix C = [C1 C2] the metrics project with (ControlSignals' defaults without one)
  B surface_C1[6], surface_C2[6];
  for (int i = 0; i < 6; ++i) {
    const bool ism = S.law == Law::task_ismc || S.law == Law::hybrid_ismc;
    surface_C1[i] = ism ? C1[i] : S.law == Law::smc ? Lambda[i] : B(0.0);
    surface_C2[i] = ism ? C2[i] : B(1.0);
  }
  const B h(S.step), dt(S.control_period), hold(S.hold);

  Mask live = B(0.0) == B(0.0);  // lanes still running
  bool reported[W] = {};
  Accumulator acc;
  double t_end = 0.0;  // simulated time reached (the last completed step)
  // lanes in `m` stop here: their metrics so far, how and when they ended
  const auto fail = [&](const Mask& m, Status st, const B& value, double t, int leg) {
    for (int i = 0; i < lanes; ++i) {
      if (reported[i] || !m.get(i)) continue;
      reported[i] = true;
      finish(acc, i, out[i]);
      out[i].status = st;
      out[i].value = lane(value, i);
      out[i].t_fail = t;
      out[i].t_end = t_end;
      out[i].leg = leg;
    }
    live = live & !m;
  };

  // the plant starts on the trajectory (plus the offset), the estimator at the known pose
  State x;
  const auto reference = [&S](long k) {
    return S.reference_row ? S.reference_row(S.reference_context, k) : S.reference + 18 * k;
  };
  const double* ref0 = reference(0);
  for (int i = 0; i < 6; ++i) {
    x.X[i] = B(ref0[i] + S.initial_offset[i]);
    x.Xd[i] = B(ref0[6 + i]);
  }
  Kin k, k_hat, k_mid, k_ref;
  kinematics(S.plant, x.X, k);
  B X_hat[6], Xd_hat[6];
  for (int i = 0; i < 6; ++i) X_hat[i] = B(ref0[i]);
  bool warm_ready = false;
  // the estimator's LU of k_hat.JX: kept from one sample's rate estimate to the next sample's
  // first Newton step, which factors the same k_hat.JX (the same bits, one LU fewer per sample)
  Lu lu_hat;
  bool lu_hat_current = false;

  Surface surface;                 // the ISM controllers' integrals
  B integral[6], prev_e[6];        // pid's
  B tau[6], force[6], applied[6];  // commanded; the actuators' force and its mean over a step
  for (int i = 0; i < 6; ++i) integral[i] = prev_e[i] = tau[i] = force[i] = 0.0;
  bool first = true;
  alignas(64) double z_length[6][W] = {}, z_rate[6][W] = {};  // one sample's noise, per lane
  long sample = 0;
  const B tol(S.fk_tolerance), one(1.0), zero(0.0);

  for (long n = 0; n < S.steps; ++n) {
    const double t = static_cast<double>(n) * S.step;
    if (n % S.control_every == 0) {
      const double* ref = reference(sample);
      B rX[6], rXd[6], rXdd[6];
      for (int i = 0; i < 6; ++i) {
        rX[i] = B(ref[i]);
        rXd[i] = B(ref[6 + i]);
        rXdd[i] = B(ref[12 + i]);
      }
      // leg sensors (core/control/measurement.cpp): lengths and rates J_X X_dot of the true
      // pose, each lane's seeded noise, then quantisation of the length
      B q_m[6], qd_true[6], qd_meas[6];
      matvec(k.JX, x.Xd, qd_true);
      const bool noisy = S.length_noise > 0 || S.rate_noise > 0;
      if (noisy) {
        double zl[6], zr[6];
        for (int l = 0; l < W; ++l) {
          if (l < lanes) S.draw(noise[l], zl, zr);  // padding lanes repeat the last lane
          note_calls(B(), &OperationCount::normal,
                     6 * ((S.length_noise > 0 ? 1 : 0) + (S.rate_noise > 0 ? 1 : 0)));
          for (int i = 0; i < 6; ++i) {
            z_length[i][l] = zl[i];
            z_rate[i][l] = zr[i];
          }
        }
      }
      for (int i = 0; i < 6; ++i) {
        q_m[i] = k.q[i];
        qd_meas[i] = qd_true[i];
        if (S.length_noise > 0) q_m[i] = q_m[i] + B(S.length_noise) * B::load_aligned(z_length[i]);
        if (S.rate_noise > 0)
          qd_meas[i] = qd_meas[i] + B(S.rate_noise) * B::load_aligned(z_rate[i]);
        if (S.quantization > 0) q_m[i] = B(S.quantization) * round(q_m[i] / B(S.quantization));
      }
      Lu lu;
      if (S.exact_measurement) {
        // measurement.exact (MeasurementChain::sample): the true pose, rate and kinematics
        for (int i = 0; i < 6; ++i) {
          X_hat[i] = x.X[i];
          Xd_hat[i] = x.Xd[i];
        }
        k_hat = k;
      } else {
        // estimator: warm-started Newton forward kinematics (core/model/kinematics.cpp)
        if (!warm_ready) kinematics(S.plant, X_hat, k_hat);
        warm_ready = true;
        B residual = max_abs_diff(k_hat.q, q_m);
        Mask going = live;
        for (int it = 0; it < S.fk_iterations; ++it) {
          going = going & (residual > tol);
          if (!any(going)) break;
          B rhs[6], dX[6];
          for (int i = 0; i < 6; ++i) rhs[i] = q_m[i] - k_hat.q[i];
          if (!lu_hat_current) lu_factor(k_hat.JX, false, lu_hat);
          lu_solve(lu_hat, rhs, dX);
          going = going & all_finite(dX);
          for (int i = 0; i < 6; ++i) X_hat[i] = select(going, X_hat[i] + dX[i], X_hat[i]);
          kinematics(S.plant, X_hat, k_hat);
          lu_hat_current = false;
          residual = select(going, max_abs_diff(k_hat.q, q_m), residual);
        }
        if (!lu_hat_current) lu_factor(k_hat.JX, false, lu_hat);
        lu_hat_current = true;
        lu_solve(lu_hat, qd_meas, Xd_hat);
        const Mask fk_bad = live & ((residual > B(S.fk_failure_residual)) | !all_finite(X_hat));
        if (any(fk_bad)) fail(fk_bad, Status::fk_failed, residual, t, 0);
      }
      if (!any(live)) break;

      // the control law (core/control/<law>.cpp): one law for every lane of a pack
      B e[6], ed[6], s[6], u1[6];
      const bool has_surface = S.law != Law::ctc && S.law != Law::pid;
      if (S.law == Law::hybrid_ismc || S.law == Law::pid) {
        // joint space: errors of the measured legs against the legs of the desired pose
        B qd_d[6];
        joint_reference(S.nominal, rX, rXd, k_ref, qd_d);
        for (int i = 0; i < 6; ++i) {
          e[i] = k_ref.q[i] - q_m[i];
          ed[i] = qd_d[i] - qd_meas[i];
        }
      } else {
        for (int i = 0; i < 6; ++i) {
          e[i] = rX[i] - X_hat[i];
          ed[i] = rXd[i] - Xd_hat[i];
        }
      }
      const B dts = first ? zero : dt;
      if (S.law == Law::task_ismc || S.law == Law::hybrid_ismc) {
        if (first) surface.reset(Kp, Kd, e, ed);
        surface.update(Kp, Kd, C1, C2, e, ed, dts, s);
      }
      switch (S.law) {
        case Law::task_ismc:
        case Law::smc:
        case Law::ctc: {
          // task space (core/control/task_space.hpp): a nominal wrench for a_cmd plus w1
          B a[6], w1[6], u0[6];
          if (S.law == Law::task_ismc) {
            for (int i = 0; i < 6; ++i) a[i] = rXdd[i] + Kp[i] * e[i] + Kd[i] * ed[i];
            switching(K, s, phi, w1);
          } else if (S.law == Law::smc) {
            for (int i = 0; i < 6; ++i) {
              s[i] = ed[i] + Lambda[i] * e[i];
              a[i] = rXdd[i] + Lambda[i] * ed[i];
            }
            switching(K, s, phi, w1);
          } else {
            for (int i = 0; i < 6; ++i) {
              s[i] = zero;
              a[i] = rXdd[i] + Kp[i] * e[i] + Kd[i] * ed[i];
              w1[i] = zero;
            }
          }
          task_space_law(S, X_hat, Xd_hat, k_hat, a, w1, hold, k_mid, lu, u0, u1);
          for (int i = 0; i < 6; ++i) tau[i] = u0[i] + u1[i];
          break;
        }
        case Law::hybrid_ismc: {
          // tau0 = J_X^-T (generalized force at the desired motion + M_N J_X^-1 (Kp e + Kd e_dot))
          B fb[6], task_acc[6], gf[6], Macc[6], w[6], u0[6], MN[6][6];
          for (int i = 0; i < 6; ++i) fb[i] = Kp[i] * e[i] + Kd[i] * ed[i];
          lu_factor(k_ref.JX, false, lu);
          lu_solve(lu, fb, task_acc);
          B Iw[3][3];
          world_inertia(S.nominal, k_ref, Iw);
          generalized_force(S.nominal, k_ref, Iw, rXd, rXdd, gf);
          mass_matrix(S.nominal, k_ref, Iw, MN);
          matvec(MN, task_acc, Macc);
          for (int i = 0; i < 6; ++i) w[i] = gf[i] + Macc[i];
          lu_factor(k_ref.JX, true, lu);
          lu_solve(lu, w, u0);
          switching(K, s, phi, u1);
          for (int i = 0; i < 6; ++i) tau[i] = u0[i] + u1[i];
          break;
        }
        case Law::pid: {
          // trapezoidal integral of the leg errors; gravity feed-forward at the desired pose
          if (first)
            for (int i = 0; i < 6; ++i) integral[i] = zero;
          else
            for (int i = 0; i < 6; ++i)
              integral[i] = integral[i] + (B(0.5) * dt) * (prev_e[i] + e[i]);
          B still[6], gq[6], gff[6];
          for (int i = 0; i < 6; ++i) {
            prev_e[i] = e[i];
            still[i] = zero;
            s[i] = zero;
            u1[i] = zero;
          }
          B Iw[3][3];
          world_inertia(S.nominal, k_ref, Iw);
          generalized_force(S.nominal, k_ref, Iw, still, still, gq);
          lu_factor(k_ref.JX, true, lu);
          lu_solve(lu, gq, gff);
          for (int i = 0; i < 6; ++i)
            tau[i] = gff[i] + kp[i] * e[i] + kd[i] * ed[i] + ki[i] * integral[i];
          break;
        }
      }
      first = false;
      const Mask tau_bad = live & !all_finite(tau);
      if (any(tau_bad)) fail(tau_bad, Status::nonfinite_force, zero, t, 0);
      if (!any(live)) break;

      B err[6];
      for (int i = 0; i < 6; ++i) err[i] = rX[i] - x.X[i];
      accumulate(acc, dt, t, err, tau, u1, qd_true, s, e, ed, surface_C1, surface_C2, phi,
                 has_surface);
      if (observer && sample % observer->every == 0)
        log_sample(*observer, t, rX, x.X, X_hat, k.q, tau, s, u1);
      ++sample;
    }
    if (S.actuator) {
      if (n == 0) saturate(S, tau, force);  // steady state at the first command
      actuator_step(S, force, tau, applied);
    }
    rk4_step(S.plant, x, S.actuator ? applied : tau, h, k, live);
    t_end = t + S.step;
    // checks on the true state (ClosedLoop::run's check_state)
    const Mask state_bad = live & !(all_finite(x.X) & all_finite(x.Xd));
    if (any(state_bad)) fail(state_bad, Status::nonfinite_state, zero, t_end, 0);
    for (int i = 0; i < 6 && any(live); ++i) {
      const Mask out_of_range =
          live & !((k.q[i] >= B(S.leg_length_min)) & (k.q[i] <= B(S.leg_length_max)));
      if (any(out_of_range)) fail(out_of_range, Status::leg_length, k.q[i], t_end, i);
    }
    if (n % 10 == 0 && any(live)) {
      // The condition check asks Setup::rcond (the scalar loop's Hager estimate) only of lanes
      // that condition_bound cannot decide. That estimate of ||A^-1||_1 is the largest of a few
      // norms ||A^-1 x||_1 with ||x||_1 = 1, so it is at most the norm itself, to a relative
      // rounding below 1e-4 at a condition below 1e8 (growth 2^5, 6 x 6). A lane whose bound is
      // below half the limit therefore passes the estimate's check too: the decision, and so
      // every result, is the estimate's bit for bit. NaN bounds are not below anything.
      const Mask decided = condition_bound(k.JX) < B(std::min(S.max_jacobian_condition / 2, 1e8));
      alignas(64) double cond[W];
      for (int l = 0; l < W; ++l) {
        cond[l] = 1.0;
        if (l >= lanes || !live.get(l) || decided.get(l)) continue;
        double m[36];
        for (int c = 0; c < 6; ++c)
          for (int r = 0; r < 6; ++r) m[c * 6 + r] = lane(k.JX[r][c], l);
        cond[l] = S.rcond(m);
        note_calls(B(), &OperationCount::rcond, 1);
      }
      const B rc = B::load_aligned(cond);
      const Mask bad = live & !decided & !(rc > B(1.0 / S.max_jacobian_condition));
      if (any(bad)) {
        const B c = one / rc;
        fail(bad, Status::condition, c, t_end, 0);
      }
    }
    if (!any(live)) break;
  }
  for (int i = 0; i < lanes; ++i) {
    if (reported[i]) continue;
    finish(acc, i, out[i]);
    out[i].status = Status::none;
    out[i].t_end = t_end;
  }
}

}  // namespace ismc::lockstep::ISMC_LOCKSTEP_NS
