#include "designers/common/module_loader.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <stdexcept>

namespace ismc::designers {
namespace {

const void* load(const std::string& path, const char* entry_symbol, ModuleCheck accept,
                 std::string& why) {
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    why = dlerror();
    return nullptr;
  }
  using Entry = const void* (*)();
  const auto entry = reinterpret_cast<Entry>(dlsym(handle, entry_symbol));
  if (!entry) {
    why = std::string("no symbol ") + entry_symbol;
    return nullptr;
  }
  const void* e = entry();
  return accept(e, why) ? e : nullptr;
}

}  // namespace

const void* load_module(const std::string& family, const ModulePlaces& places,
                        const char* entry_symbol, ModuleCheck accept) {
  std::string tried;
  const char* env = places.environment ? std::getenv(places.environment) : nullptr;
  // an installed program's module, wherever its prefix was moved: bin/../lib/ismc/
  std::string beside;
  char self[4096];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  if (n > 0 && places.from_bin && *places.from_bin) {
    const std::string program(self, static_cast<std::size_t>(n));
    beside = program.substr(0, program.rfind('/') + 1) + places.from_bin;
  }
  for (const char* path : {env ? env : "", places.build ? places.build : "", beside.c_str(),
                           places.install ? places.install : ""}) {
    if (!*path) continue;
    std::string why;
    if (const void* e = load(path, entry_symbol, accept, why)) return e;
    tried += std::string("\n  ") + path + ": " + why;
  }
  throw std::runtime_error("the " + family + " designers could not load their module, " +
                           places.file_name + " (set " + places.environment +
                           " to its path); tried:" + tried);
}

}  // namespace ismc::designers
