#pragma once
// Parameters of the measurement chain (docs/model.md, Measurement chain) and their schema.
#include <cstdint>

#include "core/util/schema.hpp"

namespace ismc {

struct MeasurementParams {
  bool exact = false;                 // true: the controller sees the true state
  double length_quantization = 1e-6;  // m (0: none)
  double length_noise = 0.0;          // m, std of Gaussian noise on leg lengths
  double rate_noise = 0.0;            // m/s, std of Gaussian noise on leg rates
  std::uint64_t seed = 1;             // noise generator seed
  int fk_iterations = 2;              // Newton iterations per sample, warm-started
  double fk_tolerance = 1e-12;        // m
  double fk_failure_residual = 1e-4;  // m, a larger FK residual stops the run
};

template <class V>
void visit(V& v, MeasurementParams& p) {
  v.field("exact", p.exact);
  v.field("length_quantization", p.length_quantization, nonnegative());
  v.field("length_noise", p.length_noise, nonnegative());
  v.field("rate_noise", p.rate_noise, nonnegative());
  v.field("seed", p.seed);
  v.field("fk_iterations", p.fk_iterations, closed(1, 1000));
  v.field("fk_tolerance", p.fk_tolerance, positive());
  v.field("fk_failure_residual", p.fk_failure_residual, positive());
}

}  // namespace ismc
