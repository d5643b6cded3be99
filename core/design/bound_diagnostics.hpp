#pragma once
// Where a design ends relative to its box: which variables sit on a bound, and whether that bound
// binds (a one-sided finite-difference step inward lowers the fitness). A design decided by the
// box rather than by the fitness shows up here as most variables on a bound, each binding.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/design/evaluation.hpp"

namespace ismc {

struct ActiveBound {
  int index = 0;  // 0-based variable index
  std::string name;
  std::string side;  // "lower" or "upper"
  double value = 0, bound = 0;
  bool probed = false;        // the inward step was evaluated
  bool binds = false;         // f(inward step) < f(design)
  double inward_fitness = 0;  // f at the inward step (if probed)
};

// on a bound: within this fraction of the box width of it
inline constexpr double kBoundTolerance = 1e-3;

struct BoundDiagnostics {
  double tolerance = kBoundTolerance;  // on a bound: within tolerance x box width of it
  double step = 1e-2;                  // inward step, fraction of the box width
  std::vector<ActiveBound> active;
  long evaluations = 0;  // extra evaluations spent on the inward steps
};

// The variables of x within tolerance x width of a bound (no evaluation).
BoundDiagnostics find_active_bounds(const std::vector<double>& x, const std::vector<double>& lower,
                                    const std::vector<double>& upper, double tolerance = 1e-3);
// The same, and if `probe`, one inward step per active variable (a batch through the objective;
// these evaluations are outside any designer's budget) compared with the design's fitness f_x.
BoundDiagnostics diagnose_bounds(const Objective& objective, const Point& x, double f_x, bool probe,
                                 double tolerance = 1e-3, double step = 1e-2);

nlohmann::json to_json(const BoundDiagnostics& d);
// The one-line warning for `ismc design` when more than half the variables end on a bound;
// empty otherwise.
std::string bound_warning(const BoundDiagnostics& d, int dimension);

}  // namespace ismc
