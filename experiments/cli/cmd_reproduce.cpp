// `ismc reproduce`: the paper reproduction, the README's main job.
#include <iostream>

#include "experiments/cli/commands.hpp"
#include "experiments/cli/plots.hpp"
#include "experiments/reproduction/reproduction.hpp"

namespace ismc::cli {

Runner add_reproduce(CLI::App& app) {
  auto o = std::make_shared<repro::Options>();
  auto no_plots = std::make_shared<bool>(false);
  auto quiet = std::make_shared<bool>(false);
  CLI::App* sub =
      app.add_subcommand("reproduce", "Reproduce the paper's tables and figures (REPORT.md)");
  sub->add_flag("--quick", o->quick,
                "the same pipeline on a short horizon with tiny budgets (tests)");
  sub->add_option("--out", o->out, "output directory")->required();
  sub->add_option("--scenario", o->scenario,
                  "scenario (default: experiments/scenarios/paper.yaml, or quick.yaml)");
  sub->add_option("--threads", o->threads, "OpenMP threads")->check(CLI::PositiveNumber);
  sub->add_option("--seed", o->seed, "GA seed");
  sub->add_option("--seed-designs", o->seed_designs,
                  "folder of the same GA's runs at other seeds (seed-K/result.json): every claim "
                  "is judged again on each; empty: none");
  sub->add_option("--controllers-suite", o->controllers_suite,
                  "the committed suite of both controllers designed (its runs/ are read for the "
                  "report; missing: the report says so)");
  sub->add_option("--fronts-suite", o->fronts_suite,
                  "the committed fronts suite (its hypervolume.csv is read for the report)");
  sub->add_option("--all-fronts", o->all_fronts,
                  "the four controllers' committed fronts (benchmarks/fronts/all_controllers.py; "
                  "its summary.json is read for the report)");
  sub->add_option("--plant", o->plant,
                  "plant engine of the design, the u_m study and the slices: closed-form | mujoco "
                  "(the comparison runs on the scenario's plant and, if built, also on MuJoCo)");
  sub->add_flag("--no-plots", *no_plots, "skip the matplotlib figures");
  sub->add_flag("--quiet", *quiet, "no progress on stderr");
  return [o, no_plots, quiet] {
    o->plots = !*no_plots;
    o->progress = !*quiet;
    const repro::Reproduction r = repro::run(*o);
    repro::write_outputs(r);
    if (o->plots) run_plot_script("plot_reproduction.py", o->out);
    std::cout << "reproduce: report in " << o->out << "/REPORT.md\n";
    return 0;
  };
}

}  // namespace ismc::cli
