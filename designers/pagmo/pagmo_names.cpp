// The pagmo family's algorithm names and schedules (pagmo_bridge.hpp, pagmo_mo_bridge.hpp): plain
// data, in the family's library, so that listing and checking pagmo designers does not load pagmo
// (pagmo_loader.cpp loads it when a pass first runs).
#include "designers/pagmo/pagmo_mo_bridge.hpp"

namespace ismc::pagmo_bridge {

std::vector<std::string> algorithm_names() {
  return {"sga", "de", "sade", "de1220", "cmaes", "xnes", "pso", "pso_gen", "bee_colony"};
}

bool generational(const std::string& algorithm) {
  return algorithm != "pso" && algorithm != "bee_colony";
}

unsigned evaluations_per_generation(const std::string& algorithm, unsigned population) {
  // bee_colony: employed bees (or a scout) and onlooker bees, one population each
  return algorithm == "bee_colony" ? 2 * population : population;
}

std::vector<std::string> mo_algorithm_names() { return {"nsga2", "moead", "nspso", "maco"}; }

bool mo_batched(const std::string& algorithm) { return algorithm != "moead"; }

}  // namespace ismc::pagmo_bridge
