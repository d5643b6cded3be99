// Designer suites (issue 6 acceptance 2 and 5): an interrupted suite resumes to the same tables;
// bad suite files are refused before any run.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "tests/cli_support.hpp"
#include "tests/run_files.hpp"

namespace ismc {
namespace {

// (scenario paths in a suite file are relative to it: the temporary suite files name the
// repository's quick scenario by absolute path)
const std::string kSuite = R"(name: resume-test
budget: 24
seeds: [1, 2, 3]
threads: 1
designers: [ga, random, compass]
problems:
  - {name: quick, scenario: )" +
                           test::repo_file("experiments/scenarios/quick.yaml") + R"(,
     set: ["design.ga.population=6"]}
  - {name: quick-chattering, scenario: )" +
                           test::repo_file("experiments/scenarios/quick.yaml") + R"(,
     set: ["design.ga.population=6", "fitness.factors=[c_s, unmatched, chattering]"]}
)";

using test::count_results;

// Every result.json under `dir` with its inode and modification time (ns).
std::map<std::string, std::pair<ino_t, long long>> result_files(const std::filesystem::path& dir) {
  std::map<std::string, std::pair<ino_t, long long>> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    if (e.path().filename() != "result.json") continue;
    struct stat st {};
    if (stat(e.path().c_str(), &st) != 0) continue;
    out[e.path().string()] = {st.st_ino, st.st_mtim.tv_sec * 1000000000LL + st.st_mtim.tv_nsec};
  }
  return out;
}

TEST(Suite, InterruptedSuiteResumesToTablesIdenticalToAnUninterruptedRun) {
  test::TempDir dir;
  const std::string suite = dir.write("suite.yaml", kSuite);
  const char* bin = std::getenv("ISMC_BIN");
  ASSERT_NE(bin, nullptr);
  // uninterrupted
  auto full = test::run_cli("bench suite --quiet --no-plots --suite " + suite + " --out " +
                            dir.file("full"));
  ASSERT_EQ(full.code, 0) << full.err;
  // interrupted: start it, kill it once some runs are done but not all, start it again
  const std::string part = dir.file("part");
  const std::string cmd = std::string(bin) + " bench suite --quiet --no-plots --suite " + suite +
                          " --out " + part + " >/dev/null 2>&1 & echo $!";
  FILE* p = popen(cmd.c_str(), "r");
  int pid = 0;
  ASSERT_EQ(fscanf(p, "%d", &pid), 1);
  pclose(p);
  for (int i = 0; i < 2000 && count_results(part + "/runs") < 4; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  kill(pid, SIGKILL);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const int before = count_results(part + "/runs");
  EXPECT_GE(before, 1);
  EXPECT_LT(before, 14) << "the suite finished before it could be interrupted";
  const auto kept = result_files(part + "/runs");
  auto resumed =
      test::run_cli("bench suite --quiet --no-plots --suite " + suite + " --out " + part);
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  // the runs finished before the interruption were kept, not run again (a rerun would replace
  // result.json by rename: a new inode and a new modification time)
  const auto after = result_files(part + "/runs");
  for (const auto& [path, id] : kept) {
    ASSERT_TRUE(after.count(path)) << path;
    EXPECT_EQ(after.at(path), id) << path << " was written again";
  }
  // 3 seeds x 2 problems for ga and random; compass does not use the seed: one run per problem
  EXPECT_EQ(count_results(part + "/runs"), 14);
  const std::string md = test::slurp(part + "/summary.md");
  EXPECT_NE(md.find("14 of 14 runs finished"), std::string::npos) << md;
  // one run, reported as one (not as 3 copies: issue 11, no pseudo-replication)
  EXPECT_NE(md.find("| compass (1) | 1 |"), std::string::npos) << md;
  EXPECT_EQ(md.find("rerun the command"), std::string::npos) << md;  // not called partial
  for (const char* f :
       {"fixed_budget.csv", "ecdf.csv", "convergence.csv", "ranksum.csv", "summary.md"})
    EXPECT_EQ(test::slurp(dir.file(std::string("full/") + f)), test::slurp(part + "/" + f)) << f;
  // no half-written file anywhere
  for (const auto& e : std::filesystem::recursive_directory_iterator(part))
    EXPECT_NE(e.path().extension(), ".tmp") << e.path();

  // split in two shards sharing one folder: each takes its own runs, together the same tables
  const std::string sharded = dir.file("sharded");
  auto first = test::run_cli("bench suite --quiet --no-plots --shard 1/2 --suite " + suite +
                             " --out " + sharded);
  ASSERT_EQ(first.code, 0) << first.err;
  EXPECT_EQ(count_results(sharded + "/runs"), 7);
  auto second = test::run_cli("bench suite --quiet --no-plots --shard 2/2 --suite " + suite +
                              " --out " + sharded);
  ASSERT_EQ(second.code, 0) << second.err;
  EXPECT_EQ(count_results(sharded + "/runs"), 14);
  for (const char* f :
       {"fixed_budget.csv", "ecdf.csv", "convergence.csv", "ranksum.csv", "summary.md"})
    EXPECT_EQ(test::slurp(dir.file(std::string("full/") + f)), test::slurp(sharded + "/" + f)) << f;
}

// A CSV without one column (the wall time, which differs between two runs of the same suite).
std::string without_column(const std::string& csv, const std::string& name) {
  std::istringstream in(csv);
  std::string out, line;
  long drop = -1;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::istringstream row(line);
    for (std::string c; std::getline(row, c, ',');) cells.push_back(c);
    if (drop < 0) drop = std::find(cells.begin(), cells.end(), name) - cells.begin();
    for (long i = 0; i < static_cast<long>(cells.size()); ++i)
      if (i != drop) out += cells[static_cast<std::size_t>(i)] + ",";
    out += "\n";
  }
  return out;
}

// Issue 23 item 6 (compact suites): with `histories: gzip` each finished run keeps only
// history.csv.gz, which gzip itself (not ismc's reader) decompresses to the plain suite's
// history.csv (but for the wall times); the summary tables and the export are those of the plain
// suite; a damaged file is refused naming it, exit 2.
TEST(Suite, GzipHistoriesDecompressToThePlainHistoryAndGiveTheSameTables) {
  test::TempDir dir;
  const std::string plain = dir.write("plain.yaml", kSuite);
  const std::string packed = dir.write("packed.yaml", kSuite + "histories: gzip\n");
  ASSERT_EQ(test::run_cli("bench suite --quiet --no-plots --suite " + plain + " --out " +
                          dir.file("plain"))
                .code,
            0);
  const auto r = test::run_cli("bench suite --quiet --no-plots --suite " + packed + " --out " +
                               dir.file("packed"));
  ASSERT_EQ(r.code, 0) << r.err;
  int compressed = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir.file("packed/runs"))) {
    if (e.path().filename() != "result.json") continue;
    const auto run = e.path().parent_path();
    EXPECT_FALSE(std::filesystem::exists(run / "history.csv")) << run;
    const std::string rel = std::filesystem::relative(run, dir.file("packed")).string();
    FILE* p = popen(("gzip -dc " + (run / "history.csv.gz").string()).c_str(), "r");
    ASSERT_NE(p, nullptr);
    std::string text;
    char buf[4096];
    for (std::size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) text.append(buf, n);
    EXPECT_EQ(pclose(p), 0) << rel;
    EXPECT_EQ(without_column(text, "wall_time"),
              without_column(test::slurp(dir.file("plain/" + rel + "/history.csv")), "wall_time"))
        << rel;
    ++compressed;
  }
  EXPECT_EQ(compressed, 14);
  for (const char* f :
       {"fixed_budget.csv", "ecdf.csv", "convergence.csv", "ranksum.csv", "summary.md"})
    EXPECT_EQ(test::slurp(dir.file(std::string("plain/") + f)),
              test::slurp(dir.file(std::string("packed/") + f)))
        << f;
  // --summary-only --threads 3 writes the same summary: those threads are only the summary's own
  // evaluations', and it still reports the suite file's threads as the runs' (a mislabel once)
  const std::string summary = test::slurp(dir.file("plain/summary.md"));
  ASSERT_NE(summary.find(" 1 thread(s)."), std::string::npos) << summary;
  const auto again =
      test::run_cli("bench suite --quiet --no-plots --summary-only --threads 3 --suite " + plain +
                    " --out " + dir.file("plain"));
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_EQ(test::slurp(dir.file("plain/summary.md")), summary);
  const auto ex_plain = test::run_cli("export " + dir.file("plain"));
  const auto ex_packed = test::run_cli("export " + dir.file("packed"));
  ASSERT_EQ(ex_packed.code, 0) << ex_packed.err;
  EXPECT_EQ(without_column(ex_plain.out, "wall_time_s"),
            without_column(ex_packed.out, "wall_time_s"));
  // (distinct_points comes from each history: equal rows mean the .gz files were read)
  // a damaged history is named
  const std::string victim = dir.file("packed/runs/quick/ga/seed-1/history.csv.gz");
  dir.write("packed/runs/quick/ga/seed-1/history.csv.gz", "not gzip at all, but long enough");
  const auto bad = test::run_cli("bench suite --quiet --no-plots --summary-only --suite " + packed +
                                 " --out " + dir.file("packed"));
  EXPECT_EQ(bad.code, 2) << bad.err;
  EXPECT_NE(bad.err.find(victim), std::string::npos) << bad.err;
}

// Issue 26 item 5: SIGINT during a suite stops the run in progress after its batch, keeps its
// logged evaluations (no result.json), writes the partial summary, says what is kept and the
// command that resumes, and exits 128 + SIGINT; the resumed suite ends with the uninterrupted
// run's history and result.
TEST(Suite, SigintKeepsTheLoggedEvaluationsWritesThePartialSummaryAndSaysHowToResume) {
  test::TempDir dir;
  const std::string suite =
      dir.write("suite.yaml",
                "name: sigint\nbudget: 1200\nseeds: [1]\nthreads: 1\n"
                "designers: [random]\nproblems:\n  - {name: quick, scenario: " +
                    test::repo_file("experiments/scenarios/quick.yaml") +
                    ", set: [\"design.random.batch=4\"]}\n");
  const auto full = test::run_cli("bench suite --quiet --no-plots --suite " + suite + " --out " +
                                  dir.file("full"));
  ASSERT_EQ(full.code, 0) << full.err;
  const std::string part = dir.file("part");
  const std::string run = part + "/runs/quick/random/seed-1";
  const pid_t pid =
      test::spawn_cli({"bench", "suite", "--no-plots", "--suite", suite, "--out", part},
                      dir.file("o"), dir.file("e"));
  auto rows = [](const std::string& path) {
    const std::string t = test::slurp(path);
    return static_cast<long>(std::count(t.begin(), t.end(), '\n'));
  };
  for (int i = 0; i < 20000 && rows(run + "/history.csv") < 1 + 3 * 4; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  kill(pid, SIGINT);
  const int code = test::wait_cli(pid);
  const std::string err = test::slurp(dir.file("e"));
  EXPECT_EQ(code, 128 + SIGINT) << err;
  ASSERT_FALSE(std::filesystem::exists(run + "/result.json")) << "finished before the interrupt";
  const long kept = rows(run + "/history.csv") - 1;
  EXPECT_GE(kept, 12);
  EXPECT_NE(err.find("suite: interrupted: 0 of 1 runs are finished and kept; the run in progress "
                     "keeps its " +
                     std::to_string(kept) + " logged evaluations"),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("Resume with the same command: ismc bench suite --suite " + suite + " --out " +
                     part),
            std::string::npos)
      << err;
  EXPECT_NE(test::slurp(part + "/summary.md").find("0 of 1 runs finished"), std::string::npos);

  const auto resumed =
      test::run_cli("bench suite --quiet --no-plots --suite " + suite + " --out " + part);
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_EQ(without_column(test::slurp(run + "/history.csv"), "wall_time"),
            without_column(test::slurp(dir.file("full/runs/quick/random/seed-1/history.csv")),
                           "wall_time"));
  for (const char* f : {"fixed_budget.csv", "ranksum.csv", "ecdf.csv", "convergence.csv"})
    EXPECT_EQ(test::slurp(dir.file(std::string("full/") + f)), test::slurp(part + "/" + f)) << f;
}

// Issue 23 item 1: a problem on a shorter horizon than the 10 s task (quick.yaml: 1 s) has each
// best design re-evaluated on the full task; the value is the one `simulate --design` gives the
// run's design on the scenario at 10 s, and the reference gains score exp(-2) there.
TEST(Suite, AShortHorizonProblemsDesignsAreReEvaluatedOnTheFullTask) {
  test::TempDir dir;
  const std::string suite =
      dir.write("suite.yaml",
                "name: full\nbudget: 4\nseeds: [1]\nthreads: 1\n"
                "designers: [random]\nproblems:\n  - {name: quick, scenario: " +
                    test::repo_file("experiments/scenarios/quick.yaml") + "}\n");
  ASSERT_EQ(
      test::run_cli("bench suite --quiet --no-plots --suite " + suite + " --out " + dir.file("o"))
          .code,
      0);
  const std::string md = test::slurp(dir.file("o/summary.md"));
  EXPECT_NE(md.find("### Re-evaluated on the full task"), std::string::npos) << md;
  std::istringstream csv(test::slurp(dir.file("o/full_task.csv")));
  std::string header, row;
  std::getline(csv, header);
  std::getline(csv, row);
  EXPECT_EQ(header,
            "problem,designer,seed,in_sample,held_out,reference_held_out,"
            "loses_to_reference");
  std::vector<std::string> cells;
  std::istringstream r(row);
  for (std::string c; std::getline(r, c, ',');) cells.push_back(c);
  ASSERT_EQ(cells.size(), 7u) << row;
  const std::string run = dir.file("o/runs/quick/random/seed-1");
  const auto sim = test::run_cli("simulate --quiet --design " + run +
                                 " --set trajectory.duration=10 --out " + dir.file("s"));
  ASSERT_EQ(sim.code, 0) << sim.err;
  const auto m = nlohmann::json::parse(test::slurp(dir.file("s/metrics.json")));
  const double on_task = m["design"]["fitness"].get<double>();
  EXPECT_NEAR(std::stod(cells[4]), on_task, 1e-5 * std::max(on_task, 1e-300)) << row;
  EXPECT_NEAR(std::stod(cells[5]), std::exp(-2.0), 1e-6);
  const auto cached = nlohmann::json::parse(test::slurp(run + "/full_task.json"));
  EXPECT_EQ(cached["fitness"][0].get<double>(), on_task);  // every digit, in the cache
}

TEST(Suite, MaxRunsDoesAPartAndTheSummarySaysHowMuchIsFinished) {
  test::TempDir dir;
  const std::string suite = dir.write("suite.yaml", kSuite);
  const std::string out = dir.file("o");
  auto part = test::run_cli("bench suite --quiet --no-plots --max-runs 2 --suite " + suite +
                            " --out " + out);
  ASSERT_EQ(part.code, 0) << part.err;
  EXPECT_EQ(count_results(out + "/runs"), 2);
  const std::string md = test::slurp(out + "/summary.md");
  EXPECT_NE(md.find("2 of 14 runs finished"), std::string::npos) << md;
  EXPECT_NE(md.find("rerun the command"), std::string::npos) << md;
  auto none = test::run_cli("bench suite --quiet --no-plots --max-runs 0 --suite " + suite +
                            " --out " + out);
  ASSERT_EQ(none.code, 0) << none.err;
  EXPECT_EQ(count_results(out + "/runs"), 2);  // summarises only
}

// A suite's run folder is a design folder (issue 26 item 5): `simulate --design` reruns its best
// design on the problem's own scenario, overrides included, and gets the run's terms.
TEST(Suite, ARunFolderIsADesignFolderThatSimulateReruns) {
  test::TempDir dir;
  const std::string suite = dir.write("suite.yaml", kSuite);
  const std::string out = dir.file("o");
  ASSERT_EQ(test::run_cli("bench suite --quiet --no-plots --max-runs 14 --suite " + suite +
                          " --out " + out)
                .code,
            0);
  // quick-chattering's overrides (factors with chattering) must come back from scenario.yaml
  const std::string run = out + "/runs/quick-chattering/random/seed-1";
  ASSERT_TRUE(std::filesystem::exists(run + "/scenario.yaml"));
  const auto sim = test::run_cli("simulate --quiet --design " + run + " --out " + dir.file("s"));
  ASSERT_EQ(sim.code, 0) << sim.err;
  const auto result = nlohmann::json::parse(test::slurp(run + "/result.json"));
  const auto metrics = nlohmann::json::parse(test::slurp(dir.file("s/metrics.json")));
  EXPECT_EQ(metrics["terms"]["c_s"], result["terms"]["c_s"]);
  EXPECT_EQ(metrics["terms"]["chattering"], result["terms"]["chattering"]);
  EXPECT_EQ(test::slurp(run + "/scenario.yaml").find("chattering") != std::string::npos, true);
}

// --reevaluate (docs/suites.md#re-evaluation): every finished run's best design evaluated again
// gives its recorded fitness and terms bit for bit, so the command exits 0; a recorded fitness one
// ulp off is found, named in reevaluation.csv with its relative change, and the command exits 1.
TEST(Suite, ReevaluateFindsEveryRunsRecordedBitsAndAFitnessOneUlpOff) {
  test::TempDir dir;
  const std::string suite = dir.write("suite.yaml", kSuite);
  const std::string out = dir.file("o");
  ASSERT_EQ(test::run_cli("bench suite --quiet --no-plots --max-runs 4 --suite " + suite +
                          " --out " + out)
                .code,
            0);
  const auto same = test::run_cli("bench suite --reevaluate --suite " + suite + " --out " + out);
  EXPECT_EQ(same.code, 0) << same.out << same.err;
  EXPECT_NE(same.out.find("4 of 4 runs the same bit for bit"), std::string::npos) << same.out;
  // one run's recorded fitness moved by one ulp
  const std::string run = out + "/runs/quick/random/seed-1/result.json";
  auto result = nlohmann::json::parse(test::slurp(run));
  const double f = result["fitness"].get<double>();
  ASSERT_GT(f, 0.0);
  result["fitness"] = std::nextafter(f, 1.0);
  std::ofstream(run) << result.dump(2);
  const auto moved = test::run_cli("bench suite --reevaluate --suite " + suite + " --out " + out);
  EXPECT_EQ(moved.code, 1) << moved.out << moved.err;
  EXPECT_NE(moved.out.find("3 of 4 runs the same bit for bit"), std::string::npos) << moved.out;
  EXPECT_NE(moved.out.find("(quick random seed 1)"), std::string::npos) << moved.out;
  const std::string csv = test::slurp(out + "/reevaluation.csv");
  EXPECT_NE(csv.find("\nquick,random,1,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",no\n"), std::string::npos) << csv;
  const auto none =
      test::run_cli("bench suite --reevaluate --suite " + suite + " --out " + dir.file("empty"));
  EXPECT_EQ(none.code, 2) << none.err;
  EXPECT_NE(none.err.find("it holds no runs/ folder"), std::string::npos) << none.err;
}

// Every committed suite file of the command line is valid: designers known, scenarios and
// overrides load. (benchmarks/suites/python/suite.yaml names designers its Python driver
// registers: tests/python/test_module.py loads it.)
TEST(Suite, EveryCommittedSuiteFileLoads) {
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator("benchmarks/suites")) {
    if (e.path().extension() != ".yaml") continue;
    ++files;
    test::TempDir dir;
    const auto r = test::run_cli("bench suite --quiet --no-plots --max-runs 0 --suite " +
                                 e.path().string() + " --out " + dir.file("o"));
    EXPECT_EQ(r.code, 0) << e.path() << ": " << r.err;
    EXPECT_NE(test::slurp(dir.file("o/summary.md")).find(" runs finished"), std::string::npos);
  }
  EXPECT_GE(files, 3);
}

TEST(Suite, MalformedShardRefusedBeforeAnyRun) {
  for (const char* bad : {"3/2", "0/2", "1/0", "1-2", "1/2x"}) {
    test::TempDir dir;
    const std::string suite = dir.write("suite.yaml", kSuite);
    const auto r = test::run_cli(std::string("bench suite --quiet --no-plots --shard ") + bad +
                                 " --suite " + suite + " --out " + dir.file("o"));
    EXPECT_EQ(r.code, 2) << bad << ": " << r.err;
    EXPECT_NE(r.err.find("--shard"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(bad), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("1 <= K <= N"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir.file("o/runs")));
  }
}

void expect_refused(const std::string& text, const std::vector<std::string>& needles) {
  test::TempDir dir;
  const std::string suite = dir.write("suite.yaml", text);
  const auto r =
      test::run_cli("bench suite --quiet --no-plots --suite " + suite + " --out " + dir.file("o"));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find(suite), std::string::npos) << "the message does not name the file:\n"
                                                  << r.err;
  for (const auto& n : needles) EXPECT_NE(r.err.find(n), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("o/runs")));  // refused before any run
}

TEST(Suite, UnknownDesignerRefusedBeforeAnyRun) {
  expect_refused(
      "budget: 10\nseeds: [1]\ndesigners: [ga, annealing]\n"
      "problems: [{name: q, scenario: " +
          test::repo_file("experiments/scenarios/quick.yaml") + "}]\n",
      {"designers[1]", "annealing", "known designers"});
}
TEST(Suite, NegativeBudgetRefused) {
  expect_refused(
      "budget: -5\nseeds: [1]\ndesigners: [ga]\n"
      "problems: [{name: q, scenario: " +
          test::repo_file("experiments/scenarios/quick.yaml") + "}]\n",
      {"budget", "-5", ">= 1"});
}
TEST(Suite, NoSeedsRefused) {
  expect_refused(
      "budget: 10\nseeds: []\ndesigners: [ga]\n"
      "problems: [{name: q, scenario: " +
          test::repo_file("experiments/scenarios/quick.yaml") + "}]\n",
      {"seeds", "non-empty"});
}

// Issue 15 acceptance 5: a suite shows each run's progress (iteration, evaluations, best, ETA)
// from its first tenth on, and the overall count the summary will use.
TEST(Suite, ProgressLinesWithinTheFirstTenthOfEveryRun) {
  test::TempDir dir;
  const std::string suite =
      dir.write("suite.yaml",
                "budget: 60\nseeds: [1]\ndesigners: [random, ga]\n"
                "problems:\n  - {name: quick, scenario: " +
                    test::repo_file("experiments/scenarios/quick.yaml") +
                    ", set: [design.random.batch=5, design.ga.population=5]}\n");
  const auto r =
      test::run_cli("bench suite --no-plots --suite " + suite + " --out " + dir.file("o"));
  ASSERT_EQ(r.code, 0) << r.err;
  for (const std::string run :
       {"suite: run 1/2 quick random seed 1", "suite: run 2/2 quick ga seed 1"}) {
    const auto at = r.err.find(run + ": iteration ");
    ASSERT_NE(at, std::string::npos) << run << "\n" << r.err;
    const std::string line = r.err.substr(at, r.err.find('\n', at) - at);
    long used = 0, budget = 0;
    ASSERT_EQ(std::sscanf(line.c_str() + line.find("evaluations "), "evaluations %ld/%ld", &used,
                          &budget),
              2)
        << line;
    EXPECT_EQ(budget, 60) << line;
    EXPECT_LE(used, 6) << "first progress line after more than 10 % of the run: " << line;
    for (const char* part : {"best fitness", "ETA"})
      EXPECT_NE(line.find(part), std::string::npos) << line;
  }
  EXPECT_NE(r.err.find("1 of 2 runs finished, the summary will use them"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("2 of 2 runs finished, the summary will use them"), std::string::npos)
      << r.err;
}

}  // namespace
}  // namespace ismc
