// run_pass and run_mo_pass of pagmo_bridge.hpp: loads the pagmo module (pagmo_module.hpp) on the
// first pass and calls its implementations. The module is looked for at $ISMC_PAGMO_MODULE, then
// where this build put it, then in lib/ismc/ beside the running program's bin/, then where the
// build installs it.
#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

#include "designers/pagmo/pagmo_module.hpp"

namespace ismc::pagmo_bridge {
namespace {

const ModuleEntry* load(const std::string& path, std::string& why) {
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    why = dlerror();
    return nullptr;
  }
  using Entry = const ModuleEntry* (*)();
  const auto entry = reinterpret_cast<Entry>(dlsym(handle, kModuleEntrySymbol));
  if (!entry) {
    why = std::string("no symbol ") + kModuleEntrySymbol;
    return nullptr;
  }
  const ModuleEntry* e = entry();
  if (e->abi != kModuleAbi || e->settings_size != sizeof(Settings) ||
      e->mo_settings_size != sizeof(MoSettings)) {
    why = "built from another version of ismc (rebuild it)";
    return nullptr;
  }
  return e;
}

const ModuleEntry& module() {
  static const ModuleEntry* const entry = [] {
    std::string tried;
    const char* env = std::getenv("ISMC_PAGMO_MODULE");
    // an installed program's module, wherever its prefix was moved: bin/../lib/ismc/
    std::string beside;
    char self[4096];
    const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
    if (n > 0) {
      const std::string program(self, static_cast<std::size_t>(n));
      beside = program.substr(0, program.rfind('/') + 1) + ISMC_PAGMO_MODULE_FROM_BIN;
    }
    for (const char* path :
         {env ? env : "", ISMC_PAGMO_MODULE_BUILD, beside.c_str(), ISMC_PAGMO_MODULE_INSTALL}) {
      if (!*path) continue;
      std::string why;
      if (const ModuleEntry* e = load(path, why)) return e;
      tried += std::string("\n  ") + path + ": " + why;
    }
    throw std::runtime_error(
        "the pagmo designers could not load their module, libismc_pagmo_module.so (set "
        "ISMC_PAGMO_MODULE to its path); tried:" +
        tried);
  }();
  return *entry;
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
