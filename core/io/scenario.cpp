#include "core/io/scenario.hpp"

#include "core/design/design_section.hpp"
#include "core/design/fitness_config.hpp"

#include <fstream>
#include <sstream>

#include "core/control/controller_registry.hpp"
#include "core/io/run_folder.hpp"
#include "core/io/scenario_checks.hpp"
#include "core/sim/plant_engine.hpp"
#include "core/util/format.hpp"
#include "core/util/messages.hpp"

namespace ismc {
namespace {

// `controllers`, `fitness` and `design` are read raw here and then parsed by their owners'
// schemas (each controller's, the fitness section's, the design section's with every designer
// family's options); written, they are the typed sections' YAML.
template <class V>
void visit_scenario(V& v, Scenario& s, YAML::Node& controllers, YAML::Node& fitness,
                    YAML::Node& design) {
  v.field("name", s.name, {});
  v.section("model", s.model);
  v.field("perturbed_plant", s.perturbed_plant);
  v.section("perturbation", s.perturbation);
  v.section("plant", s.plant);
  v.section("trajectory", s.trajectory);
  v.section("simulation", s.simulation);
  v.section("measurement", s.measurement);
  v.section("forward_kinematics", s.fk);
  v.field("controller", s.controller, {});
  v.raw("controllers", controllers);
  v.raw("fitness", fitness);
  v.raw("design", design);
}

}  // namespace

Scenario parse_scenario(YAML::Node root, const std::string& file) {
  Scenario s;
  s.source = file;
  if (root.IsNull() || !root.IsDefined()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) throw InputError(file + ": a scenario must be a mapping of keys");
  SchemaReader reader(root, file, "");
  YAML::Node controllers(YAML::NodeType::Map), fitness(YAML::NodeType::Map),
      design(YAML::NodeType::Map);
  visit_scenario(reader, s, controllers, fitness, design);
  reader.finish();
  const std::pair<const char*, const YAML::Node*> sections[] = {
      {"controllers", &controllers}, {"fitness", &fitness}, {"design", &design}};
  for (const auto& [section, n] : sections)
    if (!n->IsMap()) throw InputError(bad_value(file, section, to_yaml(*n), "a mapping of keys"));
  check_scenario(s);
  // an engine that was not built is bad input here, before anything is written
  PlantEngineRegistry::instance().require(s.plant.engine, file + ": key 'plant.engine'");
  check_controller(s);
  s.controllers = controller_set_from(controllers, file);
  s.fitness = fitness_config_from(fitness, s, file);
  s.design = design_section_from(design, file);
  s.given_fitness = flatten_yaml(fitness, "fitness");
  s.given_design = flatten_yaml(design, "design");
  return s;
}

namespace {

// The file's YAML tree: a mapping of keys. `origin` (a flag) names where the path came from.
YAML::Node read_scenario_file(const std::string& path, const std::string& origin) {
  const std::string text =
      read_input_file(path, origin.empty() ? "scenario file" : origin, "a scenario YAML file");
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(path + ": not valid YAML: " + e.what());
  }
  // an empty file is a mistake (a wrong path, a file not yet written), never "all defaults"
  if (!root.IsDefined() || root.IsNull())
    throw InputError(path +
                     ": the scenario file is empty; allowed: a mapping of scenario keys "
                     "(docs/scenarios.md), or {} for every default");
  if (!root.IsMap()) throw InputError(path + ": a scenario must be a mapping of keys");
  return root;
}

bool parses(const YAML::Node& root, const std::string& path) {
  try {
    parse_scenario(YAML::Clone(root), path);
    return true;
  } catch (const InputError&) {
    return false;
  }
}

// Called while the error of the scenario with every override is being handled. When the file
// alone is good, the first override that makes it bad is blamed instead of the file: the same
// error, with the override as its source. Otherwise the error is rethrown as it is.
[[noreturn]] void blame_override(const YAML::Node& file_root, const std::vector<std::string>& sets,
                                 const std::string& path, const std::string& label) {
  if (!parses(file_root, path)) throw;
  YAML::Node root = YAML::Clone(file_root);
  for (const auto& o : sets) {
    apply_override(root, o);
    if (!parses(root, path)) parse_scenario(root, label + " '" + o + "'");  // throws
  }
  throw;  // not reached: the full set failed, so one of its prefixes does
}

// The file's tree with the overrides, parsed; a bad key or value only an override brings is
// blamed on it.
Scenario with_overrides(const YAML::Node& file_root, const std::vector<std::string>& overrides,
                        const std::string& path, const std::string& label) {
  YAML::Node root = YAML::Clone(file_root);
  for (const auto& o : overrides) apply_override(root, o);
  try {
    return parse_scenario(root, path);
  } catch (const InputError&) {
    if (overrides.empty()) throw;
    blame_override(file_root, overrides, path, label);
  }
}

}  // namespace

Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides,
                       const std::string& origin, const std::string& override_label) {
  return with_overrides(read_scenario_file(path, origin), overrides, path, override_label);
}

Scenario default_scenario(const std::vector<std::string>& overrides) {
  return with_overrides(YAML::Node(YAML::NodeType::Map), overrides, "<defaults>", "--set");
}

YAML::Node resolved_yaml(const Scenario& s) {
  Scenario copy = s;
  YAML::Node controllers = s.controllers.yaml();  // every controller's resolved parameters
  YAML::Node fitness = fitness_yaml(s.fitness);   // every fitness key and its value
  // a design section given is written resolved (it reads back the same); none stays none
  YAML::Node design(YAML::NodeType::Map);
  if (s.design.given)
    design = resolved_design_yaml(s.design, s.controller, design_request_of(s.design));
  SchemaWriter w;
  visit_scenario(w, copy, controllers, fitness, design);
  YAML::Node out = w.node();
  // plant.engine is written only when it is not the default closed-form plant: the resolved
  // scenario (and so every fingerprint and committed result) of a closed-form run is the same as
  // before the key existed, and still reads back to the same scenario
  // the trajectory's scale and phase likewise only when they are not the paper's
  if (s.trajectory.scale == 1.0) out["trajectory"].remove("scale");
  if (s.trajectory.phase == 0.0) out["trajectory"].remove("phase");
  // the manoeuvres' keys only for their kind (and the kind only when it is not the paper's)
  const TrajectoryKind kind = s.trajectory.kind;
  if (kind == TrajectoryKind::paper) out["trajectory"].remove("kind");
  if (kind != TrajectoryKind::step_hold)
    for (const char* k : {"rise", "hold"}) out["trajectory"].remove(k);
  if (kind != TrajectoryKind::random)
    for (const char* k : {"seed", "bandwidth", "components"}) out["trajectory"].remove(k);
  // plant.actuator likewise only when the legs have actuator dynamics
  if (!s.plant.actuator.enabled()) out["plant"].remove("actuator");
  if (s.plant.engine == PlantParams{}.engine && !s.plant.actuator.enabled()) out.remove("plant");
  return out;
}

void check_controller(const Scenario& s) {
  const ControllerRegistry& reg = ControllerRegistry::instance();
  const auto names = reg.names();
  if (std::find(names.begin(), names.end(), s.controller) == names.end())
    throw InputError(bad_value(s.source, "controller", s.controller, "one of " + reg.names_list()));
}

}  // namespace ismc
