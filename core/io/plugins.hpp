#pragma once
// Designer plugins: shared libraries built outside this repository against the installed
// package (docs/plugins.md). A plugin defines
//   extern "C" void ismc_register_designers(ismc::DesignerRegistry& registry);
// and registers its families there; the host calls it with its own registry, so a plugin never
// needs a registry singleton of its own. Loading resolves the plugin's references to ismc code
// against the host executable (built with exported symbols).
#include <string>
#include <vector>

namespace ismc {

// The symbol every plugin defines.
inline constexpr const char* kPluginEntry = "ismc_register_designers";

// Load each plugin and register its designers; InputError naming the path (missing file, not a
// shared library, no entry point, or a name that is already registered).
void load_plugins(const std::vector<std::string>& paths);

}  // namespace ismc
