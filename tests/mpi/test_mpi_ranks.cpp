// Designs and suites over MPI ranks (issue 12 acceptance 2 and 3, docs/parallel.md): the same
// command under `mpirun -n 3` gives the same history.csv and result.json as one process (wall
// times aside), and an MPI suite killed part-way and resumed ends with the tables of an
// uninterrupted 1-process suite. Built and registered only with ISMC_WITH_MPI (label `mpi`).
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <thread>

#include "core/parallel/mpi_batch.hpp"
#include "tests/cli_support.hpp"
#include "tests/run_files.hpp"

extern char** environ;

namespace ismc {
namespace {

// mpirun refuses to start as root unless told; CI runs as root. In a container, Open MPI's
// shared-memory single-copy mode (CMA) may be forbidden: plain copies work everywhere.
void allow_root() {
  setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
  setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
  setenv("OMPI_MCA_btl_vader_single_copy_mechanism", "none", 0);
}

std::string mpirun(int ranks) {
  allow_root();
  return std::string(ISMC_MPIEXEC) + " --oversubscribe -n " + std::to_string(ranks) + " " +
         std::getenv("ISMC_BIN");
}

// `ismc ARGS` as one process, or under mpirun with `ranks` ranks
test::CliResult run(int ranks, const std::string& args) {
  if (ranks == 1) return test::run_cli(args);
  test::TempDir tmp;
  test::CliResult r;
  const std::string cmd =
      mpirun(ranks) + " " + args + " >" + tmp.file("out") + " 2>" + tmp.file("err");
  const int status = std::system(cmd.c_str());
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = test::slurp(tmp.file("out"));
  r.err = test::slurp(tmp.file("err"));
  return r;
}

// history.csv without its last column (wall_time, the only one that may differ)
std::string without_wall_times(const std::string& csv) {
  std::istringstream in(csv);
  std::string out, line;
  while (std::getline(in, line)) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

// result.json without what records how it ran: the wall time, and the rank count (checked to be
// the number of ranks, then dropped)
nlohmann::json result_without_wall_time(const std::string& path) {
  nlohmann::json j = nlohmann::json::parse(test::slurp(path));
  j.erase("wall_time_s");
  EXPECT_EQ(j["mpi_ranks"], path.find("/three/") != std::string::npos ? 3 : 1) << path;
  j.erase("mpi_ranks");
  return j;
}

long lines(const std::string& path) {
  const std::string t = test::slurp(path);
  return static_cast<long>(std::count(t.begin(), t.end(), '\n'));
}

void expect_same_design_on_three_ranks(const std::string& designer, const std::string& sets) {
  SCOPED_TRACE(designer);
  test::TempDir dir;
  const std::string args =
      "design --quiet --scenario experiments/scenarios/quick.yaml --budget 18 "
      "--seed 3 --designer " +
      designer + " " + sets + " --out ";
  const auto one = run(1, args + dir.file("one"));
  ASSERT_EQ(one.code, 0) << one.err;
  const auto three = run(3, args + dir.file("three"));
  ASSERT_EQ(three.code, 0) << three.err;
  const std::string h1 = test::slurp(dir.file("one/history.csv"));
  const std::string h3 = test::slurp(dir.file("three/history.csv"));
  const long evaluations =
      nlohmann::json::parse(test::slurp(dir.file("one/result.json")))["evaluations"];
  EXPECT_GE(evaluations, 14);  // two generations at least
  EXPECT_EQ(std::count(h1.begin(), h1.end(), '\n'), evaluations + 1) << h1;  // and the header
  EXPECT_EQ(without_wall_times(h1), without_wall_times(h3));
  EXPECT_EQ(result_without_wall_time(dir.file("one/result.json")),
            result_without_wall_time(dir.file("three/result.json")));
  EXPECT_EQ(test::slurp(dir.file("one/scenario.yaml")),
            test::slurp(dir.file("three/scenario.yaml")));
  // a multi-objective design's front (docs/multi_objective.md)
  EXPECT_EQ(test::slurp(dir.file("one/front.csv")), test::slurp(dir.file("three/front.csv")));
  if (designer.rfind("pagmo_mo:", 0) == 0) {
    EXPECT_GE(lines(dir.file("one/front.csv")), 2);  // a design at least
  }
}

// The shares of a batch (issue 21: hand out packs, not halves). Pinned cases worked by hand, then
// every batch size up to 70 on 1 to 5 ranks and pack widths 1, 2, 4, 8: the shares tile [0, n) in
// rank order, each starts on a pack boundary, and the ranks' pack counts differ by at most one.
TEST(MpiShares, EveryRankGetsWholePacksAndEveryPointOneRank) {
  using P = std::pair<int, int>;
  // a GA generation of 20 on 4 lanes: 2 packs on rank 0, 3 on rank 1 (halves would be 4 + 4 + 2)
  EXPECT_EQ(mpi::share_of(20, 0, 2, 4), P(0, 8));
  EXPECT_EQ(mpi::share_of(20, 1, 2, 4), P(8, 20));
  // on 8 lanes: one full pack on rank 0; a full and a half pack on rank 1
  EXPECT_EQ(mpi::share_of(20, 0, 2, 8), P(0, 8));
  EXPECT_EQ(mpi::share_of(20, 1, 2, 8), P(8, 20));
  // one point at a time (the scalar path): halves
  EXPECT_EQ(mpi::share_of(20, 0, 2, 1), P(0, 10));
  EXPECT_EQ(mpi::share_of(20, 1, 2, 1), P(10, 20));
  // fewer packs than ranks: the first ranks idle, the last one runs the pack
  EXPECT_EQ(mpi::share_of(3, 0, 3, 4), P(0, 0));
  EXPECT_EQ(mpi::share_of(3, 2, 3, 4), P(0, 3));
  for (int unit : {1, 2, 4, 8})
    for (int ranks = 1; ranks <= 5; ++ranks)
      for (int n = 0; n <= 70; ++n) {
        SCOPED_TRACE("n " + std::to_string(n) + ", ranks " + std::to_string(ranks) + ", unit " +
                     std::to_string(unit));
        int next = 0, fewest = n, most = 0;
        for (int r = 0; r < ranks; ++r) {
          const auto [b, e] = mpi::share_of(n, r, ranks, unit);
          EXPECT_EQ(b, next);
          EXPECT_LE(b, e);
          EXPECT_TRUE(b % unit == 0 || b == n);
          next = e;
          const int packs = (e - b + unit - 1) / unit;
          fewest = std::min(fewest, packs);
          most = std::max(most, packs);
        }
        EXPECT_EQ(next, n);
        EXPECT_LE(most - fewest, 1);
      }
}

TEST(MpiDesign, GaOnThreeRanksGivesTheOneProcessHistory) {
  expect_same_design_on_three_ranks("ga", "--set design.ga.population=7");
}

TEST(MpiDesign, NloptOnThreeRanksGivesTheOneProcessHistory) {
  expect_same_design_on_three_ranks("nlopt:GN_CRS2_LM", "--set design.nlopt.population=14");
}

TEST(MpiDesign, PagmoOnThreeRanksGivesTheOneProcessHistory) {
  expect_same_design_on_three_ranks("pagmo:sga", "--set design.pagmo.population=7 --threads 2");
}

TEST(MpiDesign, MultiObjectiveOnThreeRanksGivesTheOneProcessFront) {
  expect_same_design_on_three_ranks("pagmo_mo:nsga2",
                                    "--set 'fitness.objectives=[deviation, chattering]' "
                                    "--set design.pagmo_mo.population=8 --no-plots");
}

TEST(MpiDesign, BadInputOnEveryRankIsReportedOnceWithExitCode2) {
  test::TempDir dir;
  const auto r = run(3,
                     "design --quiet --scenario experiments/scenarios/quick.yaml --budget 0 "
                     "--out " +
                         dir.file("o"));
  EXPECT_EQ(r.code, 2) << r.err;
  const std::string needle = "--budget has value '0'";
  const auto first = r.err.find(needle);
  ASSERT_NE(first, std::string::npos) << r.err;
  EXPECT_EQ(r.err.find(needle, first + 1), std::string::npos) << "printed more than once:\n"
                                                              << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("o/history.csv")));
}

// (scenario paths in a suite file are relative to it: the repository's quick scenario by
// absolute path)
const std::string kSuite = R"(name: mpi-resume-test
budget: 80
seeds: [1, 2, 3, 4, 5]
threads: 1
designers: [ga, random, compass]
problems:
  - {name: quick, scenario: )" +
                           test::repo_file("experiments/scenarios/quick.yaml") + R"(,
     set: ["design.ga.population=4", "trajectory.duration=4"]}
)";

using test::count_results;

// Start `cmd` (through sh, exec'ed so the pid is mpirun's own) in a process group of its own, so
// that mpirun and its ranks can be killed at once, as a lost job is.
pid_t spawn(const std::string& cmd) {
  const std::string line = "exec " + cmd + " >/dev/null 2>&1";
  const char* argv[] = {"/bin/sh", "-c", line.c_str(), nullptr};
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attr, 0);
  pid_t pid = 0;
  EXPECT_EQ(posix_spawn(&pid, "/bin/sh", nullptr, &attr, const_cast<char**>(argv), environ), 0);
  posix_spawnattr_destroy(&attr);
  return pid;
}

TEST(MpiSuite, KilledAndResumedOnThreeRanksGivesTheTablesOfAnUninterruptedProcess) {
  test::TempDir dir;
  const std::string suite = dir.write("suite.yaml", kSuite);
  const std::string args = "bench suite --quiet --no-plots --suite " + suite + " --out ";
  const auto full = run(1, args + dir.file("full"));
  ASSERT_EQ(full.code, 0) << full.err;
  const int total = count_results(dir.file("full/runs"));
  ASSERT_EQ(total, 11);  // ga and random at 5 seeds, compass once

  // on 3 ranks: stopped after 3 runs (--max-runs), then killed (mpirun and every rank, SIGKILL)
  // once more runs are stored, then the same command again
  const std::string part = dir.file("part");
  const auto first = run(3, args + part + " --max-runs 3");
  ASSERT_EQ(first.code, 0) << first.err;
  EXPECT_EQ(count_results(part + "/runs"), 3);
  const pid_t pid = spawn(mpirun(3) + " " + args + part);
  // killed at the first run it stores: the later 7 runs take long enough that a loaded machine (3
  // ranks on 2 cores) cannot finish them between two looks (at 5 runs and 5 ms a look it once did;
  // at 1 s of trajectory a run, once the kernel got faster, they all finished before the kill)
  for (int i = 0; i < 30000 && count_results(part + "/runs") < 4; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  kill(-pid, SIGKILL);  // mpirun and every rank, at once
  int status = 0;
  waitpid(pid, &status, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const int before = count_results(part + "/runs");
  EXPECT_GE(before, 3);
  EXPECT_LT(before, total) << "the suite finished before it could be killed";
  const auto resumed = run(3, args + part);
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_EQ(count_results(part + "/runs"), total);
  for (const char* f :
       {"fixed_budget.csv", "ecdf.csv", "convergence.csv", "ranksum.csv", "summary.md"})
    EXPECT_EQ(test::slurp(dir.file(std::string("full/") + f)), test::slurp(part + "/" + f)) << f;
  for (const auto& e : std::filesystem::recursive_directory_iterator(part))
    EXPECT_NE(e.path().extension(), ".tmp") << e.path();
  // every run's files too (wall times aside)
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir.file("full/runs"))) {
    if (e.path().filename() != "history.csv") continue;
    const auto rel = std::filesystem::relative(e.path(), dir.file("full"));
    EXPECT_EQ(without_wall_times(test::slurp(e.path())),
              without_wall_times(test::slurp(part + "/" + rel.string())))
        << rel;
  }
}

}  // namespace
}  // namespace ismc
