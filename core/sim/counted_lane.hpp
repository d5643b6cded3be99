#pragma once
// A one-lane stand-in for an xsimd batch that the lock-step kernel (core/sim/lockstep_kernel.hpp)
// can be compiled with: every operation is the same IEEE operation on one double, and each is
// counted (lockstep_abi.hpp's OperationCount). The kernel compiled with it gives the floating-point
// work of a control step exactly, for the roofline estimate of results/scaling, without hardware
// counters; and because it shares no code with xsimd, a lane's result on it matching the SIMD
// lanes bit for bit checks that the kernel's result depends on its values only.
#include <cmath>

#include "core/sim/lockstep_abi.hpp"

namespace ismc::lockstep::counted {

// The count the operations go to (one per thread: set by the kernel's entry point).
inline thread_local OperationCount* tally = nullptr;
inline void add(long OperationCount::*what, long n = 1) {
  if (tally) tally->*what += n;
}

struct Mask {
  bool v;
  bool get(int) const { return v; }
};
inline Mask operator&(Mask a, Mask b) { return {a.v && b.v}; }
inline Mask operator|(Mask a, Mask b) { return {a.v || b.v}; }
inline Mask operator!(Mask a) { return {!a.v}; }
inline bool any(Mask m) { return m.v; }

struct Lane {
  static constexpr int size = 1;
  double v = 0.0;
  Lane() = default;
  Lane(double x) : v(x) {}  // NOLINT: a broadcast, as xsimd's batch(double)
  static Lane load_aligned(const double* p) { return {p[0]}; }
  void store_aligned(double* p) const { p[0] = v; }
};

inline Lane operator+(Lane a, Lane b) {
  add(&OperationCount::add);
  return {a.v + b.v};
}
inline Lane operator-(Lane a, Lane b) {
  add(&OperationCount::add);
  return {a.v - b.v};
}
inline Lane operator-(Lane a) {
  add(&OperationCount::other);
  return {-a.v};
}
inline Lane operator*(Lane a, Lane b) {
  add(&OperationCount::mul);
  return {a.v * b.v};
}
inline Lane operator/(Lane a, Lane b) {
  add(&OperationCount::div);
  return {a.v / b.v};
}
inline Mask compare(bool r) {
  add(&OperationCount::other);
  return {r};
}
inline Mask operator<(Lane a, Lane b) { return compare(a.v < b.v); }
inline Mask operator<=(Lane a, Lane b) { return compare(a.v <= b.v); }
inline Mask operator>(Lane a, Lane b) { return compare(a.v > b.v); }
inline Mask operator>=(Lane a, Lane b) { return compare(a.v >= b.v); }
inline Mask operator==(Lane a, Lane b) { return compare(a.v == b.v); }

inline Lane sqrt(Lane a) {
  add(&OperationCount::sqrt);
  return {std::sqrt(a.v)};
}
inline Lane abs(Lane a) {
  add(&OperationCount::other);
  return {std::fabs(a.v)};
}
// xsimd's min and max on x86 (minpd, maxpd): the second operand unless the first is smaller
// (larger), which is what they return for ordered values
inline Lane min(Lane a, Lane b) {
  add(&OperationCount::other);
  return {a.v < b.v ? a.v : b.v};
}
inline Lane max(Lane a, Lane b) {
  add(&OperationCount::other);
  return {a.v > b.v ? a.v : b.v};
}
inline Lane round(Lane a) {
  add(&OperationCount::other);
  return {std::round(a.v)};
}
inline Lane copysign(Lane a, Lane b) {
  add(&OperationCount::other);
  return {std::copysign(a.v, b.v)};
}
inline Lane select(Mask m, Lane a, Lane b) {
  add(&OperationCount::other);
  return m.v ? a : b;
}
// a call the kernel makes per lane (sine, cosine, tanh, a normal draw, a condition estimate)
inline void note_calls(const Lane&, long OperationCount::*what, long n) { add(what, n); }

}  // namespace ismc::lockstep::counted
