// Termination reasons are one enum with the names result.json has always used, and a design
// result's brief report names the designer, the fitness, the evaluations and the reason.
#include <gtest/gtest.h>

#include "core/design/designer.hpp"

namespace ismc {
namespace {

TEST(Termination, EveryReasonRoundTripsThroughItsNameAndOtherTextIsRefused) {
  const std::vector<std::pair<Termination, std::string>> names{
      {Termination::finished, "finished"},
      {Termination::budget, "budget"},
      {Termination::wall_time, "wall_time"},
      {Termination::interrupted, "interrupted"},
      {Termination::converged, "converged"},
      {Termination::max_iterations, "max_iterations"},
      {Termination::max_generations, "max_generations"},
      {Termination::stalled, "stalled"},
      {Termination::failed, "failed"},
      {Termination::unsupported, "unsupported"}};
  for (const auto& [t, name] : names) {
    EXPECT_EQ(to_string(t), name);
    EXPECT_EQ(termination_from_string(name), t) << name;
  }
  EXPECT_FALSE(termination_from_string("Budget").has_value());
  EXPECT_FALSE(termination_from_string("").has_value());
}

TEST(Termination, BriefReportNamesDesignerFitnessEvaluationsAndReason) {
  DesignResult r;
  r.best_x = {1.0};
  r.best.fitness = 0.425532;
  r.evaluations = 420;
  r.wall_time = 12.5;
  r.termination = Termination::budget;
  r.message = "evaluation budget spent";
  EXPECT_EQ(r.brief("nlopt:LN_COBYLA"),
            "nlopt:LN_COBYLA: best fitness 0.425532 after 420 evaluations in 12.5 s; "
            "termination: budget (evaluation budget spent)");
  // one evaluation is singular (issue 26: "after 1 evaluations" read badly)
  r.evaluations = 1;
  r.termination = Termination::finished;
  r.message.clear();
  EXPECT_EQ(r.brief("ga"),
            "ga: best fitness 0.425532 after 1 evaluation in 12.5 s; termination: finished");
  r.best_x.clear();
  EXPECT_NE(r.brief("ga").find("no point was evaluated"), std::string::npos);
}

}  // namespace
}  // namespace ismc
