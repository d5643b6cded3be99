// The researcher's first hour (issue 26 item 5), each as a new user meets it on the command line:
// the tutorial scenario's first design beats the reference and says so; a design where most
// evaluations score 0 warns; a budget below one iteration warns; a budget stop of a solver is
// named a budget stop, not its failure; result.json records the reference verdict, the plant
// engine, the MPI ranks and the evaluator; simulate --design with another --scenario says what
// it replaces.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/cli_support.hpp"

namespace ismc {
namespace {

nlohmann::json result_of(const std::string& dir) {
  return nlohmann::json::parse(test::slurp(dir + "/result.json"));
}

// The fitness column of a history.csv, read independently of the program's reader.
std::vector<double> logged_fitness(const std::string& path) {
  std::istringstream in(test::slurp(path));
  std::string line;
  std::getline(in, line);
  std::size_t column = 0;
  {
    std::istringstream header(line);
    std::string name;
    for (std::size_t i = 0; std::getline(header, name, ','); ++i)
      if (name == "fitness") column = i;
  }
  std::vector<double> f;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string cell;
    for (std::size_t i = 0; std::getline(row, cell, ','); ++i)
      if (i == column) f.push_back(std::stod(cell));
  }
  return f;
}

// The command docs/first_design.md gives: a GA of 200 evaluations on the tutorial scenario (the
// full 10 s task). The reference (the paper's K with C1 = 0, phi = 1) scores exp(-2) by
// construction of the weights.
TEST(FirstHour, TheTutorialScenariosFirstDesignBeatsTheReferenceAndSaysSo) {
  test::TempDir dir;
  const auto r = test::run_cli(
      "design --scenario experiments/scenarios/first-design.yaml --designer ga --budget 200 "
      "--threads 2 --no-plots --out " +
      dir.file("first"));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = result_of(dir.file("first"));
  EXPECT_NEAR(j["reference"]["fitness"].get<double>(), std::exp(-2.0), 1e-12);
  EXPECT_GT(j["fitness"].get<double>(), j["reference"]["fitness"].get<double>());
  EXPECT_NEAR(j["fitness"].get<double>(), 0.149864, 1e-6);  // the GA at seed 1, as documented
  EXPECT_TRUE(j["reference"]["beaten"].get<bool>());
  EXPECT_NE(r.err.find("the scenario's own gains score 0.135335; the design beats them"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(j["warnings"].empty()) << j["warnings"];
  EXPECT_EQ(j["zero_fitness_evaluations"], 0);
  // what ran it
  EXPECT_EQ(j["plant_engine"], "closed-form");
  EXPECT_EQ(j["mpi_ranks"], 1);
  EXPECT_NE(j["evaluator"].get<std::string>().find("lock-step"), std::string::npos);
}

// quick.yaml's box is wide: compass scores 0 at every one of its 40 evaluations
TEST(FirstHour, MostEvaluationsScoringZeroWarnsWithTheCountOfTheHistory) {
  test::TempDir dir;
  const auto r = test::run_cli(
      "design --scenario experiments/scenarios/quick.yaml --designer compass --budget 40 "
      "--quiet --no-plots --out " +
      dir.file("d"));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto f = logged_fitness(dir.file("d/history.csv"));
  ASSERT_EQ(f.size(), 40u);
  const long zeros = std::count(f.begin(), f.end(), 0.0);
  EXPECT_GT(2 * zeros, 40);
  const auto j = result_of(dir.file("d"));
  EXPECT_EQ(j["zero_fitness_evaluations"].get<long>(), zeros);
  const std::string words = std::to_string(zeros) + " of 40 evaluations scored fitness 0";
  EXPECT_NE(r.err.find(words), std::string::npos) << r.err;  // printed even with --quiet
  ASSERT_EQ(j["warnings"].size(), 1u);
  EXPECT_NE(j["warnings"][0].get<std::string>().find(words), std::string::npos);
  EXPECT_FALSE(j["reference"]["beaten"].get<bool>());
  // the tutorial's first design does not warn (above); nor does a design whose zeros are few
}

// A finite-difference gradient on 12 variables costs 2 x 12 + 1 = 25 evaluations, a GA
// generation its population.
TEST(FirstHour, ABudgetBelowOneIterationWarnsAndABudgetStopIsNamedAsOne) {
  for (const char* designer : {"ipopt", "ceres"}) {
    SCOPED_TRACE(designer);
    test::TempDir dir;
    const auto below =
        test::run_cli(std::string("design --scenario "
                                  "experiments/scenarios/quick.yaml --designer ") +
                      designer + " --budget 20 --quiet --no-plots --out " + dir.file("below"));
    ASSERT_EQ(below.code, 0) << below.err;
    EXPECT_NE(below.err.find(std::string("a budget of 20 evaluations is below one iteration of ") +
                             designer + " (25 evaluations on 12 variables"),
              std::string::npos)
        << below.err;
    const auto j = result_of(dir.file("below"));
    EXPECT_EQ(j["termination"], "budget");
    const std::string message = j["message"];
    EXPECT_EQ(message.rfind("stopped by the evaluation budget after ", 0), 0u) << message;
    EXPECT_NE(message.find("only says that it was cut off"), std::string::npos) << message;
    EXPECT_EQ(message.find("returned"), std::string::npos) << message;
    // at 25 evaluations one iteration fits: no budget warning
    const auto enough = test::run_cli(
        std::string("design --scenario experiments/scenarios/quick.yaml --designer ") + designer +
        " --budget 25 --quiet --no-plots --out " + dir.file("enough"));
    ASSERT_EQ(enough.code, 0) << enough.err;
    EXPECT_EQ(enough.err.find("below one iteration"), std::string::npos) << enough.err;
  }
  test::TempDir dir;
  const auto ga = test::run_cli(
      "design --scenario experiments/scenarios/quick.yaml --designer ga --budget 19 --quiet "
      "--no-plots --out " +
      dir.file("ga"));
  ASSERT_EQ(ga.code, 0) << ga.err;
  EXPECT_NE(ga.err.find("a budget of 19 evaluations is below one iteration of ga (20 evaluations"),
            std::string::npos)
      << ga.err;
}

// A suite's run folder reruns its own problem; naming another scenario beside it replaces the
// run's overrides, and simulate says which.
TEST(FirstHour, SimulateADesignOnAnotherScenarioSaysWhatItReplaces) {
  test::TempDir dir;
  ASSERT_EQ(test::run_cli("design --scenario experiments/scenarios/first-design.yaml --designer "
                          "random --budget 4 --quiet --no-plots --out " +
                          dir.file("d"))
                .code,
            0);
  // the design's scenario file with one override less or more: as a user passing the base
  // scenario of a suite problem would
  const auto other = test::run_cli("simulate --quiet --design " + dir.file("d") +
                                   " --scenario experiments/scenarios/first-design.yaml --set "
                                   "trajectory.duration=2 --duration 0.05 --out " +
                                   dir.file("s"));
  ASSERT_EQ(other.code, 0) << other.err;
  EXPECT_NE(other.err.find("is not the design's own scenario"), std::string::npos) << other.err;
  EXPECT_NE(other.err.find("(" + dir.file("d") +
                           "/scenario.yaml): trajectory.duration: 10 in the design's, 2 in "
                           "--scenario. The design is simulated on --scenario"),
            std::string::npos)
      << other.err;
  const auto own = test::run_cli("simulate --quiet --design " + dir.file("d") +
                                 " --duration 0.05 --out " + dir.file("s2"));
  ASSERT_EQ(own.code, 0) << own.err;
  EXPECT_EQ(own.err.find("is not the design's own scenario"), std::string::npos) << own.err;
}

// The suite summary prints the reference, and how many runs beat it, counted here from the runs'
// own result.json files.
TEST(FirstHour, ASuiteSummarySaysHowManyRunsBeatTheReference) {
  test::TempDir dir;
  const std::string suite =
      dir.write("suite.yaml",
                "name: r\nbudget: 6\nseeds: [1, 2, 3]\nthreads: 1\n"
                "designers: [random]\nproblems:\n  - {name: first, scenario: " +
                    test::repo_file("experiments/scenarios/first-design.yaml") + "}\n");
  const auto r =
      test::run_cli("bench suite --quiet --no-plots --suite " + suite + " --out " + dir.file("s"));
  ASSERT_EQ(r.code, 0) << r.err;
  int beat = 0;
  for (int seed = 1; seed <= 3; ++seed) {
    const auto j = result_of(dir.file("s/runs/first/random/seed-" + std::to_string(seed)));
    beat += j["fitness"].get<double>() > std::exp(-2.0);
  }
  const std::string md = test::slurp(dir.file("s/summary.md"));
  EXPECT_NE(md.find("The reference gains (the scenario's own) score 0.135335; " +
                    std::to_string(beat) + " of 3 runs beat them."),
            std::string::npos)
      << md;
}

}  // namespace
}  // namespace ismc
