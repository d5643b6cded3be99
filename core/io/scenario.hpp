#pragma once
// Scenario files: load, validate every key, and write the fully resolved scenario beside results
// (docs/scenarios.md). The Scenario struct itself lives in core/sim/scenario.hpp.
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "core/design/scenario.hpp"

namespace ismc {

// Load and validate; `overrides` are "key.path=value" strings applied before validation. `origin`
// (a flag such as "--scenario") names where the path came from in the message of a missing file;
// a bad key or value that only an override brings is blamed on it ("--set 'a.b=v'").
Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides = {},
                       const std::string& origin = "", const std::string& override_label = "--set");
// Defaults with overrides (no file).
Scenario default_scenario(const std::vector<std::string>& overrides = {});
// Validate a YAML tree as a scenario; `file` is used in messages.
Scenario parse_scenario(YAML::Node root, const std::string& file);
// The fully resolved scenario as YAML.
YAML::Node resolved_yaml(const Scenario& s);
// Refuse a `controller` that is not a registered controller's name.
void check_controller(const Scenario& s);

}  // namespace ismc
