#include "core/io/plugins.hpp"

#include <dlfcn.h>

#include <set>

#include "core/design/designer_registry.hpp"
#include "core/util/errors.hpp"

namespace ismc {

void load_plugins(const std::vector<std::string>& paths) {
  static std::set<std::string> loaded;  // a plugin named twice is loaded once
  for (const std::string& path : paths) {
    if (loaded.count(path)) continue;
    // RTLD_NOW: an unresolved symbol is reported here, not as a crash in the middle of a run
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle)
      throw InputError("plugin '" + path + "' cannot be loaded: " + dlerror() +
                       "; allowed: a shared library built against this ismc version");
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
    loaded.insert(path);  // the handle stays open: its designers live until exit
  }
}

}  // namespace ismc
