#pragma once
// Fitness weights fixed by the problem (docs/fitness.md#weights): `fitness.reference` names a
// controller and, optionally, its parameters; the weights are then the factor terms of that
// controller on the problem's plants, whatever controller is designed. So two controllers
// designed on one problem are scored against the same reference terms and their fitness values
// compare (by default each controller is normalised at its own gains, and they do not).
#include <yaml-cpp/yaml.h>

#include <memory>
#include <string>
#include <vector>

#include "core/control/controller_set.hpp"

namespace ismc {

struct Scenario;

struct FitnessReference {
  std::string controller;  // empty: the controller under design, at the scenario's own gains
  // the scenario's `controllers.<controller>` entry with `parameters` read over it; null when
  // no parameters are given (the scenario's entry as it is)
  std::shared_ptr<const ControllerPrototype> parameters;
  std::vector<std::string> parameter_keys;  // the keys `parameters` gave, written back
  bool given() const { return !controller.empty(); }
};

// Parse and validate `fitness.reference` (a mapping {controller, parameters}) over the
// scenario's `controllers`; `node` undefined or null: not given. Errors name the file, the key
// and what is allowed.
FitnessReference fitness_reference_from(const YAML::Node& node, const ControllerSet& controllers,
                                        const std::string& file);
// The section as fitness_reference_from reads it back.
YAML::Node fitness_reference_yaml(const FitnessReference& r);
// The terms (fitness_term_names order) of the reference controller on the scenario's fitness
// plants, aggregated as the fitness aggregates them. Throws InputError if its run fails.
std::vector<double> reference_terms_of(const Scenario& s, const FitnessReference& r);

}  // namespace ismc
