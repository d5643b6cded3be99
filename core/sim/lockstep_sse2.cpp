// The lock-step kernel for sse2 (flags set in core/CMakeLists.txt).
#define ISMC_LOCKSTEP_ARCH sse2
#define ISMC_LOCKSTEP_NS isa_sse2
#include "core/sim/lockstep_kernel.hpp"

namespace ismc::lockstep {

void run_sse2(const Setup& setup, const Gains* gains, void* const* noise, int lanes,
              LaneResult* out) {
  isa_sse2::run(setup, gains, noise, lanes, out);
}

void probe_sse2(const BodyModel& model, double h, const ProbeState* in, int lanes,
                ProbeResult* out) {
  isa_sse2::probe(model, h, in, lanes, out);
}

const char* compiler_sse2() { return ISMC_LOCKSTEP_COMPILER; }

void math_sse2(const double* x, int n, double* sin, double* cos, double* tanh) {
  isa_sse2::probe_math(x, n, sin, cos, tanh);
}

}  // namespace ismc::lockstep
