// The lock-step kernel on the plain one-lane type (core/sim/one_lane.hpp): one candidate, as
// single evaluations and ismc simulate run it. Flags as the other kernels' (core/CMakeLists.txt):
// no contraction, so the lane computes what a SIMD lane computes. Built for every x86-64
// processor: its fused multiply-adds are the C library's fma; lockstep_one_lane_fma.cpp is the
// same lane with FMA instructions, and run_one_lane chooses between the two.
#include "core/sim/one_lane.hpp"

#define ISMC_LOCKSTEP_LANE ::ismc::lockstep::one_lane::Plain
#define ISMC_LOCKSTEP_NS one_lane_kernel
#include "core/sim/lockstep_kernel.hpp"

namespace ismc::lockstep {

void run_one_lane_generic(const Setup& setup, const Gains& gains, void* noise, LaneResult& out,
                          const Observer* observer) {
  void* const engines[1] = {noise};
  one_lane_kernel::run(setup, &gains, engines, 1, &out, observer);
}

const char* compiler_one_lane_generic() { return ISMC_LOCKSTEP_COMPILER; }

void math_one_lane_generic(const double* x, int n, double* sin, double* cos, double* tanh) {
  one_lane_kernel::probe_math(x, n, sin, cos, tanh);
}

void run_one_lane(const Setup& setup, const Gains& gains, void* noise, LaneResult& out,
                  const Observer* observer) {
  static const bool fma = __builtin_cpu_supports("fma");
  (fma ? run_one_lane_fma : run_one_lane_generic)(setup, gains, noise, out, observer);
}

void math_one_lane(const double* x, int n, double* sin, double* cos, double* tanh) {
  static const bool fma = __builtin_cpu_supports("fma");
  (fma ? math_one_lane_fma : math_one_lane_generic)(x, n, sin, cos, tanh);
}

}  // namespace ismc::lockstep
