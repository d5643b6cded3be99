#include "core/io/scenario.hpp"

#include <fstream>
#include <sstream>

#include "core/control/controller_registry.hpp"
#include "core/io/scenario_checks.hpp"

namespace ismc {
namespace {

template <class V>
void visit_scenario(V& v, Scenario& s) {
  v.field("name", s.name, {});
  v.section("model", s.model);
  v.field("perturbed_plant", s.perturbed_plant);
  v.section("perturbation", s.perturbation);
  v.section("trajectory", s.trajectory);
  v.section("simulation", s.simulation);
  v.section("measurement", s.measurement);
  v.section("forward_kinematics", s.fk);
  v.field("controller", s.controller, {});
  v.raw("controllers", s.controllers);
  v.raw("fitness", s.fitness);
  v.raw("design", s.design);
}

}  // namespace

Scenario::Scenario(const Scenario& o)
    : name(o.name), source(o.source), model(o.model), perturbation(o.perturbation),
      trajectory(o.trajectory), simulation(o.simulation), measurement(o.measurement), fk(o.fk),
      controller(o.controller), controllers(YAML::Clone(o.controllers)),
      fitness(YAML::Clone(o.fitness)), design(YAML::Clone(o.design)),
      perturbed_plant(o.perturbed_plant) {}

Scenario& Scenario::operator=(const Scenario& o) {
  if (this == &o) return *this;
  name = o.name;
  source = o.source;
  model = o.model;
  perturbation = o.perturbation;
  trajectory = o.trajectory;
  simulation = o.simulation;
  measurement = o.measurement;
  fk = o.fk;
  controller = o.controller;
  perturbed_plant = o.perturbed_plant;
  // reset() rebinds the handle; operator= would overwrite the node other copies still share
  controllers.reset(YAML::Clone(o.controllers));
  fitness.reset(YAML::Clone(o.fitness));
  design.reset(YAML::Clone(o.design));
  return *this;
}

Scenario parse_scenario(YAML::Node root, const std::string& file) {
  Scenario s;
  s.source = file;
  if (root.IsNull() || !root.IsDefined()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) throw InputError(file + ": a scenario must be a mapping of keys");
  SchemaReader reader(root, file, "");
  visit_scenario(reader, s);
  reader.finish();
  for (const char* section : {"controllers", "fitness", "design"}) {
    const YAML::Node n = section == std::string("controllers") ? s.controllers
                         : section == std::string("fitness")   ? s.fitness
                                                               : s.design;
    if (!n.IsMap())
      throw InputError(file + ": key '" + section + "' has value '" + to_yaml(n) +
                       "'; allowed: a mapping of keys");
  }
  check_scenario(s);
  validate_controllers(s);
  return s;
}

Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open scenario file");
  YAML::Node root;
  try {
    root = YAML::Load(in);
  } catch (const YAML::Exception& e) {
    throw InputError(path + ": not valid YAML: " + e.what());
  }
  if (!root.IsDefined() || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) throw InputError(path + ": a scenario must be a mapping of keys");
  for (const auto& o : overrides) apply_override(root, o);
  return parse_scenario(root, path);
}

Scenario default_scenario(const std::vector<std::string>& overrides) {
  YAML::Node root(YAML::NodeType::Map);
  for (const auto& o : overrides) apply_override(root, o);
  return parse_scenario(root, "<defaults>");
}

YAML::Node resolved_yaml(const Scenario& s) {
  Scenario copy = s;
  SchemaWriter w;
  visit_scenario(w, copy);
  YAML::Node out = w.node();
  out["controllers"] = validate_controllers(s);  // every controller's resolved parameters
  return out;
}

}  // namespace ismc
