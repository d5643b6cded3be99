// The suite summary says when problems side by side score fitness on different scales (issue 23
// acceptance 4): different weights or factors get a note with each problem's weights; problems
// on one scale (fitness.reference or the same controller and plants) get none.
#include <gtest/gtest.h>

#include "benchmarks/harness/suite_weights.hpp"

namespace ismc::bench {
namespace {

nlohmann::json result(const std::string& controller, std::vector<double> weights,
                      const std::string& reference = "") {
  nlohmann::json j;
  j["controller"] = controller;
  j["fitness_factors"] = {"c_s", "unmatched"};
  j["fitness_weights"] = weights;
  if (!reference.empty()) j["fitness_reference"] = {{"controller", reference}};
  return j;
}

TEST(SuiteWeights, TheSummaryNotesProblemsWhoseWeightsDiffer) {
  const auto a = problem_scale("task", result("task-ismc", {0.0123, 0.456}));
  const auto b = problem_scale("hybrid", result("hybrid-ismc", {0.789, 0.0101}));
  const std::string note = weights_note({a, b});
  EXPECT_NE(note.find("Fitness scales differ between problems"), std::string::npos) << note;
  EXPECT_NE(note.find("| hybrid | hybrid-ismc | its own gains | c_s, unmatched | 0.789, 0.0101 |"),
            std::string::npos)
      << note;
  EXPECT_NE(note.find("| task | task-ismc |"), std::string::npos) << note;
  // the same factors under other weights differ too; other factors under the same weights too
  auto c = b;
  c.factors = {"c_s", "unmatched_true"};
  c.weights = a.weights;
  EXPECT_FALSE(weights_note({a, c}).empty());
}

TEST(SuiteWeights, NoNoteOnOneScaleOrForOneProblem) {
  const auto a = problem_scale("task", result("task-ismc", {0.0123, 0.456}, "task-ismc"));
  const auto b = problem_scale("hybrid", result("hybrid-ismc", {0.0123, 0.456}, "task-ismc"));
  EXPECT_EQ(weights_note({a, b}), "");
  EXPECT_EQ(weights_note({problem_scale("x", result("hybrid-ismc", {1, 2}))}), "");
  EXPECT_EQ(b.reference, "task-ismc");
}

}  // namespace
}  // namespace ismc::bench
