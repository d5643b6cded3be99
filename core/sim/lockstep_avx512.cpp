// The lock-step kernel for avx512 (flags set in core/CMakeLists.txt).
#define ISMC_LOCKSTEP_ARCH avx512f
#define ISMC_LOCKSTEP_NS isa_avx512
#include "core/sim/lockstep_kernel.hpp"

namespace ismc::lockstep {

void run_avx512(const Setup& setup, const Gains* gains, void* const* noise, int lanes,
                LaneResult* out) {
  isa_avx512::run(setup, gains, noise, lanes, out);
}

void probe_avx512(const BodyModel& model, double h, const ProbeState* in, int lanes,
                  ProbeResult* out) {
  isa_avx512::probe(model, h, in, lanes, out);
}

const char* compiler_avx512() { return ISMC_LOCKSTEP_COMPILER; }

void math_avx512(const double* x, int n, double* sin, double* cos, double* tanh) {
  isa_avx512::probe_math(x, n, sin, cos, tanh);
}

}  // namespace ismc::lockstep
