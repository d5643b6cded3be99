#pragma once
// The scenario's `design` section, typed (docs/design.md): the controller and space under design,
// the request it states (designer, budget, seed, wall_time) and each designer family's options,
// parsed by that family's schema. Parsed and validated once when the scenario is loaded.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/design/design_space.hpp"
#include "core/design/designer_registry.hpp"

namespace ismc {

struct DesignRequest;  // core/design/design_request.hpp

struct DesignSection {
  bool given = false;      // the file had a `design` section with keys
  std::string controller;  // `design.controller`; empty: the scenario's `controller`
  // `space`: a named box (paper, extended, hybrid), or the variables of a list
  std::string space_name = "paper";
  std::vector<DesignVariable> variables;  // non-empty: a list space
  std::string designer = "ga";
  bool designer_given = false;
  Budget budget;  // evaluations and wall_time
  std::uint64_t seed = 1;
  // every `design.<family>` section given, in the file's order, parsed by its family
  std::vector<std::pair<std::string, std::shared_ptr<const DesignerOptions>>> families;

  // The options of `family` (null if its section is not given).
  const DesignerOptions* options(const std::string& family) const;
};

// Parse and validate a `design` section (null or undefined: every default): its keys
// (controller, space, designer, budget, seed, wall_time, one section per family), the options of
// every family section present against the family's schema, whether that designer is the one run
// or not, and the requested designer built with its options (its cross-field checks). Messages
// name `file`.
DesignSection design_section_from(const YAML::Node& section, const std::string& file);

// The space under design; `scenario_controller` is the scenario's `controller`, designed unless
// the section names another.
DesignSpace design_space_of(const DesignSection& d, const std::string& scenario_controller);

// The request the section states (designer, budget, seed, wall_time); the defaults of
// DesignRequest for what it leaves out.
DesignRequest design_request_of(const DesignSection& d);

// `designer` (a registry name) with the section's options of its family, or its defaults.
std::unique_ptr<Designer> make_designer(const DesignSection& d, const std::string& designer,
                                        const std::string& file);

// The `design` section of a run of `req` with every key and its value: the controller, the space
// as its list of variables, designer, budget, seed, wall_time, and each designer family's
// section present (and the requested one's) with every option (docs/outputs.md).
YAML::Node resolved_design_yaml(const DesignSection& d, const std::string& scenario_controller,
                                const DesignRequest& req);

}  // namespace ismc
