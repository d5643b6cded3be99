#pragma once
// Why a design ended: one enum, parsed once, written by its name (result.json's `termination`,
// history and suite tables keep the names they always had).
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace ismc {

enum class Termination {
  finished,         // the designer ran to its own end
  budget,           // the evaluation budget is spent
  wall_time,        // the wall-time budget is spent
  interrupted,      // a stop was requested (SIGINT/SIGTERM); --resume continues it
  converged,        // the designer's own tolerances were met
  max_iterations,   // the designer's iteration limit
  max_generations,  // the GA's / pagmo's generation limit
  stalled,          // no improvement over the designer's stall window
  failed,           // the library reported a failure
  unsupported,      // the problem is outside what the designer handles
};

const char* to_string(Termination t);
// The enum of a name written by to_string; nullopt for any other text.
std::optional<Termination> termination_from_string(std::string_view name);
// Every name to_string writes, in the order of the enum (for messages listing what is allowed).
std::vector<std::string> termination_names();
inline std::ostream& operator<<(std::ostream& os, Termination t) { return os << to_string(t); }

}  // namespace ismc
