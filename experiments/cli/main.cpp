// The ismc experiment runner. Exit codes: 0 success, 2 bad usage or input, 1 runtime failure.
#include <cstdlib>
#include <iostream>
#include <map>

#include "core/sim/lockstep.hpp"
#include "core/util/errors.hpp"
#include "core/util/version.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/cli/parallel.hpp"

namespace {

// The commands every MPI rank takes part in (the others run on rank 0 alone).
bool collective(CLI::App& app) {
  for (auto* sub : app.get_subcommands()) {
    if (sub->get_name() == "design") return true;
    if (sub->get_name() == "bench")
      for (auto* b : sub->get_subcommands())
        if (b->get_name() == "suite" || b->get_name() == "scaling") return true;
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  ismc::cli::ParallelSession session(&argc, &argv);
  const ismc::cli::World& world = ismc::cli::world();
  if (!session.refusal().empty()) {
    const char* r = std::getenv("OMPI_COMM_WORLD_RANK");
    if (!r || std::atoi(r) == 0) std::cerr << "ismc: error: " << session.refusal() << "\n";
    return 2;
  }
  CLI::App app{"ismc: integral sliding surface design on a Stewart platform"};
  app.option_defaults()->always_capture_default();  // --help shows every default
  app.set_version_flag("--version", [] {
    return std::string(ismc::kVersion) + "\n" + ismc::cli::parallel_note() + "\n" +
           ismc::kernel_compilers();
  });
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
  add(ismc::cli::add_landscape);
  add(ismc::cli::add_export);
  add(ismc::cli::add_plot);
  // every rank parses the same command line; only rank 0 prints what parsing says
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return world.rank == 0 ? app.exit(e) : 0;
  } catch (const CLI::ParseError& e) {
    if (world.rank == 0) app.exit(e);
    return 2;
  }
  const bool together = collective(app);
  if (!together && world.rank != 0) return 0;
  try {
    for (auto* sub : app.get_subcommands()) return runners.at(sub)();
  } catch (const ismc::cli::RankFailed& f) {
    if (!f.message.empty()) std::cerr << "ismc: " << f.message << "\n";
    return f.code;
  } catch (const ismc::InputError& e) {
    return ismc::cli::report_failure(together, 2, std::string("error: ") + e.what());
  } catch (const std::exception& e) {
    return ismc::cli::report_failure(together, 1, std::string("failure: ") + e.what());
  }
  return 0;
}
