#pragma once
// Designer suites (docs/suites.md): designers x seeds x problems at a fixed budget. Every run keeps
// its result.json and history.csv under runs/<problem>/<designer>/seed-<k>/; a run whose
// result.json exists is done, so an interrupted suite resumes without redoing finished runs, and
// every file is written atomically. The summary (fixed-budget table, COCO-style fixed-target ECDFs,
// convergence quartiles, pairwise rank-sum tests) is computed from the run files alone.
#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "benchmarks/harness/suite_fronts.hpp"
#include "core/io/scenario.hpp"

namespace ismc::bench {

// A held-out instance of a problem (docs/suites.md#held-out-validation): the problem's scenario
// with further overrides (another trajectory, plant or measurement chain), never shown to the
// designers; each run's best design is evaluated on it after the run.
struct HeldOutInstance {
  std::string name;
  std::vector<std::string> sets;  // applied after the problem's own `set` list
};

struct SuiteProblem {
  std::string name;
  std::string scenario;           // path as the suite file gives it (relative to that file)
  std::string scenario_file;      // the path to open
  std::vector<std::string> sets;  // overrides
  // per designer of the suite: false if, with this problem's designer options, it does not use
  // the seed (Designer::uses_seed), so its run at the first seed stands for every seed
  std::vector<bool> uses_seed;
  std::vector<HeldOutInstance> held_out;  // empty: no held-out validation
  FrontNormalisation front;  // a multi-objective problem's fixed ideal and nadir (fronts tables)
  // a problem on a shorter horizon than the full task: its best designs re-evaluated on it
  std::vector<HeldOutInstance> full_task;
};

struct SuiteSpec {
  std::string name = "suite";
  std::string file;
  long budget = 420;
  std::vector<std::uint64_t> seeds;
  int threads = 1;
  std::vector<std::string> designers;
  std::vector<SuiteProblem> problems;
  std::vector<std::string> plugins;  // designer plugins, resolved against the suite file's folder
  bool gzip_histories = false;       // `histories: gzip`: finished runs keep history.csv.gz
  // Not from the file: set asynchronously (SIGINT, SIGTERM) by the command running the suite.
  // The run in progress stops after its batch and keeps its logged evaluations (no result.json,
  // so it continues from them when the suite is resumed); no further run starts; the summary
  // covers the finished runs.
  const std::atomic<bool>* stop = nullptr;
};

// The folder of one run: OUT/runs/<problem>/<designer, ':' as '_'>/seed-<k>.
std::string run_folder(const std::string& out, const SuiteProblem& p, const std::string& designer,
                       std::uint64_t seed);

// Parse and validate the whole suite file before any run (benchmarks/harness/suite_file.cpp).
SuiteSpec load_suite(const std::string& path);
// Which runs one process takes: run k (1-based, in suite order) belongs to shard
// ((k - 1) mod count) + 1, so `count` processes (or machines) sharing one output folder split a
// suite without overlap. A shard is a scheduling choice only: results do not depend on it.
struct SuiteShard {
  int index = 1;
  int count = 1;
};
// Parse "K/N" (1 <= K <= N); `what` names the option in the error.
SuiteShard parse_shard(const std::string& text, const std::string& what);

// Run what is not done yet (at most max_runs new runs if >= 0: a suite may be run in parts),
// then write the summary of every finished run. Returns the number of runs done now. Before any
// run, every run folder already in `out` is checked against its fingerprint: a folder of another
// run (other budget, scenario, `set` list, designer options) is refused with InputError naming it
// and what differs, or with `force` moved aside to out/stale-N/ (never deleted).
//
// The pending runs go to `schedule`, which does each somewhere (here, or on other MPI ranks:
// docs/parallel.md) and hands its output to `store` in this process, in any order, one at a time;
// an empty scheduler does them one after the other here.
struct SuiteRun;
struct SuiteRunOutput;
using RunStore = std::function<void(const SuiteRun&, const SuiteRunOutput&)>;
using SuiteScheduler =
    std::function<void(const SuiteSpec&, const std::vector<SuiteRun>&, const RunStore& store)>;
int run_suite(const SuiteSpec& spec, const std::string& out, bool progress, int max_runs = -1,
              SuiteShard shard = {}, bool force = false, const SuiteScheduler& schedule = {});

// One run of a suite: problem, designer and seed (indices into the spec), and its place k
// (1-based) in suite order.
struct SuiteRun {
  std::size_t problem = 0, designer = 0;
  std::uint64_t seed = 0;
  std::size_t k = 0;
};
// What one run produces: the contents of its history.csv and result.json, its best fitness and
// wall time.
struct SuiteRunOutput {
  std::string history_csv, result_json;
  double fitness = 0, wall_time = 0;
  bool interrupted = false;  // stopped by SuiteSpec::stop: its history is kept, not its result
};
// Do one run here (spec.threads threads): writes its fingerprint and streams its history into its
// folder under `out` (continuing a run stopped half-way), and returns its files; store_run writes
// them.
SuiteRunOutput execute_run(const SuiteSpec& spec, const std::string& out, const SuiteRun& run,
                           bool progress);
// Write a run's files atomically, result.json last: it marks the run done.
void store_run(const SuiteSpec& spec, const std::string& out, const SuiteRun& run,
               const SuiteRunOutput& o);
// Summarise the run files (also called by run_suite). `threads` > 0: the threads of the
// evaluations the summary makes itself (held-out and full-task instances); else the suite's.
// The summary reports spec.threads as the runs' threads either way.
void summarise_suite(const SuiteSpec& spec, const std::string& out, int threads = 0);

}  // namespace ismc::bench
