#pragma once
// The scenario's `controllers` section, typed: every registered controller's parameters, parsed
// once by that controller's schema when the scenario is loaded (docs/scenarios.md). Entries are
// immutable and shared, so copying a scenario copies pointers, never YAML.
#include <yaml-cpp/yaml.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/control/parameter_binding.hpp"

namespace ismc {

class ControllerSet {
 public:
  // every registered controller at its defaults
  ControllerSet();
  // The parameters of controller `name` (InputError naming the known ones if it is not).
  const ControllerPrototype& at(const std::string& name) const;
  std::shared_ptr<const ControllerPrototype> share(const std::string& name) const;
  // Controller `name`'s parameters become `params` (a mapping, or null for the defaults), read
  // by its schema; messages name `file` and `controllers.NAME.KEY`.
  void parse(const std::string& name, const YAML::Node& params, const std::string& file);
  // Controller `name`'s parameters become `p`.
  void set(const std::string& name, std::shared_ptr<const ControllerPrototype> p);
  // `overrides` read over controller `name`'s current parameters; messages name `file`.
  void merge(const std::string& name, const YAML::Node& overrides, const std::string& file);
  // Design variables `names` of controller `name` set to `values` (InputError for a name that
  // is not one of its parameters, or a value outside its range).
  void set_values(const std::string& name, const std::vector<std::string>& names,
                  const std::vector<double>& values);
  // Every controller's parameters with their values, by name (resolved scenario.yaml).
  YAML::Node yaml() const;

 private:
  std::map<std::string, std::shared_ptr<const ControllerPrototype>> by_name_;
};

// Parse a scenario's whole `controllers` mapping (unknown controller names and non-mappings are
// refused, naming `file`).
ControllerSet controller_set_from(const YAML::Node& section, const std::string& file);

}  // namespace ismc
