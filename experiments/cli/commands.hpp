#pragma once
// Each subcommand of the `ismc` program registers itself on the app and returns its runner.
#include <CLI/CLI.hpp>
#include <functional>

namespace ismc::cli {

using Runner = std::function<int()>;

Runner add_dynamics(CLI::App& app);
Runner add_simulate(CLI::App& app);
Runner add_design(CLI::App& app);
Runner add_designers(CLI::App& app);
Runner add_bench(CLI::App& app);
Runner add_reproduce(CLI::App& app);
Runner add_landscape(CLI::App& app);
Runner add_export(CLI::App& app);
Runner add_plot(CLI::App& app);

}  // namespace ismc::cli
