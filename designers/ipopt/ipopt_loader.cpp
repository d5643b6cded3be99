// solve of ipopt_bridge.hpp: loads the Ipopt module on the first solve and calls it. The module is
// looked for at $ISMC_IPOPT_MODULE, then where this build put it, then in lib/ismc/ beside the
// running program's bin/, then where the build installs it (designers/common/module_loader.hpp).
#include <string>

#include "designers/common/module_loader.hpp"
#include "designers/ipopt/ipopt_bridge.hpp"

namespace ismc::ipopt_bridge {
namespace {

bool accept(const void* entry, std::string& why) {
  const auto* e = static_cast<const ModuleEntry*>(entry);
  if (e->abi == kModuleAbi && e->settings_size == sizeof(Settings)) return true;
  why = "built from another version of ismc (rebuild it)";
  return false;
}

const ModuleEntry& module() {
  static const auto* const entry = static_cast<const ModuleEntry*>(designers::load_module(
      "ipopt",
      {"libismc_ipopt_module.so", "ISMC_IPOPT_MODULE", ISMC_IPOPT_MODULE_BUILD,
       ISMC_IPOPT_MODULE_FROM_BIN, ISMC_IPOPT_MODULE_INSTALL},
      kModuleEntrySymbol, &accept));
  return *entry;
}

}  // namespace

Outcome solve(const Settings& settings, Problem& problem) {
  return module().solve(settings, problem);
}

}  // namespace ismc::ipopt_bridge
