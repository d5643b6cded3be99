#pragma once
// A scenario as a design sees it: the closed loop (core/sim/scenario.hpp) with the typed
// `fitness` and `design` sections. Every section is parsed and validated when the file is loaded
// (core/io/scenario.hpp); no YAML is kept.
#include <map>
#include <string>

#include "core/design/design_section.hpp"
#include "core/design/fitness_config.hpp"
#include "core/sim/scenario.hpp"

namespace ismc {

struct Scenario : LoopScenario {
  FitnessConfig fitness;
  DesignSection design;
  // The `fitness` and `design` sections as the file gave them, flattened (key path -> value):
  // only to recognise run folders made before those sections were written resolved
  // (core/io/run_folder.cpp).
  std::map<std::string, std::string> given_fitness, given_design;
};

}  // namespace ismc
