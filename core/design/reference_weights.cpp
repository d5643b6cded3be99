#include "core/design/reference_weights.hpp"

#include "core/control/controller_registry.hpp"
#include "core/design/fitness.hpp"
#include "core/util/errors.hpp"
#include "core/util/messages.hpp"
#include "core/util/schema.hpp"

namespace ismc {

FitnessReference fitness_reference_from(const YAML::Node& node, const ControllerSet& controllers,
                                        const std::string& file) {
  FitnessReference r;
  if (!node.IsDefined() || node.IsNull()) return r;
  if (!node.IsMap())
    throw InputError(bad_value(file, "fitness.reference", to_yaml(node),
                               "a mapping {controller: NAME, parameters: {...}}"));
  SchemaReader reader(node, file, "fitness.reference.");
  const ControllerRegistry& reg = ControllerRegistry::instance();
  const auto names = reg.names();
  reader.field("controller", r.controller, names);
  YAML::Node params;
  reader.raw("parameters", params);
  reader.finish();
  if (r.controller.empty()) reader.fail("controller", "(missing)", "one of " + reg.names_list());
  if (params.IsDefined() && !params.IsNull()) {
    if (!params.IsMap())
      reader.fail("parameters", to_yaml(params),
                  "a mapping of parameters of controller '" + r.controller + "'");
    // validated here, with the key's own path, by the controller's schema
    r.parameters =
        controllers.at(r.controller).merged(params, file, "fitness.reference.parameters.");
    for (const auto& kv : params) r.parameter_keys.push_back(kv.first.as<std::string>());
  }
  return r;
}

YAML::Node fitness_reference_yaml(const FitnessReference& r) {
  YAML::Node out(YAML::NodeType::Map);
  out["controller"] = r.controller;
  if (r.parameters) {
    const YAML::Node all = r.parameters->yaml();
    YAML::Node given(YAML::NodeType::Map);
    for (const auto& k : r.parameter_keys) given[k] = all[k];
    out["parameters"] = given;
  }
  return out;
}

std::vector<double> reference_terms_of(const Scenario& s, const FitnessReference& r) {
  // the same problem with the reference controller under "design" and no variables: its
  // evaluator's own reference run is the run we want, on the same plants and aggregate
  Scenario ref = s;
  ref.fitness.reference = {};
  ref.fitness.weights.clear();
  if (r.parameters) ref.controllers.set(r.controller, r.parameters);
  ref.controller = r.controller;
  DesignSpace space;
  space.controller = r.controller;
  const FitnessEvaluator f(ref, space);
  return f.reference_terms();
}

}  // namespace ismc
