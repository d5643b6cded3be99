// solve of ceres_bridge.hpp: loads the Ceres module on the first solve and calls it. The module is
// looked for at $ISMC_CERES_MODULE, then where this build put it, then in lib/ismc/ beside the
// running program's bin/, then where the build installs it (designers/common/module_loader.hpp).
#include <string>

#include "designers/ceres/ceres_bridge.hpp"
#include "designers/common/module_loader.hpp"

namespace ismc::ceres_bridge {
namespace {

const ModuleEntry& module() {
  return designers::module_entry<ModuleEntry>(
      "ceres",
      {"libismc_ceres_module.so", "ISMC_CERES_MODULE", ISMC_CERES_MODULE_BUILD,
       ISMC_CERES_MODULE_FROM_BIN, ISMC_CERES_MODULE_INSTALL},
      kModuleEntrySymbol);
}

}  // namespace

Outcome solve(const Settings& settings, double* x, Problem& problem) {
  return module().solve(settings, x, problem);
}

}  // namespace ismc::ceres_bridge
