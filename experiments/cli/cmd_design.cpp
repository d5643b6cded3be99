// `ismc design` and `ismc designers`.
// A design folder holds fingerprint.json (what made it), scenario.yaml (the resolved scenario with
// the designer, budget and seed in its `design` section: `ismc design --scenario DIR/scenario.yaml`
// reruns it), history.csv (appended as evaluations finish) and result.json. SIGINT or SIGTERM
// ends the design after the batch being evaluated, with result.json saying `termination:
// interrupted`; `ismc design --resume DIR` continues it to the result of an uninterrupted run.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "core/design/design_run.hpp"
#include "core/design/designer_registry.hpp"
#include "core/io/plugins.hpp"
#include "core/io/run_folder.hpp"
#include "core/io/scenario.hpp"
#include "core/sim/outputs.hpp"
#include "core/util/messages.hpp"
#include "core/util/schema.hpp"
#include "core/util/text_file.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/cli/interrupt.hpp"
#include "experiments/cli/parallel.hpp"
#include "experiments/cli/plots.hpp"

namespace ismc::cli {
namespace fs = std::filesystem;
namespace {

struct DesignArgs {
  std::string scenario, designer = "ga", out, resume;
  long budget = 420;
  long long seed = 1;
  int threads = 1;
  std::string wall = "0";  // as given: checked, and quoted in its message, as the user wrote it
  std::vector<std::string> sets, plugins;
  bool quiet = false, force = false;
  bool diagnose_bounds = false;
  bool no_plots = false;  // a multi-objective design draws front.png unless given
  bool plot = false;      // draw convergence.png (and front.png) as `ismc plot OUT`
  // which of designer, budget, seed, wall time were given (else the scenario's `design` section)
  bool has_designer = false, has_budget = false, has_seed = false, has_wall = false;
};

// A multi-objective design's front.csv, hypervolume.csv and (unless --no-plots) front.png
// (docs/multi_objective.md#outputs).
void write_front(const std::string& dir, const DesignOutcome& o, bool plots) {
  if (o.front_csv.empty()) return;
  write_file_atomic(dir + "/front.csv", o.front_csv);
  write_file_atomic(dir + "/hypervolume.csv", o.hypervolume_csv);
  if (plots) run_plot_script("plot_front.py", dir);
}

// Run (or resume) the design into `dir` and write its outputs; 128 + signal if interrupted.
int design_into(const Scenario& s, DesignRequest req, const std::string& dir, bool quiet,
                bool plots) {
  req.history_path = dir + "/history.csv";
  DesignOutcome o;
  InterruptGuard interrupt;
  req.budget.stop = interrupt.flag();
  // under MPI every rank evaluates; rank 0 alone runs the designer and writes the outputs
  std::optional<DesignOutcome> found = run_design_on_ranks(s, req);
  if (!found) return 0;
  o = std::move(*found);
  write_file_atomic(dir + "/history.csv", o.history_csv);
  write_file_atomic(dir + "/result.json", o.result_json.dump(2) + "\n");
  write_front(dir, o, plots);
  if (o.result.termination == Termination::interrupted) {
    std::cerr << "design: interrupted by signal " << interrupt.signal() << " after "
              << o.result.evaluations << " of " << req.budget.evaluations
              << " evaluations; best fitness so far " << o.result.best.fitness << "; " << dir
              << "/result.json says termination: interrupted. Continue with: ismc design "
                 "--resume "
              << dir << "\n";
    return interrupt.exit_code();
  }
  if (!quiet)
    std::cerr << "design: " << o.result.brief(req.designer)
              << (world().size > 1 ? " on " + std::to_string(world().size) + " MPI ranks" : "")
              << "; " << reference_verdict(o) << "; results in " << dir << "\n";
  // printed even with --quiet: a design decided by the box is a result the user must see
  const std::string warning = bound_warning(o.bounds, static_cast<int>(o.result.best_x.size()));
  if (!warning.empty()) std::cerr << warning << "\n";
  for (const std::string& w : o.warnings) std::cerr << w << "\n";
  return 0;
}

int run_design_cmd(const DesignArgs& a) {
  load_plugins(a.plugins);
  if (a.seed < 0)
    throw InputError(bad_value("--seed", "", std::to_string(a.seed), "an integer >= 0"));
  if (a.threads < 1)
    throw InputError(bad_value("--threads", "", std::to_string(a.threads), "an integer >= 1"));
  if (a.budget < 1)
    throw InputError(bad_value("--budget", "", std::to_string(a.budget), "an integer >= 1"));
  const double wall = number_in(a.wall, nonnegative(), "--wall-time");
  const Scenario s = load_scenario(a.scenario, a.sets, "--scenario");
  DesignRequest req =
      design_request_of(s.design);  // the scenario's, unless given on the command line
  if (a.has_designer) req.designer = a.designer;
  if (a.has_budget) req.budget.evaluations = a.budget;
  if (a.has_seed) req.seed = static_cast<std::uint64_t>(a.seed);
  if (a.has_wall) req.budget.wall_seconds = wall;
  req.threads = a.threads;
  req.progress = !a.quiet;
  req.diagnose_bounds = a.diagnose_bounds;
  // validate the designer and its options before any work
  make_designer(s.design, req.designer, s.source);
  const bool writer = world().rank == 0;  // under MPI, rank 0 alone touches the folder
  const bool fresh = !fs::exists(a.out);
  if (writer) {
    claim_run_folder(a.out, design_fingerprint(s, req), a.force, "--out");
    fs::remove(a.out + "/result.json");  // the folder's earlier run of the same design is redone
    write_file_atomic(a.out + "/scenario.yaml", to_yaml(design_scenario_yaml(s, req)) + "\n");
    write_plant_model(a.out, *make_plant_engine(s));  // the MuJoCo plant's plant.mjcf.xml
    record_plugins(a.out);  // --resume and simulate --design load them again
  }
  try {
    return design_into(s, req, a.out, a.quiet, !a.no_plots);
  } catch (const InputError&) {
    if (fresh && writer) fs::remove_all(a.out);  // bad input found while setting up: nothing left
    throw;
  }
}

int resume_design_cmd(const DesignArgs& a) {
  load_plugins(a.plugins);
  const std::string& dir = a.resume;
  if (!fs::exists(dir + "/fingerprint.json") || !fs::exists(dir + "/scenario.yaml"))
    throw InputError(bad_value("--resume", "", dir, "the --out folder of an `ismc design`",
                               "not a design folder (no fingerprint.json and scenario.yaml)"));
  load_recorded_plugins(dir);
  const Scenario s = load_scenario(dir + "/scenario.yaml", {}, "--resume");
  DesignRequest req = design_request_of(s.design);
  req.threads = a.threads;
  req.progress = !a.quiet;
  const std::string why = run_folder_conflict(dir, design_fingerprint(s, req));
  if (!why.empty())
    throw InputError(bad_value(
        "--resume", "", dir, "an unmodified design folder",
        "its scenario.yaml is not the design its fingerprint.json records (" + why + ")"));
  if (fs::exists(dir + "/result.json")) {
    const auto j = nlohmann::json::parse(read_text_file(dir + "/result.json"));
    if (j.value("termination", "") != "interrupted") {
      if (world().rank == 0)
        std::cerr << "design: " << dir
                  << " is finished (termination: " << j.value("termination", "?")
                  << "); nothing to resume\n";
      return 0;
    }
  }
  const DesignSpace space = design_space_of(s.design, s.controller);
  req.replay = parse_history_csv(fs::exists(dir + "/history.csv")
                                     ? read_text_file(dir + "/history.csv")
                                     : history_csv_header(space.names(), fitness_term_names()),
                                 dir + "/history.csv", space.names(), fitness_term_names());
  // the log as read (an unfinished last line dropped), before new rows are appended to it
  if (world().rank == 0)
    write_file_atomic(dir + "/history.csv",
                      history_csv(req.replay, space.names(), fitness_term_names()));
  if (!a.quiet && world().rank == 0)
    std::cerr << "design: resuming " << req.designer << " in " << dir << " after "
              << req.replay.size() << " logged evaluations\n";
  return design_into(s, req, dir, a.quiet, !a.no_plots);
}

// `ismc designers --options NAME`: the family's options, defaults and what each allows.
int print_options(const std::string& name) {
  const std::string family = name.substr(0, name.find(':'));
  for (const auto& d : DesignerRegistry::instance().list()) {
    if (d.name != family) continue;
    std::cout << "options of " << d.name << (d.takes_algorithm ? ":ALG" : "")
              << ", set under design." << d.name << " (e.g. --set design." << d.name << ".";
    const auto rows = d.describe ? d.describe() : std::vector<OptionDoc>{};
    std::cout << (rows.empty() ? std::string("KEY=VALUE")
                               : rows.front().key + "=" + rows.front().value)
              << "):\n";
    std::size_t w = 3;
    for (const auto& r : rows) w = std::max(w, r.key.size());
    for (const auto& r : rows)
      std::cout << "  " << r.key << std::string(w + 2 - r.key.size(), ' ') << r.value << "  ("
                << r.allowed << ")\n";
    if (rows.empty()) std::cout << "  (none)\n";
    return 0;
  }
  throw InputError(bad_value("option '--options'", "", name,
                             "a designer family, one of " +
                                 DesignerRegistry::instance().names_list() +
                                 " (a plugin's: load it with --plugin)"));
}

int run_designers(const std::vector<std::string>& plugins, const std::string& options) {
  load_plugins(plugins);
  if (!options.empty()) return print_options(options);
  for (const auto& d : DesignerRegistry::instance().list()) {
    std::cout << d.name << (d.takes_algorithm ? ":ALG" : "") << "  " << d.description
              << (d.multi_objective ? " (multi-objective: needs fitness.objectives)" : "") << "\n";
    if (!d.algorithms.empty()) {
      std::cout << "    ALG:";
      for (const auto& a : d.algorithms) std::cout << " " << a;
      std::cout << "\n";
    }
  }
  for (const auto& u : DesignerRegistry::instance().unavailable())
    std::cout << u.family << "  (not built: install " << u.package << ", configure with -D"
              << u.option << "=ON)\n";
  return 0;
}

}  // namespace

Runner add_design(CLI::App& app) {
  auto a = std::make_shared<DesignArgs>();
  CLI::App* sub = app.add_subcommand("design", "Design the sliding surface with a designer");
  auto* scenario = sub->add_option("--scenario", a->scenario, "scenario YAML file");
  auto* designer = sub->add_option("--designer", a->designer,
                                   "designer name (see `ismc designers`; default: the scenario's "
                                   "design.designer, else ga)");
  auto* budget = sub->add_option("--budget", a->budget,
                                 "fitness evaluations, finite differences included (default: "
                                 "design.budget, else 420)");
  auto* wall =
      sub->add_option("--wall-time", a->wall,
                      "wall-time budget, s, 0 for none (default: design.wall_time, else 0)");
  auto* seed = sub->add_option("--seed", a->seed, "random seed (default: design.seed, else 1)");
  sub->add_option("--threads", a->threads,
                  "OpenMP threads for batch evaluation (results do not "
                  "depend on it)")
      ->capture_default_str();
  auto* sets = sub->add_option("--set", a->sets, "override a scenario key: key.path=value");
  auto* out = sub->add_option("--out", a->out, "output directory");
  auto* resume = sub->add_option("--resume", a->resume,
                                 "continue the interrupted design in this folder (to the result "
                                 "of an uninterrupted run)");
  sub->add_flag("--force", a->force,
                "move an --out folder holding a different run aside (to OUT.stale-N)");
  sub->add_flag("--quiet", a->quiet, "no progress on stderr");
  sub->add_flag("--diagnose-bounds", a->diagnose_bounds,
                "probe each variable that ends on a bound with one inward step (does it bind?); "
                "extra evaluations, reported apart from the budget");
  sub->add_flag("--no-plots", a->no_plots,
                "a multi-objective design: write front.csv and hypervolume.csv without drawing "
                "front.png");
  sub->add_flag("--plot", a->plot,
                "draw the design's convergence against the reference gains (PNG, as `ismc plot "
                "OUT`)");
  sub->add_option("--plugin", a->plugins, "designer plugin (shared library) to load; repeatable");
  for (auto* o : {scenario, designer, budget, wall, seed, sets, out}) resume->excludes(o);
  return [a, scenario, out, designer, budget, seed, wall] {
    const auto plotted = [&a](int code, const std::string& dir) {
      if (code == 0 && a->plot && world().rank == 0) run_plot_script("plot_folder.py", dir);
      return code;
    };
    if (!a->resume.empty()) return plotted(resume_design_cmd(*a), a->resume);
    if (scenario->count() == 0 || out->count() == 0)
      throw InputError("ismc design needs --scenario and --out (or --resume DIR)");
    a->has_designer = designer->count() > 0;
    a->has_budget = budget->count() > 0;
    a->has_seed = seed->count() > 0;
    a->has_wall = wall->count() > 0;
    return plotted(run_design_cmd(*a), a->out);
  };
}

Runner add_designers(CLI::App& app) {
  auto plugins = std::make_shared<std::vector<std::string>>();
  auto options = std::make_shared<std::string>();
  CLI::App* sub =
      app.add_subcommand("designers", "List the designers with a one-line description each");
  sub->add_option("--plugin", *plugins, "designer plugin (shared library) to load; repeatable");
  sub->add_option("--options", *options,
                  "print this designer family's options with defaults and allowed values");
  return [plugins, options] { return run_designers(*plugins, *options); };
}

}  // namespace ismc::cli
