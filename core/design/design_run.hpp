#pragma once
// One design run end to end, shared by `ismc design`, the suites and the reproduction:
// the problem from the scenario, the designer by name, the batch evaluator, the evaluation log,
// and the outputs (result.json, history.csv). A run can stream its history as it goes, stop on
// request (a signal) with the best point so far, and be resumed by replaying its logged
// evaluations.
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/design/batch.hpp"
#include "core/design/bound_diagnostics.hpp"
#include "core/design/design_history.hpp"
#include "core/design/design_log.hpp"
#include "core/design/design_request.hpp"
#include "core/design/design_section.hpp"
#include "core/design/designer.hpp"

namespace ismc {

// The problem a design run evaluates: the scenario's design space, its fitness and the local
// batch evaluator. MPI worker ranks build the same one to evaluate their share of each batch.
struct DesignProblem {
  DesignProblem(const Scenario& s, int threads);
  DesignProblem(const DesignProblem&) = delete;
  DesignProblem& operator=(const DesignProblem&) = delete;
  DesignSpace space;
  FitnessEvaluator fitness;
  BatchEvaluator batch;
};

struct DesignOutcome {
  DesignResult result;
  std::vector<EvaluationRecord> history;
  Evaluation reference;     // the scenario's own gains (the paper's), for comparison
  BoundDiagnostics bounds;  // where the best design sits in the box
  nlohmann::json result_json;
  std::string history_csv;
  // a multi-objective problem's front.csv and hypervolume.csv (core/design/front.hpp); empty
  // for a single-objective one
  std::string front_csv, hypervolume_csv;
  // what the user should know of this run, one line each (also result.json's "warnings"): a
  // budget below one iteration of the designer, most evaluations scoring 0
  std::vector<std::string> warnings;
};

// The closing words on the reference (the scenario's own gains, the paper's in the paper
// scenario): "the scenario's own gains score F; the design beats them" (or "does not beat
// them"), for the command's closing line and a suite's progress.
std::string reference_verdict(const DesignOutcome& o);
// How many logged evaluations scored fitness 0 exactly (failed runs, or a product fitness that
// underflowed), and the warning printed when they are more than half of them ("" otherwise).
long zero_fitness_evaluations(const DesignOutcome& o);
std::string zero_fitness_warning(const DesignOutcome& o);

// The checks run_design makes before any evaluation (the design section, the request, the
// designer name and options); returns the designer.
std::unique_ptr<Designer> check_design_request(const Scenario& s, const DesignRequest& req);

DesignOutcome run_design(const Scenario& s, const DesignRequest& req);

}  // namespace ismc
