// parallel.hpp with MPI (built with ISMC_WITH_MPI).
#include <mpi.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <vector>

#include "benchmarks/harness/suite_mpi.hpp"
#include "core/parallel/mpi_batch.hpp"
#include "core/parallel/mpi_wire.hpp"
#include "core/util/errors.hpp"
#include "experiments/cli/parallel.hpp"

namespace ismc::cli {
namespace {

World g_world;
bool g_together = false;  // the ranks have started working together (see report_failure)

// Every rank's exit code so far (0: fine), gathered on every rank.
std::vector<int> gather_codes(int mine) {
  std::vector<int> codes(static_cast<std::size_t>(g_world.size));
  MPI_Request req;
  MPI_Iallgather(&mine, 1, MPI_INT, codes.data(), 1, MPI_INT, MPI_COMM_WORLD, &req);
  mpi::wait(req, MPI_STATUS_IGNORE, 20000);  // without holding a core while others compute
  return codes;
}

// Every rank calls this once, when it is ready to work with the others: if a rank has failed
// before (report_failure), all learn it here and stop with the worst code.
void start_together() {
  if (g_together) return;
  const std::vector<int> codes = gather_codes(0);
  const int worst = *std::max_element(codes.begin(), codes.end());
  if (worst == 0) {
    g_together = true;
    return;
  }
  std::string failed;
  for (int r = 0; r < g_world.size; ++r)
    if (codes[r] != 0) failed += (failed.empty() ? "" : ", ") + std::to_string(r);
  throw RankFailed{worst, g_world.rank == 0 ? "error: rank(s) " + failed +
                                                  " failed before the work began (see above)"
                                            : ""};
}

// Started by a launcher (mpirun, mpiexec, srun)? Only then is MPI initialised: a plain
// `ismc ...` stays one process and does not pay MPI's start-up (about 2 s for a singleton).
bool launched_as_rank() {
  for (const char* var : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(var)) return true;
  return false;
}

bool g_initialised = false;

}  // namespace

ParallelSession::ParallelSession(int* argc, char*** argv) {
  if (!launched_as_rank()) return;
  int provided = 0;
  // serialized: rank 0 of a suite hands out runs on a second thread while its first one computes
  MPI_Init_thread(argc, argv, MPI_THREAD_SERIALIZED, &provided);
  g_initialised = true;
  g_world.rank = mpi::rank();
  g_world.size = mpi::size();
}

ParallelSession::~ParallelSession() {
  if (!g_initialised) return;
  // wait for every rank without holding a core (MPI_Finalize may busy-wait), then end
  MPI_Request req;
  MPI_Ibarrier(MPI_COMM_WORLD, &req);
  mpi::wait(req, MPI_STATUS_IGNORE, 20000);
  mpi::finalize();
}

const World& world() { return g_world; }

std::string parallel_note() {
  char lib[MPI_MAX_LIBRARY_VERSION_STRING];
  int len = 0;
  MPI_Get_library_version(lib, &len);
  std::string v(lib, static_cast<std::size_t>(len));
  v = v.substr(0, v.find_first_of(",\n"));
  return "MPI: " + v +
         (g_initialised ? " (" + std::to_string(g_world.size) + " rank(s) in this job)"
                        : " (one process: start under mpirun or srun for ranks)");
}

int report_failure(bool collective, int code, const std::string& message) {
  const std::string who =
      g_world.rank == 0 ? "ismc: " : "ismc (rank " + std::to_string(g_world.rank) + "): ";
  if (!collective || g_world.size == 1) {
    std::cerr << "ismc: " << message << "\n";
    return code;
  }
  if (g_together) {  // other ranks may be waiting for this one
    std::cerr << who << message << "\n";
    std::cerr.flush();
    MPI_Abort(MPI_COMM_WORLD, code);
  }
  const std::vector<int> codes = gather_codes(code);
  if (g_world.rank == 0 || codes[0] == 0) std::cerr << who << message << "\n";
  return *std::max_element(codes.begin(), codes.end());
}

std::optional<DesignOutcome> run_design_on_ranks(const Scenario& s, const DesignRequest& req) {
  if (g_world.size == 1) return run_design(s, req);
  if (g_world.rank != 0) {
    check_design_request(s, req);
    const DesignProblem problem(s, req.threads);
    start_together();
    mpi::serve_batches(problem.batch);
    return std::nullopt;
  }
  DesignRequest spread = req;
  spread.ranks = g_world.size;
  spread.distribute = [](const BatchEvaluator& local) -> std::unique_ptr<Objective> {
    start_together();
    return std::make_unique<mpi::MpiBatchEvaluator>(local);
  };
  return run_design(s, spread);
}

std::optional<int> run_suite_on_ranks(const bench::SuiteSpec& spec, const std::string& out,
                                      bool progress, int max_runs, bench::SuiteShard shard,
                                      bool force) {
  if (g_world.size == 1) return bench::run_suite(spec, out, progress, max_runs, shard, force);
  if (g_world.rank != 0) {
    start_together();
    bench::serve_suite_runs(spec, out);
    return std::nullopt;
  }
  const bench::SuiteScheduler mpi = bench::mpi_suite_scheduler(out, progress);
  return bench::run_suite(spec, out, progress, max_runs, shard, force,
                          [&](const bench::SuiteSpec& sp, const std::vector<bench::SuiteRun>& runs,
                              const bench::RunStore& store) {
                            start_together();
                            mpi(sp, runs, store);
                          });
}

std::optional<nlohmann::json> run_scaling_on_ranks(const Scenario& s, bench::ScalingOptions o) {
  if (g_world.size == 1) return bench::run_scaling(s, o);
  if (g_world.rank != 0) {
    bench::serve_scaling(s, o, [](const BatchEvaluator& b) {
      start_together();  // the first time: after this rank has built the problem
      mpi::serve_batches(b);
    });
    return std::nullopt;
  }
  o.ranks = g_world.size;
  o.distribute = [](const BatchEvaluator& local) -> std::unique_ptr<Objective> {
    start_together();
    return std::make_unique<mpi::MpiBatchEvaluator>(local);
  };
  return bench::run_scaling(s, o);
}

}  // namespace ismc::cli
