// The lock-step kernel for avx2 (flags set in core/CMakeLists.txt).
#define ISMC_LOCKSTEP_ARCH avx2
#define ISMC_LOCKSTEP_NS isa_avx2
#include "core/sim/lockstep_kernel.hpp"

namespace ismc::lockstep {

void run_avx2(const Setup& setup, const Gains* gains, void* const* noise, int lanes,
              LaneResult* out) {
  isa_avx2::run(setup, gains, noise, lanes, out);
}

void probe_avx2(const BodyModel& model, double h, const ProbeState* in, int lanes,
                ProbeResult* out) {
  isa_avx2::probe(model, h, in, lanes, out);
}

const char* compiler_avx2() { return ISMC_LOCKSTEP_COMPILER; }

void math_avx2(const double* x, int n, double* sin, double* cos, double* tanh) {
  isa_avx2::probe_math(x, n, sin, cos, tanh);
}

}  // namespace ismc::lockstep
