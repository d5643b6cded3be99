// `ismc bench micro | scaling | suite`.
#include <filesystem>
#include <iostream>

#include "benchmarks/harness/micro.hpp"
#include "benchmarks/harness/scaling.hpp"
#include "benchmarks/harness/suite.hpp"
#include "benchmarks/harness/suite_reevaluate.hpp"
#include "core/io/scenario.hpp"
#include "core/sim/outputs.hpp"
#include "core/util/format.hpp"
#include "core/util/messages.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/cli/interrupt.hpp"
#include "experiments/cli/parallel.hpp"
#include "experiments/cli/plots.hpp"

namespace ismc::cli {
namespace {

struct BenchArgs {
  std::string out, scenario = "experiments/scenarios/paper.yaml", suite, filter, shard = "1/1";
  std::vector<std::string> sets;
  int repetitions = 5, max_threads = 2, batch = 8, repeats = 3, max_runs = -1, threads = 0;
  bool quiet = false, no_plots = false, force = false, summary_only = false, reevaluate = false;
};

}  // namespace

Runner add_bench(CLI::App& app) {
  auto a = std::make_shared<BenchArgs>();
  CLI::App* bench = app.add_subcommand("bench", "Benchmarks: micro, scaling, suite");
  bench->require_subcommand(1);
  CLI::App* micro = bench->add_subcommand("micro", "Google Benchmark micro-benchmarks, medians");
  micro->add_option("--repetitions", a->repetitions, "repetitions per benchmark")
      ->check(CLI::PositiveNumber);
  micro->add_option("--filter", a->filter, "benchmark name regex");
  micro->add_option("--out", a->out, "output directory")->required();
  CLI::App* scaling = bench->add_subcommand(
      "scaling", "Scaling of the batch evaluator over threads (and MPI ranks under mpirun)");
  scaling->add_option("--scenario", a->scenario, "scenario YAML file");
  scaling->add_option("--set", a->sets, "override a scenario key");
  scaling->add_option("--max-threads", a->max_threads, "threads 1..N")->check(CLI::PositiveNumber);
  scaling->add_option("--batch", a->batch, "points per batch")->check(CLI::PositiveNumber);
  scaling->add_option("--repeats", a->repeats, "batches per thread count (median)")
      ->check(CLI::PositiveNumber);
  scaling->add_option("--out", a->out, "output directory")->required();
  scaling->add_flag("--quiet", a->quiet, "no progress on stderr");
  CLI::App* suite =
      bench->add_subcommand("suite", "Designers x seeds x problems at a fixed budget (resumable)");
  suite->add_option("--suite", a->suite, "suite YAML file")->required();
  suite->add_option("--out", a->out, "output directory (rerun to resume)")->required();
  suite->add_option("--max-runs", a->max_runs,
                    "run at most this many new runs, then summarise (run a suite in parts)");
  suite->add_option("--shard", a->shard,
                    "K/N: take every N-th run starting at the K-th, so N processes sharing --out "
                    "split the suite (results do not depend on it)");
  suite
      ->add_option("--threads", a->threads,
                   "threads per run, overriding the suite file's (with --summary-only: the "
                   "threads of the summary's own held-out evaluations)")
      ->check(CLI::Range(1, 1024));
  suite->add_flag("--force", a->force,
                  "move runs made with another budget, scenario, set list or designer options "
                  "aside (to OUT/stale-N/) instead of refusing them");
  suite->add_flag("--quiet", a->quiet, "no progress on stderr");
  suite->add_flag("--no-plots", a->no_plots, "skip the matplotlib figures");
  suite
      ->add_flag("--summary-only", a->summary_only,
                 "run nothing and check no fingerprint: summarise the finished runs in --out "
                 "again (e.g. runs made by an older ismc, with today's statistics)")
      ->excludes("--max-runs")
      ->excludes("--shard")
      ->excludes("--force");
  suite
      ->add_flag("--reevaluate", a->reevaluate,
                 "run nothing: evaluate every finished run's best design in --out again and "
                 "compare it with its result.json, bit for bit (OUT/reevaluation.csv)")
      ->excludes("--max-runs")
      ->excludes("--shard")
      ->excludes("--force")
      ->excludes("--summary-only");

  return [a, micro, scaling, suite]() {
    if (micro->parsed()) {
      const auto j = bench::run_micro(a->repetitions, a->filter);
      ensure_directory(a->out);
      write_file_atomic(a->out + "/micro.json", j.dump(2) + "\n");
      write_file_atomic(a->out + "/micro.md", bench::micro_markdown(j));
      std::cout << bench::micro_markdown(j);
    } else if (scaling->parsed()) {
      const Scenario s = load_scenario(a->scenario, a->sets, "--scenario");
      if (world().rank == 0) ensure_directory(a->out);
      bench::ScalingOptions o;
      o.max_threads = a->max_threads;
      o.batch = a->batch;
      o.repeats = a->repeats;
      o.progress = !a->quiet;
      const std::optional<nlohmann::json> found = run_scaling_on_ranks(s, o);
      if (!found) return 0;  // another rank: rank 0 writes
      const nlohmann::json& j = *found;
      write_file_atomic(a->out + "/scaling.json", j.dump(2) + "\n");
      write_file_atomic(a->out + "/scaling.md", bench::scaling_markdown(j));
      std::cout << bench::scaling_markdown(j);
    } else if (suite->parsed()) {
      bench::SuiteSpec spec = bench::load_suite(a->suite);  // validated before any run
      const bench::SuiteShard shard = bench::parse_shard(a->shard, "option '--shard'");
      // --summary-only runs nothing: its --threads are the summary's own evaluations', and the
      // summary still reports the suite file's threads as the runs'
      if (a->threads > 0 && !a->summary_only) spec.threads = a->threads;
      if (a->reevaluate) {
        if (world().rank != 0) return 0;
        if (!std::filesystem::is_directory(a->out + "/runs"))
          throw InputError(bad_value("--out", "", a->out, "the --out of a suite run",
                                     "it holds no runs/ folder"));
        const bench::Reevaluation r = bench::reevaluate_suite(spec, a->out, spec.threads);
        std::cout << "suite re-evaluation: " << r.identical << " of " << r.runs
                  << " runs the same bit for bit; largest relative change of a fitness "
                  << format_number(r.max_relative, digits::summary)
                  << (r.worst.empty() ? "" : " (" + r.worst + ")") << "; " << a->out
                  << "/reevaluation.csv\n";
        return r.identical == r.runs ? 0 : 1;
      }
      if (a->summary_only) {
        if (world().rank != 0) return 0;
        if (!std::filesystem::is_directory(a->out + "/runs"))
          throw InputError(bad_value("--out", "", a->out, "the --out of a suite run",
                                     "it holds no runs/ folder"));
        bench::summarise_suite(spec, a->out, a->threads);
        if (!a->no_plots) run_plot_script("plot_suite.py", a->out);
        std::cout << "suite summary: " << a->out << "/summary.md\n";
        return 0;
      }
      // SIGINT, SIGTERM: the run in progress stops after its batch, the summary covers the
      // finished runs, and run_suite says what is kept and how to resume (128 + signal)
      InterruptGuard interrupt;
      spec.stop = interrupt.flag();
      if (!run_suite_on_ranks(spec, a->out, !a->quiet, a->max_runs, shard, a->force)) return 0;
      if (!a->no_plots) run_plot_script("plot_suite.py", a->out);
      std::cout << "suite summary: " << a->out << "/summary.md\n";
      if (interrupt.signal() != 0) return interrupt.exit_code();
    }
    return 0;
  };
}

}  // namespace ismc::cli
