// `ismc simulate`: one closed-loop run; writes timeseries.csv, metrics.json, scenario.yaml and
// fingerprint.json. The gains may come from a design (`--design DIR`, or `--gains result.json`):
// its best point, through the design space its result.json records; metrics.json then also holds
// the fitness of that point on this scenario.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "core/control/controller_registry.hpp"
#include "core/design/fitness.hpp"
#include "core/io/plugins.hpp"
#include "core/io/run_folder.hpp"
#include "core/io/scenario.hpp"
#include "core/sim/outputs.hpp"
#include "core/sim/run_controller.hpp"
#include "core/util/messages.hpp"
#include "core/util/schema.hpp"
#include "core/util/version.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/cli/design_point.hpp"
#include "experiments/cli/plots.hpp"

namespace ismc::cli {
namespace {

struct SimulateArgs {
  std::string scenario, controller, gains, design, out;
  std::vector<std::string> sets;
  std::string duration;  // as given: checked, and quoted in its message, as the user wrote it
  long pick = -1;        // a design of the front (evaluation index in DIR/front.csv)
  bool quiet = false, force = false, plot = false;
};

int simulate_into(const Scenario& s, const YAML::Node& resolved, const SimulateArgs& a,
                  const nlohmann::json& design_fitness);

// A multi-objective design's objectives at the point, from the same evaluation (and which design
// of its front was picked).
void design_objectives(const DesignPoint& d, const FitnessEvaluator& fitness, const Evaluation& e,
                       nlohmann::json& out) {
  std::vector<ObjectiveSpec> specs;
  for (const auto& name : d.objectives) specs.push_back({name, 0});
  if (specs.empty()) specs = fitness.config().objectives;
  if (specs.empty()) return;
  const ObjectiveSet set(specs, fitness.scenario());
  const std::vector<double> v = set.of(e);
  for (std::size_t i = 0; i < v.size(); ++i) out["objectives"][set.names()[i]] = v[i];
  if (d.pick >= 0) out["pick"] = d.pick;
}

// --design DIR with --scenario FILE simulates the design on FILE instead of DIR/scenario.yaml
// (the design's problem with its overrides, a suite run's `set` list included): say so when they
// differ, so that dropped overrides are not silent.
void say_what_the_scenario_replaces(const SimulateArgs& a, const Scenario& given) {
  const std::string own_file = a.design + "/scenario.yaml";
  if (!std::filesystem::exists(own_file)) return;
  auto comparable = [](const Scenario& sc) {
    YAML::Node n = resolved_yaml(sc);
    for (const char* k : {"name", "design", "controller", "controllers"}) n.remove(k);
    return simulate_fingerprint(sc, n);
  };
  const Scenario own = load_scenario(own_file, {}, "--design");
  const std::string diff = fingerprint_differences(comparable(own), comparable(given), 4,
                                                   "in the design's", "in --scenario");
  if (diff.empty()) return;
  std::cerr << "simulate: note: --scenario " << a.scenario << " is not the design's own scenario ("
            << own_file << "): " << diff << ". The design is simulated on --scenario; without it, "
            << "on its own problem\n";
}

int run(const SimulateArgs& a) {
  std::vector<std::string> sets = a.sets;
  if (!a.controller.empty()) sets.insert(sets.begin(), "controller=" + a.controller);
  const bool from_design = !a.design.empty() || (!a.gains.empty() && is_design_result(a.gains));
  if (a.pick >= 0 && a.design.empty())
    throw InputError(bad_value("--pick", "", std::to_string(a.pick),
                               "--design DIR --pick N (an evaluation index of DIR/front.csv)",
                               "without --design"));
  if (a.scenario.empty() && a.design.empty())
    throw InputError(
        "ismc simulate needs --scenario (or --design DIR, whose scenario.yaml it uses)");
  if (!a.design.empty()) load_recorded_plugins(a.design);
  Scenario s = a.scenario.empty() ? load_scenario(a.design + "/scenario.yaml", sets, "--design")
                                  : load_scenario(a.scenario, sets, "--scenario");
  if (!a.design.empty() && !a.scenario.empty()) say_what_the_scenario_replaces(a, s);
  const double duration =
      a.duration.empty() ? s.trajectory.duration : number_in(a.duration, positive(), "--duration");
  nlohmann::json design_fitness;
  if (from_design) {
    const DesignPoint d = a.pick >= 0 ? read_front_point(a.design, a.pick)
                          : a.design.empty()
                              ? read_design_point(a.gains, "--gains")
                              : read_design_point(a.design + "/result.json", "--design");
    try {
      ControllerRegistry::instance().get(d.space.controller);
    } catch (const InputError& e) {
      throw InputError(d.file + ": key 'controller': " + e.what());
    }
    // a design's gains belong to its controller: another one is refused, not silently replaced
    if (!a.controller.empty() && a.controller != d.space.controller)
      throw InputError(
          bad_value("--controller", "", a.controller,
                    d.space.controller + " (or --scenario without --design for another controller)",
                    "the design in " + d.file + " is of '" + d.space.controller + "'"));
    // the fitness of the point on this scenario, weights normalised at the scenario's own gains
    const FitnessEvaluator fitness(s, d.space);
    const Evaluation e = fitness.evaluate(d.x);
    design_fitness["result"] = d.file;
    design_fitness["fitness"] = e.fitness;
    design_fitness["reason"] = e.reason;
    for (std::size_t i = 0; i < e.terms.size(); ++i)
      design_fitness["terms"][fitness_term_names()[i]] = e.terms[i];
    design_objectives(d, fitness, e, design_fitness);
    // the controller with the design's gains
    s.controller = d.space.controller;
    // bound as the evaluator binds them: the same parameters, the same slots
    s.controllers.set_values(s.controller, d.space.names(), d.x);
  } else if (!a.gains.empty()) {
    // a gains file is a mapping of the controller's parameters
    YAML::Node g;
    try {
      g = YAML::Load(read_input_file(a.gains, "--gains", "a YAML gains file or a result.json"));
    } catch (const YAML::Exception& e) {
      throw InputError(a.gains + ": cannot read gains file: " + e.what());
    }
    if (!g.IsMap()) throw InputError(a.gains + ": a gains file must be a mapping of parameters");
    s.controllers.merge(s.controller, g, a.gains);
  }
  s.trajectory.duration = duration;
  const YAML::Node resolved = resolved_yaml(s);
  const bool fresh = !std::filesystem::exists(a.out);
  claim_run_folder(a.out, simulate_fingerprint(s, resolved), a.force, "--out");
  try {
    return simulate_into(s, resolved, a, design_fitness);
  } catch (const InputError&) {
    if (fresh) std::filesystem::remove_all(a.out);  // bad input found while setting up
    throw;
  }
}

int simulate_into(const Scenario& s, const YAML::Node& resolved, const SimulateArgs& a,
                  const nlohmann::json& design_fitness) {
  const bool from_design = !design_fitness.is_null();

  const ClosedLoop loop(s);
  const auto t0 = std::chrono::steady_clock::now();
  RunOptions opt;
  opt.log = true;
  std::string path;
  const SimulationResult r = run_controller(loop, s.controller, opt, &path);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  nlohmann::json j = to_json(r.metrics);
  j["status"] = r.ok() ? "ok" : "failed";
  j["reason"] = r.reason();
  j["t_end"] = r.t_end;
  j["controller"] = s.controller;
  j["scenario"] = s.name;
  j["plant_engine"] = s.plant.engine;
  j["closed_loop"] = path;
  j["measurement_seed"] = s.measurement.seed;
  j["version"] = kVersion;
  j["wall_time_s"] = wall;
  if (from_design) j["design"] = design_fitness;
  write_timeseries_csv(a.out + "/timeseries.csv", r.series);
  write_file_atomic(a.out + "/scenario.yaml", to_yaml(resolved) + "\n");
  write_plant_model(a.out, loop.engine());  // the MuJoCo plant's plant.mjcf.xml
  write_file_atomic(a.out + "/metrics.json", j.dump(2) + "\n");
  if (!a.quiet) {
    std::cerr << "simulate: " << s.controller << " on '" << s.name << "', " << r.t_end << " s in "
              << wall << " s wall, status " << (r.ok() ? "ok" : "failed: " + r.reason()) << "\n";
  }
  return 0;
}

}  // namespace

Runner add_simulate(CLI::App& app) {
  auto a = std::make_shared<SimulateArgs>();
  CLI::App* sub = app.add_subcommand("simulate", "Run one controller in closed loop on a scenario");
  sub->add_option("--scenario", a->scenario,
                  "scenario YAML file (default with --design: DIR/scenario.yaml)");
  sub->add_option("--controller", a->controller, "controller name (default: the scenario's)");
  auto* gains = sub->add_option("--gains", a->gains,
                                "YAML file with the controller's parameters, or a design's "
                                "result.json (its best point)");
  sub->add_option("--design", a->design,
                  "a design folder: its best point as the gains, its scenario.yaml as the "
                  "scenario unless --scenario is given")
      ->excludes(gains);
  sub->add_option("--pick", a->pick,
                  "with --design of a multi-objective design: rerun design N of its front "
                  "(N: its evaluation index, the index column of DIR/front.csv)")
      ->check(CLI::NonNegativeNumber);
  sub->add_flag("--force", a->force,
                "move an --out folder holding a different run aside (to OUT.stale-N)");
  sub->add_option("--set", a->sets, "override a scenario key: key.path=value");
  sub->add_option("--duration", a->duration, "simulated time, s > 0 (default: the scenario's)");
  sub->add_option("--out", a->out, "output directory")->required();
  sub->add_flag("--quiet", a->quiet, "no progress on stderr");
  sub->add_flag("--plot", a->plot,
                "draw the tracking errors, s/phi and the switching forces (PNG, as `ismc plot "
                "OUT`)");
  return [a] {
    const int code = run(*a);
    if (code == 0 && a->plot) run_plot_script("plot_folder.py", a->out);
    return code;
  };
}

}  // namespace ismc::cli
