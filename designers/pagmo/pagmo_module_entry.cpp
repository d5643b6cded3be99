// The pagmo module's one exported symbol (pagmo_module.hpp).
#include "designers/pagmo/pagmo_module.hpp"

extern "C" __attribute__((visibility("default"))) const ismc::pagmo_bridge::ModuleEntry*
ismc_pagmo_module_entry() {
  using namespace ismc::pagmo_bridge;
  static const ModuleEntry entry{kModuleAbi, sizeof(Settings), sizeof(MoSettings), &module_run_pass,
                                 &module_run_mo_pass};
  return &entry;
}
