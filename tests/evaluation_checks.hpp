#pragma once
// Shared checks of the lock-step tests (tests/sim/test_lockstep*.cpp, test_run_controller.cpp):
// two evaluations, or two closed-loop runs, are the same bits in everything they report.
#include <cstring>

#include "core/design/evaluation.hpp"
#include "core/sim/simulation.hpp"

namespace ismc::test {

inline bool same_bits(const Evaluation& a, const Evaluation& b) {
  return a.reason == b.reason && a.t_end == b.t_end && a.fitness == b.fitness &&
         a.terms == b.terms && a.residuals == b.residuals;
}

// Two results with the same bits in every metric, the same end and the same failure.
inline bool same_run(const SimulationResult& a, const SimulationResult& b) {
  bool same = a.t_end == b.t_end && a.reason() == b.reason();
  struct Compare {
    bool& same;
    void operator()(const char*, bool, const Vec6& x, const Vec6& y) const {
      same = same && std::memcmp(x.data(), y.data(), sizeof(double) * 6) == 0;
    }
    void operator()(const char*, bool, double x, double y) const {
      same = same && std::memcmp(&x, &y, sizeof x) == 0;
    }
    void operator()(const char*, bool, long x, long y) const { same = same && x == y; }
  };
  visit_metrics(Compare{same}, a.metrics, b.metrics);
  return same;
}

}  // namespace ismc::test
