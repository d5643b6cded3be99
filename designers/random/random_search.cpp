// `random`: uniform random search in the bounds, the baseline every comparison needs.
// Points are drawn in batches of `batch` (one iteration each) until the budget is spent.
#include "core/design/designer_registry.hpp"

namespace ismc {
namespace {

struct RandomOptions {
  int batch = 20;
};
template <class V>
void visit(V& v, RandomOptions& o) {
  v.field("batch", o.batch, closed(1, 1e6));
}

class RandomSearch : public Designer {
 public:
  explicit RandomSearch(const RandomOptions& o) : o_(o) {}

 private:
  DesignReport run(DesignContext& ctx) override {
    for (int it = 0; ctx.remaining() > 0; ++it) {
      const long n = std::min<long>(o_.batch, ctx.remaining());
      std::vector<Point> pts(n);
      for (auto& x : pts) x = ctx.uniform_point();
      ctx.evaluate(pts, it);
      ctx.end_iteration(it);
    }
    return {Termination::budget, "evaluation budget spent"};
  }
  RandomOptions o_;
};

const DesignerRegistration registration{designer_entry<RandomSearch, RandomOptions>(
    "random", "uniform random search in the bounds (baseline)")};

}  // namespace
}  // namespace ismc
