// `scalarised:DESIGNER`: the weighted-scalarisation baseline of multi-objective design
// (docs/multi_objective.md#designers). It runs any single-objective designer (`scalarised:ga`,
// `scalarised:nlopt:LN_BOBYQA`, ...) once per weight vector w of a simplex lattice (every w with
// components k / divisions summing to 1, in a fixed order), on the scalarisation
//   weighted_sum: g(x) = sum_i w_i o_i(x) / r_i
//   chebyshev:    g(x) = max_i w_i o_i(x) / r_i        (ideal point 0: the objectives are >= 0)
// with r the problem's hypervolume reference point, as the fitness exp(-g) (so -ln f = g, with
// residuals sqrt(w_i o_i / r_i), or sqrt(g) for chebyshev). The inner designer's options are
// design.scalarised.options.<family> (options.ga, options.nlopt, ...). The budget is split evenly
// over the weights, what a run leaves unused going to the ones after it; each run's seed is drawn
// from the run's generator. Every evaluation goes through this run's context (logged, counted, the
// front of all of them is the run's front); details.optima lists each weight's best point.
// The weighted sum reaches only the supported (convex-hull) part of a front; Chebyshev reaches
// every Pareto-optimal point for some weight.
#include <algorithm>
#include <cmath>
#include <optional>

#include "core/design/designer_registry.hpp"
#include "core/util/messages.hpp"

namespace ismc {
namespace {

struct ScalarisedOptions {
  std::string method = "weighted_sum";
  int divisions = 10;  // simplex-lattice divisions: 11 weight vectors for 2 objectives, 66 for 3
  // the inner designers' options, one section per family as in `design` (options.ga,
  // options.nlopt, ...): each is checked, the inner designer's family's is used
  YAML::Node options;
};
template <class V>
void visit(V& v, ScalarisedOptions& o) {
  v.field("method", o.method, {"weighted_sum", "chebyshev"});
  v.field("divisions", o.divisions, closed(1, 1000));
  v.raw("options", o.options);
}

// Every weight vector of m components k_i / h (k_i >= 0 integers, sum h), first component first
// and largest first: (1, 0), (0.9, 0.1), ..., (0, 1) for m = 2, h = 10.
void lattice(int m, int h, std::vector<int>& head, std::vector<std::vector<double>>& out,
             int total) {
  if (m == 1) {
    head.push_back(h);
    std::vector<double> w;
    for (int k : head) w.push_back(static_cast<double>(k) / total);
    out.push_back(w);
    head.pop_back();
    return;
  }
  for (int k = h; k >= 0; --k) {
    head.push_back(k);
    lattice(m - 1, h - k, head, out, total);
    head.pop_back();
  }
}

// The single-objective problem the inner designer sees: each evaluation scalarised by one weight
// vector. Evaluations go through the outer context (iteration: this run's batch counter).
class ScalarisedObjective : public Objective {
 public:
  ScalarisedObjective(DesignContext& ctx, std::vector<double> w, bool chebyshev, int& batch)
      : ctx_(ctx), w_(std::move(w)), chebyshev_(chebyshev), batch_(batch) {}
  int dimension() const override { return ctx_.dimension(); }
  const std::vector<std::string>& variable_names() const override {
    return ctx_.objective().variable_names();
  }
  const std::vector<double>& lower() const override { return ctx_.lower(); }
  const std::vector<double>& upper() const override { return ctx_.upper(); }
  const std::vector<std::string>& term_names() const override {
    return ctx_.objective().term_names();
  }
  int residual_count() const override { return chebyshev_ ? 1 : static_cast<int>(w_.size()); }
  int threads() const override { return ctx_.objective().threads(); }
  std::vector<Evaluation> evaluate_batch(const std::vector<Point>& points) const override {
    std::vector<Evaluation> ev;
    try {
      ev = ctx_.evaluate(points, batch_);
    } catch (const BudgetExhausted& b) {
      stop_ = b;  // the outer run ends (wall time, a stop request): the inner one stops too
      throw;
    }
    ctx_.end_iteration(batch_++);
    for (auto& e : ev) scalarise(e);
    return ev;
  }
  const std::optional<BudgetExhausted>& stop() const { return stop_; }
  // g of an evaluation (inf if penalised)
  double value(const Evaluation& e) const {
    if (!e.ok()) return INFINITY;
    const auto& r = ctx_.objective().reference_point();
    double g = 0;
    for (std::size_t i = 0; i < w_.size(); ++i) {
      const double part = w_[i] * e.objectives[i] / r[i];
      g = chebyshev_ ? std::max(g, part) : g + part;
    }
    return g;
  }

 private:
  void scalarise(Evaluation& e) const {
    const double g = value(e);
    if (!e.ok() || !std::isfinite(g)) {
      if (e.ok()) e.reason = "non-finite scalarised objective";
      e.fitness = 0;
      e.residuals.assign(residual_count(), 0.0);
      return;
    }
    const auto& r = ctx_.objective().reference_point();
    e.fitness = std::exp(-g);
    e.residuals.clear();
    if (chebyshev_)
      e.residuals.push_back(std::sqrt(std::max(g, 0.0)));
    else
      for (std::size_t i = 0; i < w_.size(); ++i)
        e.residuals.push_back(std::sqrt(std::max(w_[i] * e.objectives[i] / r[i], 0.0)));
  }

  DesignContext& ctx_;
  std::vector<double> w_;
  bool chebyshev_;
  int& batch_;
  mutable std::optional<BudgetExhausted> stop_;
};

class ScalarisedDesigner : public Designer {
 public:
  ScalarisedDesigner(const ScalarisedOptions& o, const DesignerArgs& args)
      : o_(o), inner_(args.algorithm), file_(args.file), path_(args.path) {
    // the inner designer and the options are checked now, before any evaluation
    if (inner_is_multi_objective())
      throw InputError("designer 'scalarised:" + inner_ +
                       "': the inner designer must be single-objective; allowed: any designer "
                       "of `ismc designers` that is not multi-objective");
    check_options();
    inner_uses_seed_ = make_inner()->uses_seed();
  }
  bool uses_seed() const override { return inner_uses_seed_; }

 private:
  // The registry entry of a single-objective family (none if there is no such family).
  static std::optional<DesignerInfo> family_info(const std::string& family) {
    for (const auto& d : DesignerRegistry::instance().list())
      if (d.name == family && !d.multi_objective) return d;
    return std::nullopt;
  }
  void check_options() const {
    if (!o_.options.IsDefined() || o_.options.IsNull()) return;
    if (!o_.options.IsMap())
      throw InputError(bad_value(file_, path_ + "options", to_yaml(o_.options),
                                 "a mapping of designer families to their options"));
    for (const auto& kv : o_.options) {
      const std::string family = kv.first.as<std::string>();
      const std::optional<DesignerInfo> d = family_info(family);
      if (!d) {
        std::string list;
        for (const auto& e : DesignerRegistry::instance().list())
          if (!e.multi_objective) list += (list.empty() ? "" : ", ") + e.name;
        throw InputError(file_ + ": unknown key '" + path_ + "options." + family + "' (value '" +
                         to_yaml(kv.second) +
                         "'); allowed keys: the single-objective designer families " + list);
      }
      d->make(d->takes_algorithm && !d->algorithms.empty() ? d->algorithms.front() : "", kv.second,
              file_, path_ + "options." + family + ".");
    }
  }
  std::unique_ptr<Designer> make_inner() const {
    const auto colon = inner_.find(':');
    const std::string family = inner_.substr(0, colon);
    const YAML::Node options =
        o_.options.IsMap() && o_.options[family] ? o_.options[family] : YAML::Node();
    const std::optional<DesignerInfo> d = family_info(family);
    if (d && d->takes_algorithm == (colon != std::string::npos))
      return d->make(colon == std::string::npos ? "" : inner_.substr(colon + 1), options, file_,
                     path_ + "options." + family + ".");
    return DesignerRegistry::instance().make(inner_, options, file_);  // its error
  }
  bool inner_is_multi_objective() const {
    const std::string family = inner_.substr(0, inner_.find(':'));
    for (const auto& d : DesignerRegistry::instance().list())
      if (d.name == family) return d.multi_objective;
    return false;
  }

  std::string explain_unsupported(const Objective& objective) const override {
    const std::size_t m = objective.objective_names().size();
    if (m >= 2) return "";
    return "designer 'scalarised:" + inner_ + "' is multi-objective and the problem has " +
           std::to_string(m) +
           " objectives; allowed: a problem with fitness.objectives (at least 2), or a "
           "single-objective designer";
  }

  DesignReport run(DesignContext& ctx) override {
    const std::size_t m = ctx.objective().objective_names().size();
    std::vector<std::vector<double>> weights;
    std::vector<int> head;
    lattice(static_cast<int>(m), o_.divisions, head, weights, o_.divisions);
    const bool chebyshev = o_.method == "chebyshev";
    std::uniform_int_distribution<std::uint64_t> seeds;
    int batch = 0;
    DesignReport report;
    report.details["method"] = o_.method;
    report.details["inner_designer"] = inner_;
    report.details["optima"] = nlohmann::json::array();
    long runs = 0;
    for (std::size_t k = 0; k < weights.size() && ctx.remaining() > 0; ++k) {
      const long share = ctx.remaining() / static_cast<long>(weights.size() - k);
      const std::uint64_t seed = seeds(ctx.rng());
      if (share < 1) continue;  // fewer evaluations left than weights: the later ones run
      const ScalarisedObjective objective(ctx, weights[k], chebyshev, batch);
      const DesignResult r = make_inner()->design(objective, Budget{share, 0}, seed);
      ++runs;
      if (objective.stop()) {  // the outer run's budget, wall time or a stop request
        report.termination = objective.stop()->why;
        report.message = "stopped in the run of weight " + std::to_string(k + 1) + " of " +
                         std::to_string(weights.size());
        return report;
      }
      nlohmann::json opt = {{"weights", weights[k]},
                            {"evaluations", r.evaluations},
                            {"termination", to_string(r.termination)},
                            {"seed", seed}};
      if (!r.best_x.empty()) {
        opt["x"] = r.best_x;
        opt["objectives"] = r.best.objectives;
        opt["scalarised"] = objective.value(r.best);
      }
      report.details["optima"].push_back(opt);
    }
    report.termination = Termination::finished;
    report.message = o_.method + " over " + std::to_string(runs) + " of " +
                     std::to_string(weights.size()) + " weight vectors with " + inner_ + ", " +
                     std::to_string(ctx.used()) + " evaluations";
    return report;
  }

  ScalarisedOptions o_;
  std::string inner_, file_, path_;
  bool inner_uses_seed_ = true;
};

DesignerInfo info() {
  DesignerInfo i = designer_entry<ScalarisedDesigner, ScalarisedOptions>(
      "scalarised",
      "any single-objective designer on a sweep of weighted-sum or Chebyshev scalarisations of "
      "fitness.objectives, the budget split over the weights",
      {"ga", "random", "compass"});
  i.multi_objective = true;
  return i;
}

const DesignerRegistration registration{info()};

}  // namespace
}  // namespace ismc
