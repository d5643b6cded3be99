#include "core/design/design_run.hpp"

#include <iostream>

#include "core/design/design_replay.hpp"
#include "core/design/designer_registry.hpp"
#include "core/design/front.hpp"
#include "core/util/format.hpp"
#include "core/util/version.hpp"

namespace ismc {
namespace {

nlohmann::json named(const std::vector<std::string>& names, const std::vector<double>& v) {
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t i = 0; i < names.size() && i < v.size(); ++i) j[names[i]] = v[i];
  return j;
}

}  // namespace

std::string reference_verdict(const DesignOutcome& o) {
  const double f = o.result.best.fitness, r = o.reference.fitness;
  std::string v = "the scenario's own gains score " + format_number(r, digits::summary);
  if (!o.reference.reason.empty()) return v + " (their run failed: " + o.reference.reason + ")";
  return v + (f > r ? "; the design beats them" : "; the design does not beat them");
}

long zero_fitness_evaluations(const DesignOutcome& o) {
  long zeros = 0;
  for (const auto& rec : o.history) zeros += rec.eval.fitness == 0.0;
  return zeros;
}

std::string zero_fitness_warning(const DesignOutcome& o) {
  const long zeros = zero_fitness_evaluations(o), n = static_cast<long>(o.history.size());
  if (n == 0 || 2 * zeros <= n) return "";
  return "design: warning: " + std::to_string(zeros) + " of " + std::to_string(n) +
         " evaluations scored fitness 0 (failed runs, or a product fitness that underflowed): "
         "the designer had almost nothing to climb. A problem whose fitness varies over the box "
         "(docs/first_design.md), a smaller box or fixed weights (fitness.reference) give it "
         "more";
}

DesignProblem::DesignProblem(const Scenario& s, int threads)
    : space(design_space_of(s.design, s.controller)), fitness(s, space), batch(fitness, threads) {}

std::unique_ptr<Designer> check_design_request(const Scenario& s, const DesignRequest& req) {
  std::string why;
  if (!req.is_valid(&why)) throw InputError(why);
  return make_designer(s.design, req.designer, s.source);
}

DesignOutcome run_design(const Scenario& s, const DesignRequest& req) {
  auto designer = check_design_request(s, req);
  const DesignProblem problem(s, req.threads);
  const DesignSpace& space = problem.space;
  const FitnessEvaluator& fitness = problem.fitness;
  std::unique_ptr<Objective> spread = req.distribute ? req.distribute(problem.batch) : nullptr;
  const Objective& batch = spread ? *spread : static_cast<const Objective&>(problem.batch);

  // a replayed evaluation gets the residuals the evaluator gives its terms (they are not logged)
  const std::vector<EvaluationRecord> replay = replay_log(req.replay, fitness);
  const auto& names = fitness_term_names();
  const ReplayObjective objective(batch, replay, req.designer);
  // a multi-objective problem (fitness.objectives): the designer sees the objectives
  const MultiObjectiveProblem multi(fitness, s.source);
  const VectorObjective vector(objective, multi.set, multi.reference);
  const Objective& seen = multi.set.empty() ? static_cast<const Objective&>(objective) : vector;

  DesignLog log(req.progress, req.progress_label);
  // which path evaluates, once per run (issue 26: `ismc design` said nothing of it)
  if (req.progress)
    std::cerr << req.progress_label << ": evaluator " << fitness.evaluator() << "\n";
  if (!req.history_path.empty())
    log.stream_to(req.history_path, space.names(), names, replay.size());
  DesignOutcome out;
  const long per_iteration = designer->evaluations_per_iteration(space.dimension());
  if (req.budget.evaluations < per_iteration)
    out.warnings.push_back(
        "design: warning: a budget of " + std::to_string(req.budget.evaluations) +
        " evaluations is below one iteration of " + req.designer + " (" +
        std::to_string(per_iteration) + " evaluations on " + std::to_string(space.dimension()) +
        " variables: a finite-difference gradient or a generation), so it stops before its "
        "first step; give it a budget of several iterations");
  out.result = designer->design(seen, req.budget, req.seed, &log);
  spread.reset();  // the other ranks are free now
  if (objective.replayed() < replay.size())
    throw RuntimeFailure("designer '" + req.designer + "' cannot be resumed: it ended after " +
                         std::to_string(objective.replayed()) + " of the " +
                         std::to_string(replay.size()) + " logged evaluations");
  out.history = std::move(log.records);
  out.reference = fitness.evaluate_reference();
  if (const std::string zeros = zero_fitness_warning(out); !zeros.empty())
    out.warnings.push_back(zeros);
  if (!out.result.best_x.empty())
    // on this process's own evaluator: the other ranks were released above (`batch` may be
    // the spread objective, gone now)
    out.bounds = diagnose_bounds(problem.batch, out.result.best_x, out.result.best.fitness,
                                 req.diagnose_bounds);

  const auto& terms = fitness_term_names();
  const auto vars = space.names();
  nlohmann::json j;
  j["designer"] = req.designer;
  j["controller"] = space.controller;
  j["scenario"] = s.name;
  j["version"] = kVersion;
  j["seed"] = req.seed;
  j["threads"] = req.threads;
  j["mpi_ranks"] = req.ranks;
  j["plant_engine"] = s.plant.engine;
  j["evaluator"] = fitness.evaluator();
  j["budget"] = req.budget.evaluations;
  j["evaluations"] = out.result.evaluations;
  j["termination"] = to_string(out.result.termination);
  j["message"] = out.result.message;
  j["best"] = named(vars, out.result.best_x);
  j["fitness"] = out.result.best.fitness;
  j["terms"] = named(terms, out.result.best.terms);
  j["reason"] = out.result.best.reason;
  j["fitness_factors"] = fitness.config().factors;
  j["fitness_weights"] = fitness.weights();
  j["weights_note"] = fitness.config().reference.given()
                          ? "weights are the factor terms of fitness.reference (controller '" +
                                fitness.config().reference.controller +
                                "') unless fitness.weights gives them"
                          : "weights are the factor terms at the scenario's own controller gains "
                            "unless fitness.weights gives them";
  if (fitness.config().reference.given())
    j["fitness_reference"] = {{"controller", fitness.config().reference.controller},
                              {"terms", named(terms, fitness.reference_terms())}};
  j["reference"] = {
      {"fitness", out.reference.fitness},
      {"terms", named(terms, out.reference.terms)},
      {"reason", out.reference.reason},
      {"beaten", out.reference.reason.empty() && out.result.best.fitness > out.reference.fitness}};
  j["zero_fitness_evaluations"] = zero_fitness_evaluations(out);
  j["warnings"] = out.warnings;
  j["space"] = nlohmann::json::array();
  for (const auto& v : space.variables)
    j["space"].push_back({{"name", v.name}, {"lower", v.lower}, {"upper", v.upper}});
  j["active_bounds"] = to_json(out.bounds);
  j["details"] = out.result.details;
  j["wall_time_s"] = out.result.wall_time;
  out.result_json = j;
  out.history_csv = history_csv(out.history, vars, terms);
  if (!multi.set.empty()) {  // fronts as results (core/design/front.hpp)
    out.result_json["multi_objective"] = front_json(multi, out.history);
    out.front_csv = front_csv(out.history, vars, multi.set.names());
    out.hypervolume_csv = hypervolume_csv(hypervolume_trace(out.history, multi.reference));
  }
  return out;
}

}  // namespace ismc
