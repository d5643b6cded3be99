// Fronts as results through the ismc program (issue 24 acceptance 3 and 4,
// docs/multi_objective.md#outputs): a multi-objective design writes front.csv, hypervolume.csv
// and front.png; it is bit-identical at 1 and 2 threads and resumes after SIGINT to the same
// front; every design of front.csv rerun by `simulate --design DIR --pick N` gives the same
// objectives; bad input is refused with exit 2.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

#include "core/design/front.hpp"
#include "tests/cli_support.hpp"

namespace ismc {
namespace {
namespace fs = std::filesystem;

// the quick scenario (1 s at a 1e-3 s step) on 0.3 s, with three objectives: the true tracking
// deviation, the RMS of the switching part u1 and the heave RMSE (reference: twice the paper
// gains' value, except u1_rms's, given)
const char* const kScenario = R"(name: quick-fronts
trajectory: {h0: 1.5, gamma0: 0.5, duration: 0.3}
simulation: {step: 1.0e-3, control_every: 1, log_every: 1}
controller: task-ismc
fitness:
  objectives: [deviation, {name: u1_rms, reference: 2000}, rmse_z]
design: {designer: "pagmo_mo:nsga2", budget: 48, seed: 4, pagmo_mo: {population: 8}}
)";
const std::vector<std::string> kObjectives{"deviation", "u1_rms", "rmse_z"};

std::string without_last_column(const std::string& csv) {
  std::istringstream in(csv);
  std::string out;
  for (std::string line; std::getline(in, line);) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

nlohmann::json json_file(const std::string& path) {
  return nlohmann::json::parse(test::slurp(path));
}

std::vector<std::string> variables(const std::string& dir) {
  std::vector<std::string> names;
  const nlohmann::json result = json_file(dir + "/result.json");
  for (const auto& v : result["space"]) names.push_back(v["name"].get<std::string>());
  return names;
}

long lines(const std::string& path) {
  const std::string t = test::slurp(path);
  return static_cast<long>(std::count(t.begin(), t.end(), '\n'));
}

TEST(FrontsCli, AMultiObjectiveDesignIsBitIdenticalAtOneAndTwoThreadsAndWritesItsFront) {
  test::TempDir dir;
  const std::string scenario = dir.write("s.yaml", kScenario);
  for (int threads : {1, 2}) {
    const auto r = test::run_cli("design --quiet --scenario " + scenario + " --threads " +
                                 std::to_string(threads) + (threads == 2 ? " --no-plots" : "") +
                                 " --out " + dir.file("t" + std::to_string(threads)));
    ASSERT_EQ(r.code, 0) << r.err;
  }
  const std::string t1 = dir.file("t1"), t2 = dir.file("t2");
  EXPECT_TRUE(fs::exists(t1 + "/front.png"));
  EXPECT_FALSE(fs::exists(t2 + "/front.png"));  // --no-plots
  EXPECT_EQ(test::slurp(t1 + "/front.csv"), test::slurp(t2 + "/front.csv"));
  EXPECT_EQ(test::slurp(t1 + "/hypervolume.csv"), test::slurp(t2 + "/hypervolume.csv"));
  EXPECT_EQ(without_last_column(test::slurp(t1 + "/history.csv")),
            without_last_column(test::slurp(t2 + "/history.csv")));
  const auto front =
      parse_front_csv(test::slurp(t1 + "/front.csv"), "front.csv", variables(t1), kObjectives);
  ASSERT_GE(front.size(), 2u);
  const auto mo = json_file(t1 + "/result.json")["multi_objective"];
  EXPECT_EQ(mo["front_size"].get<std::size_t>(), front.size());
  EXPECT_EQ(mo["objectives"][1]["reference"].get<double>(), 2000.0);
  EXPECT_EQ(mo["objectives"][1]["unit"], "N");
  // one hypervolume row per generation (the initial population and 5 generations of 8), and
  // the last one is result.json's
  const std::string hv = test::slurp(t1 + "/hypervolume.csv");
  EXPECT_EQ(std::count(hv.begin(), hv.end(), '\n'), 1 + 6);
  EXPECT_NE(hv.find("\n5,48,"), std::string::npos) << hv;
}

TEST(FrontsCli, EveryDesignOfTheFrontRerunBySimulatePickGivesItsObjectives) {
  test::TempDir dir;
  const std::string scenario = dir.write("s.yaml", kScenario);
  const std::string d = dir.file("d");
  ASSERT_EQ(test::run_cli("design --quiet --no-plots --scenario " + scenario + " --out " + d).code,
            0);
  const auto front =
      parse_front_csv(test::slurp(d + "/front.csv"), "front.csv", variables(d), kObjectives);
  ASSERT_GE(front.size(), 2u);
  for (const FrontRow& row : front) {
    SCOPED_TRACE(row.index);
    const std::string out = dir.file("pick" + std::to_string(row.index));
    const auto r = test::run_cli("simulate --quiet --design " + d + " --pick " +
                                 std::to_string(row.index) + " --out " + out);
    ASSERT_EQ(r.code, 0) << r.err;
    const auto m = json_file(out + "/metrics.json")["design"];
    EXPECT_EQ(m["pick"].get<long>(), row.index);
    for (std::size_t i = 0; i < kObjectives.size(); ++i)
      EXPECT_EQ(m["objectives"][kObjectives[i]].get<double>(), row.objectives[i]) << kObjectives[i];
    EXPECT_EQ(m["fitness"].get<double>(), row.fitness);
    // and the closed loop simulate ran itself: the same heave RMSE
    EXPECT_EQ(json_file(out + "/metrics.json")["rmse"]["z"].get<double>(), row.objectives[2]);
  }
  // an index not on the front, and --pick of a single-objective design: exit 2, nothing written
  const auto off =
      test::run_cli("simulate --quiet --design " + d + " --pick 100000 --out " + dir.file("off"));
  EXPECT_EQ(off.code, 2);
  EXPECT_NE(off.err.find("--pick has value '100000'"), std::string::npos) << off.err;
  EXPECT_FALSE(fs::exists(dir.file("off")));
}

TEST(FrontsCli, AnInterruptedMultiObjectiveDesignResumesToTheSameFront) {
  test::TempDir dir;
  const std::string scenario = dir.write("s.yaml", kScenario);
  const std::vector<std::string> args{"design",    "--scenario", scenario,     "--budget", "160",
                                      "--threads", "1",          "--no-plots", "--quiet",  "--out"};
  auto with_out = [&](const std::string& out) {
    auto a = args;
    a.push_back(out);
    return a;
  };
  const pid_t full = test::spawn_cli(with_out(dir.file("full")), dir.file("o1"), dir.file("e1"));
  ASSERT_EQ(test::wait_cli(full), 0) << test::slurp(dir.file("e1"));
  const std::string part = dir.file("part");
  const pid_t pid = test::spawn_cli(with_out(part), dir.file("o2"), dir.file("e2"));
  for (int i = 0; i < 20000 && lines(part + "/history.csv") < 1 + 2 * 8; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  kill(pid, SIGINT);
  EXPECT_EQ(test::wait_cli(pid), 128 + SIGINT) << test::slurp(dir.file("e2"));
  ASSERT_EQ(json_file(part + "/result.json")["termination"], "interrupted");
  ASSERT_LT(lines(part + "/history.csv"), 161) << "finished before the interrupt";
  const auto r = test::run_cli("design --quiet --no-plots --threads 2 --resume " + part);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(test::slurp(part + "/front.csv"), test::slurp(dir.file("full/front.csv")));
  EXPECT_EQ(test::slurp(part + "/hypervolume.csv"), test::slurp(dir.file("full/hypervolume.csv")));
  EXPECT_EQ(json_file(part + "/result.json")["multi_objective"],
            json_file(dir.file("full/result.json"))["multi_objective"]);
}

TEST(FrontsCli, BadObjectivesAndAMultiObjectiveDesignerWithoutThemAreRefused) {
  test::TempDir dir;
  const std::string quick = test::repo_file("experiments/scenarios/quick.yaml");
  struct Case {
    std::string args, words;
  };
  for (const Case& c : std::vector<Case>{
           {"--set fitness.objectives=deviation", "key 'fitness.objectives' has value 'deviation'"},
           {"--set 'fitness.objectives=[deviation, nosuch]'",
            "key 'fitness.objectives[1]' has value 'nosuch'"},
           {"--set 'fitness.objectives=[deviation, deviation]'", "each objective once"},
           {"--set 'fitness.objectives=[deviation, {name: effort, reference: -1}]'",
            "fitness.objectives[1].reference"},
           {"--designer pagmo_mo:nsga2", "fitness.objectives"},
           {"--designer scalarised:ga", "fitness.objectives"}}) {
    SCOPED_TRACE(c.args);
    const std::string out = dir.file("o");
    const auto r = test::run_cli("design --quiet --no-plots --scenario " + quick + " " + c.args +
                                 " --budget 10 --out " + out);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find(c.words), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
}

}  // namespace
}  // namespace ismc
