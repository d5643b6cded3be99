#pragma once
// Shared check of the lock-step tests (tests/sim/test_lockstep.cpp, test_lockstep_laws.cpp): two
// evaluations are the same bits in everything a run reports.
#include "core/design/evaluation.hpp"

namespace ismc::test {

inline bool same_bits(const Evaluation& a, const Evaluation& b) {
  return a.reason == b.reason && a.t_end == b.t_end && a.fitness == b.fitness &&
         a.terms == b.terms && a.residuals == b.residuals;
}

}  // namespace ismc::test
