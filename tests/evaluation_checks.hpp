#pragma once
// Shared checks of the lock-step tests (tests/sim/test_lockstep*.cpp, test_run_controller.cpp):
// two evaluations, or two closed-loop runs, are the same bits in everything they report.
#include <cmath>
#include <cstring>
#include <string>

#include "core/design/evaluation.hpp"
#include "core/sim/simulation.hpp"

namespace ismc::test {

inline bool same_bits(const Evaluation& a, const Evaluation& b) {
  return a.reason == b.reason && a.t_end == b.t_end && a.fitness == b.fitness &&
         a.terms == b.terms && a.residuals == b.residuals;
}

// How far the kernel may be from ClosedLoop::run on a run that ends, relative to each term. The
// two differ only in the sines, cosines and tanh (the kernel's own are within 2 ulp of the C
// library's: tests/sim/test_lane_math.cpp), a relative change of at most 4.4e-16 per call. The
// closed loop of a run that ends is stable, so a change does not grow; the terms are built from
// tracking errors of about 1e-7 on poses of about 0.1 (the quick and paper scenarios), so a pose
// change of 4.4e-16 x 0.1 per step, even if every one of 1e5 steps added to it, moves an error by
// at most 4.4e-12, 4.4e-5 of it. The tolerance is 1e-4 of each term (failing runs excluded: they
// are unstable); measured differences are about 1e-8.
constexpr double kScalarTolerance = 1e-4;
inline bool within_tolerance(const Evaluation& a, const Evaluation& b) {
  if (a.terms.size() != b.terms.size()) return false;
  for (std::size_t t = 0; t < a.terms.size(); ++t)
    if (!(std::abs(a.terms[t] - b.terms[t]) <= kScalarTolerance * std::abs(b.terms[t]) + 1e-300))
      return false;
  return std::abs(a.fitness - b.fitness) <= kScalarTolerance * std::abs(b.fitness) + 1e-300;
}

// The term of `a` farthest from `b`'s, relative to it: for failure messages.
inline std::string farthest_term(const Evaluation& a, const Evaluation& b) {
  std::size_t worst = 0;
  double d = -1;
  for (std::size_t t = 0; t < std::min(a.terms.size(), b.terms.size()); ++t) {
    const double r = std::abs(a.terms[t] - b.terms[t]) / (std::abs(b.terms[t]) + 1e-300);
    if (r > d) d = r, worst = t;
  }
  return "term " + std::to_string(worst) + " " + std::to_string(a.terms[worst]) + " against " +
         std::to_string(b.terms[worst]) + " (relative " + std::to_string(d) + ")";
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
