// `es`: a (1+lambda) evolution strategy with the 1/5th success rule, as an out-of-tree plugin.
// Each generation samples `lambda` Gaussian offspring around the parent (one parallel batch),
// keeps the best if it improves on the parent, and widens the step after a successful
// generation and narrows it otherwise (Rechenberg's rule). Points are clipped to the box.
#include <algorithm>
#include <random>

#include "core/design/designer_registry.hpp"
#include "core/design/plugin_abi.hpp"

namespace es_plugin {

struct EsOptions {
  int lambda = 8;             // offspring per generation
  double initial_step = 0.2;  // standard deviation, fraction of each variable's range
};
template <class V>
void visit(V& v, EsOptions& o) {
  v.field("lambda", o.lambda, ismc::closed(1, 1000));
  v.field("initial_step", o.initial_step, ismc::Range{0.0, 1.0, true, false});
}

class OnePlusLambda : public ismc::Designer {
 public:
  explicit OnePlusLambda(const EsOptions& o) : o_(o) {}

 private:
  ismc::DesignReport run(ismc::DesignContext& ctx) override {
    const int d = ctx.dimension();
    std::normal_distribution<double> n01(0.0, 1.0);
    // a seeded start point, so every seed is an independent run
    ismc::Point parent = ctx.uniform_point();
    double f_parent = ctx.evaluate_one(parent, 0).fitness;
    double step = o_.initial_step;
    for (int g = 1; ctx.remaining() > 0; ++g) {
      std::vector<ismc::Point> children(o_.lambda, parent);
      for (auto& c : children)
        for (int i = 0; i < d; ++i) {
          const double range = ctx.upper()[i] - ctx.lower()[i];
          c[i] = std::clamp(c[i] + step * range * n01(ctx.rng()), ctx.lower()[i], ctx.upper()[i]);
        }
      const std::vector<ismc::Evaluation> ev = ctx.evaluate(children, g);
      std::size_t best = 0;
      for (std::size_t k = 1; k < ev.size(); ++k)
        if (ev[k].fitness > ev[best].fitness) best = k;
      const bool success = ev[best].fitness > f_parent;
      if (success) {
        parent = children[best];
        f_parent = ev[best].fitness;
      }
      step = std::clamp(step * (success ? 1.5 : 0.82), 1e-6, 0.5);
      ctx.end_iteration(g);
    }
    return {ismc::Termination::budget, "evaluation budget spent"};
  }
  EsOptions o_;
};

}  // namespace es_plugin

// The plugin's one entry point: the host passes its registry. The macro also exports the plugin
// ABI this plugin is built against, which the host checks before calling it.
ISMC_DESIGNER_PLUGIN(registry) {
  registry.add(ismc::designer_entry<es_plugin::OnePlusLambda, es_plugin::EsOptions>(
      "es", "(1+lambda) evolution strategy with the 1/5th success rule (example plugin)"));
}
