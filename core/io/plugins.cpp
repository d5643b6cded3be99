#include "core/io/plugins.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

#include "core/design/designer_registry.hpp"
#include "core/design/plugin_abi.hpp"
#include "core/sim/outputs.hpp"
#include "core/util/errors.hpp"
#include "core/util/text_file.hpp"
#include "core/util/version.hpp"

namespace ismc {
namespace {

// Refuses a plugin built against another plugin ABI before any of its code that touches ismc
// types runs: the layouts it was compiled with may not be this program's.
void check_abi(void* handle, const std::string& path) {
  const std::string here =
      "this ismc " + std::string(kVersion) + " has plugin ABI " + std::to_string(kPluginAbi);
  const std::string allowed = "; allowed: a plugin rebuilt against this ismc (plugin ABI " +
                              std::to_string(kPluginAbi) + ", docs/plugins.md)";
  auto abi = reinterpret_cast<int (*)()>(dlsym(handle, kPluginAbiEntry));
  if (!abi)
    throw InputError("plugin '" + path + "' carries no plugin ABI version (no " + kPluginAbiEntry +
                     "; it was not defined with ISMC_DESIGNER_PLUGIN); " + here + allowed);
  auto built_with = reinterpret_cast<const char* (*)()>(dlsym(handle, kPluginVersionEntry));
  const int theirs = abi();
  if (theirs != kPluginAbi)
    throw InputError("plugin '" + path + "' was built for plugin ABI " + std::to_string(theirs) +
                     (built_with ? " (ismc " + std::string(built_with()) + ")" : "") + "; " + here +
                     allowed);
}

std::vector<std::string>& loaded_list() {
  static std::vector<std::string> loaded;
  return loaded;
}

}  // namespace

const std::vector<std::string>& loaded_plugins() { return loaded_list(); }

void load_plugins(const std::vector<std::string>& paths) {
  static std::set<std::string> loaded;  // a plugin named twice is loaded once
  for (const std::string& path : paths) {
    // dlopen takes a name without a slash from its search path, not from here
    const std::string file = std::filesystem::absolute(path).lexically_normal().string();
    if (loaded.count(file)) continue;
    // RTLD_NOW: an unresolved symbol is reported here, not as a crash in the middle of a run
    void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle)
      throw InputError("plugin '" + path + "' cannot be loaded: " + dlerror() +
                       "; allowed: a shared library built against this ismc version");
    check_abi(handle, path);
    using Entry = void (*)(DesignerRegistry&);
    auto entry = reinterpret_cast<Entry>(dlsym(handle, kPluginEntry));
    if (!entry)
      throw InputError("plugin '" + path + "' defines no function " + kPluginEntry +
                       "; allowed: a library with extern \"C\" void " + kPluginEntry +
                       "(ismc::DesignerRegistry&)");
    try {
      entry(DesignerRegistry::instance());
    } catch (const InputError& e) {
      throw InputError("plugin '" + path + "': " + e.what());
    }
    loaded.insert(file);  // the handle stays open: its designers live until exit
    loaded_list().push_back(file);
  }
}

void record_plugins(const std::string& dir) {
  if (loaded_plugins().empty()) return;
  write_file_atomic(dir + "/plugins.json",
                    nlohmann::json{{"plugins", loaded_plugins()}}.dump(2) + "\n");
}

void load_recorded_plugins(const std::string& dir) {
  const std::string file = dir + "/plugins.json";
  if (!std::filesystem::exists(file)) return;
  std::vector<std::string> paths;
  try {
    paths =
        nlohmann::json::parse(read_text_file(file)).at("plugins").get<std::vector<std::string>>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file + ": key 'plugins': " + e.what() +
                     "; allowed: {\"plugins\": [shared-library paths]}");
  }
  try {
    load_plugins(paths);
  } catch (const InputError& e) {
    throw InputError(file + " (the plugins this design was made with): " + e.what());
  }
}

}  // namespace ismc
