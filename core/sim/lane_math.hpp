#pragma once
// Sine, cosine and tanh of the lock-step kernel (core/sim/lockstep_kernel.hpp), written once for
// its lane type: only additions, multiplications, fused multiply-adds, divisions, round, compares
// and selects, each an IEEE operation on every lane, so one lane computes the same bits whatever
// the lane type (an xsimd batch of any instruction set, or a one-lane type of
// core/sim/one_lane.hpp), and the kernel needs no per-lane C library call. The algorithms and
// coefficients are Cephes' (S. L. Moshier, sin.c, tanh.c, exp.c): polynomial and rational
// approximations on a reduced argument, within about 1 ulp of the correctly rounded value on the
// kernel's range (tests/sim/test_lane_math.cpp measures it).
//
// Each template is instantiated with one lane type only, in the one translation unit of that type
// (its instruction set's flags and -ffp-contract=off), so no two instruction sets share a copy.

namespace ismc::lockstep::lane_math {

// Fused multiply-adds, each rounded once: a b + c, a b - c and c - a b. FusedOps<B> is specialised
// for its lane type by each translation unit that includes the kernel
// (core/sim/lockstep_kernel.hpp).
template <class B>
struct FusedOps;
template <class B>
inline B mul_add(const B& a, const B& b, const B& c) {
  return FusedOps<B>::mul_add(a, b, c);
}
template <class B>
inline B mul_sub(const B& a, const B& b, const B& c) {
  return FusedOps<B>::mul_sub(a, b, c);
}
template <class B>
inline B neg_mul_add(const B& a, const B& b, const B& c) {
  return FusedOps<B>::neg_mul_add(a, b, c);
}

// c[0] z^(N-1) + ... + c[N-1] by Horner's rule, one fused multiply-add per degree
template <class B, int N>
inline B horner(const B& z, const double (&c)[N]) {
  B p(c[0]);
  for (int i = 1; i < N; ++i) p = mul_add(p, z, B(c[i]));
  return p;
}

// sin x and cos x for |x| below about 1e8 (the Cody-Waite reduction by pi/4 in three parts is
// exact there); beyond, and for non-finite x, finite or NaN values without a trap.
template <class B>
inline void sincos(const B& x, B& s, B& c) {
  // k = nearest integer to x / (pi / 2): the reduced r = x - k pi / 2 lies in [-pi/4, pi/4]
  const B k = round(x * B(0.63661977236758134308));
  const B y = k + k;  // in units of pi / 4
  const B r = neg_mul_add(y, B(2.69515142907905952645e-15),
                          neg_mul_add(y, B(3.77489470793079817668e-8),
                                      neg_mul_add(y, B(7.85398125648498535156e-1), x)));
  const B z = r * r;
  // sin r = r + r z P(z), cos r = 1 - z / 2 + z^2 Q(z) on [-pi/4, pi/4], by Horner's rule
  const B ps = horner(
      z, {1.58962301576546568060e-10, -2.50507477628578072866e-8, 2.75573136213857245213e-6,
          -1.98412698295895385996e-4, 8.33333333332211858878e-3, -1.66666666666666307295e-1});
  const B pc =
      horner(z, {-1.13585365213876817300e-11, 2.08757008419747316778e-9, -2.75573141792967388112e-7,
                 2.48015872888517045348e-5, -1.38888888888730564116e-3, 4.16666666666665929218e-2});
  const B sr = mul_add(r * z, ps, r);
  const B cr = mul_add(z * z, pc, neg_mul_add(B(0.5), z, B(1.0)));
  // the quadrant q = k mod 4, by floor(k / 4) = round(k / 4 - 3/8) (k / 4 is exact and its
  // fraction a multiple of 1/4, so the rounding never ties)
  const B q = k - B(4.0) * round(k * B(0.25) - B(0.375));
  const auto q0 = q == B(0.0), q1 = q == B(1.0), q2 = q == B(2.0);
  s = select(q0, sr, select(q1, cr, select(q2, -sr, -cr)));
  c = select(q0, cr, select(q1, -sr, select(q2, -cr, sr)));
}

// e^x for 0 <= x <= 40, as the kernel's tanh needs it: x = n ln 2 + r with |r| <= ln 2 / 2, a
// Pade form of e^r, then the exact power 2^n (n <= 58) from its binary digits.
template <class B>
inline B exp_0_40(const B& x) {
  const B n = round(x * B(1.4426950408889634074));
  const B r =
      neg_mul_add(n, B(1.42860682030941723212e-6), neg_mul_add(n, B(6.93145751953125e-1), x));
  const B rr = r * r;
  const B p = r * horner(rr, {1.26177193074810590878e-4, 3.02994407707441961300e-2,
                              9.99999999999999999910e-1});
  const B q = horner(rr, {3.00198505138664455042e-6, 2.52448340349684104192e-3,
                          2.27265548208155028766e-1, 2.00000000000000000009e0});
  const B er = B(1.0) + B(2.0) * (p / (q - p));
  B m = n, scale = B(1.0);
  const double kPowers[][2] = {{32, 4294967296.0}, {16, 65536.0}, {8, 256.0},
                               {4, 16.0},          {2, 4.0},      {1, 2.0}};
  for (const auto& [bit, power] : kPowers) {
    const auto has = m >= B(bit);
    m = select(has, m - B(bit), m);
    scale = select(has, scale * B(power), scale);
  }
  return er * scale;
}

// tanh x for |x| <= 20 (the kernel saturates beyond, where tanh is 1 to double precision): a
// rational form x + x^3 P(x^2) / Q(x^2) below 0.625, 1 - 2 / (e^(2|x|) + 1) with x's sign above.
template <class B>
inline B tanh(const B& x) {
  const B a = abs(x);
  const B z = x * x;
  const B p =
      horner(z, {-9.64399179425052238628e-1, -9.92877231001918586564e1, -1.61468768441708447952e3});
  const B q = horner(
      z, {1.0, 1.12811678491632931402e2, 2.23548839060100448583e3, 4.84406305325125486048e3});
  const B small = mul_add(x * z, p / q, x);
  const B e = exp_0_40(min(a + a, B(40.0)));
  const B large = copysign(B(1.0) - B(2.0) / (e + B(1.0)), x);
  return select(a < B(0.625), small, large);
}

}  // namespace ismc::lockstep::lane_math
