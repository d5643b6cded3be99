#pragma once
// The OpenMP scaling harness (docs/benchmarks.md#scaling): evaluations per second and parallel
// efficiency of the batch evaluator for 1..N threads (medians over repeats, all measured in one
// run), the cost of one evaluation against trajectory duration, and of one GA generation against
// population size. It also checks that every thread count returns bit-identical evaluations.
#include <nlohmann/json.hpp>
#include <string>

#include "core/io/scenario.hpp"

namespace ismc::bench {

struct ScalingOptions {
  int max_threads = 2;
  int batch = 8;         // points per batch (a multiple of every thread count is fairest)
  int repeats = 3;       // median over this many batches per thread count
  std::vector<double> durations{1, 2, 5, 10};  // s, cost against trajectory duration
  std::vector<int> populations{10, 20, 40};    // GA generation cost against population size
  bool progress = true;
};

nlohmann::json run_scaling(const Scenario& s, const ScalingOptions& o);
std::string scaling_markdown(const nlohmann::json& j);

}  // namespace ismc::bench
