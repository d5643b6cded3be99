// `pagmo:ALG`: pagmo2's single-objective population-based algorithms on the box
// (docs/designers.md): sga, de, sade, de1220, cmaes, xnes, pso, pso_gen, bee_colony. The objective
// is a pagmo problem with fitness -ln f (= sum (term/w)^2, capped at designers::kNegLogFitnessCap
// for a penalised point) and the box as bounds; the initial population (uniform in the box) is
// evaluated through a user-defined pagmo::bfe. Population size design.pagmo.population (20); seeds
// (algorithm and population) drawn from the run's generator; generations: as many as the budget
// covers (the run ends when the remaining budget cannot cover the next generation), or
// design.pagmo.generations. Defaults are pagmo's, except xnes.sigma0 = 0.1 (pagmo: 0.5 of the box
// width, with which, its samples clipped to the box, xNES does worse than random search at 420
// evaluations on the test functions) and force_bounds on for cmaes and xnes (samples clipped to the
// box).
//
// Batches. pagmo 2.18 asks the problem for one fitness at a time inside evolve() (only pso_gen
// takes a bfe), but every generation of these algorithms asks for `population` points (bee_colony:
// two phases of `population`), so the run is replayed: each pass runs the algorithm from its seed
// against a cache of evaluated points; the first point not in the cache opens a window (the
// generation it belongs to, request indices aligned to the population size); the unknown points of
// that window are collected, pagmo gets a placeholder for them, and the pass is abandoned when the
// window closes. The collected points are then evaluated as ONE ctx.evaluate batch (in parallel on
// the OpenMP batch evaluator) and the next pass goes one generation further. A pass that needs no
// new point is the finished run: pagmo's own evolve(gen = G), bit for bit, whatever the thread
// count, with its stopping rules (ftol, xtol) and state (bee_colony's trial counters) intact.
// For the generational algorithms (sga, de, sade, de1220, cmaes, xnes, pso_gen) the points of a
// generation do not depend on one another, so every window costs exactly its points. The
// asynchronous ones (pso, bee_colony) update their state after every point, so a point of a
// generation may depend on the value of an earlier one: by default their window is one point
// (evaluated alone, exact, no parallelism within the generation); with design.pagmo.speculative
// their windows are whole generations too, and a point computed from a placeholder may never be
// asked for by the true run: it is still evaluated and logged (and counts against the budget;
// on the paper scenario about half of pso's evaluations), details.speculative_unused says how many.
// (pso_gen is pagmo's generational PSO, batched exactly.)
// The budget: before each window, if the remaining evaluations cannot cover it, the run stops
// ("budget"). BudgetExhausted never crosses pagmo: ctx.evaluate is only called between passes;
// the only exception thrown through pagmo's evolve is the bridge's private Abandon (pagmo is
// exception-neutral C++, unlike NLopt's C core).
#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>

#include "core/design/designer_registry.hpp"
#include "designers/common/objective_values.hpp"
#include "designers/pagmo/pagmo_bridge.hpp"
#include "designers/pagmo/pagmo_report.hpp"

namespace ismc {
namespace {

using designers::kNegLogFitnessCap;

struct SgaOptions {
  double cr = 0.9, eta_c = 1.0, m = 0.02, param_m = 1.0;
  int param_s = 2;
  std::string crossover = "exponential", mutation = "polynomial", selection = "tournament";
};
template <class V>
void visit(V& v, SgaOptions& o) {
  v.field("cr", o.cr, closed(0, 1));
  v.field("eta_c", o.eta_c, closed(1, 100));
  v.field("m", o.m, closed(0, 1));
  v.field("param_m", o.param_m, closed(0, 100));
  v.field("param_s", o.param_s, closed(1, 1e6));
  v.field("crossover", o.crossover, {"exponential", "binomial", "single", "sbx"});
  v.field("mutation", o.mutation, {"polynomial", "gaussian", "uniform"});
  v.field("selection", o.selection, {"tournament", "truncated"});
}
struct DeOptions {
  double F = 0.8, CR = 0.9;
  int variant = 2;
};
template <class V>
void visit(V& v, DeOptions& o) {
  v.field("F", o.F, closed(0, 1));
  v.field("CR", o.CR, closed(0, 1));
  v.field("variant", o.variant, closed(1, 10));
}
struct SadeOptions {
  int variant = 2, variant_adptv = 1;
};
template <class V>
void visit(V& v, SadeOptions& o) {
  v.field("variant", o.variant, closed(1, 18));
  v.field("variant_adptv", o.variant_adptv, closed(1, 2));
}
struct SigmaOptions {
  double sigma0;
};
template <class V>
void visit(V& v, SigmaOptions& o) {
  v.field("sigma0", o.sigma0, Range{-1.0, 1.0, false, false});
}
struct PsoOptions {
  double omega = 0.7298, eta1 = 2.05, eta2 = 2.05, max_vel = 0.5;
  int variant = 5, neighb_type = 2, neighb_param = 4;
};
template <class V>
void visit(V& v, PsoOptions& o) {
  v.field("omega", o.omega, closed(0, 1));
  v.field("eta1", o.eta1, closed(0, 4));
  v.field("eta2", o.eta2, closed(0, 4));
  v.field("max_vel", o.max_vel, Range{0.0, 1.0, true, false});
  v.field("variant", o.variant, closed(1, 6));
  v.field("neighb_type", o.neighb_type, closed(1, 4));
  v.field("neighb_param", o.neighb_param, closed(1, 1e6));
}
struct BeeOptions {
  int limit = 20;
};
template <class V>
void visit(V& v, BeeOptions& o) {
  v.field("limit", o.limit, closed(1, 1e6));
}

struct PagmoOptions {
  int population = 20;
  int generations = 0;       // 0: as many as the budget covers
  bool speculative = false;  // pso, bee_colony: whole generations as one batch (see above)
  double ftol = 1e-6, xtol = 1e-6;
  SgaOptions sga;
  DeOptions de;
  SadeOptions sade;  // sade and de1220
  SigmaOptions cmaes{0.5};
  SigmaOptions xnes{0.1};  // pagmo's default (0.5 of the box) samples mostly on its faces
  PsoOptions pso;          // pso and pso_gen
  BeeOptions bee_colony;
};
template <class V>
void visit(V& v, PagmoOptions& o) {
  v.field("population", o.population, closed(2, 1e6));
  v.field("generations", o.generations, closed(0, 1e9));
  v.field("speculative", o.speculative);
  v.field("ftol", o.ftol, nonnegative());
  v.field("xtol", o.xtol, nonnegative());
  v.section("sga", o.sga);
  v.section("de", o.de);
  v.section("sade", o.sade);
  v.section("cmaes", o.cmaes);
  v.section("xnes", o.xnes);
  v.section("pso", o.pso);
  v.section("bee_colony", o.bee_colony);
}

pagmo_bridge::Settings settings_from(const std::string& algorithm, const PagmoOptions& o) {
  pagmo_bridge::Settings s;
  s.algorithm = algorithm;
  s.ftol = o.ftol;
  s.xtol = o.xtol;
  s.sga_cr = o.sga.cr;
  s.sga_eta_c = o.sga.eta_c;
  s.sga_m = o.sga.m;
  s.sga_param_m = o.sga.param_m;
  s.sga_param_s = static_cast<unsigned>(o.sga.param_s);
  s.sga_crossover = o.sga.crossover;
  s.sga_mutation = o.sga.mutation;
  s.sga_selection = o.sga.selection;
  s.de_F = o.de.F;
  s.de_CR = o.de.CR;
  s.de_variant = static_cast<unsigned>(o.de.variant);
  s.sade_variant = static_cast<unsigned>(o.sade.variant);
  s.sade_variant_adptv = static_cast<unsigned>(o.sade.variant_adptv);
  s.cmaes_sigma0 = o.cmaes.sigma0;
  s.xnes_sigma0 = o.xnes.sigma0;
  s.pso_omega = o.pso.omega;
  s.pso_eta1 = o.pso.eta1;
  s.pso_eta2 = o.pso.eta2;
  s.pso_max_vel = o.pso.max_vel;
  s.pso_variant = static_cast<unsigned>(o.pso.variant);
  s.pso_neighb_type = static_cast<unsigned>(o.pso.neighb_type);
  s.pso_neighb_param = static_cast<unsigned>(o.pso.neighb_param);
  s.bee_limit = static_cast<unsigned>(o.bee_colony.limit);
  return s;
}

// Answers pagmo's fitness requests from the evaluated points; collects the unknown points of one
// window (see the top of this file).
class ReplayOracle : public pagmo_bridge::Oracle {
 public:
  explicit ReplayOracle(long window) : window_(window) {}

  // collect: gather the unknown points of the first window that has some; otherwise stop at the
  // first unknown point (to see which evaluated points the run really asked for).
  void begin_pass(bool collect) {
    collect_ = collect;
    request_ = 0;
    window_start_ = -1;
    misses_.clear();
    miss_set_.clear();
    asked_.clear();
  }
  double value(const std::vector<double>& x) override {
    const long r = request_++;
    if (window_start_ >= 0 && r >= window_start_ + window_) throw pagmo_bridge::Abandon{};
    const auto it = values_.find(x);
    if (it != values_.end()) {
      asked_.insert(x);
      return it->second;
    }
    if (!collect_) throw pagmo_bridge::Abandon{};
    if (window_start_ < 0) window_start_ = r / window_ * window_;
    if (miss_set_.insert(x).second) misses_.push_back(x);
    return kNegLogFitnessCap;  // a placeholder: this pass is replayed once x is known
  }

  const std::vector<Point>& misses() const { return misses_; }
  long window_start() const { return window_start_; }
  long requests() const { return request_; }
  void store(const Point& x, double v) { values_[x] = v; }
  long known() const { return static_cast<long>(values_.size()); }
  long asked() const { return static_cast<long>(asked_.size()); }

 private:
  long window_;
  bool collect_ = true;
  long request_ = 0;
  long window_start_ = -1;
  std::map<Point, double> values_;  // every evaluated point (as pagmo asked for it)
  std::vector<Point> misses_;
  std::set<Point> miss_set_;
  std::set<Point> asked_;  // known points asked for in this pass
};

class PagmoDesigner : public Designer {
 public:
  long evaluations_per_iteration(int) const override { return o_.population; }  // a generation
  PagmoDesigner(const PagmoOptions& o, const DesignerArgs& args)
      : algorithm_(args.algorithm), o_(o), file_(args.file), path_(args.path) {
    const auto names = pagmo_bridge::algorithm_names();
    if (std::find(names.begin(), names.end(), algorithm_) == names.end()) {
      std::string list;
      for (const auto& a : names) list += (list.empty() ? "" : ", ") + a;
      throw InputError("unknown pagmo algorithm '" + algorithm_ +
                       "' in designer 'pagmo:" + algorithm_ + "'; known: " + list);
    }
  }

 private:
  DesignReport run(DesignContext& ctx) override {
    const unsigned n = static_cast<unsigned>(o_.population);
    const unsigned per_generation = pagmo_bridge::evaluations_per_generation(algorithm_, n);
    pagmo_bridge::Settings s = settings_from(algorithm_, o_);
    const long budget = ctx.remaining();
    // auto: more generations than the budget can pay for, so the run goes on until the remaining
    // budget cannot cover the next generation (a generation costs at most `per_generation`, less
    // when pagmo asks again for points already evaluated); the algorithms here use the
    // generation count only as a loop bound, so this changes nothing else
    s.generations = o_.generations > 0 ? static_cast<unsigned>(o_.generations)
                                       : static_cast<unsigned>(std::min<long>(budget, 1L << 30));
    std::uniform_int_distribution<unsigned> seeds;
    s.seed = seeds(ctx.rng());
    const unsigned population_seed = seeds(ctx.rng());

    const bool one_by_one = !pagmo_bridge::generational(algorithm_) && !o_.speculative;
    ReplayOracle oracle(one_by_one ? 1 : n);
    pagmo_bridge::PassResult pass;
    bool finished = false;
    Termination stop = Termination::budget;
    std::string stop_detail = "evaluation budget spent";
    long windows = 0;
    try {
      for (;;) {
        oracle.begin_pass(true);
        pass = run_pagmo(s, n, population_seed, ctx, oracle);
        if (oracle.misses().empty()) {
          finished = pass.finished;
          break;
        }
        const std::vector<Point>& miss = oracle.misses();
        if (ctx.used() > 0 && static_cast<long>(miss.size()) > ctx.remaining()) {
          stop = Termination::budget;
          if (ctx.remaining() > 0)
            stop_detail = "the remaining " + std::to_string(ctx.remaining()) +
                          " evaluations cannot cover the next generation (" +
                          std::to_string(miss.size()) + " points)";
          break;
        }
        std::vector<Point> points;
        for (const Point& x : miss)
          points.push_back(designers::clip_to_box(x, ctx.lower(), ctx.upper()));
        const int iteration = static_cast<int>(oracle.window_start() / n);
        const std::vector<Evaluation> ev = ctx.evaluate(points, iteration);
        for (std::size_t k = 0; k < ev.size(); ++k)
          oracle.store(miss[k], designers::capped_neg_log_fitness(ev[k]));
        ++windows;
        ctx.end_iteration(iteration);
        if (ev.size() < miss.size()) {
          stop = Termination::budget;
          break;
        }
      }
    } catch (const BudgetExhausted& b) {
      stop = b.why;
    }
    if (!finished) {  // which evaluated points did the run really ask for?
      oracle.begin_pass(false);
      run_pagmo(s, n, population_seed, ctx, oracle);
    }
    const long unused = oracle.known() - oracle.asked();
    const long planned = n + static_cast<long>(s.generations) * per_generation;

    DesignReport r =
        pagmo_designers::pagmo_report(algorithm_, n, s.generations, s.seed, population_seed);
    r.details["batches"] = windows;
    r.details["speculative_unused"] = unused;
    r.details["batch"] = one_by_one ? "point" : "generation";
    r.details["neg_log_fitness_cap"] = kNegLogFitnessCap;
    std::string what;
    if (finished) {
      r.details["pagmo_champion_f"] = pass.champion_f;
      const bool early = oracle.requests() < planned;
      r.termination = early ? Termination::converged : Termination::max_generations;
      what = early ? "stopped by its own tolerances (ftol/xtol)"
                   : "ran its " + std::to_string(s.generations) + " generations";
    } else {
      r.termination = stop;
      what = "stopped: " +
             (stop == Termination::wall_time ? std::string("wall-time budget spent") : stop_detail);
    }
    r.message = "pagmo " + algorithm_ + " (population " + std::to_string(n) + ") " + what + "; " +
                std::to_string(ctx.used()) + " evaluations in " + std::to_string(windows) +
                " batches";
    if (unused > 0) r.message += ", " + std::to_string(unused) + " of them speculative and unused";
    return r;
  }

  pagmo_bridge::PassResult run_pagmo(const pagmo_bridge::Settings& s, unsigned n, unsigned seed,
                                     const DesignContext& ctx, ReplayOracle& oracle) const {
    try {
      return pagmo_bridge::run_pass(s, n, seed, ctx.lower(), ctx.upper(), oracle);
    } catch (const std::invalid_argument& e) {
      throw InputError(file_ + ": pagmo refused the settings of '" + algorithm_ + "' (" + path_ +
                       "...): " + e.what());
    }
  }

  std::string algorithm_;
  PagmoOptions o_;
  std::string file_, path_;
};

const DesignerRegistration registration{designer_entry<PagmoDesigner, PagmoOptions>(
    "pagmo",
    "pagmo2 population-based algorithms on -ln f in the box, each generation one parallel batch",
    pagmo_bridge::algorithm_names())};

}  // namespace
}  // namespace ismc
