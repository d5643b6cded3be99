#pragma once
// What a design run is asked to do: the designer, budget, seed and threads, and how it logs,
// resumes and spreads its batches (core/design/design_run.hpp runs it).
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/design/batch.hpp"
#include "core/design/designer.hpp"

namespace ismc {

struct DesignRequest {
  std::string designer = "ga";
  Budget budget;
  std::uint64_t seed = 1;
  int threads = 1;
  // Every check of a request in one place (threads, budget): false and `why` naming the key,
  // its value and what is allowed. run_design refuses an invalid request with InputError.
  bool is_valid(std::string* why) const;
  bool progress = false;                  // progress lines on stderr
  std::string progress_label = "design";  // what starts each progress line
  // If set, history.csv rows are appended to this file as evaluations finish (flushed after each
  // batch), so an interrupted run keeps every evaluation done.
  std::string history_path;
  // Resume: the evaluations logged by an interrupted run. The designer is run again from its
  // start; as long as it asks for the logged points, in order, their logged evaluations are
  // returned instead of evaluated (and not appended to history_path again). A designer that asks
  // for another point cannot be resumed: RuntimeFailure.
  std::vector<EvaluationRecord> replay;
  // Spreads the designer's batches beyond this process (MPI ranks, docs/parallel.md): given the
  // local batch evaluator, the objective the designer optimises. Empty: the local evaluator.
  std::function<std::unique_ptr<Objective>(const BatchEvaluator&)> distribute;
  // probe every variable that ends on a bound with one inward step (extra evaluations, outside
  // the budget): does the bound bind? Without it active_bounds only lists them.
  bool diagnose_bounds = false;
  // how many processes evaluate (MPI ranks), recorded in result.json; set by the caller that
  // spreads the batches
  int ranks = 1;
};

}  // namespace ismc
