#pragma once
// Held-out validation of a suite's designs (docs/suites.md#held-out-validation). A problem may
// list held-out instances: its scenario with further overrides (the paper's trajectory at another
// scale or phase, another plant of the uncertainty set, another measurement chain or noise seed).
// The designers only ever see the problem's own (training) scenario; after a run, its best design
// is evaluated on every held-out instance, beside the problem's reference gains (the scenario's
// own controller parameters, the paper's by default) on the same instance. The summary reports per
// designer the held-out fitness with its quartiles, the ranks in sample and out of sample, and how
// many designs score below the reference gains out of sample.
#include <yaml-cpp/yaml.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "benchmarks/harness/suite.hpp"
#include "core/design/fitness.hpp"

namespace ismc::bench {

// Parse and check `problems[i].held_out` (a list of {name, set}): names distinct and non-empty,
// each instance loads with the problem's `set` list and its own, keeps the training design space,
// and differs from the training scenario (else it would not be held out). `at` names the problem
// in messages.
// The overrides of a plant drawn from the uncertainty set by `seed` (docs/suites.md#held-out-
// validation): platform mass and inertia factors in [0.8, 1.4], leg mass factor in [0.9, 1.2],
// viscous friction in [0, 60] N s/m, Coulomb friction in [0, 15] N (uniform), length
// quantisation log-uniform in [1e-6, 1e-5] m, and 1 to 3 forward-kinematics iterations: the
// ranges of the robust problem's corners (docs/design_problems.md).
std::vector<std::string> plant_draw(std::uint64_t seed);

std::vector<HeldOutInstance> held_out_instances(const YAML::Node& node, const Scenario& training,
                                                const std::string& scenario_file,
                                                const std::vector<std::string>& sets,
                                                const std::string& suite_file,
                                                const std::string& at);

// One design on each held-out instance. Each instance's fitness is its scenario's own (weights
// normalised there at the reference gains unless the scenario fixes them); `mean` is over
// instances.
struct HeldOutEvaluation {
  std::vector<double> fitness, reference;  // per instance: the design, the reference gains
  double mean = 0, reference_mean = 0;
};

// The held-out instances of one problem, their evaluators built once, when first needed.
class HeldOutSet {
 public:
  // `cache`: the file in each run's folder that keeps its evaluations; `threads`: OpenMP threads
  // for the instances of a run (the values do not depend on it)
  explicit HeldOutSet(const SuiteProblem& p, std::string cache = "held_out.json", int threads = 1)
      : p_(p), cache_(std::move(cache)), threads_(threads) {}
  // The run's best design (from its result.json) on every instance; cached in the run's folder
  // and recomputed when the instances, the design or the evaluator version (kEvaluatorVersion;
  // a cache without one is version 1's) differ from the cached ones.
  HeldOutEvaluation of_run(const std::string& run_dir, const nlohmann::json& result);
  // The scenario of instance i (the problem's, then the instance's overrides).
  Scenario scenario(std::size_t i) const;

 private:
  void build();
  const SuiteProblem& p_;
  std::string cache_;
  int threads_;
  std::vector<std::unique_ptr<FitnessEvaluator>> evaluators_;
  std::vector<double> reference_;
};

struct HeldOutRun {
  std::string designer;
  std::uint64_t seed = 0;
  double in_sample = 0;  // the run's best fitness on the training scenario
  HeldOutEvaluation held_out;
};

std::string held_out_csv_header();
// The summary's section for one problem and its rows of held_out.csv (one per run); `title` and
// `what` name the section and its instances (the full-task re-evaluation uses the same table).
void write_held_out(std::ostream& md, std::ostream& csv, const SuiteProblem& p,
                    const std::vector<std::string>& designers, const std::vector<HeldOutRun>& runs,
                    const std::string& title = "Held-out validation",
                    const std::string& what = "held-out instance(s) the designers never saw");

// The full task: the paper's 10 s trajectory. A problem on a shorter horizon gets its best
// designs re-evaluated there (docs/suites.md#the-full-task).
inline constexpr double kFullTaskDuration = 10.0;
// The full-task "instance" of a problem whose horizon is `duration` (none if it is the full task).
std::vector<HeldOutInstance> full_task_instances(double duration);

}  // namespace ismc::bench
