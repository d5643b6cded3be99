#pragma once
// The designer interface (docs/design.md#designer-interface). `Designer::design` is the one public
// entry: it validates the problem and the budget, asks the designer whether it can serve the
// problem, seeds the designer's generator, counts every evaluation, enforces the budget
// (evaluations and optional wall time), keeps the best point seen and logs every evaluation to the
// observer. A plugin overrides only `run`, asking its DesignContext for evaluations and returning
// a DesignReport of how the run ended.
#include <yaml-cpp/yaml.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/design/evaluation.hpp"
#include "core/design/termination.hpp"
#include "core/util/rng.hpp"

namespace ismc {

struct Budget {
  long evaluations = 420;   // fitness evaluations, finite differences included
  double wall_seconds = 0;  // 0: no wall-time limit
  // Ceres-style validation in one place: false and `why` (naming the key, its value and what is
  // allowed) if the budget cannot be run.
  bool is_valid(std::string* why) const;
  // Set asynchronously (SIGINT, SIGTERM) to stop the design after the batch being evaluated;
  // the design then ends with termination "interrupted" and the best point so far.
  const std::atomic<bool>* stop = nullptr;
};

struct EvaluationRecord {
  long index = 0;     // 0-based, in the order evaluations were requested
  int iteration = 0;  // generation or iteration of the designer
  Point x;
  Evaluation eval;
};

class DesignObserver {
 public:
  virtual ~DesignObserver() = default;
  virtual void on_evaluation(const EvaluationRecord&) {}
  // After the records of one batch (a point to flush logs).
  virtual void on_batch() {}
  // After each designer iteration: evaluations used so far and the best fitness.
  virtual void on_iteration(int iteration, long used, long budget, double best, double elapsed) {}
};

struct DesignResult {
  Point best_x;
  Evaluation best;
  Termination termination = Termination::finished;
  std::string message;
  long evaluations = 0;
  double wall_time = 0;
  std::uint64_t seed = 0;
  nlohmann::json details = nlohmann::json::object();  // designer-specific (e.g. solver report)

  // One paragraph for people (the CLI and suite progress): the best fitness, the evaluations and
  // time spent, why it ended and the designer's own message.
  std::string brief(const std::string& designer) const;
};

// How a run ended, in the designer's words: the one thing Designer::run returns (nodiscard, so a
// report computed and dropped is a warning). Designer::design copies it into the DesignResult.
struct [[nodiscard]] DesignReport {
  Termination termination = Termination::finished;
  std::string message;
  nlohmann::json details = nlohmann::json::object();  // designer-specific (e.g. solver report)
};

// Thrown by DesignContext::evaluate when the budget is spent; Designer::design catches it.
struct BudgetExhausted {
  Termination why;  // budget, wall_time or interrupted
  // The report of a run this ends: termination `why` and its standard message (what
  // Designer::design records when the exception leaves run).
  DesignReport report() const;
};

class DesignContext {
 public:
  DesignContext(const Objective& objective, Budget budget, std::uint64_t seed,
                DesignObserver* observer);

  const Objective& objective() const { return objective_; }
  int dimension() const { return objective_.dimension(); }
  const std::vector<double>& lower() const { return objective_.lower(); }
  const std::vector<double>& upper() const { return objective_.upper(); }
  Rng& rng() { return rng_; }
  std::uint64_t seed() const { return seed_; }
  // a point drawn uniformly from the box with rng(), one coordinate after the other
  Point uniform_point();

  // Evaluate a batch (in parallel through the objective). If the budget cannot cover the whole
  // batch, only the first `remaining()` points are evaluated and returned, and the next call
  // throws BudgetExhausted. Throws BudgetExhausted at once if nothing is left, time is up or a
  // stop was requested (why: "interrupted").
  std::vector<Evaluation> evaluate(const std::vector<Point>& points, int iteration);
  Evaluation evaluate_one(const Point& x, int iteration);

  long used() const { return used_; }
  long remaining() const { return budget_.evaluations - used_; }
  const Budget& budget() const { return budget_; }
  double elapsed() const;
  void end_iteration(int iteration);

  // best point seen so far (first of equal fitness)
  const Point& best_x() const { return best_x_; }
  const Evaluation& best() const { return best_; }
  bool has_best() const { return !best_x_.empty(); }

 private:
  const Objective& objective_;
  Budget budget_;
  std::uint64_t seed_;
  Rng rng_;
  DesignObserver* observer_;
  long used_ = 0;
  Point best_x_;
  Evaluation best_;
  std::chrono::steady_clock::time_point start_;
};

class Designer {
 public:
  virtual ~Designer() = default;
  DesignResult design(const Objective& objective, Budget budget, std::uint64_t seed,
                      DesignObserver* observer = nullptr);
  // False for a designer whose result cannot depend on the seed (a fixed start, no random
  // generator): a suite runs it once and lets that run stand for every seed. Tested for every
  // designer that says so (tests/design/test_seed_independence.cpp).
  virtual bool uses_seed() const { return true; }
  // The fewest evaluations one iteration of this designer takes on a problem of `dimension`
  // variables (a finite-difference gradient, a generation), or 0 if it has no such unit. A
  // budget below it ends the design before the designer's first step: run_design warns.
  virtual long evaluations_per_iteration(int /*dimension*/) const { return 0; }
  // Why this designer cannot serve `objective` (as Drake's ExplainUnsatisfiedProgramAttributes):
  // a sentence naming the designer and what the problem lacks, or "" if it can serve it. design()
  // refuses such a problem with an InputError carrying the sentence, before any evaluation.
  virtual std::string explain_unsupported(const Objective& /*objective*/) const { return ""; }

 private:
  // The algorithm: evaluations through `ctx`, then the report of how it ended. When the budget
  // ends the run, ctx.evaluate throws BudgetExhausted; letting it leave run reports the budget's
  // end (BudgetExhausted::report), catching it lets the designer report in its own words.
  virtual DesignReport run(DesignContext& ctx) = 0;
};

}  // namespace ismc
