#pragma once
// One closed-loop run of a scenario's controller, on the implementation that serves it: the
// kernel's one lane (core/sim/lockstep_kernel.hpp) wherever the kernel has the loop, else
// ClosedLoop::run (the MuJoCo plant, controllers of plugins, disturbances and the true
// perturbation). What ismc simulate, ismc reproduce and the Python module run.
#include <string>

#include "core/sim/simulation.hpp"

namespace ismc {

// The controller `name` (empty: the scenario's own) with its parameters from the scenario, run as
// ClosedLoop::run(controller, opt) runs it, time series included when opt.log. `path`, if not
// null, gets which implementation ran and, for ClosedLoop::run, why.
SimulationResult run_controller(const ClosedLoop& loop, const std::string& name,
                                const RunOptions& opt, std::string* path = nullptr);

}  // namespace ismc
