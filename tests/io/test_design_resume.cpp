// Interrupt-safe, resumable and reusable designs (issue 15 acceptance 3 and 4): SIGINT keeps the
// history and writes `termination: interrupted`; --resume ends with the history of an
// uninterrupted run; `simulate --design` gives the design's best fitness terms; a design rerun
// from its own scenario.yaml gives the same history.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

#include "tests/cli_support.hpp"

namespace ismc {
namespace {
namespace fs = std::filesystem;

const std::string kQuick = test::repo_file("experiments/scenarios/quick.yaml");

// history.csv rows without the last column (the wall time of each evaluation)
std::vector<std::string> comparable_history(const std::string& path) {
  std::vector<std::string> rows;
  std::istringstream in(test::slurp(path));
  for (std::string line; std::getline(in, line);) rows.push_back(line.substr(0, line.rfind(',')));
  return rows;
}

long lines(const std::string& path) {
  const std::string t = test::slurp(path);
  return static_cast<long>(std::count(t.begin(), t.end(), '\n'));
}

nlohmann::json json_file(const std::string& path) {
  return nlohmann::json::parse(test::slurp(path));
}

struct Case {
  const char* designer;
  const char* batch_option;  // one batch = 4 evaluations
};

TEST(DesignResume, SigintAfterTheSecondBatchKeepsHistoryAndResumeGivesTheUninterruptedHistory) {
  for (const Case c :
       {Case{"ga", "design.ga.population=4"}, Case{"random", "design.random.batch=4"}}) {
    SCOPED_TRACE(c.designer);
    test::TempDir dir;
    const std::vector<std::string> args{
        "design", "--scenario", kQuick, "--designer", c.designer,     "--budget", "60",   "--seed",
        "3",      "--threads",  "1",    "--set",      c.batch_option, "--quiet",  "--out"};
    auto with_out = [&](const std::string& out) {
      auto a = args;
      a.push_back(out);
      return a;
    };
    // uninterrupted
    const pid_t full = test::spawn_cli(with_out(dir.file("full")), dir.file("o1"), dir.file("e1"));
    ASSERT_EQ(test::wait_cli(full), 0) << test::slurp(dir.file("e1"));
    const auto expected = comparable_history(dir.file("full/history.csv"));
    ASSERT_EQ(expected.size(), 61u);

    // interrupted once the history holds two batches
    const std::string part = dir.file("part");
    const pid_t pid = test::spawn_cli(with_out(part), dir.file("o2"), dir.file("e2"));
    for (int i = 0; i < 20000 && lines(part + "/history.csv") < 1 + 2 * 4; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    kill(pid, SIGINT);
    const int code = test::wait_cli(pid);
    const std::string err = test::slurp(dir.file("e2"));
    EXPECT_EQ(code, 128 + SIGINT) << err;
    EXPECT_NE(err.find("interrupted"), std::string::npos) << err;
    EXPECT_NE(err.find("--resume"), std::string::npos) << err;
    const auto j = json_file(part + "/result.json");
    EXPECT_EQ(j["termination"], "interrupted");
    const auto kept = comparable_history(part + "/history.csv");
    ASSERT_GE(kept.size(), 1u + 2 * 4);
    ASSERT_LT(kept.size(), expected.size()) << "finished before the interrupt";
    EXPECT_EQ(j["evaluations"].get<std::size_t>(), kept.size() - 1);
    for (std::size_t i = 0; i < kept.size(); ++i) EXPECT_EQ(kept[i], expected[i]) << i;
    // the best so far is the best of the kept history
    EXPECT_GT(j["fitness"].get<double>(), 0.0);

    // resumed: the history of the uninterrupted run, and its result
    const std::string logged = test::slurp(part + "/history.csv");
    const auto r = test::run_cli("design --quiet --threads 1 --resume " + part);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(comparable_history(part + "/history.csv"), expected);
    // the logged evaluations were replayed, not evaluated again: their rows, wall times included,
    // are unchanged
    EXPECT_EQ(test::slurp(part + "/history.csv").substr(0, logged.size()), logged);
    const auto a = json_file(part + "/result.json"), b = json_file(dir.file("full/result.json"));
    EXPECT_EQ(a["termination"], b["termination"]);
    EXPECT_EQ(a["best"], b["best"]);
    EXPECT_EQ(a["fitness"], b["fitness"]);
    EXPECT_EQ(a["evaluations"], b["evaluations"]);
  }
}

TEST(DesignResume, ResumeRefusesAFolderThatIsNotADesign) {
  test::TempDir dir;
  const auto r = test::run_cli("design --quiet --resume " + dir.file("nothing"));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("not a design folder"), std::string::npos) << r.err;
}

// Reuse: the design's best point in `simulate`, through its result.json and scenario.yaml only.
TEST(DesignReuse, SimulateDesignReproducesTheBestFitnessTermsExactly) {
  test::TempDir dir;
  const std::string d = dir.file("d");
  ASSERT_EQ(test::run_cli("design --quiet --scenario " + kQuick +
                          " --designer random --budget 10 "
                          "--seed 5 --set design.random.batch=5 --out " +
                          d)
                .code,
            0);
  const auto result = json_file(d + "/result.json");
  for (const std::string& how : std::vector<std::string>{
           "--design " + d, "--scenario " + d + "/scenario.yaml --gains " + d + "/result.json"}) {
    SCOPED_TRACE(how);
    const std::string out = dir.file("s" + std::to_string(how.size()));
    const auto r = test::run_cli("simulate --quiet " + how + " --out " + out);
    ASSERT_EQ(r.code, 0) << r.err;
    const auto m = json_file(out + "/metrics.json");
    EXPECT_EQ(m["design"]["fitness"], result["fitness"]);
    EXPECT_EQ(m["design"]["terms"], result["terms"]);
    // the closed loop simulate ran itself with those gains gives the same c_s and unmatched terms
    // (the scenario has one perturbation: the fitness is that run's)
    EXPECT_EQ(m["terms"]["c_s"], result["terms"]["c_s"]);
    EXPECT_EQ(m["terms"]["unmatched"], result["terms"]["unmatched"]);
  }
}

TEST(DesignReuse, ADesignRerunFromItsOwnScenarioYamlGivesTheSameHistory) {
  test::TempDir dir;
  const std::string d = dir.file("d");
  // not the defaults (ga, 420, seed 1): the rerun must take them from scenario.yaml
  ASSERT_EQ(test::run_cli("design --quiet --scenario " + kQuick +
                          " --designer random --budget 12 "
                          "--seed 9 --set design.random.batch=3 --out " +
                          d)
                .code,
            0);
  const auto r =
      test::run_cli("design --quiet --scenario " + d + "/scenario.yaml --out " + dir.file("again"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(comparable_history(dir.file("again/history.csv")),
            comparable_history(d + "/history.csv"));
  const auto a = json_file(d + "/result.json"), b = json_file(dir.file("again/result.json"));
  for (const char* k : {"designer", "seed", "budget", "best", "fitness"})
    EXPECT_EQ(a[k], b[k]) << k;
  // the same run: the same fingerprint (resolved scenario, designer, options, budget, seed)
  auto values = [](const std::string& f) { return json_file(f)["values"]; };
  EXPECT_EQ(values(d + "/fingerprint.json"), values(dir.file("again/fingerprint.json")));
}

}  // namespace
}  // namespace ismc
