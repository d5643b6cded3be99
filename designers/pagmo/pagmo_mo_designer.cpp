// `pagmo_mo:ALG`: pagmo2's multi-objective algorithms on a problem's fitness.objectives
// (docs/multi_objective.md#designers): nsga2, moead (MOEA/D-DE), nspso and maco (MHACO). pagmo
// minimises each objective divided by its hypervolume reference value (so the objectives are on
// one scale for MOEA/D's decomposition and MHACO's hypervolume; NSGA-II's and NSPSO's ranking
// and crowding do not depend on it), capped at kNegLogFitnessCap; a penalised point gets the cap
// in every objective. Population design.pagmo_mo.population (20); seeds (algorithm and
// population) drawn from the run's generator.
//
// Batches. nsga2, nspso and maco take a batch fitness evaluator: the initial population and
// every generation reach the oracle as one batch, evaluated right there as one ctx.evaluate
// (parallel on the OpenMP batch evaluator, spread over MPI ranks): one pass of pagmo's own
// evolve, no replay. moead updates its population after every new point, so it asks for one
// point at a time, each evaluated alone. Generations: as many as the budget covers (a batched
// algorithm stops before a generation the remaining budget cannot cover), or
// design.pagmo_mo.generations. The oracle turns BudgetExhausted (budget, wall time, a stop
// request) into the bridge's private Abandon, which never leaves the bridge, and the designer
// reports it after the pass.
#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "core/design/designer_registry.hpp"
#include "core/util/messages.hpp"
#include "designers/common/objective_values.hpp"
#include "designers/pagmo/pagmo_mo_bridge.hpp"
#include "designers/pagmo/pagmo_report.hpp"

namespace ismc {
namespace {

using designers::kNegLogFitnessCap;

struct Nsga2Options {
  double cr = 0.95, eta_c = 10., m = 0.01, eta_m = 50.;
};
template <class V>
void visit(V& v, Nsga2Options& o) {
  v.field("cr", o.cr, Range{0.0, 1.0, false, true});
  v.field("eta_c", o.eta_c, Range{1.0, 100.0, false, true});
  v.field("m", o.m, closed(0, 1));
  v.field("eta_m", o.eta_m, Range{1.0, 100.0, false, true});
}
struct MoeadOptions {
  std::string weight_generation = "grid", decomposition = "tchebycheff";
  int neighbours = 0;  // 0: min(20, population - 1) (pagmo: 20, at most population - 1)
  double CR = 1.0, F = 0.5, eta_m = 20., realb = 0.9;
  int limit = 2;
  bool preserve_diversity = true;
};
template <class V>
void visit(V& v, MoeadOptions& o) {
  v.field("weight_generation", o.weight_generation, {"grid", "low discrepancy", "random"});
  v.field("decomposition", o.decomposition, {"tchebycheff", "weighted", "bi"});
  v.field("neighbours", o.neighbours, closed(0, 1e6));
  v.field("CR", o.CR, closed(0, 1));
  v.field("F", o.F, closed(0, 1));
  v.field("eta_m", o.eta_m, nonnegative());
  v.field("realb", o.realb, closed(0, 1));
  v.field("limit", o.limit, closed(0, 1e6));
  v.field("preserve_diversity", o.preserve_diversity);
}
struct NspsoOptions {
  double omega = 0.6, c1 = 2.0, c2 = 2.0, chi = 1.0, v_coeff = 0.5;
  int leader_selection_range = 60;
  std::string diversity_mechanism = "crowding distance";
};
template <class V>
void visit(V& v, NspsoOptions& o) {
  v.field("omega", o.omega, closed(0, 1));
  v.field("c1", o.c1, positive());
  v.field("c2", o.c2, positive());
  v.field("chi", o.chi, positive());
  v.field("v_coeff", o.v_coeff, Range{0.0, 1.0, true, false});
  v.field("leader_selection_range", o.leader_selection_range, closed(1, 100));
  v.field("diversity_mechanism", o.diversity_mechanism,
          {"crowding distance", "niche count", "max min"});
}
struct MacoOptions {
  int ker = 0;  // solution archive size; 0: the population size (pagmo's 63 needs >= 63)
  double q = 1.0;
  int threshold = 1, n_gen_mark = 7, evalstop = 100000;
  double focus = 0.;
};
template <class V>
void visit(V& v, MacoOptions& o) {
  v.field("ker", o.ker, closed(0, 1e6));
  v.field("q", o.q, nonnegative());
  v.field("threshold", o.threshold, closed(1, 1e9));
  v.field("n_gen_mark", o.n_gen_mark, closed(1, 1e9));
  v.field("evalstop", o.evalstop, closed(1, 1e9));
  v.field("focus", o.focus, nonnegative());
}

struct PagmoMoOptions {
  int population = 20;
  int generations = 0;  // 0: as many as the budget covers
  Nsga2Options nsga2;
  MoeadOptions moead;
  NspsoOptions nspso;
  MacoOptions maco;
};
template <class V>
void visit(V& v, PagmoMoOptions& o) {
  v.field("population", o.population, closed(2, 1e6));
  v.field("generations", o.generations, closed(0, 1e9));
  v.section("nsga2", o.nsga2);
  v.section("moead", o.moead);
  v.section("nspso", o.nspso);
  v.section("maco", o.maco);
}

pagmo_bridge::MoSettings settings_from(const std::string& algorithm, const PagmoMoOptions& o) {
  pagmo_bridge::MoSettings s;
  s.algorithm = algorithm;
  s.nsga2_cr = o.nsga2.cr;
  s.nsga2_eta_c = o.nsga2.eta_c;
  s.nsga2_m = o.nsga2.m;
  s.nsga2_eta_m = o.nsga2.eta_m;
  s.moead_weight_generation = o.moead.weight_generation;
  s.moead_decomposition = o.moead.decomposition;
  s.moead_neighbours = static_cast<unsigned>(
      o.moead.neighbours > 0 ? o.moead.neighbours : std::min(20, o.population - 1));
  s.moead_CR = o.moead.CR;
  s.moead_F = o.moead.F;
  s.moead_eta_m = o.moead.eta_m;
  s.moead_realb = o.moead.realb;
  s.moead_limit = static_cast<unsigned>(o.moead.limit);
  s.moead_preserve_diversity = o.moead.preserve_diversity;
  s.nspso_omega = o.nspso.omega;
  s.nspso_c1 = o.nspso.c1;
  s.nspso_c2 = o.nspso.c2;
  s.nspso_chi = o.nspso.chi;
  s.nspso_v_coeff = o.nspso.v_coeff;
  s.nspso_leader_selection_range = static_cast<unsigned>(o.nspso.leader_selection_range);
  s.nspso_diversity_mechanism = o.nspso.diversity_mechanism;
  s.maco_ker = static_cast<unsigned>(o.maco.ker > 0 ? o.maco.ker : o.population);
  s.maco_q = o.maco.q;
  s.maco_threshold = static_cast<unsigned>(o.maco.threshold);
  s.maco_n_gen_mark = static_cast<unsigned>(o.maco.n_gen_mark);
  s.maco_evalstop = static_cast<unsigned>(o.maco.evalstop);
  s.maco_focus = o.maco.focus;
  return s;
}

// Each objective over its reference value, capped; the cap for every objective of a penalised
// point (or a non-finite value).
std::vector<double> scaled_objectives(const Evaluation& e, const std::vector<double>& reference) {
  std::vector<double> out(reference.size(), kNegLogFitnessCap);
  if (!e.ok() || e.objectives.size() != reference.size()) return out;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const double v = e.objectives[i] / reference[i];
    if (std::isfinite(v)) out[i] = std::min(v, kNegLogFitnessCap);
  }
  return out;
}

// Evaluates pagmo's requests through the design context as they come.
class ContextOracle : public pagmo_bridge::VectorOracle {
 public:
  ContextOracle(DesignContext& ctx, unsigned population) : ctx_(ctx), population_(population) {}
  std::vector<std::vector<double>> values(const std::vector<std::vector<double>>& xs) override {
    if (spent_ || (ctx_.used() > 0 && static_cast<long>(xs.size()) > ctx_.remaining())) {
      if (!spent_ && ctx_.remaining() > 0)
        detail_ = "the remaining " + std::to_string(ctx_.remaining()) +
                  " evaluations cannot cover the next generation (" + std::to_string(xs.size()) +
                  " points)";
      throw pagmo_bridge::Abandon{};
    }
    std::vector<Point> points;
    for (const auto& x : xs)
      points.push_back(designers::clip_to_box(x, ctx_.lower(), ctx_.upper()));
    const int iteration = static_cast<int>(requests_ / population_);
    std::vector<Evaluation> ev;
    try {
      ev = ctx_.evaluate(points, iteration);
    } catch (const BudgetExhausted& b) {
      stop_ = b;
      throw pagmo_bridge::Abandon{};
    }
    requests_ += static_cast<long>(xs.size());
    ++batches_;
    ctx_.end_iteration(iteration);
    std::vector<std::vector<double>> out;
    const auto& reference = ctx_.objective().reference_point();
    for (const auto& e : ev) out.push_back(scaled_objectives(e, reference));
    // a first batch larger than the whole budget: pagmo gets the cap for the points left out,
    // and the next request ends the run
    while (out.size() < xs.size()) {
      out.emplace_back(reference.size(), kNegLogFitnessCap);
      spent_ = true;
    }
    return out;
  }
  const std::optional<BudgetExhausted>& stop() const { return stop_; }
  const std::string& detail() const { return detail_; }
  long batches() const { return batches_; }
  long requests() const { return requests_; }

 private:
  DesignContext& ctx_;
  unsigned population_;
  long requests_ = 0, batches_ = 0;
  bool spent_ = false;
  std::optional<BudgetExhausted> stop_;
  std::string detail_ = "evaluation budget spent";
};

class PagmoMoDesigner : public Designer {
 public:
  PagmoMoDesigner(const PagmoMoOptions& o, const DesignerArgs& args)
      : algorithm_(args.algorithm), o_(o), file_(args.file), path_(args.path) {
    const auto names = pagmo_bridge::mo_algorithm_names();
    if (std::find(names.begin(), names.end(), algorithm_) == names.end()) {
      std::string list;
      for (const auto& a : names) list += (list.empty() ? "" : ", ") + a;
      throw InputError("unknown pagmo multi-objective algorithm '" + algorithm_ +
                       "' in designer 'pagmo_mo:" + algorithm_ + "'; known: " + list);
    }
    // pagmo's own checks of the population, made here so that none fails after evaluations
    const auto refuse = [&](const std::string& key, const std::string& value,
                            const std::string& allowed) {
      throw InputError(bad_value(file_, path_ + key, value, allowed));
    };
    if (algorithm_ == "nsga2" && (o_.population < 8 || o_.population % 4 != 0))
      refuse("population", std::to_string(o_.population),
             "a multiple of 4, at least 8, for nsga2 (pagmo)");
    if (algorithm_ == "maco" && o_.maco.ker > o_.population)
      refuse("maco.ker", std::to_string(o_.maco.ker),
             "at most the population (" + std::to_string(o_.population) + ")");
    if (algorithm_ == "moead" && (o_.moead.neighbours == 1 || o_.moead.neighbours >= o_.population))
      refuse("moead.neighbours", std::to_string(o_.moead.neighbours),
             "0 (min(20, population - 1)) or 2 to population - 1 (" +
                 std::to_string(o_.population - 1) + ")");
  }

 private:
  // A single-objective problem; for moead also a population pagmo cannot decompose into weight
  // vectors for these objectives, which it would refuse only after evaluating the population.
  std::string explain_unsupported(const Objective& objective) const override {
    const std::size_t m = objective.objective_names().size();
    const std::string designer = "designer 'pagmo_mo:" + algorithm_ + "'";
    if (m < 2)
      return designer + " is multi-objective and the problem has " + std::to_string(m) +
             " objectives; allowed: a problem with fitness.objectives (at least 2), or a "
             "single-objective designer";
    if (algorithm_ != "moead") return "";
    const long n = o_.population, objectives = static_cast<long>(m);
    const std::string population = std::to_string(n), key = path_ + "population";
    if (n < objectives)
      return bad_value(file_, key, population,
                       "at least the number of objectives (" + std::to_string(m) + ")",
                       designer +
                           " gives each individual its own weight vector, the corners of "
                           "the simplex first");
    if (o_.moead.weight_generation != "grid" || m == 2) return "";
    // pagmo's grid: C(H + m - 1, m - 1) weight vectors of components k / H, for some H >= 1
    const auto grid = [&](long h) {
      long c = 1;
      for (long i = 1; i < objectives; ++i) c = c * (h + i) / i;
      return c;
    };
    long h = 1;
    while (grid(h) < n) ++h;
    if (grid(h) == n) return "";
    return bad_value(file_, key, population,
                     std::to_string(grid(h - 1)) + " or " + std::to_string(grid(h)) +
                         " (the grid sizes nearest it), or " + path_ +
                         "moead.weight_generation 'low discrepancy' or 'random'",
                     designer +
                         " with weight_generation 'grid' needs a population that fills a "
                         "uniform grid of weight vectors for " +
                         std::to_string(m) + " objectives");
  }

  DesignReport run(DesignContext& ctx) override {
    const auto& objectives = ctx.objective().objective_names();
    const unsigned n = static_cast<unsigned>(o_.population);
    pagmo_bridge::MoSettings s = settings_from(algorithm_, o_);
    s.generations = o_.generations > 0
                        ? static_cast<unsigned>(o_.generations)
                        : static_cast<unsigned>(std::min<long>(ctx.remaining(), 1L << 30));
    std::uniform_int_distribution<unsigned> seeds;
    s.seed = seeds(ctx.rng());
    const unsigned population_seed = seeds(ctx.rng());
    ContextOracle oracle(ctx, n);
    bool finished = false;
    try {
      finished = pagmo_bridge::run_mo_pass(s, n, population_seed, ctx.lower(), ctx.upper(),
                                           static_cast<unsigned>(objectives.size()), oracle);
    } catch (const std::invalid_argument& e) {
      throw InputError(file_ + ": pagmo refused the settings of '" + algorithm_ + "' (" + path_ +
                       "...): " + e.what());
    }
    DesignReport r =
        pagmo_designers::pagmo_report(algorithm_, n, s.generations, s.seed, population_seed);
    r.details["batches"] = oracle.batches();
    r.details["batch"] = pagmo_bridge::mo_batched(algorithm_) ? "generation" : "point";
    r.details["objective_cap"] = kNegLogFitnessCap;
    const std::string head = "pagmo " + algorithm_ + " (population " + std::to_string(n) + ") ";
    const std::string tail = "; " + std::to_string(ctx.used()) + " evaluations in " +
                             std::to_string(oracle.batches()) + " batches";
    if (oracle.stop()) {  // budget, wall time or interrupted
      r.termination = oracle.stop()->why;
      r.message = head + "stopped" + tail;
      return r;
    }
    if (finished) {
      const bool early = oracle.requests() < static_cast<long>(n) * (s.generations + 1);
      r.termination = early ? Termination::converged : Termination::max_generations;
      r.message = head +
                  (early ? "stopped by its own rule (maco: evalstop)"
                         : "ran its " + std::to_string(s.generations) + " generations") +
                  tail;
    } else {
      r.termination = Termination::budget;
      r.message = head + "stopped: " + oracle.detail() + tail;
    }
    return r;
  }

  std::string algorithm_;
  PagmoMoOptions o_;
  std::string file_, path_;
};

DesignerInfo info() {
  DesignerInfo i = designer_entry<PagmoMoDesigner, PagmoMoOptions>(
      "pagmo_mo",
      "pagmo2 multi-objective algorithms on fitness.objectives, each generation one parallel batch",
      pagmo_bridge::mo_algorithm_names());
  i.multi_objective = true;
  return i;
}

const DesignerRegistration registration{info()};

}  // namespace
}  // namespace ismc
