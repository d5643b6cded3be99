// run_pass and run_mo_pass of pagmo_bridge.hpp: loads the pagmo module (pagmo_module.hpp) on the
// first pass and calls its implementations. The module is looked for at $ISMC_PAGMO_MODULE, then
// where this build put it, then in lib/ismc/ beside the running program's bin/, then where the
// build installs it.
#include <string>

#include "designers/common/module_loader.hpp"
#include "designers/pagmo/pagmo_module.hpp"

namespace ismc::pagmo_bridge {
namespace {

const ModuleEntry& module() {
  return designers::module_entry<ModuleEntry>(
      "pagmo",
      {"libismc_pagmo_module.so", "ISMC_PAGMO_MODULE", ISMC_PAGMO_MODULE_BUILD,
       ISMC_PAGMO_MODULE_FROM_BIN, ISMC_PAGMO_MODULE_INSTALL},
      kModuleEntrySymbol);
}

}  // namespace

PassResult run_pass(const Settings& settings, unsigned population, unsigned population_seed,
                    const std::vector<double>& lo, const std::vector<double>& hi, Oracle& oracle) {
  return module().run_pass(settings, population, population_seed, lo, hi, oracle);
}

bool run_mo_pass(const MoSettings& settings, unsigned population, unsigned population_seed,
                 const std::vector<double>& lo, const std::vector<double>& hi, unsigned objectives,
                 VectorOracle& oracle) {
  return module().run_mo_pass(settings, population, population_seed, lo, hi, objectives, oracle);
}

}  // namespace ismc::pagmo_bridge
