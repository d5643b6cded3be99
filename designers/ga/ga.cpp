// `ga`: the paper's genetic algorithm, MATLAB R2010 `ga` with the paper's settings
// (docs/designers.md#ga):
// population 20, 20 generations, 2 elites, crossover fraction 0.8, rank scaling, stochastic
// uniform selection, scattered crossover, uniform mutation at rate 0.01, uniform initial
// population in the bounds; the whole population is evaluated every generation (20 + 20 x 20 =
// 420 evaluations). Stops at the generation limit or when the best fitness has changed by less
// than function_tolerance (relative) over stall_generations generations.
//
// `cache: true` (off by default, as in MATLAB) evaluates a design the GA has already evaluated
// only once: elites and the many mutation children that uniform mutation at rate 0.01 leaves
// unchanged are taken from the cache, so the budget buys distinct designs only. A control for
// how much of MATLAB's budget is re-evaluation; raise `generations` with it, or it stops at the
// generation limit with budget left.
#include <algorithm>
#include <cmath>
#include <map>

#include "core/design/designer_registry.hpp"
#include "core/util/messages.hpp"
#include "designers/ga/ga_operators.hpp"

namespace ismc {
namespace {

enum class Scaling { rank, proportional, top };
enum class Selection { stochastic_uniform, roulette, tournament };
enum class Crossover { scattered, single_point, two_point, intermediate, arithmetic };
enum class Mutation { uniform, gaussian, adaptive_feasible };
const Choices<Scaling> kScaling{
    {Scaling::rank, "rank"}, {Scaling::proportional, "proportional"}, {Scaling::top, "top"}};
const Choices<Selection> kSelection{{Selection::stochastic_uniform, "stochastic_uniform"},
                                    {Selection::roulette, "roulette"},
                                    {Selection::tournament, "tournament"}};
const Choices<Crossover> kCrossover{{Crossover::scattered, "scattered"},
                                    {Crossover::single_point, "single_point"},
                                    {Crossover::two_point, "two_point"},
                                    {Crossover::intermediate, "intermediate"},
                                    {Crossover::arithmetic, "arithmetic"}};
const Choices<Mutation> kMutation{{Mutation::uniform, "uniform"},
                                  {Mutation::gaussian, "gaussian"},
                                  {Mutation::adaptive_feasible, "adaptive_feasible"}};

struct GaOptions {
  int population = 20;
  int generations = 20;
  int elite = 2;
  double crossover_fraction = 0.8;
  Scaling scaling = Scaling::rank;
  double top_fraction = 0.4;
  Selection selection = Selection::stochastic_uniform;
  int tournament_size = 4;
  Crossover crossover = Crossover::scattered;
  double intermediate_ratio = 1.0;
  Mutation mutation = Mutation::uniform;
  double mutation_rate = 0.01;
  double gaussian_scale = 1.0;
  double gaussian_shrink = 1.0;
  double adaptive_step = 0.1;
  int stall_generations = 50;
  double function_tolerance = 1e-6;
  bool cache = false;
};

template <class V>
void visit(V& v, GaOptions& o) {
  v.field("population", o.population, closed(2, 1e6));
  v.field("generations", o.generations, closed(0, 1e6));
  v.field("elite", o.elite, closed(0, 1e6));
  v.field("crossover_fraction", o.crossover_fraction, closed(0, 1));
  v.field("scaling", o.scaling, kScaling);
  v.field("top_fraction", o.top_fraction, Range{0.0, 1.0, true, false});
  v.field("selection", o.selection, kSelection);
  v.field("tournament_size", o.tournament_size, closed(1, 1e6));
  v.field("crossover", o.crossover, kCrossover);
  v.field("intermediate_ratio", o.intermediate_ratio, closed(0, 2));
  v.field("mutation", o.mutation, kMutation);
  v.field("mutation_rate", o.mutation_rate, closed(0, 1));
  v.field("gaussian_scale", o.gaussian_scale, nonnegative());
  v.field("gaussian_shrink", o.gaussian_shrink, closed(0, 1));
  v.field("adaptive_step", o.adaptive_step, positive());
  v.field("stall_generations", o.stall_generations, closed(1, 1e6));
  v.field("function_tolerance", o.function_tolerance, nonnegative());
  v.field("cache", o.cache);
}

class GeneticAlgorithm : public Designer {
 public:
  GeneticAlgorithm(const GaOptions& o, const DesignerArgs& args) : o_(o) {
    if (o.elite > o.population)
      throw InputError(
          bad_value(args.file, args.path + "elite", std::to_string(o.elite),
                    "an integer <= population (" + std::to_string(o.population) + ")"));
  }
  long evaluations_per_iteration(int) const override { return o_.population; }  // a generation

 private:
  DesignReport run(DesignContext& ctx) override {
    const auto& lo = ctx.lower();
    const auto& hi = ctx.upper();
    const int n = o_.population;
    Rng& rng = ctx.rng();

    // initial population: uniform in the bounds
    std::vector<Point> pop(n);
    for (auto& x : pop) x = ctx.uniform_point();
    std::vector<double> fit = evaluate(ctx, pop, 0);
    ctx.end_iteration(0);
    // the budget ended mid-population: `finished` with no message, as the GA has always said
    if (static_cast<int>(fit.size()) < n) return {};

    const ga::GenerationPlan plan = ga::plan_generation(n, o_.elite, o_.crossover_fraction);
    std::vector<double> best_history{*std::max_element(fit.begin(), fit.end())};
    double step = o_.adaptive_step;
    for (int g = 1; g <= o_.generations; ++g) {
      // scaling, selection, shuffled parents (MATLAB stepGA)
      const std::vector<double> e = scale(fit, plan.parents());
      std::vector<int> parents = select(e, plan.parents(), rng);
      std::shuffle(parents.begin(), parents.end(), rng);

      std::vector<Point> next;
      for (int i : ga::fittest(fit, plan.elite)) next.push_back(pop[i]);
      for (int k = 0; k < plan.crossover; ++k)
        next.push_back(cross(pop[parents[2 * k]], pop[parents[2 * k + 1]], rng));
      for (int k = 0; k < plan.mutation; ++k)
        next.push_back(mutate(pop[parents[2 * plan.crossover + k]], g, step, lo, hi, rng));

      const std::vector<double> next_fit = evaluate(ctx, next, g);
      if (static_cast<int>(next_fit.size()) < n) return {};
      const double prev_best = best_history.back();
      pop = std::move(next);
      fit = next_fit;
      best_history.push_back(*std::max_element(fit.begin(), fit.end()));
      // adaptive-feasible step: grow after an improvement, shrink otherwise
      step = best_history.back() > prev_best ? std::min(1.0, 2.0 * step) : 0.5 * step;
      ctx.end_iteration(g);
      if (g >= o_.stall_generations) {
        const double now = best_history.back();
        const double then = best_history[best_history.size() - 1 - o_.stall_generations];
        if (std::abs(now - then) / std::max(1.0, std::abs(now)) <= o_.function_tolerance) {
          return {Termination::stalled,
                  "best fitness changed by less than function_tolerance over " +
                      std::to_string(o_.stall_generations) + " generations"};
        }
      }
    }
    return {Termination::max_generations,
            "generation limit " + std::to_string(o_.generations) + " reached"};
  }

  // Fitness of a population; shorter than the population if the budget ended inside it. With the
  // cache, only designs not evaluated before (and each once) reach the evaluator.
  std::vector<double> evaluate(DesignContext& ctx, const std::vector<Point>& pop, int g) {
    std::vector<double> f;
    if (!o_.cache) {
      for (const auto& e : ctx.evaluate(pop, g)) f.push_back(e.fitness);
      return f;
    }
    std::vector<Point> fresh;
    for (const Point& x : pop)
      if (!cache_.count(x) && std::find(fresh.begin(), fresh.end(), x) == fresh.end())
        fresh.push_back(x);
    const std::vector<Evaluation> ev = ctx.evaluate(fresh, g);
    for (std::size_t i = 0; i < ev.size(); ++i) cache_[fresh[i]] = ev[i].fitness;
    for (const Point& x : pop) {
      const auto it = cache_.find(x);
      if (it == cache_.end()) break;  // the budget ended before this design
      f.push_back(it->second);
    }
    return f;
  }
  std::vector<double> scale(const std::vector<double>& fit, int n_parents) const {
    switch (o_.scaling) {
      case Scaling::proportional:
        return ga::scale_proportional(fit, n_parents);
      case Scaling::top:
        return ga::scale_top(fit, n_parents, o_.top_fraction);
      case Scaling::rank:
        break;
    }
    return ga::scale_rank(fit, n_parents);
  }
  std::vector<int> select(const std::vector<double>& e, int n, Rng& rng) const {
    switch (o_.selection) {
      case Selection::roulette:
        return ga::select_roulette(e, n, rng);
      case Selection::tournament:
        return ga::select_tournament(e, n, o_.tournament_size, rng);
      case Selection::stochastic_uniform:
        break;
    }
    return ga::select_stochastic_uniform(e, n, rng);
  }
  Point cross(const Point& a, const Point& b, Rng& rng) const {
    switch (o_.crossover) {
      case Crossover::single_point:
        return ga::crossover_single_point(a, b, rng);
      case Crossover::two_point:
        return ga::crossover_two_point(a, b, rng);
      case Crossover::intermediate:
        return ga::crossover_intermediate(a, b, o_.intermediate_ratio, rng);
      case Crossover::arithmetic:
        return ga::crossover_arithmetic(a, b, rng);
      case Crossover::scattered:
        break;
    }
    return ga::crossover_scattered(a, b, rng);
  }
  Point mutate(const Point& x, int g, double step, const std::vector<double>& lo,
               const std::vector<double>& hi, Rng& rng) const {
    switch (o_.mutation) {
      case Mutation::gaussian:
        return ga::mutate_gaussian(x, o_.gaussian_scale, o_.gaussian_shrink, g, o_.generations, lo,
                                   hi, rng);
      case Mutation::adaptive_feasible:
        return ga::mutate_adaptive_feasible(x, step, lo, hi, rng);
      case Mutation::uniform:
        break;
    }
    return ga::mutate_uniform(x, o_.mutation_rate, lo, hi, rng);
  }

  GaOptions o_;
  std::map<Point, double> cache_;  // design -> fitness, with `cache`
};

const DesignerRegistration registration{designer_entry<GeneticAlgorithm, GaOptions>(
    "ga",
    "genetic algorithm as MATLAB R2010 ga with the paper's settings (20 x 20, 420 evaluations)")};

}  // namespace
}  // namespace ismc
