// parallel.hpp in a build without MPI: one process. Started by mpirun or srun as one of several
// ranks, it refuses to run, since every rank would do the whole job and write the same files.
#include <cstdlib>
#include <iostream>

#include "experiments/cli/parallel.hpp"

namespace ismc::cli {
namespace {

// The rank count a launcher announces to each rank it starts (mpirun of Open MPI, MPICH's PMI,
// srun), or 1. (Not SLURM_NTASKS: a batch script's own shell has it too.)
int launcher_ranks() {
  for (const char* var : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "SLURM_STEP_NUM_TASKS"}) {
    const char* v = std::getenv(var);
    if (v && std::atoi(v) > 1) return std::atoi(v);
  }
  return 1;
}

}  // namespace

ParallelSession::ParallelSession(int*, char***) {
  const int n = launcher_ranks();
  if (n > 1)
    refusal_ = "started as one of " + std::to_string(n) +
               " MPI ranks, but this ismc was built without MPI; install libopenmpi-dev and "
               "configure with -DISMC_WITH_MPI=ON, or run one process (use --threads)";
}

ParallelSession::~ParallelSession() = default;

const World& world() {
  static const World w;
  return w;
}

std::string parallel_note() {
  return "MPI: not built (install libopenmpi-dev, configure with -DISMC_WITH_MPI=ON)";
}

int report_failure(bool, int code, const std::string& message) {
  std::cerr << "ismc: " << message << "\n";
  return code;
}

std::optional<DesignOutcome> run_design_on_ranks(const Scenario& s, const DesignRequest& req) {
  return run_design(s, req);
}

std::optional<int> run_suite_on_ranks(const bench::SuiteSpec& spec, const std::string& out,
                                      bool progress, int max_runs, bench::SuiteShard shard,
                                      bool force) {
  return bench::run_suite(spec, out, progress, max_runs, shard, force);
}

std::optional<nlohmann::json> run_scaling_on_ranks(const Scenario& s, bench::ScalingOptions o) {
  return bench::run_scaling(s, o);
}

}  // namespace ismc::cli
