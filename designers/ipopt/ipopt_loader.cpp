// solve of ipopt_bridge.hpp: loads the Ipopt module on the first solve and calls it. The module is
// looked for at $ISMC_IPOPT_MODULE, then where this build put it, then in lib/ismc/ beside the
// running program's bin/, then where the build installs it (designers/common/module_loader.hpp).
#include <string>

#include "designers/common/module_loader.hpp"
#include "designers/ipopt/ipopt_bridge.hpp"

namespace ismc::ipopt_bridge {
namespace {

const ModuleEntry& module() {
  return designers::module_entry<ModuleEntry>(
      "ipopt",
      {"libismc_ipopt_module.so", "ISMC_IPOPT_MODULE", ISMC_IPOPT_MODULE_BUILD,
       ISMC_IPOPT_MODULE_FROM_BIN, ISMC_IPOPT_MODULE_INSTALL},
      kModuleEntrySymbol);
}

}  // namespace

Outcome solve(const Settings& settings, Problem& problem) {
  return module().solve(settings, problem);
}

}  // namespace ismc::ipopt_bridge
