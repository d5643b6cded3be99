// `ismc design` and `ismc designers`.
#include <iostream>

#include "core/io/scenario.hpp"
#include "core/design/design_run.hpp"
#include "core/design/designer_registry.hpp"
#include "core/io/plugins.hpp"
#include "core/sim/outputs.hpp"
#include "experiments/cli/commands.hpp"

namespace ismc::cli {
namespace {

struct DesignArgs {
  std::string scenario, designer = "ga", out;
  long budget = 420;
  long long seed = 1;
  int threads = 1;
  double wall = 0;
  std::vector<std::string> sets, plugins;
  bool quiet = false;
};

int run_design_cmd(const DesignArgs& a) {
  load_plugins(a.plugins);
  if (a.seed < 0)
    throw InputError("--seed has value '" + std::to_string(a.seed) + "'; allowed: an integer >= 0");
  const Scenario s = load_scenario(a.scenario, a.sets);
  DesignRequest req;
  req.designer = a.designer;
  req.budget = {a.budget, a.wall};
  req.seed = static_cast<std::uint64_t>(a.seed);
  req.threads = a.threads;
  req.progress = !a.quiet;
  if (a.threads < 1)
    throw InputError("--threads has value '" + std::to_string(a.threads) + "'; allowed: an integer >= 1");
  if (a.budget < 1)
    throw InputError("--budget has value '" + std::to_string(a.budget) + "'; allowed: an integer >= 1");
  // validate the designer name before any work
  const std::string family = a.designer.substr(0, a.designer.find(':'));
  DesignerRegistry::instance().make(a.designer, s.design[family], s.source);
  ensure_directory(a.out);
  const DesignOutcome o = run_design(s, req);
  write_file_atomic(a.out + "/history.csv", o.history_csv);
  write_file_atomic(a.out + "/scenario.yaml", to_yaml(resolved_yaml(s)) + "\n");
  write_file_atomic(a.out + "/result.json", o.result_json.dump(2) + "\n");
  if (!a.quiet)
    std::cerr << "design: " << a.designer << " best fitness " << o.result.best.fitness << " after "
              << o.result.evaluations << " evaluations (" << o.result.termination << "), "
              << o.result.wall_time << " s; results in " << a.out << "\n";
  return 0;
}

int run_designers(const std::vector<std::string>& plugins) {
  load_plugins(plugins);
  for (const auto& d : DesignerRegistry::instance().list()) {
    std::cout << d.name << (d.takes_algorithm ? ":ALG" : "") << "  " << d.description << "\n";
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
  sub->add_option("--scenario", a->scenario, "scenario YAML file")->required();
  sub->add_option("--designer", a->designer, "designer name (see `ismc designers`)");
  sub->add_option("--budget", a->budget, "fitness evaluations, finite differences included");
  sub->add_option("--wall-time", a->wall, "wall-time budget, s (0: none)");
  sub->add_option("--seed", a->seed, "random seed");
  sub->add_option("--threads", a->threads, "OpenMP threads for batch evaluation");
  sub->add_option("--set", a->sets, "override a scenario key: key.path=value");
  sub->add_option("--out", a->out, "output directory")->required();
  sub->add_flag("--quiet", a->quiet, "no progress on stderr");
  sub->add_option("--plugin", a->plugins, "designer plugin (shared library) to load; repeatable");
  return [a] { return run_design_cmd(*a); };
}

Runner add_designers(CLI::App& app) {
  auto plugins = std::make_shared<std::vector<std::string>>();
  CLI::App* sub =
      app.add_subcommand("designers", "List the designers with a one-line description each");
  sub->add_option("--plugin", *plugins, "designer plugin (shared library) to load; repeatable");
  return [plugins] { return run_designers(*plugins); };
}

}  // namespace ismc::cli
