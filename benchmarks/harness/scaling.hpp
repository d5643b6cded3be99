#pragma once
// The OpenMP scaling harness (docs/benchmarks.md#scaling): evaluations per second and parallel
// efficiency of the batch evaluator for 1..N threads (medians over repeats, all measured in one
// run), the cost of one evaluation against trajectory duration, and of one GA generation against
// population size. It also checks that every thread count returns bit-identical evaluations.
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "core/design/batch.hpp"
#include "core/io/scenario.hpp"

namespace ismc::bench {

struct ScalingOptions {
  int max_threads = 2;
  int batch = 8;    // points per batch (a multiple of every thread count is fairest)
  int repeats = 3;  // median over this many batches per thread count
  std::vector<double> durations{1, 2, 5, 10};  // s, cost against trajectory duration
  std::vector<int> populations{10, 20, 40};    // GA generation cost against population size
  bool progress = true;
  // MPI ranks (docs/parallel.md): with ranks > 1, each thread count is also measured with every
  // batch spread over all ranks by `distribute` (as DesignRequest::distribute).
  int ranks = 1;
  std::function<std::unique_ptr<Objective>(const BatchEvaluator&)> distribute;
};

nlohmann::json run_scaling(const Scenario& s, const ScalingOptions& o);
// The other ranks' side of run_scaling with ranks > 1: for each thread count in turn, `serve`
// the batches rank 0 spreads (serve returns when rank 0 is done with that thread count).
void serve_scaling(const Scenario& s, const ScalingOptions& o,
                   const std::function<void(const BatchEvaluator&)>& serve);
std::string scaling_markdown(const nlohmann::json& j);

}  // namespace ismc::bench
