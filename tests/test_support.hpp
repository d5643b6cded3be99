#pragma once
// Small helpers shared by the model tests: seeded random states in the trajectory's workspace.
#include <random>

#include "core/util/types.hpp"

namespace ismc::test {

// A pose in the workspace of the paper trajectory:
// x, y in [-0.5, 0.5] m, z in [1.3, 1.7] m, alpha in [-0.1, 0.1] rad, beta, gamma in [-0.5, 0.5]
// rad.
inline Vec6 random_pose(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Vec6 X;
  X << 0.5 * u(rng), 0.5 * u(rng), 1.5 + 0.2 * u(rng), 0.1 * u(rng), 0.5 * u(rng), 0.5 * u(rng);
  return X;
}

// A vector with entries uniform in [-a, a] for the first three and [-b, b] for the last three.
inline Vec6 random_vec(std::mt19937_64& rng, double a, double b) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Vec6 v;
  v << a * u(rng), a * u(rng), a * u(rng), b * u(rng), b * u(rng), b * u(rng);
  return v;
}

template <class A, class B>
double max_abs_diff(const A& a, const B& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

}  // namespace ismc::test
