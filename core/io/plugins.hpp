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

// The symbols every plugin defines (ISMC_DESIGNER_PLUGIN).
inline constexpr const char* kPluginEntry = "ismc_register_designers";
inline constexpr const char* kPluginAbiEntry = "ismc_plugin_abi";
inline constexpr const char* kPluginVersionEntry = "ismc_plugin_built_with";

// Load each plugin and register its designers; InputError naming the path (missing file, not a
// shared library, no entry point, another plugin ABI, or a name that is already registered). A
// relative path is taken from the working directory, with or without a folder part (`libx.so`
// is the file here, not a name for the dynamic loader's search path).
void load_plugins(const std::vector<std::string>& paths);

// The plugins loaded by this process, as absolute paths in load order.
const std::vector<std::string>& loaded_plugins();

// A design folder records the plugins loaded when it was made (DIR/plugins.json, written only
// if any was loaded), so that `design --resume`, `simulate --design` and `landscape --design`
// on it load them again: the scenario's `design.<family>` options of a plugin's designer are
// unknown keys without it.
void record_plugins(const std::string& dir);
void load_recorded_plugins(const std::string& dir);

}  // namespace ismc
