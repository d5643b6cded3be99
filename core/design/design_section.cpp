#include "core/design/design_section.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

#include "core/control/controller_registry.hpp"
#include "core/design/design_request.hpp"
#include "core/design/design_space.hpp"
#include "core/design/designer_registry.hpp"
#include "core/util/format.hpp"
#include "core/util/messages.hpp"

namespace ismc {

namespace {

const char* const kRunKeys[] = {"designer", "budget", "seed", "wall_time"};

}  // namespace

const DesignerOptions* DesignSection::options(const std::string& family) const {
  for (const auto& [name, o] : families)
    if (name == family) return o.get();
  return nullptr;
}

DesignSection design_section_from(const YAML::Node& given, const std::string& file) {
  DesignSection d;
  if (!given.IsDefined() || given.IsNull()) return d;
  if (!given.IsMap())
    throw InputError(bad_value(file, "design", to_yaml(given), "a mapping of keys"));
  d.given = given.size() > 0;
  const auto& registry = DesignerRegistry::instance();
  for (const auto& kv : given) {
    const std::string k = kv.first.as<std::string>();
    if (k == "controller" || k == "space") continue;
    if (std::find(std::begin(kRunKeys), std::end(kRunKeys), k) != std::end(kRunKeys)) continue;
    bool known = false;
    for (const auto& info : registry.list())
      if (info.name == k) {
        known = true;
        // its options against its schema, selected or not; the checks that depend on the
        // sub-algorithm (pagmo_mo's population for nsga2 or moead) when that designer is built
        d.families.emplace_back(k, registry.options(k, kv.second, file));
      }
    for (const auto& u : registry.unavailable())
      if (!known && k == u.family) {
        known = true;
        d.families.emplace_back(k, registry.options(k, kv.second, file));  // kept as given
      }
    if (!known)
      throw InputError(file + ": unknown key 'design." + k + "' (value '" + to_yaml(kv.second) +
                       "'); allowed keys in 'design': controller, space, "
                       "designer, budget, seed, wall_time, " +
                       registry.names_list() + " (the options of a plugin's designer 'design." + k +
                       "': load its library with --plugin FILE, or list it under `plugins:` in "
                       "a suite file; docs/plugins.md)");
  }
  SchemaReader r(given, file, "design.");
  double budget = static_cast<double>(d.budget.evaluations);
  r.field("controller", d.controller, {});
  r.field("designer", d.designer, {});
  r.field("budget", budget, at_least(1));
  r.field("seed", d.seed);
  r.field("wall_time", d.budget.wall_seconds, nonnegative());
  // (the family keys were checked above; no finish() here)
  if (budget != std::floor(budget) || budget > 1e15)
    r.fail("budget", format_number(budget), "an integer >= 1");
  d.budget.evaluations = static_cast<long>(budget);
  d.designer_given = given["designer"].IsDefined();
  if (!d.controller.empty()) {
    const auto names = ControllerRegistry::instance().names();
    if (std::find(names.begin(), names.end(), d.controller) == names.end())
      r.fail("controller", d.controller, "one of " + ControllerRegistry::instance().names_list());
  }
  // the space: its bounds checked now; a named box is resolved for the controller when used
  const YAML::Node space = given["space"];
  if (space && !space.IsNull()) {
    const DesignSpace parsed = design_space_from(given, d.controller, file);
    if (space.IsScalar())
      d.space_name = space.Scalar();
    else
      d.variables = parsed.variables;
  }
  try {
    make_designer(d, d.designer, file);
  } catch (const InputError& e) {
    if (!d.designer_given) throw;
    throw InputError(bad_value(file, "design.designer", d.designer,
                               "a designer whose options (design.FAMILY) it accepts", e.what()));
  }
  return d;
}

DesignSpace design_space_of(const DesignSection& d, const std::string& scenario_controller) {
  const std::string c = d.controller.empty() ? scenario_controller : d.controller;
  if (!d.variables.empty()) {
    DesignSpace s;
    s.controller = c;
    s.variables = d.variables;
    return s;
  }
  if (d.space_name == "extended") return extended_box(c);
  // the hybrid's own space designs the hybrid unless design.controller names another
  if (d.space_name == "hybrid") return hybrid_box(d.controller.empty() ? "hybrid-ismc" : c);
  return paper_box(c);
}

DesignRequest design_request_of(const DesignSection& d) {
  DesignRequest req;
  req.designer = d.designer;
  req.budget = d.budget;
  req.seed = d.seed;
  return req;
}

std::unique_ptr<Designer> make_designer(const DesignSection& d, const std::string& designer,
                                        const std::string& file) {
  const auto& registry = DesignerRegistry::instance();
  const DesignerOptions* o = d.options(designer.substr(0, designer.find(':')));
  return o ? registry.make(designer, o) : registry.make(designer, YAML::Node(), file);
}

YAML::Node resolved_design_yaml(const DesignSection& d, const std::string& scenario_controller,
                                const DesignRequest& req) {
  const DesignSpace space = design_space_of(d, scenario_controller);
  YAML::Node out(YAML::NodeType::Map);
  out["controller"] = space.controller;
  YAML::Node vars(YAML::NodeType::Sequence);
  for (const auto& v : space.variables) {
    YAML::Node var(YAML::NodeType::Map);
    var["name"] = v.name;
    var["lower"] = v.lower;
    var["upper"] = v.upper;
    var.SetStyle(YAML::EmitterStyle::Flow);
    vars.push_back(var);
  }
  out["space"] = vars;
  out["designer"] = req.designer;
  out["budget"] = req.budget.evaluations;
  out["seed"] = req.seed;
  out["wall_time"] = req.budget.wall_seconds;
  const std::string family = req.designer.substr(0, req.designer.find(':'));
  for (const auto& [k, o] : d.families) out[k] = o->yaml();
  if (!out[family])
    out[family] = DesignerRegistry::instance().options(family, YAML::Node(), "<defaults>")->yaml();
  return out;
}

bool DesignRequest::is_valid(std::string* why) const {
  if (threads < 1) {
    if (why) *why = bad_value("threads", "", std::to_string(threads), "an integer >= 1");
    return false;
  }
  return budget.is_valid(why);
}

}  // namespace ismc
