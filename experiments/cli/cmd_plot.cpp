// `ismc plot DIR`: the figures of any folder the program writes (experiments/plots/plot_folder.py
// chooses them by what the folder holds: docs/outputs.md#figures).
#include <filesystem>
#include <iostream>

#include "core/util/errors.hpp"
#include "core/util/messages.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/cli/plots.hpp"

namespace ismc::cli {
namespace fs = std::filesystem;

namespace {

// The folder kinds plot_folder.py draws, by the files that make them (checked here so that a
// wrong folder is an input error, exit 2, before Python starts).
bool plottable(const std::string& dir) {
  auto has = [&](const char* f) { return fs::exists(fs::path(dir) / f); };
  return (has("summary.md") && has("runs")) || has("timeseries.csv") || has("slices.csv") ||
         (has("history.csv") && has("result.json"));
}

}  // namespace

Runner add_plot(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand(
      "plot",
      "Figures (PNG) of a folder the program wrote: a simulation's tracking errors, s/phi and "
      "switching forces; a design's convergence against the reference gains; a landscape's "
      "slices and scale map; a suite's convergence and ECDFs");
  sub->add_option("DIR", *dir, "a folder of ismc simulate, design, landscape or bench suite")
      ->required();
  return [dir] {
    const std::string allowed =
        "a folder of `ismc simulate` (timeseries.csv), `ismc design` (history.csv, result.json), "
        "`ismc landscape` (slices.csv) or `ismc bench suite` (summary.md, runs/)";
    if (!fs::is_directory(*dir))
      throw InputError(bad_value("DIR", "", *dir, allowed,
                                 fs::exists(*dir) ? "not a folder" : "no such folder"));
    if (!plottable(*dir))
      throw InputError(bad_value("DIR", "", *dir, allowed, "it holds none of their files"));
    run_plot_script("plot_folder.py", *dir);
    return 0;
  };
}

}  // namespace ismc::cli
