#include "core/sim/run_controller.hpp"

#include "core/sim/lockstep.hpp"

namespace ismc {
namespace {

// Why the kernel cannot run this loop with these options; empty if it can.
std::string kernel_refusal(const ClosedLoop& loop, const std::string& controller,
                           const RunOptions& opt) {
  if (opt.disturbance) return "the kernel has no disturbance input";
  if (opt.true_perturbation) return "the kernel does not compute unmatched_true";
  return lockstep_unsupported(loop.scenario(), controller);
}

}  // namespace

SimulationResult run_controller(const ClosedLoop& loop, const std::string& name,
                                const RunOptions& opt, std::string* path) {
  const LoopScenario& s = loop.scenario();
  const std::string controller = name.empty() ? s.controller : name;
  std::string why = kernel_refusal(loop, controller, opt);
  if (why.empty()) {
    // one run: its reference computed as it goes, not 14.4 MB of it first
    const LockstepLoop kernel(loop, controller, opt.duration, LockstepLoop::Reference::in_blocks);
    LaneParameters p;
    if (kernel.parameters(s.controllers.at(controller), {}, nullptr, p)) {
      if (path) *path = "one-lane kernel";
      return kernel.run_one(p, opt.log ? s.simulation.log_every : 0);
    }
    why = "the parameters of '" + controller + "' are outside the kernel's ranges";
  }
  if (path) *path = "ClosedLoop::run (" + why + ")";
  const std::unique_ptr<Controller> c = make_controller(s, loop.nominal(), controller);
  return loop.run(*c, opt);
}

}  // namespace ismc
