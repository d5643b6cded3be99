#include "core/design/objectives.hpp"

#include <algorithm>
#include <cmath>

#include "core/design/fitness.hpp"
#include "core/util/errors.hpp"
#include "core/util/format.hpp"
#include "core/util/messages.hpp"

namespace ismc {

const std::vector<std::string>& objective_choices() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n = fitness_term_names();
    n.push_back("u1_rms");
    return n;
  }();
  return names;
}

std::string objective_unit(const std::string& name) {
  // pose errors mix m and rad (the Euclidean norm of the 6-vector, docs/fitness.md#terms)
  if (name == "c_s" || name == "unmatched") return "m (pose units)";
  if (name == "deviation") return "m s (pose units)";
  if (name == "s0_norm") return "m/s (pose units)";
  if (name == "rmse_x" || name == "rmse_y" || name == "rmse_z") return "m";
  if (name == "rmse_alpha" || name == "rmse_beta" || name == "rmse_gamma") return "rad";
  if (name == "chattering" || name == "tv_tau" || name == "force_rms" || name == "force_peak" ||
      name == "u1_rms")
    return "N";
  if (name == "effort" || name == "control_energy") return "N^2 s";
  return "see docs/fitness.md#terms";
}

namespace {

std::string choices_list() {
  std::string list;
  for (const auto& n : objective_choices()) list += (list.empty() ? "" : ", ") + n;
  return list;
}

[[noreturn]] void refuse(const std::string& file, const std::string& key, const YAML::Node& value,
                         const std::string& allowed) {
  throw InputError(bad_value(file, key, to_yaml(value), allowed));
}

}  // namespace

std::vector<ObjectiveSpec> objectives_from(const YAML::Node& node, const std::string& file,
                                           const std::string& key) {
  std::vector<ObjectiveSpec> out;
  if (!node.IsDefined() || node.IsNull()) return out;
  // at most 4: the exact hypervolume of a front of n designs, after every iteration, costs up to
  // n^(m-1) (about 1.4 s for 200 designs in 5 objectives, 30 s in 6)
  const std::string allowed_list = "a list of 2 to " + std::to_string(kMaxObjectives) +
                                   " objectives, each a term name or {name, reference}";
  if (!node.IsSequence() || node.size() < 2 || node.size() > kMaxObjectives)
    refuse(file, key, node, allowed_list);
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string at = key + "[" + std::to_string(i) + "]";
    ObjectiveSpec spec;
    YAML::Node name = node[i];
    if (node[i].IsMap()) {
      SchemaReader r(node[i], file, at + ".");
      r.field("name", spec.name, objective_choices());
      r.field("reference", spec.reference, nonnegative());
      r.finish();
      if (spec.name.empty())
        refuse(file, at + ".name", node[i]["name"], "one of " + choices_list());
    } else if (node[i].IsScalar()) {
      spec.name = node[i].Scalar();
    } else {
      refuse(file, at, node[i], "a term name or {name, reference}");
    }
    const auto& choices = objective_choices();
    if (std::find(choices.begin(), choices.end(), spec.name) == choices.end())
      refuse(file, node[i].IsMap() ? at + ".name" : at, node[i].IsMap() ? node[i]["name"] : node[i],
             "one of " + choices_list());
    for (const auto& earlier : out)
      if (earlier.name == spec.name)
        refuse(file, at, node[i], "an objective not listed before (each objective once)");
    out.push_back(spec);
  }
  return out;
}

YAML::Node objectives_yaml(const std::vector<ObjectiveSpec>& specs) {
  YAML::Node list(YAML::NodeType::Sequence);
  for (const auto& spec : specs) {
    YAML::Node n(YAML::NodeType::Map);
    n["name"] = spec.name;
    n["reference"] = spec.reference;
    n.SetStyle(YAML::EmitterStyle::Flow);
    list.push_back(n);
  }
  return list;
}

ObjectiveSet::ObjectiveSet(std::vector<ObjectiveSpec> specs, const Scenario& s)
    : specs_(std::move(specs)) {
  const auto& terms = fitness_term_names();
  for (const auto& spec : specs_) {
    names_.push_back(spec.name);
    const auto it = std::find(terms.begin(), terms.end(), spec.name);
    term_.push_back(it == terms.end() ? -1 : static_cast<int>(it - terms.begin()));
  }
  effort_ = static_cast<int>(std::find(terms.begin(), terms.end(), "effort") - terms.begin());
  // T = samples x control period, as the run takes them (ClosedLoop::run, and
  // experiments/reproduction's switching-part RMS)
  const SimulationParams& sp = s.simulation;
  const long steps = std::lround(s.trajectory.duration / sp.step);
  const long samples = (steps + sp.control_every - 1) / sp.control_every;
  duration_ = static_cast<double>(samples) * sp.control_period();
}

std::vector<double> ObjectiveSet::of(const Evaluation& e) const {
  std::vector<double> out(specs_.size(), INFINITY);
  if (!e.ok()) return out;
  for (std::size_t i = 0; i < specs_.size(); ++i) {
    if (term_[i] >= 0) {
      out[i] = term_[i] < static_cast<int>(e.terms.size()) ? e.terms[term_[i]] : INFINITY;
    } else {  // u1_rms
      const double effort = effort_ < static_cast<int>(e.terms.size()) ? e.terms[effort_] : NAN;
      out[i] = duration_ > 0 ? std::sqrt(effort / (6.0 * duration_)) : INFINITY;
    }
    if (std::isnan(out[i])) out[i] = INFINITY;
  }
  return out;
}

std::vector<double> ObjectiveSet::reference_point(const Evaluation& at_own_gains,
                                                  const std::string& file) const {
  const std::vector<double> own = of(at_own_gains);
  std::vector<double> r;
  for (std::size_t i = 0; i < specs_.size(); ++i) {
    if (specs_[i].reference > 0) {
      r.push_back(specs_[i].reference);
      continue;
    }
    if (!(std::isfinite(own[i]) && own[i] > 0))
      throw InputError(file + ": key 'fitness.objectives[" + std::to_string(i) +
                       "].reference' is not given and objective '" + specs_[i].name +
                       "' at the scenario's own gains is " + format_number(own[i]) +
                       (at_own_gains.ok() ? "" : " (" + at_own_gains.reason + ")") +
                       ", so twice it is no reference point; allowed: a reference > 0");
    r.push_back(2 * own[i]);
  }
  return r;
}

std::vector<Evaluation> VectorObjective::evaluate_batch(const std::vector<Point>& points) const {
  std::vector<Evaluation> out = inner_.evaluate_batch(points);
  for (auto& e : out) e.objectives = set_.of(e);
  return out;
}

}  // namespace ismc
