#include "core/design/design_run.hpp"

#include <iomanip>
#include <iostream>
#include <sstream>

#include "core/design/designer_registry.hpp"
#include "core/util/version.hpp"

namespace ismc {

void DesignLog::on_iteration(int iteration, long used, long budget, double best, double elapsed) {
  if (!progress_) return;
  const double eta = used > 0 ? elapsed * (budget - used) / used : 0.0;
  std::ostringstream os;
  os << "design: iteration " << iteration << "  evaluations " << used << "/" << budget
     << "  best fitness " << std::setprecision(6) << best << "  elapsed " << std::fixed
     << std::setprecision(1) << elapsed << " s  ETA " << eta << " s\n";
  std::cerr << os.str();
}

void validate_design_section(const Scenario& s) {
  if (!s.design.IsMap()) return;
  for (const auto& kv : s.design) {
    const std::string k = kv.first.as<std::string>();
    if (k == "controller" || k == "space") continue;
    bool known = false;
    for (const auto& d : DesignerRegistry::instance().list()) known = known || d.name == k;
    for (const auto& u : DesignerRegistry::instance().unavailable()) known = known || k == u.family;
    if (!known)
      throw InputError(s.source + ": unknown key 'design." + k +
                       "'; allowed keys in 'design': controller, space, " +
                       DesignerRegistry::instance().names_list());
  }
}

std::string history_csv(const std::vector<EvaluationRecord>& h,
                        const std::vector<std::string>& vars,
                        const std::vector<std::string>& terms) {
  std::ostringstream os;
  os.precision(17);
  os << "index,iteration";
  for (const auto& v : vars) os << "," << v;
  os << ",fitness";
  for (const auto& t : terms) os << "," << t;
  os << ",reason,wall_time\n";
  for (const auto& r : h) {
    os << r.index << "," << r.iteration;
    for (double x : r.x) os << "," << x;
    os << "," << r.eval.fitness;
    for (std::size_t i = 0; i < terms.size(); ++i)
      os << "," << (i < r.eval.terms.size() ? r.eval.terms[i] : 0.0);
    std::string reason = r.eval.reason;
    for (char& c : reason)
      if (c == '"') c = '\'';
    os << ",\"" << reason << "\"," << r.eval.wall_time << "\n";
  }
  return os.str();
}

namespace {
nlohmann::json named(const std::vector<std::string>& names, const std::vector<double>& v) {
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t i = 0; i < names.size() && i < v.size(); ++i) j[names[i]] = v[i];
  return j;
}
}  // namespace

bool DesignRequest::is_valid(std::string* why) const {
  if (threads < 1) {
    if (why) *why = "threads has value '" + std::to_string(threads) + "'; allowed: an integer >= 1";
    return false;
  }
  return budget.is_valid(why);
}

DesignOutcome run_design(const Scenario& s, const DesignRequest& req) {
  validate_design_section(s);
  std::string why;
  if (!req.is_valid(&why)) throw InputError(why);
  const std::string family = req.designer.substr(0, req.designer.find(':'));
  auto designer = DesignerRegistry::instance().make(req.designer, s.design[family], s.source);
  const DesignSpace space = design_space_from(s.design, s.controller, s.source);
  const FitnessEvaluator fitness(s, space);
  const BatchEvaluator batch(fitness, req.threads);

  DesignLog log(req.progress);
  DesignOutcome out;
  out.result = designer->design(batch, req.budget, req.seed, &log);
  out.history = std::move(log.records);
  out.reference = fitness.evaluate_reference();

  const auto& terms = fitness_term_names();
  const auto vars = space.names();
  nlohmann::json j;
  j["designer"] = req.designer;
  j["controller"] = space.controller;
  j["scenario"] = s.name;
  j["version"] = kVersion;
  j["seed"] = req.seed;
  j["threads"] = req.threads;
  j["budget"] = req.budget.evaluations;
  j["evaluations"] = out.result.evaluations;
  j["termination"] = out.result.termination;
  j["message"] = out.result.message;
  j["best"] = named(vars, out.result.best_x);
  j["fitness"] = out.result.best.fitness;
  j["terms"] = named(terms, out.result.best.terms);
  j["reason"] = out.result.best.reason;
  j["fitness_factors"] = fitness.config().factors;
  j["fitness_weights"] = fitness.weights();
  j["weights_note"] = "weights are the factor terms at the scenario's own controller gains "
                      "unless fitness.weights gives them";
  j["reference"] = {{"fitness", out.reference.fitness},
                    {"terms", named(terms, out.reference.terms)},
                    {"reason", out.reference.reason}};
  j["space"] = nlohmann::json::array();
  for (const auto& v : space.variables)
    j["space"].push_back({{"name", v.name}, {"lower", v.lower}, {"upper", v.upper}});
  j["details"] = out.result.details;
  j["wall_time_s"] = out.result.wall_time;
  out.result_json = j;
  out.history_csv = history_csv(out.history, vars, terms);
  return out;
}

}  // namespace ismc
