#pragma once
// What the gradient-based library designers (ipopt, ceres) say of a budget, in one place: a stop
// by the evaluation or wall-time budget is named as such, not as the solver's failure, and the
// evaluations one iteration needs are stated so that a budget below it is warned about.
#include <string>

#include "core/design/termination.hpp"

namespace ismc::designers {

// The objective at a point and its finite-difference gradient there (central: 2n + 1, forward:
// n + 1 evaluations), the least a gradient-based iteration takes.
inline long gradient_evaluations(const std::string& fd_scheme, int dimension) {
  return (fd_scheme == "forward" ? 1L : 2L) * dimension + 1;
}

// "stopped by the evaluation budget after COUNTS (SOLVER's status at the stop, STATUS, only
// says that it was cut off)"; `why` is budget or wall_time.
inline std::string budget_stop_message(Termination why, const std::string& counts,
                                       const std::string& solver, const std::string& status) {
  return std::string("stopped by the ") +
         (why == Termination::wall_time ? "wall-time budget" : "evaluation budget") + " after " +
         counts + " (" + solver + "'s status at the stop, " + status +
         ", only says that it was cut off)";
}

}  // namespace ismc::designers
