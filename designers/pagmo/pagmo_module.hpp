#pragma once
// The pagmo module, libismc_pagmo_module.so: pagmo_bridge.cpp and pagmo_mo_bridge.cpp with pagmo
// itself, loaded by pagmo_loader.cpp when a pagmo designer first runs a pass. libpagmo's static
// initialisers copy its tables at load, most of the start-up of a program that links it; loading it
// on first use keeps that out of every ismc run that uses no pagmo designer.
#include "designers/pagmo/pagmo_mo_bridge.hpp"

namespace ismc::pagmo_bridge {

// What the module hands the loader. The sizes catch a module built from other headers.
constexpr int kModuleAbi = 1;
constexpr const char* kModuleEntrySymbol = "ismc_pagmo_module_entry";
struct ModuleEntry {
  int abi;
  unsigned long settings_size, mo_settings_size;
  PassResult (*run_pass)(const Settings&, unsigned population, unsigned population_seed,
                         const std::vector<double>& lo, const std::vector<double>& hi, Oracle&);
  bool (*run_mo_pass)(const MoSettings&, unsigned population, unsigned population_seed,
                      const std::vector<double>& lo, const std::vector<double>& hi,
                      unsigned objectives, VectorOracle&);
  bool compatible() const {
    return abi == kModuleAbi && settings_size == sizeof(Settings) &&
           mo_settings_size == sizeof(MoSettings);
  }
};

// The module's implementations of run_pass and run_mo_pass.
PassResult module_run_pass(const Settings& settings, unsigned population, unsigned population_seed,
                           const std::vector<double>& lo, const std::vector<double>& hi,
                           Oracle& oracle);
bool module_run_mo_pass(const MoSettings& settings, unsigned population, unsigned population_seed,
                        const std::vector<double>& lo, const std::vector<double>& hi,
                        unsigned objectives, VectorOracle& oracle);

}  // namespace ismc::pagmo_bridge
