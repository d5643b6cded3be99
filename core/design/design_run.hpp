#pragma once
// One design run end to end, shared by `ismc design`, the suites and the reproduction:
// the problem from the scenario, the designer by name, the batch evaluator, the evaluation log,
// and the outputs (result.json, history.csv).
#include <nlohmann/json.hpp>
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
  bool progress = false;  // progress lines on stderr
  // Every check of a request in one place (threads, budget): false and `why` naming the key,
  // its value and what is allowed. run_design refuses an invalid request with InputError.
  bool is_valid(std::string* why) const;
};

// Records every evaluation (for history.csv) and prints progress if asked.
class DesignLog : public DesignObserver {
 public:
  explicit DesignLog(bool progress) : progress_(progress) {}
  void on_evaluation(const EvaluationRecord& r) override { records.push_back(r); }
  void on_iteration(int iteration, long used, long budget, double best, double elapsed) override;
  std::vector<EvaluationRecord> records;

 private:
  bool progress_;
};

struct DesignOutcome {
  DesignResult result;
  std::vector<EvaluationRecord> history;
  Evaluation reference;  // the scenario's own gains (the paper's), for comparison
  nlohmann::json result_json;
  std::string history_csv;
};

// Validate the scenario's `design` section keys (controller, space, one section per family).
void validate_design_section(const Scenario& s);

DesignOutcome run_design(const Scenario& s, const DesignRequest& req);

std::string history_csv(const std::vector<EvaluationRecord>& h, const std::vector<std::string>& vars,
                        const std::vector<std::string>& terms);

}  // namespace ismc
