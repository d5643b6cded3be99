#include "core/design/design_section.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

#include "core/design/design_space.hpp"
#include "core/design/designer_registry.hpp"
#include "core/util/format.hpp"
#include "core/util/messages.hpp"

namespace ismc {

namespace {

// The DesignerRegistry name used to check a family's options when that family is not the one
// run: a sub-algorithm is needed to build it, the options do not depend on which.
std::string family_probe(const DesignerInfo& d) {
  return d.takes_algorithm && !d.algorithms.empty() ? d.name + ":" + d.algorithms.front() : d.name;
}

const char* const kRunKeys[] = {"designer", "budget", "seed", "wall_time"};

}  // namespace

void validate_design_section(const Scenario& s) {
  if (!s.design.IsMap()) return;
  const auto& registry = DesignerRegistry::instance();
  for (const auto& kv : s.design) {
    const std::string k = kv.first.as<std::string>();
    if (k == "controller" || k == "space") continue;
    if (std::find(std::begin(kRunKeys), std::end(kRunKeys), k) != std::end(kRunKeys)) continue;
    bool known = false;
    for (const auto& d : registry.list())
      if (d.name == k) {
        known = true;
        registry.make(family_probe(d), kv.second, s.source);  // its options, selected or not
      }
    for (const auto& u : registry.unavailable()) known = known || k == u.family;
    if (!known)
      throw InputError(s.source + ": unknown key 'design." + k + "' (value '" + to_yaml(kv.second) +
                       "'); allowed keys in 'design': controller, space, "
                       "designer, budget, seed, wall_time, " +
                       registry.names_list() + " (the options of a plugin's designer 'design." + k +
                       "': load its library with --plugin FILE, or list it under `plugins:` in "
                       "a suite file; docs/plugins.md)");
  }
  const DesignRequest req = design_request_from(s);  // checks designer, budget, seed, wall_time
  const std::string family = req.designer.substr(0, req.designer.find(':'));
  try {
    registry.make(req.designer, s.design[family], s.source);
  } catch (const InputError& e) {
    if (!s.design["designer"].IsDefined()) throw;
    throw InputError(s.source + ": key 'design.designer' has value '" + req.designer +
                     "': " + e.what());
  }
}

DesignRequest design_request_from(const Scenario& s) {
  DesignRequest req;
  if (!s.design.IsMap()) return req;
  SchemaReader r(s.design, s.source, "design.");
  double budget = static_cast<double>(req.budget.evaluations);
  r.field("designer", req.designer, {});
  r.field("budget", budget, at_least(1));
  r.field("seed", req.seed);
  r.field("wall_time", req.budget.wall_seconds, nonnegative());
  // (the other keys of `design` are checked by validate_design_section; no finish() here)
  if (budget != std::floor(budget) || budget > 1e15)
    r.fail("budget", format_number(budget), "an integer >= 1");
  req.budget.evaluations = static_cast<long>(budget);
  return req;
}

YAML::Node resolved_design_yaml(const Scenario& s, const DesignRequest& req) {
  const YAML::Node given = s.design.IsMap() ? s.design : YAML::Node(YAML::NodeType::Map);
  const DesignSpace space = design_space_from(given, s.controller, s.source);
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
  const auto& registry = DesignerRegistry::instance();
  const std::string family = req.designer.substr(0, req.designer.find(':'));
  for (const auto& kv : given) {
    const std::string k = kv.first.as<std::string>();
    if (k == "controller" || k == "space") continue;
    if (std::find(std::begin(kRunKeys), std::end(kRunKeys), k) != std::end(kRunKeys)) continue;
    out[k] = registry.resolve(k, kv.second, s.source);
  }
  if (!out[family]) out[family] = registry.resolve(family, YAML::Node(), s.source);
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
