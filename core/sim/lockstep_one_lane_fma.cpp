// The plain one-lane kernel of core/sim/lockstep_one_lane.cpp built with FMA instructions
// (core/CMakeLists.txt): its mul_add is one vfmadd instead of a call of the C library's fma, the
// same correctly rounded value. run_one_lane takes it where the processor has FMA.
#include "core/sim/one_lane.hpp"

#define ISMC_LOCKSTEP_LANE ::ismc::lockstep::one_lane::PlainFma
#define ISMC_LOCKSTEP_NS one_lane_fma_kernel
#include "core/sim/lockstep_kernel.hpp"

namespace ismc::lockstep {

void run_one_lane_fma(const Setup& setup, const Gains& gains, void* noise, LaneResult& out,
                      const Observer* observer) {
  void* const engines[1] = {noise};
  one_lane_fma_kernel::run(setup, &gains, engines, 1, &out, observer);
}

const char* compiler_one_lane_fma() { return ISMC_LOCKSTEP_COMPILER; }

void math_one_lane_fma(const double* x, int n, double* sin, double* cos, double* tanh) {
  one_lane_fma_kernel::probe_math(x, n, sin, cos, tanh);
}

}  // namespace ismc::lockstep
