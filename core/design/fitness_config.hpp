#pragma once
// The scenario's `fitness` section, typed (docs/fitness.md): the factors and their weights, the
// plants an evaluation runs on, the reference the weights are normalised at and the objectives
// of a multi-objective problem. Parsed once when the scenario is loaded; fitness.hpp scores
// designs with it.
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "core/control/measurement_params.hpp"
#include "core/design/objectives.hpp"
#include "core/design/reference_weights.hpp"
#include "core/model/model_schema.hpp"
#include "core/util/schema.hpp"

namespace ismc {

struct LoopScenario;

// How the terms of several plants (fitness.perturbations) combine into one evaluation's.
enum class Aggregate { mean, worst };
inline const Choices<Aggregate>& aggregate_choices() {
  static const Choices<Aggregate> c{{Aggregate::mean, "mean"}, {Aggregate::worst, "worst"}};
  return c;
}

struct FitnessConfig {
  std::vector<std::string> factors{"c_s", "unmatched"};
  std::vector<double> weights;  // per factor; empty or 0 entries: normalised at the paper's gains
  Aggregate aggregate = Aggregate::mean;    // over perturbations
  double s0_limit = 1e-6;                   // |s(0)| above this is penalised (f = 0)
  std::vector<Perturbation> perturbations;  // empty: the scenario's perturbation
  // one per perturbation: that plant's measurement chain (the scenario's unless the entry has a
  // `measurement` mapping), so a set of plants can differ in quantisation as well
  std::vector<MeasurementParams> measurements;
  // whose terms the weights are normalised at (core/design/reference_weights.hpp); not given:
  // the controller under design at the scenario's own gains
  FitnessReference reference;
  // a multi-objective problem's objectives (core/design/objectives.hpp); empty: one objective
  std::vector<ObjectiveSpec> objectives;
};
// Whether a factor needs the true perturbation (unmatched_true), which only the scalar path has.
bool uses_true_perturbation(const FitnessConfig& c);

// Names of every term an evaluation reports, in order.
const std::vector<std::string>& fitness_term_names();
// Parse and validate a `fitness` section (a mapping; null or undefined: every default). A
// perturbation entry starts from the scenario's perturbation and measurement chain, and
// `reference.parameters` from its controllers; messages name `file`.
FitnessConfig fitness_config_from(const YAML::Node& section, const LoopScenario& s,
                                  const std::string& file);
// The same, messages naming the scenario's source.
FitnessConfig fitness_config_from(const YAML::Node& section, const LoopScenario& s);
// The section with every key and its value, as fitness_config_from reads it back (resolved
// scenario.yaml, docs/outputs.md).
YAML::Node fitness_yaml(const FitnessConfig& c);

}  // namespace ismc
