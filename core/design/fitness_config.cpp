// The scenario's `fitness` section: its terms, parsed into a FitnessConfig and written back
// (docs/fitness.md). The evaluator that scores designs with it is fitness.cpp.
#include <algorithm>

#include "core/design/fitness_config.hpp"

#include "core/design/scenario.hpp"
#include "core/util/format.hpp"
#include "core/util/messages.hpp"

namespace ismc {

const std::vector<std::string>& fitness_term_names() {
  static const std::vector<std::string> names{
      "c_s",       "unmatched",  "chattering",     "effort",     "deviation",     "s0_norm",
      "rmse_x",    "rmse_y",     "rmse_z",         "rmse_alpha", "rmse_beta",     "rmse_gamma",
      "force_rms", "force_peak", "control_energy", "tv_tau",     "unmatched_true"};
  return names;
}

bool uses_true_perturbation(const FitnessConfig& c) {
  return std::find(c.factors.begin(), c.factors.end(), "unmatched_true") != c.factors.end();
}

FitnessConfig fitness_config_from(const YAML::Node& section, const LoopScenario& s) {
  return fitness_config_from(section, s, s.source);
}

FitnessConfig fitness_config_from(const YAML::Node& given, const LoopScenario& s,
                                  const std::string& f) {
  FitnessConfig c;
  const YAML::Node section =
      given.IsDefined() && !given.IsNull() ? given : YAML::Node(YAML::NodeType::Map);
  if (!section.IsMap())
    throw InputError(bad_value(f, "fitness", to_yaml(section), "a mapping of keys"));
  SchemaReader r(section, f, "fitness.");
  // factors: a list of term names
  if (section["factors"]) {
    const YAML::Node n = section["factors"];
    if (!n.IsSequence() || n.size() == 0)
      r.fail("factors", to_yaml(n), "a non-empty list of term names");
    c.factors.clear();
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string t = n[i].IsScalar() ? n[i].Scalar() : to_yaml(n[i]);
      const auto& names = fitness_term_names();
      if (std::find(names.begin(), names.end(), t) == names.end()) {
        std::string list;
        for (const auto& x : names) list += (list.empty() ? "" : ", ") + x;
        r.fail("factors[" + std::to_string(i) + "]", t, "one of " + list);
      }
      c.factors.push_back(t);
    }
  }
  YAML::Node factors_node;
  r.raw("factors", factors_node);
  r.vector_field("weights", c.weights, -1, nonnegative());
  if (!c.weights.empty() && c.weights.size() != c.factors.size())
    r.fail("weights", to_yaml(section["weights"]),
           "a list of " + std::to_string(c.factors.size()) + " numbers (one per factor)");
  r.field("aggregate", c.aggregate, aggregate_choices());
  r.field("s0_limit", c.s0_limit, positive());
  YAML::Node pert, reference, objectives;
  r.raw("perturbations", pert);
  r.raw("reference", reference);
  r.raw("objectives", objectives);
  r.finish();
  c.reference = fitness_reference_from(reference, s.controllers, f);
  c.objectives = objectives_from(objectives, f, "fitness.objectives");
  if (pert.IsDefined() && !pert.IsNull()) {
    if (!pert.IsSequence() || pert.size() == 0)
      throw InputError(bad_value(f, "fitness.perturbations", to_yaml(pert),
                                 "a non-empty list of perturbation mappings"));
    for (std::size_t i = 0; i < pert.size(); ++i) {
      Perturbation p = s.perturbation;
      const std::string at = "fitness.perturbations[" + std::to_string(i) + "].";
      SchemaReader pr(pert[i], f, at);
      YAML::Node meas;
      pr.raw("measurement", meas);
      visit(pr, p);
      pr.finish();
      MeasurementParams m = s.measurement;
      if (meas.IsDefined() && !meas.IsNull()) {
        if (!meas.IsMap()) pr.fail("measurement", to_yaml(meas), "a mapping of measurement keys");
        SchemaReader mr(meas, f, at + "measurement.");
        visit(mr, m);
        mr.finish();
      }
      c.perturbations.push_back(p);
      c.measurements.push_back(m);
    }
  }
  return c;
}

YAML::Node fitness_yaml(const FitnessConfig& c) {
  YAML::Node out(YAML::NodeType::Map);
  YAML::Node factors(YAML::NodeType::Sequence), weights(YAML::NodeType::Sequence);
  for (const auto& f : c.factors) factors.push_back(f);
  for (double w : c.weights) weights.push_back(w);
  factors.SetStyle(YAML::EmitterStyle::Flow);
  weights.SetStyle(YAML::EmitterStyle::Flow);
  out["factors"] = factors;
  out["weights"] = weights;  // empty: normalised at the scenario's own gains
  out["aggregate"] = std::string(name_of(c.aggregate, aggregate_choices()));
  out["s0_limit"] = c.s0_limit;
  // only when given: a resolved scenario without it is what it was before the key existed
  if (c.reference.given()) out["reference"] = fitness_reference_yaml(c.reference);
  if (c.perturbations.empty()) {
    out["perturbations"] = YAML::Node(YAML::NodeType::Null);  // the scenario's plant
  } else {
    YAML::Node list(YAML::NodeType::Sequence);
    for (std::size_t i = 0; i < c.perturbations.size(); ++i) {
      SchemaWriter w;
      Perturbation p = c.perturbations[i];
      visit(w, p);
      YAML::Node entry = w.node();
      SchemaWriter mw;
      MeasurementParams m = c.measurements[i];
      visit(mw, m);
      entry["measurement"] = mw.node();
      list.push_back(entry);
    }
    out["perturbations"] = list;
  }
  if (!c.objectives.empty()) out["objectives"] = objectives_yaml(c.objectives);
  return out;
}

}  // namespace ismc
