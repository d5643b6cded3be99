#pragma once
#include "core/io/scenario.hpp"

namespace ismc {
// Cross-field checks that a single key's range cannot express (bounds order, start pose).
void check_scenario(const Scenario& s);
}  // namespace ismc
