#pragma once
// The `ismc` program as one of several MPI ranks (docs/parallel.md). Implemented twice:
// parallel_mpi.cpp (built with ISMC_WITH_MPI) and parallel_serial.cpp (without MPI, one process,
// and a refusal when started as several ranks: each would do the whole job).
//
// Collective commands (`design`, `bench suite`, `bench scaling`) run on every rank; rank 0 alone
// prints and writes files. Every other command runs on rank 0 only.
#include <optional>
#include <string>

#include "benchmarks/harness/scaling.hpp"
#include "benchmarks/harness/suite.hpp"
#include "core/design/design_run.hpp"

namespace ismc::cli {

struct World {
  int rank = 0;
  int size = 1;
};

// Starts MPI for the life of the program (nothing without MPI).
class ParallelSession {
 public:
  ParallelSession(int* argc, char*** argv);
  ~ParallelSession();
  ParallelSession(const ParallelSession&) = delete;
  ParallelSession& operator=(const ParallelSession&) = delete;
  // Non-empty if this process must not run (a build without MPI started as one of several ranks).
  const std::string& refusal() const { return refusal_; }

 private:
  std::string refusal_;
};

const World& world();
// One line for --version: whether MPI was built, and which.
std::string parallel_note();

// A command failed on this rank: print `message` ("ismc: error: ...") and return the exit code
// `code`. For a collective command under MPI: before the ranks started working together, every
// rank learns every rank's code and all end cleanly with the worst (a bad input fails the same
// way everywhere, and only rank 0 prints it); after, the whole job is aborted, since other ranks
// may be waiting for this one.
int report_failure(bool collective, int code, const std::string& message);

// Thrown on the ranks that did not fail when another one reported a failure before the work
// began: exit with `code`, printing `message` if it is not empty.
struct RankFailed {
  int code;
  std::string message;
};

// `ismc design` over every rank: rank 0 runs the designer (its batches spread over the ranks)
// and returns the outcome; the others evaluate their shares and return nothing.
std::optional<DesignOutcome> run_design_on_ranks(const Scenario& s, const DesignRequest& req);

// `ismc bench suite` over every rank: runs handed out one at a time to whichever rank is free.
// Returns the number of runs done now on rank 0, nothing on the others.
std::optional<int> run_suite_on_ranks(const bench::SuiteSpec& spec, const std::string& out,
                                      bool progress, int max_runs, bench::SuiteShard shard,
                                      bool force);

// `ismc bench scaling` over every rank: at each thread count, one process and then all ranks.
// Returns the measurements on rank 0, nothing on the others.
std::optional<nlohmann::json> run_scaling_on_ranks(const Scenario& s, bench::ScalingOptions o);

}  // namespace ismc::cli
