#pragma once
// The designer plugin ABI: the version of the interface a plugin is compiled against (the layouts
// of DesignerRegistry, DesignerInfo, Designer, DesignContext and the types they carry). It is
// raised whenever one of them changes, so that a plugin built against another ismc is refused at
// load, naming both versions, instead of crashing in the middle of a run (core/io/plugins.hpp).
//
// A plugin defines its entry point with the macro, which also exports the ABI and the ismc version
// the plugin was compiled against:
//   ISMC_DESIGNER_PLUGIN(registry) { registry.add(ismc::designer_entry<D, O>("name", "...")); }
#include "core/util/version.hpp"

namespace ismc {

// 2: Designer::evaluations_per_iteration; 3: Designer::run returns a DesignReport (DesignContext
// without termination, message and details), Designer::explain_unsupported
inline constexpr int kPluginAbi = 3;

class DesignerRegistry;

}  // namespace ismc

// The exported names the loader looks up (core/io/plugins.cpp).
#define ISMC_PLUGIN_EXPORT extern "C" __attribute__((visibility("default")))

#define ISMC_DESIGNER_PLUGIN(registry)                                                 \
  ISMC_PLUGIN_EXPORT int ismc_plugin_abi() { return ::ismc::kPluginAbi; }              \
  ISMC_PLUGIN_EXPORT const char* ismc_plugin_built_with() { return ::ismc::kVersion; } \
  ISMC_PLUGIN_EXPORT void ismc_register_designers(::ismc::DesignerRegistry& registry)
