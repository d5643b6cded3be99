// Run fingerprints and whole-suite validation (issue 15 acceptance 1 and 2): a suite, `design` or
// `simulate` never reuses or mixes a folder made with something else (exit 2 naming the
// difference; --force moves it aside), and every suite-file defect is refused before any run,
// with nothing written.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "core/io/run_folder.hpp"
#include "tests/cli_support.hpp"

namespace ismc {
namespace {
namespace fs = std::filesystem;

const std::string kQuick = test::repo_file("experiments/scenarios/quick.yaml");

// A small suite on the quick scenario: 2 designers x 2 seeds, `extra` appended to the problem's
// set list, another budget or scenario when asked.
std::string suite_text(long budget = 12, const std::string& scenario = kQuick,
                       const std::string& extra = "") {
  return "name: fp\nbudget: " + std::to_string(budget) +
         "\nseeds: [1, 2]\nthreads: 1\ndesigners: [random, ga]\nproblems:\n"
         "  - {name: quick, scenario: " +
         scenario + ", set: [\"design.ga.population=4\", \"design.random.batch=4\"" + extra +
         "]}\n";
}

test::CliResult suite(const std::string& file, const std::string& out,
                      const std::string& flags = "") {
  return test::run_cli("bench suite --quiet --no-plots " + flags + " --suite " + file + " --out " +
                       out);
}

const char* kTables[] = {"fixed_budget.csv", "ecdf.csv", "convergence.csv", "ranksum.csv",
                         "summary.md"};

TEST(RunFolders,
     SuiteResumeRefusesRunsOfAnotherBudgetScenarioSetListOrOptionAndForceMovesThemAside) {
  test::TempDir dir;
  const std::string out = dir.file("out");
  ASSERT_EQ(suite(dir.write("s.yaml", suite_text()), out).code, 0);
  const std::string first = test::slurp(out + "/runs/quick/ga/seed-1/result.json");
  ASSERT_FALSE(first.empty());
  // a longer scenario file
  const std::string longer =
      dir.write("longer.yaml", test::slurp(kQuick) + "\n# longer\nfitness: {s0_limit: 1.0e-5}\n");
  struct Case {
    std::string name, text, needle;
  };
  const std::vector<Case> cases{
      {"budget", suite_text(16), "design.budget: 12 in the run, 16 now"},
      {"scenario", suite_text(12, longer), "fitness.s0_limit: 1e-06 in the run, 1e-05 now"},
      {"set list", suite_text(12, kQuick, ", \"simulation.log_every=2\""),
       "simulation.log_every: 1 in the run, 2 now"},
      {"designer option", suite_text(12, kQuick, ", \"design.ga.mutation_rate=0.5\""),
       "design.ga.mutation_rate: 0.01 in the run, 0.5 now"}};
  for (const auto& c : cases) {
    const auto r = suite(dir.write("changed.yaml", c.text), out);
    EXPECT_EQ(r.code, 2) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(c.needle), std::string::npos) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find("runs/quick/"), std::string::npos) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find("--force"), std::string::npos) << c.name << ": " << r.err;
    // nothing touched
    EXPECT_EQ(test::slurp(out + "/runs/quick/ga/seed-1/result.json"), first) << c.name;
    EXPECT_FALSE(fs::exists(out + "/stale-1")) << c.name;
  }
  // --force: the stale runs are moved aside, and the tables are those of a clean run
  const std::string s16 = dir.write("s16.yaml", suite_text(16));
  const auto forced = suite(s16, out, "--force");
  ASSERT_EQ(forced.code, 0) << forced.err;
  EXPECT_EQ(test::slurp(out + "/stale-1/runs/quick/ga/seed-1/result.json"), first);
  ASSERT_EQ(suite(s16, dir.file("clean")).code, 0);
  for (const char* f : kTables)
    EXPECT_EQ(test::slurp(out + "/" + f), test::slurp(dir.file("clean/") + f)) << f;
  EXPECT_NE(test::slurp(out + "/summary.md").find("Budget 16"), std::string::npos);
  // and the same suite again reuses every run
  const auto again = suite(s16, out);
  EXPECT_EQ(again.code, 0) << again.err;
}

TEST(RunFolders, SuiteRefusesARunFolderWithoutFingerprint) {
  test::TempDir dir;
  const std::string out = dir.file("out");
  fs::create_directories(out + "/runs/quick/random/seed-2");
  dir.write("out/runs/quick/random/seed-2/result.json", "{}");
  const auto r = suite(dir.write("s.yaml", suite_text()), out);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("runs/quick/random/seed-2: it holds a run (result.json) without "
                       "fingerprint.json"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(out + "/runs/quick/ga"));  // refused before any run
}

TEST(RunFolders, DesignOutHoldingAnotherRunIsRefusedAndForceMovesItAside) {
  test::TempDir dir;
  const std::string out = dir.file("d");
  const std::string base = "design --quiet --scenario " + kQuick + " --designer random --seed 2 ";
  ASSERT_EQ(test::run_cli(base + "--budget 6 --out " + out).code, 0);
  const std::string result = test::slurp(out + "/result.json");
  auto r = test::run_cli(base + "--budget 8 --out " + out);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("design.budget: 6 in the run, 8 now"), std::string::npos) << r.err;
  EXPECT_EQ(test::slurp(out + "/result.json"), result);
  r = test::run_cli(base + "--budget 6 --set design.random.batch=3 --out " + out);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("design.random.batch: 20 in the run, 3 now"), std::string::npos) << r.err;
  // the same design again may reuse its folder
  r = test::run_cli(base + "--budget 6 --out " + out);
  EXPECT_EQ(r.code, 0) << r.err;
  const std::string rerun = test::slurp(out + "/result.json");
  // --force: moved aside, not deleted
  r = test::run_cli(base + "--budget 8 --force --out " + out);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(test::slurp(dir.file("d.stale-1/result.json")), rerun);
  EXPECT_NE(test::slurp(out + "/result.json").find("\"budget\": 8"), std::string::npos);
}

TEST(RunFolders, SimulateOutHoldingAnotherRunIsRefused) {
  test::TempDir dir;
  const std::string base = "simulate --quiet --scenario " + kQuick + " --duration 0.2 --out ";
  ASSERT_EQ(test::run_cli("design --quiet --scenario " + kQuick +
                          " --designer random --budget 2 --out " + dir.file("d"))
                .code,
            0);
  auto r = test::run_cli(base + dir.file("d"));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("a design run, not a simulate run"), std::string::npos) << r.err;
  ASSERT_EQ(test::run_cli(base + dir.file("s")).code, 0);
  const std::string metrics = test::slurp(dir.file("s/metrics.json"));
  r = test::run_cli("simulate --quiet --scenario " + kQuick + " --duration 0.3 --out " +
                    dir.file("s"));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("trajectory.duration: 0.2 in the run, 0.3 now"), std::string::npos) << r.err;
  EXPECT_EQ(test::slurp(dir.file("s/metrics.json")), metrics);
}

// A suite run stopped half-way (killed: no result.json, an unfinished last history line) goes on
// from its logged evaluations instead of starting again, to the tables of an uninterrupted suite.
TEST(RunFolders, SuiteRunStoppedHalfWayContinuesFromItsHistory) {
  test::TempDir dir;
  const std::string file = dir.write("s.yaml", suite_text(24));
  ASSERT_EQ(suite(file, dir.file("full")).code, 0);
  const std::string part = dir.file("part");
  std::filesystem::copy(dir.file("full"), part, fs::copy_options::recursive);
  const std::string run = part + "/runs/quick/ga/seed-2";
  fs::remove(run + "/result.json");
  const std::string history = test::slurp(run + "/history.csv");
  std::size_t cut = 0;
  for (int line = 0; line < 1 + 8; ++line) cut = history.find('\n', cut) + 1;  // header, 2 batches
  const std::string kept = history.substr(0, cut);
  dir.write("part/runs/quick/ga/seed-2/history.csv",
            kept + history.substr(cut, 20));  // + half a row
  const auto r = suite(file, part);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string resumed = test::slurp(run + "/history.csv");
  EXPECT_EQ(resumed.substr(0, kept.size()), kept);  // replayed, wall times included, not redone
  for (const char* f : kTables)
    EXPECT_EQ(test::slurp(part + "/" + f), test::slurp(dir.file("full/") + f)) << f;
}

// ---- acceptance 2: suite-file defects, refused before any run, nothing written ----

void expect_refused(const std::string& name, const std::string& text,
                    const std::vector<std::string>& needles) {
  test::TempDir dir;
  const std::string file = dir.write("suite.yaml", text);
  const auto r = suite(file, dir.file("o"));
  EXPECT_EQ(r.code, 2) << name << ": " << r.err;
  for (const auto& n : needles)
    EXPECT_NE(r.err.find(n), std::string::npos) << name << ": " << r.err;
  EXPECT_FALSE(fs::exists(dir.file("o"))) << name << ": something was written";
}

std::string problems(const std::string& list) {
  return "budget: 8\nseeds: [1, 2]\ndesigners: [random, ga]\nproblems:\n" + list;
}
std::string problem(const std::string& name, const std::string& scenario,
                    const std::string& sets = "") {
  return "  - {name: " + name + ", scenario: " + scenario + ", set: [" + sets + "]}\n";
}

TEST(RunFolders, SuiteFileDefectsAreRefusedBeforeAnyRunNamingTheEntry) {
  expect_refused("duplicate problem", problems(problem("q", kQuick) + problem("q", kQuick)),
                 {"problems[1].name", "'q'", "distinct problem names"});
  expect_refused(
      "duplicate designer",
      "budget: 8\nseeds: [1]\ndesigners: [ga, random, ga]\nproblems:\n" + problem("q", kQuick),
      {"designers[2]", "'ga'", "listed twice"});
  expect_refused("duplicate seed",
                 "budget: 8\nseeds: [1, 2, 1]\ndesigners: [ga]\nproblems:\n" + problem("q", kQuick),
                 {"seeds[2]", "'1'", "listed twice"});
  expect_refused("missing scenario",
                 problems(problem("q", kQuick) + problem("gone", "nowhere.yaml")),
                 {"problems[1]", "'gone'", "nowhere.yaml", "relative to the suite file"});
  expect_refused("invalid scenario", problems(problem("q", kQuick, "\"simulation.step=-1\"")),
                 {"problems[0]", "simulation.step", "-1"});
  expect_refused("invalid option of a designer run",
                 problems(problem("q", kQuick, "\"design.ga.population=-3\"")),
                 {"problems[0]", "design.ga.population", "-3"});
  expect_refused("unknown option of a designer not run",
                 problems(problem("q", kQuick, "\"design.compass.initial_stp=0.1\"")),
                 {"problems[0]", "design.compass", "initial_stp"});
}

TEST(RunFolders, SuiteScenarioPathsAreRelativeToTheSuiteFile) {
  test::TempDir dir;
  fs::create_directories(dir.path / "suites" / "scenarios");
  dir.write("suites/scenarios/q.yaml", test::slurp(kQuick));
  const std::string file = dir.write("suites/s.yaml",
                                     "budget: 2\nseeds: [1]\ndesigners: [random]\n"
                                     "problems:\n" +
                                         problem("q", "scenarios/q.yaml"));
  const auto r = suite(file, dir.file("o"));  // run from the repository root, not suites/
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir.file("o/runs/q/random/seed-1/result.json")));
}

// A design's options are checked for every designer section, not only the selected one.
TEST(RunFolders, DesignRefusesATypoInTheOptionsOfADesignerNotSelected) {
  test::TempDir dir;
  const auto r = test::run_cli("design --quiet --scenario " + kQuick +
                               " --designer random --budget 2 --set design.compass.initial_stp=0.1"
                               " --out " +
                               dir.file("d"));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("initial_stp"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir.file("d")));
}

// The scenario.yaml beside a design writes every fitness and design key with its value (the
// space as its variables, every option of the designer); read back it is the same run: the same
// fingerprint and the same history, bit for bit.
TEST(RunFolders, ResolvedDesignScenarioReadBackGivesTheSameFingerprintAndHistory) {
  test::TempDir dir;
  const std::string a = dir.file("a"), b = dir.file("b");
  ASSERT_EQ(test::run_cli("design --quiet --scenario " + kQuick +
                          " --designer ga --budget 18 --set design.ga.population=6 --out " + a)
                .code,
            0);
  const std::string resolved = test::slurp(a + "/scenario.yaml");
  for (const char* key : {"aggregate: mean", "s0_limit:", "perturbations: ~", "- {name: K_6",
                          "mutation_rate: 0.01", "population: 6"})
    EXPECT_NE(resolved.find(key), std::string::npos) << key;
  ASSERT_EQ(test::run_cli("design --quiet --scenario " + a + "/scenario.yaml --out " + b).code, 0);
  const auto values = [](const std::string& dir) {
    return nlohmann::json::parse(test::slurp(dir + "/fingerprint.json"))["values"];
  };
  EXPECT_EQ(values(a), values(b));
  // history.csv without its last column (wall time)
  const auto strip = [](const std::string& text) {
    std::string out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) out += line.substr(0, line.rfind(',')) + "\n";
    return out;
  };
  EXPECT_EQ(strip(test::slurp(a + "/history.csv")), strip(test::slurp(b + "/history.csv")));
}

// A run folder made before the fitness and design sections were resolved (those sections as
// given in its fingerprint) holds the same run: accepted; another run is still refused.
TEST(RunFolders, AFingerprintOfTheOlderFormHoldsTheSameRun) {
  test::TempDir dir;
  const Scenario s = load_scenario(kQuick);
  DesignRequest req;
  req.designer = "random";
  req.budget = {4, 0};
  const Fingerprint now = design_fingerprint(s, req);
  ASSERT_FALSE(now.legacy.empty());
  ASSERT_NE(now.values, now.legacy);
  const std::string d = dir.file("old");
  fs::create_directories(d);
  write_fingerprint(d, Fingerprint{"design", now.legacy, {}});
  EXPECT_EQ(run_folder_conflict(d, now), "");
  req.budget = {5, 0};
  EXPECT_NE(
      run_folder_conflict(d, design_fingerprint(s, req)).find("design.budget: 4 in the run, 5 now"),
      std::string::npos);
}

// Fingerprints carry the evaluator's numerical version: a run scored by another version is
// refused naming both versions, a fingerprint written before the key existed is version 1, and
// --force moves the other version's run aside as any other run.
TEST(RunFolders, ARunOfAnotherEvaluatorVersionIsRefusedNamingBothVersions) {
  test::TempDir dir;
  const Scenario s = load_scenario(kQuick);
  DesignRequest req;
  req.designer = "random";
  req.budget = {4, 0};
  const Fingerprint now = design_fingerprint(s, req);
  ASSERT_EQ(now.values.at("evaluator.version"), std::to_string(kEvaluatorVersion));

  const std::string older = dir.file("older");  // no version key: the first evaluator
  fs::create_directories(older);
  Fingerprint without = now;
  without.values.erase("evaluator.version");
  write_fingerprint(older, without);
  const std::string older_why = run_folder_conflict(older, now);
  if (kEvaluatorVersion == 1)
    EXPECT_EQ(older_why, "");
  else
    EXPECT_NE(older_why.find("evaluator version 1"), std::string::npos) << older_why;

  const std::string other = dir.file("other");
  fs::create_directories(other);
  Fingerprint next = now;
  next.values["evaluator.version"] = std::to_string(kEvaluatorVersion + 1);
  write_fingerprint(other, next);
  const std::string why = run_folder_conflict(other, now);
  EXPECT_NE(why.find("evaluator version " + std::to_string(kEvaluatorVersion + 1)),
            std::string::npos)
      << why;
  EXPECT_NE(why.find("this ismc's is " + std::to_string(kEvaluatorVersion)), std::string::npos)
      << why;
  EXPECT_THROW(claim_run_folder(other, now, false, "--out"), InputError);
  claim_run_folder(other, now, true, "--out");  // moved aside, then claimed
  EXPECT_EQ(run_folder_conflict(other, now), "");
}

}  // namespace
}  // namespace ismc
