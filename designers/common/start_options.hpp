#pragma once
// The start of a local designer, one option block shared by the families that have it (ceres,
// ipopt, nlopt): `start`, a point of the box (empty: its centre), and `random_start`, a point drawn
// from the box by the run's seed instead. A family's visit() lists the block with visit_start()
// where its two keys go, so the keys and their order in the resolved options are the family's.
#include <string>
#include <vector>

#include "core/design/designer.hpp"
#include "core/util/schema.hpp"
#include "designers/common/objective_values.hpp"

namespace ismc::designers {

struct StartOptions {
  std::vector<double> start;  // start point (empty: the box centre)
  bool random_start = false;  // draw the start point from the box by the seed

  // a local method's result depends on the seed only through a drawn start
  bool uses_seed() const { return random_start; }
  // the start point; `path` is the family's option prefix (design.nlopt.), for messages
  Point point(DesignContext& ctx, const std::string& file, const std::string& path) const {
    return start_point(ctx, start, random_start, file, path + "start");
  }
};

template <class V>
void visit_start(V& v, StartOptions& o) {
  v.vector_field("start", o.start, -1, any_finite());
  v.field("random_start", o.random_start);
}

}  // namespace ismc::designers
