#pragma once
// One-lane stand-ins for an xsimd batch that the lock-step kernel (core/sim/lockstep_kernel.hpp)
// can be compiled with: every operation is the same IEEE operation on one double.
//  - one_lane::Plain runs single candidates (ismc simulate, single evaluations): the kernel's one
//    lane, with no SIMD register wider than a double and nothing counted; one_lane::PlainFma is
//    the same lane in the translation unit built with FMA instructions, which runs where the
//    processor has them.
//  - one_lane::Counted counts each operation (lockstep_abi.hpp's OperationCount): the kernel
//    compiled with it gives the floating-point work of a control step exactly, for the roofline
//    estimate of results/scaling, without hardware counters.
// Neither shares code with xsimd, so a lane's result on them matching the SIMD lanes bit for bit
// checks that the kernel's result depends on its values only.
#include <cmath>

#include "core/sim/lockstep_abi.hpp"

namespace ismc::lockstep::one_lane {

// The count the operations of Counted go to (one per thread: set by the kernel's entry point).
inline thread_local OperationCount* tally = nullptr;
template <bool Count>
inline void add(long OperationCount::*what, long n = 1) {
  if constexpr (Count) {
    if (tally) tally->*what += n;
  } else {
    (void)what;
    (void)n;
  }
}

struct Mask {
  bool v;
  bool get(int) const { return v; }
};
inline Mask operator&(Mask a, Mask b) { return {a.v && b.v}; }
inline Mask operator|(Mask a, Mask b) { return {a.v || b.v}; }
inline Mask operator!(Mask a) { return {!a.v}; }
inline bool any(Mask m) { return m.v; }

// The operations are hidden friends: found by argument-dependent lookup, as the kernel calls them,
// and a double converts to a lane where an xsimd batch would broadcast it. Build tells apart the
// plain lanes of the translation units compiled with and without FMA instructions, so that no
// inline function is shared between them.
template <bool Count, int Build = 0>
struct Lane {
  static constexpr int size = 1;
  double v = 0.0;
  Lane() = default;
  Lane(double x) : v(x) {}  // NOLINT: a broadcast, as xsimd's batch(double)
  static Lane load_aligned(const double* p) { return {p[0]}; }
  void store_aligned(double* p) const { p[0] = v; }

  friend Lane operator+(Lane a, Lane b) { return counted(&OperationCount::add, a.v + b.v); }
  friend Lane operator-(Lane a, Lane b) { return counted(&OperationCount::add, a.v - b.v); }
  friend Lane operator-(Lane a) { return counted(&OperationCount::other, -a.v); }
  friend Lane operator*(Lane a, Lane b) { return counted(&OperationCount::mul, a.v * b.v); }
  friend Lane operator/(Lane a, Lane b) { return counted(&OperationCount::div, a.v / b.v); }
  // a * b + c rounded once: the FMA instruction where the translation unit has it, else the C
  // library's fma, which rounds once too
  friend Lane fused_mul_add(Lane a, Lane b, Lane c) {
    return counted(&OperationCount::fma, std::fma(a.v, b.v, c.v));
  }
  // a * b - c and c - a * b, one instruction each (the negation is exact and folded in)
  friend Lane fused_mul_sub(Lane a, Lane b, Lane c) {
    return counted(&OperationCount::fma, std::fma(a.v, b.v, -c.v));
  }
  friend Lane fused_neg_mul_add(Lane a, Lane b, Lane c) {
    return counted(&OperationCount::fma, std::fma(-a.v, b.v, c.v));
  }
  friend Mask operator<(Lane a, Lane b) { return compared(a.v < b.v); }
  friend Mask operator<=(Lane a, Lane b) { return compared(a.v <= b.v); }
  friend Mask operator>(Lane a, Lane b) { return compared(a.v > b.v); }
  friend Mask operator>=(Lane a, Lane b) { return compared(a.v >= b.v); }
  friend Mask operator==(Lane a, Lane b) { return compared(a.v == b.v); }
  friend Lane sqrt(Lane a) { return counted(&OperationCount::sqrt, std::sqrt(a.v)); }
  friend Lane abs(Lane a) { return counted(&OperationCount::other, std::fabs(a.v)); }
  // xsimd's min and max on x86 (minpd, maxpd): the second operand unless the first is smaller
  // (larger), which is what they return for ordered values
  friend Lane min(Lane a, Lane b) { return counted(&OperationCount::other, a.v < b.v ? a.v : b.v); }
  friend Lane max(Lane a, Lane b) { return counted(&OperationCount::other, a.v > b.v ? a.v : b.v); }
  friend Lane round(Lane a) { return counted(&OperationCount::other, std::round(a.v)); }
  friend Lane copysign(Lane a, Lane b) {
    return counted(&OperationCount::other, std::copysign(a.v, b.v));
  }
  friend Lane select(Mask m, Lane a, Lane b) {
    return counted(&OperationCount::other, m.v ? a.v : b.v);
  }
  // a call the kernel makes per lane (sine, cosine, tanh, a normal draw, a condition estimate)
  friend void note_calls(const Lane&, long OperationCount::*what, long n) { add<Count>(what, n); }

 private:
  static Lane counted(long OperationCount::*what, double v) {
    add<Count>(what);
    return {v};
  }
  static Mask compared(bool r) {
    add<Count>(&OperationCount::other);
    return {r};
  }
};

// The lanes (their masks are one type).
using Counted = Lane<true>;
using Plain = Lane<false>;
using PlainFma = Lane<false, 1>;  // core/sim/lockstep_one_lane_fma.cpp's

}  // namespace ismc::lockstep::one_lane
