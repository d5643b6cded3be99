// `ismc simulate`: one closed-loop run; writes timeseries.csv, metrics.json, scenario.yaml.
#include <chrono>
#include <fstream>
#include <iostream>

#include "core/io/scenario.hpp"
#include "core/control/controller_registry.hpp"
#include "core/sim/outputs.hpp"
#include "core/util/version.hpp"
#include "experiments/cli/commands.hpp"

namespace ismc::cli {
namespace {

struct SimulateArgs {
  std::string scenario, controller, gains, out;
  std::vector<std::string> sets;
  double duration = -1;
  bool quiet = false;
};

int run(const SimulateArgs& a) {
  std::vector<std::string> sets = a.sets;
  if (!a.controller.empty()) sets.insert(sets.begin(), "controller=" + a.controller);
  Scenario s = load_scenario(a.scenario, sets);
  if (!a.gains.empty()) {
    // a gains file is a mapping of the controller's parameters
    YAML::Node g;
    try {
      g = YAML::LoadFile(a.gains);
    } catch (const YAML::Exception& e) {
      throw InputError(a.gains + ": cannot read gains file: " + e.what());
    }
    if (!g.IsMap()) throw InputError(a.gains + ": a gains file must be a mapping of parameters");
    YAML::Node section = s.controllers[s.controller];
    if (!section.IsMap()) section = YAML::Node(YAML::NodeType::Map);
    for (const auto& kv : g) section[kv.first.as<std::string>()] = kv.second;
    s.controllers[s.controller] = section;
    const std::string file = s.source;
    s.source = a.gains;
    validate_controllers(s);
    s.source = file;
  }
  if (a.duration > 0) s.trajectory.duration = a.duration;
  ensure_directory(a.out);

  const ClosedLoop loop(s);
  auto controller = make_controller(s, loop.nominal());
  const auto t0 = std::chrono::steady_clock::now();
  RunOptions opt;
  opt.log = true;
  const SimulationResult r = loop.run(*controller, opt);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  nlohmann::json j = to_json(r.metrics);
  j["status"] = r.ok ? "ok" : "failed";
  j["reason"] = r.reason;
  j["t_end"] = r.t_end;
  j["controller"] = s.controller;
  j["scenario"] = s.name;
  j["measurement_seed"] = s.measurement.seed;
  j["version"] = kVersion;
  j["wall_time_s"] = wall;
  write_file_atomic(a.out + "/timeseries.csv", timeseries_csv(r.series));
  write_file_atomic(a.out + "/scenario.yaml", to_yaml(resolved_yaml(s)) + "\n");
  write_file_atomic(a.out + "/metrics.json", j.dump(2) + "\n");
  if (!a.quiet) {
    std::cerr << "simulate: " << s.controller << " on '" << s.name << "', " << r.t_end << " s in "
              << wall << " s wall, status " << (r.ok ? "ok" : "failed: " + r.reason) << "\n";
  }
  return 0;
}

}  // namespace

Runner add_simulate(CLI::App& app) {
  auto a = std::make_shared<SimulateArgs>();
  CLI::App* sub = app.add_subcommand("simulate", "Run one controller in closed loop on a scenario");
  sub->add_option("--scenario", a->scenario, "scenario YAML file")->required();
  sub->add_option("--controller", a->controller, "controller name (default: the scenario's)");
  sub->add_option("--gains", a->gains, "YAML file with the controller's parameters");
  sub->add_option("--set", a->sets, "override a scenario key: key.path=value");
  sub->add_option("--duration", a->duration, "simulated time, s (default: the scenario's)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--out", a->out, "output directory")->required();
  sub->add_flag("--quiet", a->quiet, "no progress on stderr");
  return [a] { return run(*a); };
}

}  // namespace ismc::cli
