#pragma once
// One random engine type for the whole project, always seeded explicitly.
#include <cstdint>
#include <random>

namespace ismc {
using Rng = std::mt19937_64;
}  // namespace ismc
