#include "benchmarks/harness/suite.hpp"
#include "core/io/scenario.hpp"
#include "core/util/format.hpp"
#include "core/util/messages.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "benchmarks/harness/history_file.hpp"
#include "benchmarks/harness/run_history.hpp"
#include "benchmarks/harness/stats.hpp"
#include "benchmarks/harness/suite_heldout.hpp"
#include "benchmarks/harness/suite_tables.hpp"
#include "benchmarks/harness/suite_weights.hpp"
#include "core/design/bound_diagnostics.hpp"
#include "core/design/design_run.hpp"
#include "core/design/designer_registry.hpp"
#include "core/io/plugins.hpp"
#include "core/io/run_folder.hpp"
#include "core/sim/outputs.hpp"
#include "core/util/text_file.hpp"

namespace ismc::bench {
namespace fs = std::filesystem;
namespace {

std::string dir_name(std::string designer) {
  for (char& c : designer)
    if (c == ':') c = '_';
  return designer;
}

std::string run_dir(const std::string& out, const SuiteProblem& p, const std::string& d,
                    std::uint64_t seed) {
  return run_folder(out, p, d, seed);
}

// A designer that does not use the seed has one run per problem, at the first seed, which stands
// for every seed.
bool has_own_run(const SuiteSpec& spec, const SuiteProblem& p, std::size_t designer,
                 std::uint64_t seed) {
  return p.uses_seed[designer] || seed == spec.seeds.front();
}

// The evaluations an interrupted run logged, the file rewritten to exactly them (an unfinished
// last line dropped) so that the resumed run appends after them.
std::vector<EvaluationRecord> logged_evaluations(const Scenario& s, const std::string& history) {
  const DesignSpace space = design_space_of(s.design, s.controller);
  auto log =
      parse_history_csv(read_text_file(history), history, space.names(), fitness_term_names());
  write_file_atomic(history, history_csv(log, space.names(), fitness_term_names()));
  return log;
}

}  // namespace

std::string run_folder(const std::string& out, const SuiteProblem& p, const std::string& designer,
                       std::uint64_t seed) {
  return out + "/runs/" + p.name + "/" + dir_name(designer) + "/seed-" + std::to_string(seed);
}

SuiteShard parse_shard(const std::string& text, const std::string& what) {
  SuiteShard s;
  char slash = 0;
  std::istringstream in(text);
  if (!(in >> s.index >> slash >> s.count) || slash != '/' || in.peek() != EOF || s.count < 1 ||
      s.index < 1 || s.index > s.count)
    throw InputError(bad_value(what, "", text, "K/N with 1 <= K <= N, e.g. 1/2"));
  return s;
}

int run_suite(const SuiteSpec& spec, const std::string& out, bool progress, int max_runs,
              SuiteShard shard, bool force, const SuiteScheduler& schedule) {
  // Every run of the suite, in suite order (seeds outermost: a suite run in parts covers every
  // designer on the first seeds), with its fingerprint.
  struct Run {
    std::size_t k, problem, designer;
    std::uint64_t seed;
    std::string dir;
    Fingerprint fingerprint;
  };
  std::vector<Scenario> scenarios;
  std::vector<Run> runs;
  std::size_t k = 0;
  for (const SuiteProblem& p : spec.problems)
    scenarios.push_back(load_scenario(p.scenario_file, p.sets));
  for (std::uint64_t seed : spec.seeds)
    for (std::size_t pi = 0; pi < spec.problems.size(); ++pi) {
      const SuiteProblem& p = spec.problems[pi];
      for (std::size_t di = 0; di < spec.designers.size(); ++di) {
        ++k;
        if (!has_own_run(spec, p, di, seed)) continue;  // the first seed's run stands for it
        DesignRequest req;
        req.designer = spec.designers[di];
        req.budget = {spec.budget, 0};
        req.seed = seed;
        runs.push_back({k, pi, di, seed, run_dir(out, p, spec.designers[di], seed),
                        design_fingerprint(scenarios[pi], req)});
      }
    }
  const std::size_t total = k;

  // Before any run: the folders of other runs (every shard's) are refused or moved aside.
  std::vector<std::pair<const Run*, std::string>> stale;
  for (const Run& r : runs) {
    const std::string why = run_folder_conflict(r.dir, r.fingerprint);
    if (!why.empty()) stale.emplace_back(&r, why);
  }
  if (!stale.empty() && !force) {
    std::string list;
    for (std::size_t i = 0; i < stale.size() && i < 3; ++i)
      list += "\n  " + stale[i].first->dir + ": " + stale[i].second;
    if (stale.size() > 3) list += "\n  and " + std::to_string(stale.size() - 3) + " more";
    throw InputError(
        bad_value("--out", "", out,
                  "the same suite, another --out, or --force to move the stale runs "
                  "aside (to " +
                      out + "/stale-N/, nothing is deleted)",
                  "it holds " + std::to_string(stale.size()) +
                      " run(s) made with something else than this suite file says:" + list + "\n"));
  }
  if (!stale.empty()) {
    const std::string aside = free_stale_name(out + "/stale");
    for (const auto& [r, why] : stale)
      move_aside(r->dir, aside + "/" + fs::relative(r->dir, out).string());
    std::cerr << "suite: moved " << stale.size() << " stale run(s) aside to " << aside << "\n";
  }

  ensure_directory(out);
  std::size_t finished = 0;
  for (const Run& r : runs) finished += fs::exists(r.dir + "/result.json");
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<SuiteRun> pending;
  for (const Run& r : runs) {
    if (static_cast<int>((r.k - 1) % shard.count) != shard.index - 1) continue;  // another shard's
    if (fs::exists(r.dir + "/result.json")) continue;  // finished earlier, same fingerprint
    if (max_runs >= 0 && static_cast<int>(pending.size()) >= max_runs) continue;
    pending.push_back({r.problem, r.designer, r.seed, r.k});
  }
  int done_now = 0;
  long interrupted_logged = -1;  // evaluations the interrupted run keeps (-1: none interrupted)
  const RunStore store = [&](const SuiteRun& r, const SuiteRunOutput& o) {
    store_run(spec, out, r, o);
    if (o.interrupted) {
      interrupted_logged = std::count(o.history_csv.begin(), o.history_csv.end(), '\n') - 1;
      return;
    }
    ++done_now;
    ++finished;
    if (progress) {
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const std::size_t left = pending.size() - static_cast<std::size_t>(done_now);
      std::cerr << "suite: run " << r.k << "/" << total << " " << spec.problems[r.problem].name
                << " " << spec.designers[r.designer] << " seed " << r.seed << ": best fitness "
                << o.fitness << " (" << o.wall_time << " s); " << finished << " of " << runs.size()
                << " runs finished, the summary will use them; this job: " << left << " to go, ETA "
                << format_number(wall / done_now * left, 3) << " s\n";
    }
  };
  if (schedule)
    schedule(spec, pending, store);
  else
    for (const SuiteRun& r : pending) {
      if (spec.stop && spec.stop->load()) break;
      store(r, execute_run(spec, out, r, progress));
    }
  summarise_suite(spec, out);
  if (spec.stop && spec.stop->load())
    std::cerr << "suite: interrupted: " << finished << " of " << runs.size()
              << " runs are finished and kept"
              << (interrupted_logged >= 0
                      ? "; the run in progress keeps its " + std::to_string(interrupted_logged) +
                            " logged evaluations and continues from them"
                      : std::string())
              << "; " << out << "/summary.md covers the finished runs. Resume with the same "
              << "command: ismc bench suite --suite " << spec.file << " --out " << out << "\n";
  return done_now;
}

SuiteRunOutput execute_run(const SuiteSpec& spec, const std::string& out, const SuiteRun& run,
                           bool progress) {
  const SuiteProblem& p = spec.problems.at(run.problem);
  const std::string& d = spec.designers.at(run.designer);
  const Scenario sc = load_scenario(p.scenario_file, p.sets);
  const std::string dir = run_dir(out, p, d, run.seed);
  std::ostringstream label;
  label << "suite: run " << run.k << "/"
        << spec.problems.size() * spec.seeds.size() * spec.designers.size() << " " << p.name << " "
        << d << " seed " << run.seed;
  DesignRequest req;
  req.designer = d;
  req.budget = {spec.budget, 0};
  req.seed = run.seed;
  const Fingerprint fingerprint = design_fingerprint(sc, req);  // as run_suite checked it
  req.budget.stop = spec.stop;
  req.threads = spec.threads;
  req.diagnose_bounds = true;  // does each bound the best design sits on bind?
  req.progress = progress;
  req.progress_label = label.str();
  req.history_path = dir + "/history.csv";
  // a run stopped half-way (same fingerprint, no result.json) continues from its history
  const bool partial = fs::exists(req.history_path);
  ensure_directory(dir);
  write_fingerprint(dir, fingerprint);
  // the resolved scenario with the problem's overrides, as `ismc design` writes it, so that
  // `simulate --design DIR` and `landscape --design DIR` rerun this run's problem
  write_file_atomic(dir + "/scenario.yaml", to_yaml(design_scenario_yaml(sc, req)) + "\n");
  record_plugins(dir);
  DesignOutcome o;
  try {
    if (partial) req.replay = logged_evaluations(sc, req.history_path);
    o = run_design(sc, req);
  } catch (const std::exception& e) {
    if (!partial) throw;
    // an unreadable log, or a designer that does not replay: the run is done again
    req.replay.clear();
    o = run_design(sc, req);
  }
  if (progress)
    std::cerr << label.str() << ": " << o.result.brief(d) << "; " << reference_verdict(o) << "\n";
  return {o.history_csv, o.result_json.dump(2) + "\n", o.result.best.fitness, o.result.wall_time,
          o.result.termination == Termination::interrupted};
}

void store_run(const SuiteSpec& spec, const std::string& out, const SuiteRun& run,
               const SuiteRunOutput& o) {
  const std::string dir =
      run_dir(out, spec.problems.at(run.problem), spec.designers.at(run.designer), run.seed);
  ensure_directory(dir);
  if (spec.gzip_histories && !o.interrupted)
    write_compressed_history(dir, o.history_csv);  // a finished run's: never appended again
  else
    write_file_atomic(dir + "/history.csv", o.history_csv);
  if (!o.interrupted) write_file_atomic(dir + "/result.json", o.result_json);  // marks it done
}

void summarise_suite(const SuiteSpec& spec, const std::string& out, int threads) {
  const int evaluation_threads = threads > 0 ? threads : spec.threads;
  std::ostringstream md, fixed, ecdf, conv, ranks, timing, held_csv;
  std::ostringstream hv_runs, hv_fixed, hv_ranks, hv_ecdf, attainment;  // fronts (suite_fronts)
  std::ostringstream full_csv;  // the full-task re-evaluation, as held_out.csv
  held_csv << held_out_csv_header();
  full_csv << held_out_csv_header();
  hv_runs << hypervolume_runs_header();
  hv_fixed << "budget," << fixed_budget_header();
  hv_ranks << "budget," << rank_sum_header();
  hv_ecdf << hypervolume_ecdf_header();
  attainment << attainment_header();
  md << "# Suite `" << spec.name << "`\n\nBudget " << spec.budget << " evaluations, seeds";
  for (auto s : spec.seeds) md << " " << s;
  md << ", " << spec.threads << " thread(s). Fitness is maximised (f in [0, 1]).\n\n";
  std::size_t finished = 0, total = 0;
  for (const auto& p : spec.problems)
    for (std::size_t di = 0; di < spec.designers.size(); ++di)
      for (std::uint64_t seed : spec.seeds) {
        if (!has_own_run(spec, p, di, seed)) continue;
        ++total;
        finished += fs::exists(run_dir(out, p, spec.designers[di], seed) + "/result.json");
      }
  md << "**" << finished << " of " << total << " runs finished**"
     << (finished < total ? " (a suite run in parts: rerun the command to go on; the tables cover "
                            "the finished runs only)"
                          : "")
     << ".\n\n";
  fixed << fixed_budget_header();
  ecdf << "problem,designer,evaluations,fraction\n";
  conv << "problem,designer,evaluations,q1,median,q3\n";
  ranks << rank_sum_header();
  timing << "problem,designer,runs,median_wall_s,median_evaluations\n";
  // ECDF targets relative to the best fitness any run reached (COCO style, on -ln f)
  const std::vector<double> deltas{2, 1, 0.5, 0.2, 0.1, 0.05, 0.02, 0.01, 0.005, 0.002, 0.001};
  std::vector<long> grid;
  for (double e = 1; e < spec.budget; e *= 1.25) grid.push_back(static_cast<long>(std::ceil(e)));
  grid.push_back(spec.budget);
  grid.erase(std::unique(grid.begin(), grid.end()), grid.end());

  std::vector<std::string> inconsistent;  // a seed-independent designer that gave another result
  std::vector<ProblemScale> scales;       // each problem's fitness scale, from its first run
  for (const auto& p : spec.problems) {
    // every independent run once: a designer that does not use the seed has only its run at the
    // first seed (any other run of it is checked against that one, never counted)
    std::vector<DesignerRuns> runs(spec.designers.size());
    std::vector<std::vector<std::string>> best_keys(spec.designers.size());
    std::map<std::string, std::vector<std::vector<double>>> curves;  // designer -> runs
    std::map<std::string, std::vector<double>> walls, evals;
    double f_best = 0;
    // the reference gains' fitness (the scenario's own gains, the same in every run of the
    // problem)
    double reference = std::nan("");
    // evaluated only if the problem lists held-out instances
    HeldOutSet held_out(p, "held_out.json", evaluation_threads);
    std::vector<HeldOutRun> held_out_runs;
    // a problem on a shorter horizon: its best designs on the full task, as one more instance
    SuiteProblem on_full_task = p;
    on_full_task.held_out = p.full_task;
    HeldOutSet full_task(on_full_task, "full_task.json", evaluation_threads);
    std::vector<HeldOutRun> full_task_runs;
    for (std::size_t di = 0; di < spec.designers.size(); ++di) {
      const std::string& d = spec.designers[di];
      runs[di].name = d;
      runs[di].uses_seed = p.uses_seed[di];
      const std::string first = run_dir(out, p, d, spec.seeds.front());
      for (std::uint64_t seed : spec.seeds) {
        const std::string dir = run_dir(out, p, d, seed);
        if (!fs::exists(dir + "/result.json")) continue;
        const auto j = nlohmann::json::parse(read_text_file(dir + "/result.json"));
        if (scales.empty() || scales.back().problem != p.name)
          scales.push_back(problem_scale(p.name, j));
        if (!has_own_run(spec, p, di, seed)) {  // a real run at this seed too: the same result?
          if (fs::exists(first + "/result.json")) {
            const auto jf = nlohmann::json::parse(read_text_file(first + "/result.json"));
            if (jf["fitness"] != j["fitness"] || jf["best"] != j["best"])
              inconsistent.push_back(p.name + " " + d + " seed " + std::to_string(seed));
          }
          continue;
        }
        const HistorySummary h = read_history(read_run_history(dir));
        curves[d].push_back(h.best_so_far);
        runs[di].distinct.push_back(static_cast<double>(h.distinct));
        runs[di].finals.push_back(j["fitness"].get<double>());
        if (j.contains("reference") && j["reference"].contains("fitness"))
          reference = j["reference"]["fitness"].get<double>();
        best_keys[di].push_back(j["best"].dump());
        if (!p.held_out.empty())
          held_out_runs.push_back({d, seed, j["fitness"].get<double>(), held_out.of_run(dir, j)});
        if (!p.full_task.empty())
          full_task_runs.push_back({d, seed, j["fitness"].get<double>(), full_task.of_run(dir, j)});
        walls[d].push_back(j["wall_time_s"].get<double>());
        evals[d].push_back(j["evaluations"].get<double>());
        f_best = std::max(f_best, j["fitness"].get<double>());
        // where the best design sits in the box (computed here, so older run files count too)
        std::vector<double> x, lo, hi;
        for (const auto& v : j["space"]) {
          lo.push_back(v["lower"].get<double>());
          hi.push_back(v["upper"].get<double>());
          x.push_back(j["best"].value(v["name"].get<std::string>(), 0.0));
        }
        runs[di].dimension = static_cast<int>(x.size());
        runs[di].on_bounds.push_back(
            static_cast<double>(find_active_bounds(x, lo, hi).active.size()));
        if (j.contains("active_bounds") && j["active_bounds"]["binding"].is_number())
          runs[di].binding.push_back(j["active_bounds"]["binding"].get<double>());
      }
    }
    // runs that coincide at every seed: one run (its curve and timing once too)
    bool any_same = false;
    for (std::size_t di = 0; di < spec.designers.size(); ++di)
      if (collapse_same_best(runs[di], best_keys[di])) {
        any_same = true;
        const std::string& d = spec.designers[di];
        curves[d].resize(1);
        walls[d].resize(1);
        evals[d].resize(1);
      }
    md << "## Problem `" << p.name << "`\n\nScenario `" << p.scenario << "`";
    for (const auto& s : p.sets) md << ", `" << s << "`";
    md << ". Best fitness reached by any run: " << format_number(f_best, digits::summary) << ".";
    int beat_reference = 0, counted_runs = 0;  // runs as the tables count them (after collapse)
    for (const auto& r : runs)
      for (double f : r.finals) {
        beat_reference += f > reference;
        ++counted_runs;
      }
    if (!std::isnan(reference) && counted_runs > 0)
      md << " The reference gains (the scenario's own) score "
         << format_number(reference, digits::summary) << "; " << beat_reference << " of "
         << counted_runs << " runs beat them.";
    md << "\n\n";
    if (p.front.given()) {
      // a multi-objective problem: its designers are compared on fronts, not on the scalar
      // fitness they do not optimise
      md << "A multi-objective problem: the scalar fitness tables are left out; its designers "
            "are compared by the hypervolume of their fronts.\n\n";
      write_fronts(spec, p, out, {md, hv_runs, hv_fixed, hv_ranks, hv_ecdf, attainment});
      continue;
    }
    write_fixed_budget(md, fixed, p.name, runs);
    for (std::size_t di = 0; di < spec.designers.size(); ++di) {
      const std::string& d = spec.designers[di];
      if (runs[di].finals.empty()) continue;
      timing << p.name << "," << d << "," << runs[di].finals.size() << ","
             << quantile(walls[d], 0.5) << "," << quantile(evals[d], 0.5) << "\n";
      // fixed-target ECDF and convergence quartiles on the evaluation grid
      for (long e : grid) {
        std::vector<double> at;
        for (const auto& c : curves[d])
          at.push_back(c.empty() ? 0.0 : c[std::min<std::size_t>(e, c.size()) - 1]);
        ecdf << p.name << "," << d << "," << e << "," << fixed_target_fraction(at, f_best, deltas)
             << "\n";
        conv << p.name << "," << d << "," << e << "," << quantile(at, 0.25) << ","
             << quantile(at, 0.5) << "," << quantile(at, 0.75) << "\n";
      }
    }
    if (std::find(p.uses_seed.begin(), p.uses_seed.end(), false) != p.uses_seed.end())
      md << "\n(1) does not use the seed (a fixed start, no random numbers): one run, at seed "
         << spec.seeds.front() << ", reported as one run and left out of the tests.\n";
    if (any_same)
      md << "\n(=) uses the seed, but its run at every seed ended on the same best design with the "
            "same fitness: seed-independent in effect, so counted as one run and left out of the "
            "tests.\n";
    md << "\n";
    write_rank_sum_tests(md, ranks, p.name, runs);
    write_held_out(md, held_csv, p, spec.designers, held_out_runs);
    write_held_out(md, full_csv, on_full_task, spec.designers, full_task_runs,
                   "Re-evaluated on the full task",
                   "instance, the problem on the full " + format_number(kFullTaskDuration) +
                       " s task (the horizon the designs are for; fitness normalised there)");
  }
  md << weights_note(scales);
  if (!inconsistent.empty()) {
    md << "**Inconsistent**: these runs of a designer that says it does not use the seed differ "
          "from its run at the first seed:";
    for (const auto& s : inconsistent) md << " " << s << ";";
    md << "\n\n";
  }
  md << "Files: `fixed_budget.csv`, `ecdf.csv` (fraction of (run, target) pairs reached, targets "
        "-ln f <= -ln f_best + {2, 1, ..., 0.001}), `convergence.csv` (quartiles of best-so-far), "
        "`ranksum.csv`, `timing.csv` (wall time; the only file that differs between reruns), and "
        "`runs/` with every run's result.json and history.csv.\n";
  write_file_atomic(out + "/fixed_budget.csv", fixed.str());
  write_file_atomic(out + "/ecdf.csv", ecdf.str());
  write_file_atomic(out + "/convergence.csv", conv.str());
  write_file_atomic(out + "/ranksum.csv", ranks.str());
  write_file_atomic(out + "/timing.csv", timing.str());
  bool any_held_out = false, any_front = false, any_full_task = false;
  for (const auto& p : spec.problems) {
    any_held_out = any_held_out || !p.held_out.empty();
    any_full_task = any_full_task || !p.full_task.empty();
    any_front = any_front || p.front.given();
  }
  if (any_held_out) write_file_atomic(out + "/held_out.csv", held_csv.str());
  if (any_full_task) write_file_atomic(out + "/full_task.csv", full_csv.str());
  if (any_front) {
    write_file_atomic(out + "/hypervolume.csv", hv_runs.str());
    write_file_atomic(out + "/hypervolume_fixed_budget.csv", hv_fixed.str());
    write_file_atomic(out + "/hypervolume_ranksum.csv", hv_ranks.str());
    write_file_atomic(out + "/hypervolume_ecdf.csv", hv_ecdf.str());
    write_file_atomic(out + "/attainment.csv", attainment.str());
  }
  write_file_atomic(out + "/summary.md", md.str());
}

}  // namespace ismc::bench
