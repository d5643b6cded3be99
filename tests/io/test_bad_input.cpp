// Inputs that used to crash the program or waste a run (a design variable with an index out of
// range, a misspelt variable, a pose with no leg forces) end with exit 2 and a message naming
// what was wrong; an exception inside a parallel loop never terminates the process.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/design/batch.hpp"
#include "core/design/designer_registry.hpp"
#include "core/util/errors.hpp"
#include "tests/cli_support.hpp"

namespace ismc {
namespace {

// `word` occurs in `msg` as a whole token, not inside a longer name (so "K_7" is not found in
// "K_70" and "phi" is not found in "phii").
bool has_token(const std::string& msg, const std::string& word) {
  auto part = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  for (auto p = msg.find(word); p != std::string::npos; p = msg.find(word, p + 1)) {
    const auto end = p + word.size();
    if ((p == 0 || !part(msg[p - 1])) && (end >= msg.size() || !part(msg[end]))) return true;
  }
  return false;
}

// A quick scenario whose design space is one variable named `name`.
test::CliResult design_with_variable(const test::TempDir& dir, const std::string& name) {
  const std::string scenario =
      dir.write("s.yaml",
                "name: bad\ntrajectory: {duration: 0.05}\nsimulation: {step: 1.0e-3}\n"
                "design:\n  space:\n    - {name: " +
                    name + ", lower: 1, upper: 2}\n");
  return test::run_cli("design --scenario " + scenario + " --designer random --budget 4 --quiet " +
                       "--threads 2 --out " + dir.file("out"));
}

// The bad-input table: inputs a new user tries (docs/conventions.md). Each must exit 2 before
// anything runs, with a message naming the source (file or flag), the key, the value as given and
// what is allowed, and write nothing. In `args` and the words, {dir} is a fresh folder holding
// empty.yaml (no bytes), comments.yaml (only a comment) and design/ (a finished one-point design).
struct BadInputCase {
  std::string name;
  std::string args;                 // the command line, without --out
  std::vector<std::string> words;   // each must be in the message
  std::vector<std::string> absent;  // none may be in the message
};

std::ostream& operator<<(std::ostream& os, const BadInputCase& c) { return os << c.name; }

const std::string kQuick = "experiments/scenarios/quick.yaml";

std::vector<BadInputCase> bad_input_table() {
  const std::string sim = "simulate --scenario " + kQuick;
  return {
      {"EmptyScenarioFile",
       "simulate --scenario {dir}/empty.yaml",
       {"{dir}/empty.yaml", "the scenario file is empty", "allowed: a mapping of scenario keys"},
       {}},
      {"ScenarioFileWithOnlyAComment",
       "design --scenario {dir}/comments.yaml --designer random --budget 2",
       {"{dir}/comments.yaml", "is empty", "allowed: a mapping of scenario keys"},
       {}},
      {"DirectoryAsScenario",
       "simulate --scenario {dir}",
       {"--scenario has value '{dir}'", "allowed: a scenario YAML file", "a directory"},
       {"basic_filebuf", "underflow"}},
      {"MissingScenarioNamesTheFlag",
       "simulate --scenario {dir}/missing.yaml",
       {"--scenario has value '{dir}/missing.yaml'", "allowed: a scenario YAML file",
        "no such file"},
       {}},
      {"MissingScenarioOfADesignNamesTheFlag",
       "design --scenario {dir}/missing.yaml --designer random --budget 2",
       {"--scenario has value '{dir}/missing.yaml'", "no such file"},
       {}},
      {"MissingDesignFolderNamesTheFlag",
       "simulate --design {dir}/no-design",
       {"--design has value '{dir}/no-design/", "no such file"},
       {}},
      {"MissingGainsFileNamesTheFlag",
       sim + " --gains {dir}/gains.yaml",
       {"--gains has value '{dir}/gains.yaml'", "no such file"},
       {}},
      {"UnknownKeyViaSetIsBlamedOnTheFlag",
       sim + " --set trajectory.durration=2",
       {"--set 'trajectory.durration=2'", "unknown key 'trajectory.durration'", "(value '2')",
        "allowed keys in 'trajectory'", "duration"},
       {kQuick}},
      {"UnknownSectionViaSetIsBlamedOnTheFlag",
       sim + " --set simulaton.step=0.001",
       {"--set 'simulaton.step=0.001'", "unknown key 'simulaton'", "allowed keys", "simulation"},
       {kQuick}},
      {"BadValueViaSetIsBlamedOnTheFlagAsGiven",
       sim + " --set trajectory.duration=-1.0",
       {"--set 'trajectory.duration=-1.0'", "key 'trajectory.duration' has value '-1.0'",
        "allowed: a number > 0"},
       {kQuick, "-1.000000"}},
      {"DurationZero",
       sim + " --duration 0",
       {"--duration has value '0'; allowed: a number > 0"},
       {"1.79769", "[0 - "}},
      {"DurationNegative",
       sim + " --duration -1",
       {"--duration has value '-1'; allowed: a number > 0"},
       {"1.79769", "-1.000000"}},
      {"DurationNan",
       sim + " --duration nan",
       {"--duration has value 'nan'; allowed: a number > 0"},
       {}},
      {"DurationInf",
       sim + " --duration inf",
       {"--duration has value 'inf'; allowed: a number > 0"},
       {}},
      {"DurationNotANumber",
       sim + " --duration 2s",
       {"--duration has value '2s'; allowed: a number, a number > 0"},
       {}},
      {"WallTimeNegativeQuotedAsGiven",
       "design --scenario " + kQuick + " --designer random --budget 2 --wall-time -1",
       {"--wall-time has value '-1'; allowed: a number >= 0"},
       {"-1.000000"}},
      {"WallTimeNan",
       "design --scenario " + kQuick + " --designer random --budget 2 --wall-time nan",
       {"--wall-time has value 'nan'; allowed: a number >= 0"},
       {}},
      {"SimulateADesignWithAnotherController",
       "simulate --design {dir}/design --controller hybrid-ismc",
       {"--controller has value 'hybrid-ismc'", "is of 'task-ismc'", "allowed: task-ismc"},
       {}},
      {"LandscapeRowsNotAParameter",
       "landscape --design {dir}/design --rows XYZ",
       {"--rows has value 'XYZ'", "allowed: a parameter of the design space of", "one of C1, K"},
       {}},
      {"LandscapeColumnsNotAParameter",
       "landscape --design {dir}/design --columns phi",
       {"--columns has value 'phi'", "one of C1, K"},
       {}},
      // a designer that cannot serve the problem says so before it runs (issue 22 item 2)
      {"MultiObjectiveDesignerOnASingleObjectiveProblem",
       "design --scenario " + kQuick + " --designer scalarised:random --budget 10",
       {"designer 'scalarised:random' is multi-objective and the problem has 0 objectives",
        "allowed: a problem with fitness.objectives (at least 2)"},
       {}},
      // more plugin cases in tests/io/test_plugin_abi.cpp
      {"PluginBuiltForAnotherAbi",
       std::string("designers --plugin ") + ISMC_TEST_PLUGIN_OTHER_ABI,
       {ISMC_TEST_PLUGIN_OTHER_ABI, "was built for plugin ABI", "has plugin ABI",
        "allowed: a plugin rebuilt against this ismc"},
       {}},
  };
}

std::string with_dir(std::string s, const std::string& dir) {
  for (auto p = s.find("{dir}"); p != std::string::npos; p = s.find("{dir}", p + dir.size()))
    s.replace(p, 5, dir);
  return s;
}

class BadInputTable : public ::testing::TestWithParam<BadInputCase> {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::TempDir;
    dir_->write("empty.yaml", "");
    dir_->write("comments.yaml", "# a scenario, one day\n");
    const auto r =
        test::run_cli("design --scenario " + kQuick +
                      " --designer random --budget 1 --quiet --out " + dir_->file("design"));
    ASSERT_EQ(r.code, 0) << r.err;
  }
  static void TearDownTestSuite() { delete dir_; }
  static test::TempDir* dir_;
};
test::TempDir* BadInputTable::dir_ = nullptr;

TEST_P(BadInputTable, Exits2NamingSourceKeyValueAndWhatIsAllowedAndWritesNothing) {
  const BadInputCase& c = GetParam();
  const std::string dir = dir_->path.string();
  const std::string out = dir + "/out-" + c.name;
  const bool writes = c.args.rfind("designers", 0) != 0;  // `designers` only lists
  const auto r = test::run_cli(with_dir(c.args, dir) + (writes ? " --out " + out : ""));
  EXPECT_EQ(r.code, 2) << r.err;
  for (const auto& w : c.words)
    EXPECT_NE(r.err.find(with_dir(w, dir)), std::string::npos) << "lacks '" << w << "':\n" << r.err;
  for (const auto& w : c.absent)
    EXPECT_EQ(r.err.find(w), std::string::npos) << "has '" << w << "':\n" << r.err;
  EXPECT_NE(r.err.find("ismc: error: "), std::string::npos) << r.err;  // one line, no usage dump
  EXPECT_FALSE(std::filesystem::exists(out)) << "written: " << out;
}

INSTANTIATE_TEST_SUITE_P(Cases, BadInputTable, ::testing::ValuesIn(bad_input_table()),
                         [](const auto& info) { return info.param.name; });

// MOEA/D on a grid of weight vectors that the population does not fill: pagmo refused it only
// after evaluating the first population; the designer refuses it with exit 2 before any.
TEST(BadInput, MoeadWithAPopulationOffItsWeightGridExits2NamingTheDesignerAndTheGrid) {
  const auto designers = DesignerRegistry::instance().list();
  if (std::none_of(designers.begin(), designers.end(),
                   [](const DesignerInfo& d) { return d.name == "pagmo_mo"; }))
    GTEST_SKIP() << "pagmo not built";
  test::TempDir dir;
  const std::string objectives = " --set 'fitness.objectives=[deviation, chattering, unmatched]'";
  const auto r =
      test::run_cli("design --scenario " + kQuick + objectives +
                    " --designer pagmo_mo:moead --budget 30 --quiet --out " + dir.file("out"));
  EXPECT_EQ(r.code, 2) << r.err;
  for (const char* w :
       {"ismc: error: ", "key 'design.pagmo_mo.population' has value '20'",
        "designer 'pagmo_mo:moead' with weight_generation 'grid' needs a population",
        "for 3 objectives", "allowed: 15 or 21"})
    EXPECT_NE(r.err.find(w), std::string::npos) << "lacks '" << w << "':\n" << r.err;
  EXPECT_EQ(r.err.find("pagmo refused"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("out")));
  // 28 = C(6 + 2, 2), a grid size that the check of design.pagmo_mo (made as for nsga2) accepts
  const auto fine = test::run_cli("design --scenario " + kQuick + objectives +
                                  " --designer pagmo_mo:moead --set design.pagmo_mo.population=28 "
                                  "--budget 30 --quiet --out " +
                                  dir.file("fine"));
  EXPECT_EQ(fine.code, 0) << fine.err;
}

TEST(BadInput, DesignVariableWithIndexOutOfRangeExits2NamingItAndTheAllowedNames) {
  test::TempDir dir;
  const auto r = design_with_variable(dir, "K_7");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(has_token(r.err, "K_7")) << r.err;
  EXPECT_TRUE(has_token(r.err, "K_6")) << r.err;  // the names that exist are listed
  EXPECT_TRUE(has_token(r.err, "C1_1")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("out/result.json")));
}

TEST(BadInput, MisspeltDesignVariablesExit2BeforeAnyEvaluation) {
  for (const std::string name : {"Kk_1", "phii"}) {
    test::TempDir dir;
    const auto r = design_with_variable(dir, name);
    EXPECT_EQ(r.code, 2) << name << ": " << r.err;
    EXPECT_TRUE(has_token(r.err, name)) << r.err;
    EXPECT_TRUE(has_token(r.err, "phi")) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir.file("out/history.csv"))) << name;
  }
}

TEST(BadInput, AValidScalarVariableStillRuns) {  // the check above must not refuse good names
  test::TempDir dir;
  const auto r = design_with_variable(dir, "phi");
  EXPECT_EQ(r.code, 0) << r.err;
}

TEST(BadInput, DynamicsAtAPoseOutsideTheLegStrokeExits2NamingPoseAndLegLength) {
  const auto r = test::run_cli("dynamics --pose 0 0 0 0 0 0");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.err.find("--pose"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("'0 0 0 0 0 0'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("leg 1 length 0.34"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("simulation.leg_length_min"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("null"), std::string::npos);
}

TEST(BadInput, DynamicsAboveTheJacobianConditionLimitExits2NamingTheConditionNumber) {
  // the run-time estimate (1-norm, from the LU factors, as the simulation's stop check) is 42.5
  // at the home pose; a limit of 16 still admits the scenario's start pose (its load-time check
  // uses another norm) but refuses this pose, naming the number
  const auto r =
      test::run_cli("dynamics --pose 0 0 1.5 0 0 0 --set simulation.max_jacobian_condition=16");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.err.find("J_X condition number 42.5"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("simulation.max_jacobian_condition"), std::string::npos) << r.err;
  EXPECT_EQ(test::run_cli("dynamics --pose 0 0 1.5 0 0 0").code, 0);
}

TEST(BadInput, ParallelForRethrowsTheLowestIndexErrorOnTheCallingThread) {
  for (int threads : {1, 2}) {
    try {
      parallel_for(8, threads, [](int i) {
        if (i == 5 || i == 3) throw InputError("item " + std::to_string(i));
      });
      FAIL() << "no exception";
    } catch (const InputError& e) {
      EXPECT_STREQ(e.what(), "item 3") << threads << " threads";
    }
  }
}

TEST(BadInput, DuplicateDesignerNameIsAnErrorRaisedOnFirstUse) {
  DesignerRegistry r;
  DesignerInfo info;
  info.name = "twice";
  r.add(info);
  EXPECT_THROW(r.add(info), InputError);
  r.defer_error("designer family 'twice' is registered twice");
  EXPECT_THROW(r.list(), InputError);
  EXPECT_THROW(r.make("twice", YAML::Node(), "test"), InputError);
}

}  // namespace
}  // namespace ismc
