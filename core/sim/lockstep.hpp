#pragma once
// Lock-step evaluation (docs/performance.md#lock-step-evaluation): the closed loops of many
// candidates at once, one SIMD lane per candidate, with the instruction set chosen at run time
// (SSE2 2 lanes, AVX2 4, AVX-512 8), for every controller of core/control and the measurement
// chain with seeded sensor noise. A lane's result depends only on its candidate: not on its
// lane, its group or the instruction set: it is the plain one lane's (LockstepLoop::run_one), bit
// for bit (tests/sim/test_lockstep*.cpp). It agrees with ClosedLoop::run's to the last bits of the
// sines and cosines (docs/performance.md#lock-step-evaluation).
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "core/control/gains.hpp"
#include "core/control/parameter_binding.hpp"
#include "core/sim/lockstep_abi.hpp"
#include "core/sim/simulation.hpp"
#include "core/util/large_pages.hpp"

namespace ismc {

enum class SimdSet { none, sse2, avx2, avx512 };
std::string to_string(SimdSet s);
int lanes_of(SimdSet s);
// The widest set that this build has and this processor runs. The environment variable
// ISMC_SIMD (none | sse2 | avx2 | avx512) narrows it; a set the machine lacks is refused.
SimdSet simd_set();

// Which compiler built the kernel units this machine runs: the widest set's, the one lane's with
// FMA and the plain one lane's (cmake/IsmcKernelCompiler.cmake), for `ismc --version`.
std::string kernel_compilers();

// Why the lock-step path cannot run this scenario's loop for `controller`; empty if it can.
std::string lockstep_unsupported(const LoopScenario& s, const std::string& controller);

// The kernel's model functions (mass matrix, bias, forward dynamics, one RK4 step of length h)
// on `states`, in packs of the set's width: for tests against StewartModel.
std::vector<lockstep::ProbeResult> probe_model(const StewartModel& model, double h,
                                               const std::vector<lockstep::ProbeState>& states,
                                               SimdSet set);

// The kernel's sine, cosine and tanh of `x` (core/sim/lane_math.hpp) on the lanes of `set`, or on
// the plain one lane for SimdSet::none: for tests against the C library and across lane types.
struct LaneMath {
  std::vector<double> sin, cos, tanh;
};
LaneMath probe_lane_math(const std::vector<double>& x, SimdSet set);

// A candidate's parameters, as its controller's own struct (ctc: PdGains).
using LaneParameters = std::variant<IsmcGains, SmcGains, PdGains, PidGains>;

struct ReferenceSource;  // lockstep.cpp
struct ReferenceBlocks;

class LockstepLoop {
 public:
  // How the reference trajectory of the control samples is computed: once, for the many runs
  // of an evaluator, or by each run as it goes, in blocks (one run, as `ismc simulate`'s: the
  // paper run's whole reference is 14.4 MB of fresh memory). The same values either way.
  enum class Reference { whole, in_blocks };
  // `loop` and `controller` must be ones lockstep_unsupported accepts; `duration` as
  // RunOptions::duration (<= 0: the trajectory's).
  LockstepLoop(const ClosedLoop& loop, const std::string& controller, double duration = -1.0,
               Reference reference = Reference::whole);
  // The controller's parameter struct with the bound values written; false if a value is
  // outside its parameter's range (that candidate is not run).
  bool parameters(const ControllerPrototype& proto, const std::vector<int>& bound,
                  const double* values, LaneParameters& out) const;
  // Every candidate's run, in order, as ClosedLoop::run reports it (no time series). Candidates
  // go in groups of the set's width; on AVX-512 a last group of 4 or fewer runs on AVX2.
  std::vector<SimulationResult> run(const std::vector<LaneParameters>& candidates,
                                    SimdSet set) const;
  std::vector<SimulationResult> run(const std::vector<IsmcGains>& gains, SimdSet set) const;
  // One candidate on the plain one-lane kernel (what single evaluations and ismc simulate run);
  // with log_every > 0 its time series too, every log_every-th control sample, as ClosedLoop::run
  // logs it. The same result as on any instruction set's lanes.
  SimulationResult run_one(const LaneParameters& candidate, long log_every = 0) const;
  // The same on the one lane built without FMA instructions (its fused multiply-adds the C
  // library's fma): what run_one runs on a processor without FMA.
  SimulationResult run_one_without_fma(const LaneParameters& candidate) const;
  // One candidate's run on the counted one-lane kernel (core/sim/one_lane.hpp): its
  // operations, and its result (the same as on any instruction set's lanes).
  lockstep::OperationCount count_operations(const LaneParameters& candidate,
                                            SimulationResult* result = nullptr) const;

 private:
  lockstep::Gains lane_gains(const LaneParameters& p) const;
  // setup_ for one run: with Reference::in_blocks, reading blocks of `blocks`
  lockstep::Setup run_setup(ReferenceBlocks& blocks) const;

  std::vector<double, LargePageAllocator<double>> reference_;  // 18 per control sample
  std::shared_ptr<const ReferenceSource> source_;              // Reference::in_blocks
  lockstep::Setup setup_;
  StewartModel nominal_;  // pid's joint-space gain scaling
  ControlContext context_;
  std::uint64_t noise_seed_ = 0;  // measurement.seed: each candidate's noise engine starts there
};

}  // namespace ismc
