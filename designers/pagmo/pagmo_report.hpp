#pragma once
// What the single- and multi-objective pagmo designers report in common: the algorithm, its
// population and generations and the two seeds (result.json `details`); each adds its own.
#include <string>

#include "core/design/designer.hpp"

namespace ismc::pagmo_designers {

inline DesignReport pagmo_report(const std::string& algorithm, long population,
                                 unsigned generations, unsigned algorithm_seed,
                                 unsigned population_seed) {
  DesignReport r;
  r.details["pagmo_algorithm"] = algorithm;
  r.details["population"] = population;
  r.details["generations"] = generations;
  r.details["algorithm_seed"] = algorithm_seed;
  r.details["population_seed"] = population_seed;
  return r;
}

}  // namespace ismc::pagmo_designers
