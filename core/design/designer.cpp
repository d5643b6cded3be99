#include "core/design/designer.hpp"

#include <cmath>
#include <sstream>
#include <utility>

#include "core/util/errors.hpp"
#include "core/util/format.hpp"
#include "core/util/messages.hpp"

namespace ismc {

std::string DesignResult::brief(const std::string& designer) const {
  std::string b =
      designer + ": best fitness " + format_number(best.fitness, digits::summary) + " after " +
      std::to_string(evaluations) + (evaluations == 1 ? " evaluation in " : " evaluations in ") +
      format_number(wall_time, digits::summary) + " s; termination: " + to_string(termination);
  if (!message.empty()) b += " (" + message + ")";
  if (best_x.empty()) b += "; no point was evaluated";
  return b;
}

DesignReport BudgetExhausted::report() const {
  return {why, why == Termination::wall_time     ? "wall-time budget spent"
               : why == Termination::interrupted ? "interrupted before the budget was spent"
                                                 : "evaluation budget spent"};
}

DesignContext::DesignContext(const Objective& objective, Budget budget, std::uint64_t seed,
                             DesignObserver* observer)
    : objective_(objective),
      budget_(budget),
      seed_(seed),
      rng_(seed),
      observer_(observer),
      start_(std::chrono::steady_clock::now()) {}

Point DesignContext::uniform_point() {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  Point x(dimension());
  for (int i = 0; i < dimension(); ++i) x[i] = lower()[i] + u01(rng_) * (upper()[i] - lower()[i]);
  return x;
}

double DesignContext::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

std::vector<Evaluation> DesignContext::evaluate(const std::vector<Point>& points, int iteration) {
  if (remaining() <= 0) throw BudgetExhausted{Termination::budget};
  if (budget_.wall_seconds > 0 && elapsed() >= budget_.wall_seconds)
    throw BudgetExhausted{Termination::wall_time};
  if (budget_.stop && budget_.stop->load()) throw BudgetExhausted{Termination::interrupted};
  const std::size_t n = std::min<std::size_t>(points.size(), static_cast<std::size_t>(remaining()));
  std::vector<Point> batch(points.begin(), points.begin() + static_cast<long>(n));
  // the wrapper checks dimensions; bounds and finiteness are the evaluator's (f = 0, a reason)
  for (const auto& p : batch)
    if (static_cast<int>(p.size()) != dimension())
      throw RuntimeFailure("designer asked for a point of dimension " + std::to_string(p.size()) +
                           ", the problem has " + std::to_string(dimension()));
  std::vector<Evaluation> out = objective_.evaluate_batch(batch);
  for (std::size_t i = 0; i < n; ++i) {
    const EvaluationRecord rec{used_, iteration, batch[i], out[i]};
    if (!has_best() || out[i].fitness > best_.fitness) {
      best_x_ = batch[i];
      best_ = out[i];
    }
    ++used_;
    if (observer_) observer_->on_evaluation(rec);
  }
  if (observer_) observer_->on_batch();
  return out;
}

Evaluation DesignContext::evaluate_one(const Point& x, int iteration) {
  return evaluate({x}, iteration).at(0);
}

void DesignContext::end_iteration(int iteration) {
  if (observer_)
    observer_->on_iteration(iteration, used_, budget_.evaluations, has_best() ? best_.fitness : 0.0,
                            elapsed());
}

bool Budget::is_valid(std::string* why) const {
  std::string w;
  if (evaluations <= 0)
    w = bad_value("budget.evaluations", "", std::to_string(evaluations), "an integer >= 1");
  else if (wall_seconds < 0 || !std::isfinite(wall_seconds))
    w = bad_value("budget.wall_seconds", "", format_number(wall_seconds, digits::decimal),
                  "a number >= 0 (0: none)");
  if (why) *why = w;
  return w.empty();
}

DesignResult Designer::design(const Objective& objective, Budget budget, std::uint64_t seed,
                              DesignObserver* observer) {
  std::string why;
  if (!budget.is_valid(&why)) throw InputError(why);
  const int d = objective.dimension();
  if (d <= 0) throw InputError("the design space is empty; allowed: at least one variable");
  for (int i = 0; i < d; ++i) {
    const double lo = objective.lower()[i], hi = objective.upper()[i];
    if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo <= hi))
      throw InputError("design variable '" + objective.variable_names()[i] + "' has bounds [" +
                       std::to_string(lo) + ", " + std::to_string(hi) +
                       "]; allowed: finite bounds with lower <= upper");
  }
  if (const std::string why = explain_unsupported(objective); !why.empty()) throw InputError(why);
  DesignContext ctx(objective, budget, seed, observer);
  DesignReport report;
  try {
    report = run(ctx);
  } catch (const BudgetExhausted& b) {
    report = b.report();
  }
  DesignResult r;
  r.best_x = ctx.best_x();
  r.best = ctx.best();
  r.termination = report.termination;
  r.message = std::move(report.message);
  r.evaluations = ctx.used();
  r.wall_time = ctx.elapsed();
  r.seed = seed;
  r.details = std::move(report.details);
  return r;
}

}  // namespace ismc
