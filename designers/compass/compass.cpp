// `compass`: compass (coordinate pattern) search, the worked example of designers/README.md.
// From the box centre (or a point drawn by the seed, random_start), try +-step along every axis as
// one parallel batch; move to the best neighbour if it improves the fitness, otherwise halve the
// step. Stops when the step (relative to the box) falls below `min_step` or the budget is spent.
#include "core/design/designer_registry.hpp"

namespace ismc {
namespace {

struct CompassOptions {
  double initial_step = 0.25;  // fraction of each variable's range
  double min_step = 1e-6;
  bool random_start = false;  // start at a point drawn from the box by the seed, not the centre
};
template <class V>
void visit(V& v, CompassOptions& o) {
  v.field("initial_step", o.initial_step, Range{0.0, 1.0, true, false});
  v.field("min_step", o.min_step, positive());
  v.field("random_start", o.random_start);
}

class CompassSearch : public Designer {
 public:
  explicit CompassSearch(const CompassOptions& o) : o_(o) {}
  // deterministic from its start point, which the seed draws only with random_start
  bool uses_seed() const override { return o_.random_start; }

 private:
  DesignReport run(DesignContext& ctx) override {
    const int d = ctx.dimension();
    Point x(d);
    for (int i = 0; i < d; ++i) x[i] = 0.5 * (ctx.lower()[i] + ctx.upper()[i]);
    if (o_.random_start) x = ctx.uniform_point();
    double fx = ctx.evaluate_one(x, 0).fitness;
    double step = o_.initial_step;
    for (int it = 1; step >= o_.min_step; ++it) {
      // the 2d neighbours, clipped to the box
      std::vector<Point> trial;
      for (int i = 0; i < d; ++i)
        for (double sign : {1.0, -1.0}) {
          Point y = x;
          const double range = ctx.upper()[i] - ctx.lower()[i];
          y[i] = std::min(ctx.upper()[i], std::max(ctx.lower()[i], y[i] + sign * step * range));
          trial.push_back(y);
        }
      const std::vector<Evaluation> ev = ctx.evaluate(trial, it);
      std::size_t best = 0;
      for (std::size_t k = 1; k < ev.size(); ++k)
        if (ev[k].fitness > ev[best].fitness) best = k;
      if (ev[best].fitness > fx) {
        x = trial[best];
        fx = ev[best].fitness;
      } else {
        step *= 0.5;
      }
      ctx.end_iteration(it);
    }
    return {Termination::converged, "step below min_step"};
  }
  CompassOptions o_;
};

const DesignerRegistration registration{designer_entry<CompassSearch, CompassOptions>(
    "compass", "compass search (coordinate pattern search), the plugin example")};

}  // namespace
}  // namespace ismc
