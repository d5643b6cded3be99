#pragma once
// A suite's finished runs evaluated again by this build (docs/suites.md#re-evaluation): each run's
// best design, on its problem's scenario, against the fitness and terms its result.json recorded.
// Bit-identical values show that this build computes what the build that ran the suite computed;
// after a change of the evaluator (a re-baselining) the differences are the change, run by run.
#include <string>

#include "benchmarks/harness/suite.hpp"

namespace ismc::bench {

struct Reevaluation {
  long runs = 0;            // finished runs evaluated again
  long identical = 0;       // with the recorded fitness and every recorded term, bit for bit
  double max_relative = 0;  // the largest relative change of a fitness (0 if none changed)
  std::string worst;        // the run with that change (empty if none changed)
};

// Evaluates every finished run of `spec` in `out` (`threads` threads) and writes
// out/reevaluation.csv: problem, designer, seed, the recorded and the new fitness, their relative
// change, the largest relative change of a term and whether everything has the same bits.
Reevaluation reevaluate_suite(const SuiteSpec& spec, const std::string& out, int threads);

}  // namespace ismc::bench
