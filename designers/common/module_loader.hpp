#pragma once
// A designer family's module: a MODULE library that holds the family's solver library, loaded with
// dlopen when the family first runs, so that no other ismc run pays for loading it (pagmo's
// static initialisers, Ipopt's libraries). The family's names and options stay in the program,
// so listing designers loads nothing.
#include <string>

namespace ismc::designers {

// Where a module may be, tried in this order (an empty or null place is skipped).
struct ModulePlaces {
  const char* file_name;    // for messages, e.g. "libismc_ipopt_module.so"
  const char* environment;  // a variable that may hold its path, e.g. "ISMC_IPOPT_MODULE"
  const char* build;        // where this build put it
  const char* from_bin;     // relative to the running program's folder (an installed bin/)
  const char* install;      // where the build installs it
};

// Whether a module's entry is one this program can use; if not, why.
using ModuleCheck = bool (*)(const void* entry, std::string& why);

// The entry (what the exported function `entry_symbol` returns) of the first place that loads and
// whose entry `accept` takes. Throws std::runtime_error naming the family, the variable and every
// place tried, with why each failed.
const void* load_module(const std::string& family, const ModulePlaces& places,
                        const char* entry_symbol, ModuleCheck accept);

// The family's module entry (Entry, what `entry_symbol` returns), loaded on the first call and
// kept; a module whose entry's compatible() is false (its ABI or the sizes of the structs that
// cross differ) is refused as built from another version.
template <class Entry>
const Entry& module_entry(const std::string& family, const ModulePlaces& places,
                          const char* entry_symbol) {
  static const auto* const entry = static_cast<const Entry*>(
      load_module(family, places, entry_symbol, [](const void* e, std::string& why) {
        if (static_cast<const Entry*>(e)->compatible()) return true;
        why = "built from another version of ismc (rebuild it)";
        return false;
      }));
  return *entry;
}

}  // namespace ismc::designers
