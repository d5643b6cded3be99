// The ismc experiment runner. Exit codes: 0 success, 2 bad usage or input, 1 runtime failure.
#include <iostream>
#include <map>

#include "core/util/errors.hpp"
#include "core/util/version.hpp"
#include "experiments/cli/commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"ismc: integral sliding surface design on a Stewart platform"};
  app.option_defaults()->always_capture_default();  // --help shows every default
  app.set_version_flag("--version", std::string(ismc::kVersion));
  app.require_subcommand(1);
  std::map<CLI::App*, ismc::cli::Runner> runners;
  auto add = [&](ismc::cli::Runner (*f)(CLI::App&)) {
    const std::size_t before = app.get_subcommands({}).size();
    ismc::cli::Runner r = f(app);
    runners[app.get_subcommands({}).at(before)] = r;
  };
  add(ismc::cli::add_dynamics);
  add(ismc::cli::add_simulate);
  add(ismc::cli::add_design);
  add(ismc::cli::add_designers);
  add(ismc::cli::add_bench);
  add(ismc::cli::add_reproduce);
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }
  try {
    for (auto* sub : app.get_subcommands()) return runners.at(sub)();
  } catch (const ismc::InputError& e) {
    std::cerr << "ismc: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "ismc: failure: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
