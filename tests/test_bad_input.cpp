// Inputs that used to crash the program or waste a run (a design variable with an index out of
// range, a misspelt variable, a pose with no leg forces) end with exit 2 and a message naming
// what was wrong; an exception inside a parallel loop never terminates the process.
#include <gtest/gtest.h>

#include <stdexcept>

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
