#pragma once
// Every registered designer, as `name` or `family:ALG`, for the tests that must cover them all:
// taken from the registry, so a new family is tested without editing a list.
#include <string>
#include <vector>

#include "core/design/designer_registry.hpp"

namespace ismc::test {

inline std::vector<std::string> every_designer() {
  std::vector<std::string> names;
  for (const auto& d : DesignerRegistry::instance().list()) {
    if (d.algorithms.empty()) names.push_back(d.name);
    for (const auto& a : d.algorithms) names.push_back(d.name + ":" + a);
  }
  return names;
}

}  // namespace ismc::test
