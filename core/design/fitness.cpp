// The fitness evaluator: a design point simulated on every perturbation, its terms combined and
// scored (docs/fitness.md), on the lock-step path when it serves the problem. The `fitness`
// section it reads is parsed in fitness_config.cpp.
#include "core/design/fitness.hpp"

#include <chrono>
#include <cmath>
#include <sstream>

#include "core/control/controller_registry.hpp"
#include "core/design/batch.hpp"
#include "core/util/format.hpp"

namespace ismc {
namespace {

std::vector<double> terms_of(const Metrics& m) {
  std::vector<double> t{m.c_s, m.unmatched, m.tv_u1, m.effort, m.deviation, m.s0_norm};
  for (int a = 0; a < 6; ++a) t.push_back(m.rmse[a]);
  for (double v : {m.force_rms, m.force_peak, m.control_energy, m.tv_tau}) t.push_back(v);
  t.push_back(m.unmatched_true);  // 0 unless a factor (the run is asked for it)
  return t;
}

}  // namespace

double Evaluation::neg_log_fitness() const { return fitness > 0 ? -std::log(fitness) : INFINITY; }

FitnessEvaluator::FitnessEvaluator(const Scenario& s, DesignSpace space, SimdSet simd)
    : scenario_(s), space_(std::move(space)), config_(s.fitness) {
  // the controller under design and its base parameters
  ControllerRegistry::instance().get(space_.controller);
  // resolved: every parameter present with its value, so a design variable replaces one element
  prototype_ = s.controllers.share(space_.controller);
  // every variable binds to a double of that controller's parameters, once, here: a name that
  // binds to none is refused with the names that exist
  bound_ = prototype_->bind(space_.names(), space_.controller, s.source, "design.space");
  // one closed loop per perturbation (the plant differs, the nominal model does not)
  if (config_.perturbations.empty()) {
    loops_.push_back(std::make_unique<ClosedLoop>(s));
  } else {
    for (std::size_t i = 0; i < config_.perturbations.size(); ++i) {
      Scenario sp = s;
      sp.perturbation = config_.perturbations[i];
      if (i < config_.measurements.size()) sp.measurement = config_.measurements[i];
      loops_.push_back(std::make_unique<ClosedLoop>(sp));
    }
  }
  // the lock-step evaluator, when it serves every loop of this problem
  simd_ = simd;
  if (uses_true_perturbation(config_)) {
    run_options_.true_perturbation = true;
    scalar_why_ = "it does not compute unmatched_true (a fitness factor)";
  }
  for (const auto& loop : loops_) {
    const std::string why = lockstep_unsupported(loop->scenario(), space_.controller);
    if (!why.empty() && scalar_why_.empty()) scalar_why_ = why;
  }
  if (simd_ == SimdSet::none && scalar_why_.empty())
    scalar_why_ = "the instruction set is none (ISMC_SIMD, or asked for the scalar path)";
  if (scalar_why_.empty())
    for (const auto& loop : loops_)
      lockstep_.push_back(std::make_unique<LockstepLoop>(*loop, space_.controller));
  const auto& names = fitness_term_names();
  for (const auto& f : config_.factors)
    factor_index_.push_back(
        static_cast<int>(std::find(names.begin(), names.end(), f) - names.begin()));
  // weights: given, or the term values at the scenario's own gains
  weights_.assign(config_.factors.size(), 0.0);
  bool need_reference = config_.weights.empty();
  for (double w : config_.weights) need_reference = need_reference || w == 0.0;
  if (need_reference && config_.reference.given()) {
    reference_terms_ = reference_terms_of(s, config_.reference);
  } else if (need_reference) {
    const Evaluation ref = run(Point{});
    if (!ref.reason.empty())
      throw InputError(s.source + ": the reference run at the scenario's own '" +
                       space_.controller + "' gains failed (" + ref.reason +
                       "), so fitness weights cannot be normalised; give fitness.weights");
    reference_terms_ = ref.terms;
  }
  for (std::size_t j = 0; j < weights_.size(); ++j) {
    const double given = config_.weights.empty() ? 0.0 : config_.weights[j];
    const double ref = reference_terms_.empty() ? 0.0 : reference_terms_[factor_index_[j]];
    weights_[j] = given > 0 ? given : (ref > 0 ? ref : 1.0);
  }
}

Evaluation FitnessEvaluator::run(const Point& x) const {
  std::vector<SimulationResult> results;
  results.reserve(loops_.size());
  static const std::vector<int> kNone;
  const std::vector<int>& bound = x.empty() ? kNone : bound_;
  // the kernel's one lane where it serves the problem (the result of a lane of a batch), else
  // ClosedLoop::run with the controller the prototype makes
  LaneParameters g;
  const bool on_kernel =
      !lockstep_.empty() && lockstep_.front()->parameters(*prototype_, bound, x.data(), g);
  for (std::size_t i = 0; i < loops_.size(); ++i) {
    if (on_kernel) {
      results.push_back(lockstep_[i]->run_one(g));
    } else {
      const ClosedLoop& loop = *loops_[i];
      std::string error;
      const std::unique_ptr<Controller> c = prototype_->make(
          bound, x.data(), loop.nominal(), control_context(loop.scenario()), &error);
      if (!c) {
        Evaluation e;
        e.reason = "invalid controller parameters: " + error;
        return e;
      }
      results.push_back(loop.run(*c, run_options_));
    }
    if (!results.back().ok()) break;  // the later plants are not run
  }
  std::vector<const SimulationResult*> runs;
  for (const auto& r : results) runs.push_back(&r);
  return combine(runs);
}

Evaluation FitnessEvaluator::combine(const std::vector<const SimulationResult*>& runs) const {
  Evaluation e;
  std::vector<std::vector<double>> per_loop;
  for (const SimulationResult* r : runs) {
    e.t_end = r->t_end;
    if (!r->ok()) {
      e.reason = "run failed: " + r->reason();
      e.terms = terms_of(r->metrics);
      return e;
    }
    per_loop.push_back(terms_of(r->metrics));
  }
  // aggregate over perturbations
  e.terms.assign(per_loop.front().size(), 0.0);
  for (const auto& t : per_loop)
    for (std::size_t i = 0; i < t.size(); ++i)
      e.terms[i] = config_.aggregate == Aggregate::worst ? std::max(e.terms[i], t[i])
                                                         : e.terms[i] + t[i] / per_loop.size();
  return e;
}

void FitnessEvaluator::score(Evaluation& e) const {
  e.residuals.assign(weights_.size(), 0.0);
  if (!e.reason.empty()) {
    e.fitness = 0.0;
    return;
  }
  const double s0 = e.terms[5];
  if (s0 > config_.s0_limit) {
    e.reason = "|s(0)| = " + format_number(s0, digits::value) + " above fitness.s0_limit " +
               format_number(config_.s0_limit, digits::value);
    e.fitness = 0.0;
    return;
  }
  double nll = 0;
  for (std::size_t j = 0; j < weights_.size(); ++j) {
    e.residuals[j] = e.terms[factor_index_[j]] / weights_[j];
    nll += e.residuals[j] * e.residuals[j];
  }
  e.fitness = std::exp(-nll);
  if (!std::isfinite(e.fitness)) {
    e.reason = "non-finite fitness";
    e.fitness = 0.0;
  }
}

std::string FitnessEvaluator::refusal(const Point& x) const {
  bool finite = static_cast<int>(x.size()) == space_.dimension();
  for (double v : x) finite = finite && std::isfinite(v);
  if (!finite) return "non-finite candidate or wrong dimension";
  for (int i = 0; i < space_.dimension(); ++i) {
    const auto& v = space_.variables[i];
    if (!(x[i] >= v.lower && x[i] <= v.upper))
      return "out of bounds: " + v.name + " = " + format_number(x[i], digits::value) +
             " outside [" + format_number(v.lower, digits::value) + ", " +
             format_number(v.upper, digits::value) + "]";
  }
  return {};
}

Evaluation FitnessEvaluator::evaluate(const Point& x) const {
  const auto t0 = std::chrono::steady_clock::now();
  Evaluation e;
  e.reason = refusal(x);
  if (e.reason.empty()) {
    // never throws: a failure of any kind is a penalised evaluation with its reason
    try {
      e = run(x);
    } catch (const std::exception& err) {
      e = Evaluation{};
      e.reason = std::string("evaluation failed: ") + err.what();
    }
  }
  if (e.terms.empty()) e.terms.assign(fitness_term_names().size(), 0.0);
  score(e);
  e.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return e;
}

std::string FitnessEvaluator::evaluator() const {
  if (lockstep_.empty()) return "scalar (lock-step not used: " + scalar_why_ + ")";
  return "lock-step (" + to_string(simd_) + ", " + std::to_string(lanes_of(simd_)) + " lanes)";
}

std::vector<Evaluation> FitnessEvaluator::evaluate_batch(const std::vector<Point>& xs,
                                                         int threads) const {
  std::vector<Evaluation> out(xs.size());
  const int n = static_cast<int>(xs.size());
  if (lockstep_.empty()) {
    parallel_for(n, threads, [&](int i) { out[i] = evaluate(xs[i]); });
    return out;
  }
  // candidates that simulate go to the lanes; the rest (non-finite, out of bounds, parameters
  // out of range) are scored by evaluate, which refuses them without a run
  std::vector<int> lanes;
  std::vector<LaneParameters> gains;
  for (int i = 0; i < n; ++i) {
    const Point& x = xs[i];
    LaneParameters g;
    if (refusal(x).empty() && lockstep_.front()->parameters(*prototype_, bound_, x.data(), g)) {
      lanes.push_back(i);
      gains.push_back(g);
    } else {
      out[i] = evaluate(x);
    }
  }
  const int width = lanes_of(simd_);
  const int groups = (static_cast<int>(lanes.size()) + width - 1) / width;
  parallel_for(groups, threads, [&](int gi) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::size_t begin = static_cast<std::size_t>(gi) * width;
    const std::size_t end = std::min(lanes.size(), begin + width);
    const std::vector<LaneParameters> group(gains.begin() + begin, gains.begin() + end);
    std::vector<std::vector<SimulationResult>> per_loop;
    std::string error;
    try {
      for (const auto& loop : lockstep_) per_loop.push_back(loop->run(group, simd_));
    } catch (const std::exception& err) {
      error = std::string("evaluation failed: ") + err.what();
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() /
        static_cast<double>(end - begin);
    for (std::size_t j = 0; j < end - begin; ++j) {
      Evaluation e;
      if (error.empty()) {
        std::vector<const SimulationResult*> runs;
        for (const auto& results : per_loop) {
          runs.push_back(&results[j]);
          if (!results[j].ok()) break;
        }
        e = combine(runs);
      } else {
        e.reason = error;
      }
      if (e.terms.empty()) e.terms.assign(fitness_term_names().size(), 0.0);
      score(e);
      e.wall_time = wall;
      out[lanes[begin + j]] = e;
    }
  });
  return out;
}

Evaluation FitnessEvaluator::evaluate_reference() const {
  const auto t0 = std::chrono::steady_clock::now();
  Evaluation e = run(Point{});
  if (e.terms.empty()) e.terms.assign(fitness_term_names().size(), 0.0);
  score(e);
  e.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return e;
}

}  // namespace ismc
