#pragma once
// What the library-backed designers minimise, from one Evaluation
// (docs/designers.md#objective-values):
// - minimisers: -ln f = sum (term/w)^2, computed from the residuals so that it stays exact (and
//   informative) where f itself underflows to 0 (-ln f > 745, common far from the reference
//   gains), and capped at kNegLogFitnessCap = 1e10. A penalised point (f = 0 with a reason:
//   failed run, |s(0)| limit, out of bounds; -ln f = inf) gets the cap: a large finite number the
//   libraries can handle (1e300 would overflow the quadratic models of BOBYQA/COBYLA and the
//   finite differences).
// - least squares: the residuals term/w; a penalised point's residuals are not meaningful, so each
//   becomes sqrt(kNegLogFitnessCap / m) (sum of squares = the cap, as for the minimisers).
#include <string>
#include <vector>

#include "core/design/designer.hpp"

namespace ismc::designers {

constexpr double kNegLogFitnessCap = 1e10;

// min(-ln f, kNegLogFitnessCap), -ln f = sum of squared residuals (or -ln of the fitness if the
// evaluation has no residuals); the cap for a penalised point or a non-finite value.
double capped_neg_log_fitness(const Evaluation& e);

// m residuals term/w; for a penalised point (a reason, f = 0), or residuals that are missing or not
// finite, m values sqrt(kNegLogFitnessCap / m).
std::vector<double> bounded_residuals(const Evaluation& e, int m);

// The start point of a local method: the box centre if `start` is empty, else `start`, which must
// have one value per design variable inside the bounds (InputError naming the scenario `file` and
// the `key`, e.g. design.nlopt.start, otherwise).
Point start_point(const DesignContext& ctx, const std::vector<double>& start,
                  const std::string& file, const std::string& key);

// The same with `random_start`: a point drawn uniformly from the box by the run's seed (so each
// seed is an independent run, as COCO's instances), which `start` must then leave empty.
Point start_point(DesignContext& ctx, const std::vector<double>& start, bool random_start,
                  const std::string& file, const std::string& key);

// x clipped into the box (a guard against a library stepping an ulp outside its bounds).
Point clip_to_box(const Point& x, const std::vector<double>& lo, const std::vector<double>& hi);

}  // namespace ismc::designers
