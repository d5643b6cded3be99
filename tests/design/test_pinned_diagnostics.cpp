// Bound diagnostics pinned to hand-worked values at their edges (issue 25 item 7): a distance of
// exactly tolerance x width is on the bound, the nearer bound wins and a tie goes to the lower one,
// a fixed variable is never listed, the inward step is step x width (clipped to the box), a bound
// binds only if the inward step is strictly worse, and the warning starts beyond half the
// variables. Each test sits where a one-line slip (< for <=, a swapped side, an off-by-one name)
// changes what result.json or `ismc design` says.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <mutex>

#include "core/design/bound_diagnostics.hpp"

namespace ismc {
namespace {

// An objective whose fitness is a given function, recording every point it is asked for.
class RecordingObjective : public Objective {
 public:
  RecordingObjective(std::vector<std::string> names, std::vector<double> lo, std::vector<double> hi,
                     std::function<double(const Point&)> f)
      : names_(std::move(names)), lo_(std::move(lo)), hi_(std::move(hi)), f_(std::move(f)) {}
  int dimension() const override { return static_cast<int>(lo_.size()); }
  const std::vector<std::string>& variable_names() const override { return names_; }
  const std::vector<double>& lower() const override { return lo_; }
  const std::vector<double>& upper() const override { return hi_; }
  const std::vector<std::string>& term_names() const override { return terms_; }
  int residual_count() const override { return 0; }
  std::vector<Evaluation> evaluate_batch(const std::vector<Point>& pts) const override {
    std::vector<Evaluation> out;
    for (const Point& p : pts) {
      asked.push_back(p);
      Evaluation e;
      e.fitness = f_(p);
      out.push_back(e);
    }
    return out;
  }
  mutable std::vector<Point> asked;

 private:
  std::vector<std::string> names_, terms_{"f"};
  std::vector<double> lo_, hi_;
  std::function<double(const Point&)> f_;
};

// Box [0, 4] and tolerance 0.25: "near" is 0.25 x 4 = 1, exact in binary.
//   x_1 = 1          1 from the lower bound (= near): listed, lower      (a slip to < drops it)
//   x_2 = 3          1 from the upper bound (= near): listed, upper
//   x_3 = 1 + ulp    just beyond reach of the lower bound: not listed
//   x_4 = 3 - ulp    just beyond reach of the upper bound: not listed
TEST(PinnedDiagnostics, ADistanceOfExactlyToleranceTimesWidthIsOnTheBoundAndOneUlpMoreIsNot) {
  const std::vector<double> lo(4, 0.0), hi(4, 4.0);
  const Point x{1.0, 3.0, std::nextafter(1.0, 2.0), std::nextafter(3.0, 2.0)};
  const BoundDiagnostics d = find_active_bounds(x, lo, hi, 0.25);
  EXPECT_EQ(d.tolerance, 0.25);
  ASSERT_EQ(d.active.size(), 2u);
  EXPECT_EQ(d.active[0].index, 0);
  EXPECT_EQ(d.active[0].name, "x_1");
  EXPECT_EQ(d.active[0].side, "lower");
  EXPECT_EQ(d.active[0].value, 1.0);
  EXPECT_EQ(d.active[0].bound, 0.0);
  EXPECT_EQ(d.active[1].index, 1);
  EXPECT_EQ(d.active[1].name, "x_2");
  EXPECT_EQ(d.active[1].side, "upper");
  EXPECT_EQ(d.active[1].value, 3.0);
  EXPECT_EQ(d.active[1].bound, 4.0);
}

// Tolerance 0.5 on [0, 4]: near = 2, so the midpoint 2 is within reach of both bounds.
//   x_1 = 2          a tie: the lower bound                       (a slip to < says upper)
//   x_2 = 2 + ulp    nearer the upper bound: upper
//   x_3 = 2 - ulp    nearer the lower bound: lower
// and x_4 on a fixed variable [1, 1] is never listed (a fixed variable has no inside), while
// x_5 after it keeps its own index and name.
TEST(PinnedDiagnostics, TheNearerBoundWinsATieGoesToTheLowerAndAFixedVariableIsNeverListed) {
  const std::vector<double> lo{0, 0, 0, 1, 0}, hi{4, 4, 4, 1, 4};
  const Point x{2.0, std::nextafter(2.0, 4.0), std::nextafter(2.0, 0.0), 1.0, 4.0};
  const BoundDiagnostics d = find_active_bounds(x, lo, hi, 0.5);
  ASSERT_EQ(d.active.size(), 4u);
  EXPECT_EQ(d.active[0].side, "lower");
  EXPECT_EQ(d.active[0].bound, 0.0);
  EXPECT_EQ(d.active[1].side, "upper");
  EXPECT_EQ(d.active[1].bound, 4.0);
  EXPECT_EQ(d.active[2].side, "lower");
  EXPECT_EQ(d.active[3].index, 4);
  EXPECT_EQ(d.active[3].name, "x_5");
  EXPECT_EQ(d.active[3].side, "upper");
}

// f = 0.5 - 0.01 x_1 on [0, 10]^2 (x_2 has no effect), at x = (0, 10): both on a bound.
// Step 0.1 x width 10 = 1 inward: the probes are (1, 10) and (0, 9).
//   C1_1: f(1, 10) = 0.49 < 0.5: binds
//   K_1:  f(0, 9)  = 0.5 = f(x): does not bind (strictly lower only; a slip to <= says binds)
// result.json: count 2, binding 1, names from the objective, 2 diagnostic evaluations.
TEST(PinnedDiagnostics, TheInwardStepIsStepTimesWidthAndABoundBindsOnlyIfStrictlyWorse) {
  const RecordingObjective f({"C1_1", "K_1"}, {0, 0}, {10, 10},
                             [](const Point& p) { return 0.5 - 0.01 * p[0]; });
  const BoundDiagnostics d = diagnose_bounds(f, {0.0, 10.0}, 0.5, true, 1e-3, 0.1);
  ASSERT_EQ(f.asked.size(), 2u);
  EXPECT_EQ(f.asked[0], (Point{1.0, 10.0}));
  EXPECT_EQ(f.asked[1], (Point{0.0, 9.0}));
  ASSERT_EQ(d.active.size(), 2u);
  EXPECT_EQ(d.evaluations, 2);
  EXPECT_EQ(d.step, 0.1);
  EXPECT_EQ(d.active[0].name, "C1_1");
  EXPECT_EQ(d.active[0].side, "lower");
  EXPECT_TRUE(d.active[0].probed);
  EXPECT_TRUE(d.active[0].binds);
  EXPECT_DOUBLE_EQ(d.active[0].inward_fitness, 0.49);
  EXPECT_EQ(d.active[1].name, "K_1");
  EXPECT_EQ(d.active[1].side, "upper");
  EXPECT_TRUE(d.active[1].probed);
  EXPECT_FALSE(d.active[1].binds);
  EXPECT_EQ(d.active[1].inward_fitness, 0.5);
  const nlohmann::json j = to_json(d);
  EXPECT_EQ(j["count"], 2);
  EXPECT_EQ(j["binding"], 1);
  EXPECT_EQ(j["diagnostic_evaluations"], 2);
  EXPECT_EQ(j["variables"][0]["name"], "C1_1");
  EXPECT_EQ(j["variables"][0]["binds"], true);
  EXPECT_EQ(j["variables"][0]["bound"], 0.0);
  EXPECT_EQ(j["variables"][1]["binds"], false);
  EXPECT_EQ(j["variables"][1]["value"], 10.0);
  EXPECT_EQ(j["variables"][1]["bound"], 10.0);
}

// A step longer than the box is clipped: step 1.5 x width 10 = 15 from x_1 = 0 ends at 10, and
// from x_2 = 10 at 0 (the opposite bounds, not 15 and -5).
TEST(PinnedDiagnostics, AnInwardStepLongerThanTheBoxEndsOnTheOppositeBound) {
  const RecordingObjective f({"a", "b"}, {0, 0}, {10, 10}, [](const Point&) { return 0.25; });
  const BoundDiagnostics d = diagnose_bounds(f, {0.0, 10.0}, 0.25, true, 1e-3, 1.5);
  ASSERT_EQ(f.asked.size(), 2u);
  EXPECT_EQ(f.asked[0], (Point{10.0, 10.0}));
  EXPECT_EQ(f.asked[1], (Point{0.0, 0.0}));
  EXPECT_EQ(to_json(d)["binding"], 0);  // flat: nothing binds, and binding is 0, not null
}

// The warning starts beyond half the variables: 2 of 4 on a bound is no warning, 3 of 4 is,
// with the sides counted (2 lower, 1 upper); dimension 0 never warns.
TEST(PinnedDiagnostics, TheWarningStartsBeyondHalfTheVariablesAndCountsTheSides) {
  BoundDiagnostics d;
  ActiveBound lower, upper;
  lower.side = "lower";
  upper.side = "upper";
  d.active = {lower, upper};
  EXPECT_EQ(bound_warning(d, 4), "");
  d.active.push_back(lower);
  EXPECT_EQ(bound_warning(d, 4),
            "design: warning: 3 of 4 variables end on a bound (2 lower, 1 upper): the box, not "
            "the fitness, may decide this design (see active_bounds in result.json)");
  EXPECT_EQ(bound_warning(d, 0), "");
}

}  // namespace
}  // namespace ismc
