#pragma once
// A suite over MPI ranks (docs/parallel.md#suites): rank 0 holds the list of pending runs and
// hands the next one to whichever rank is free (rank 0 runs them too, on its main thread, while
// a second thread answers the other ranks). Each rank does whole runs on its own threads (writing
// the run's fingerprint and streaming its history into the run folder, on a file system every
// rank sees) and sends the finished files back; rank 0 writes them atomically, result.json last,
// so a killed job resumes from the files like a 1-process suite.
#include "benchmarks/harness/suite.hpp"

namespace ismc::bench {

// Rank 0's scheduler for run_suite (its own runs print progress if asked); every other rank
// must be in serve_suite_runs with the same `out`.
SuiteScheduler mpi_suite_scheduler(const std::string& out, bool progress);
// A worker rank: do the runs rank 0 hands out until it says stop.
void serve_suite_runs(const SuiteSpec& spec, const std::string& out);

}  // namespace ismc::bench
