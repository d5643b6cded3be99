// The lock-step kernel on the counted one-lane type (core/sim/one_lane.hpp): the
// floating-point work of a run, operation by operation. Flags as the other kernels'
// (core/CMakeLists.txt): no contraction, so the lane computes what a SIMD lane computes.
#include "core/sim/one_lane.hpp"

#define ISMC_LOCKSTEP_LANE ::ismc::lockstep::one_lane::Counted
#define ISMC_LOCKSTEP_NS counted_kernel
#include "core/sim/lockstep_kernel.hpp"

namespace ismc::lockstep {

void run_counted(const Setup& setup, const Gains& gains, void* noise, LaneResult& out,
                 OperationCount& count) {
  one_lane::tally = &count;
  void* const engines[1] = {noise};
  counted_kernel::run(setup, &gains, engines, 1, &out);
  one_lane::tally = nullptr;
  count.samples += out.samples;
  count.steps += std::lround(out.t_end / setup.step);
}

}  // namespace ismc::lockstep
