// Bound diagnostics (issue 11, acceptance 1 and 2): which variables of a design sit on a bound,
// and whether each bound binds (an inward step lowers the fitness).
#include <gtest/gtest.h>

#include "core/design/batch.hpp"
#include "core/design/bound_diagnostics.hpp"
#include "core/design/design_run.hpp"
#include "core/design/designer_registry.hpp"
#include "core/io/scenario.hpp"
#include "tests/cli_support.hpp"
#include "tests/test_functions.hpp"

namespace ismc {
namespace {

Point sphere_optimum(int d) {
  Point x(d);
  for (int i = 0; i < d; ++i) x[i] = test::sphere_centre(i);
  return x;
}

// Known interior optimum: the shifted sphere's centre is inside [-5, 5]^12; nothing on a bound.
TEST(BoundDiagnostics, InteriorOptimumOfShiftedSphereHasNoActiveBound) {
  const auto f = test::shifted_sphere();
  const Point x = sphere_optimum(12);
  const double fx = f.evaluate_batch({x})[0].fitness;
  const BoundDiagnostics d = diagnose_bounds(f, x, fx, true);
  EXPECT_TRUE(d.active.empty());
  EXPECT_EQ(d.evaluations, 0);
  EXPECT_TRUE(bound_warning(d, 12).empty());
}

// Known vertex optimum: the sphere centred at x_i = 6 outside [-5, 5]^12 is best at the corner
// x = 5; every variable is on its upper bound and every bound binds.
TEST(BoundDiagnostics, VertexOptimumListsEveryVariableOnItsUpperBoundEachBinding) {
  const auto f = test::sphere_beyond_upper_bound();
  const Point x(12, 5.0);
  const double fx = f.evaluate_batch({x})[0].fitness;
  const BoundDiagnostics d = diagnose_bounds(f, x, fx, true);
  ASSERT_EQ(d.active.size(), 12u);
  EXPECT_EQ(d.evaluations, 12);
  for (const auto& b : d.active) {
    EXPECT_EQ(b.side, "upper") << b.name;
    EXPECT_TRUE(b.probed && b.binds) << b.name;
    EXPECT_LT(b.inward_fitness, fx) << b.name;
  }
  EXPECT_NE(bound_warning(d, 12).find("12 of 12 variables end on a bound (0 lower, 12 upper)"),
            std::string::npos);
}

// A bound that does not bind: the interior-optimum sphere at its optimum except x_1 pushed to
// the lower bound; the inward step moves towards the optimum and raises the fitness.
TEST(BoundDiagnostics, PointOnABoundAwayFromTheOptimumIsOnTheBoundButNotBinding) {
  const auto f = test::shifted_sphere();
  Point x = sphere_optimum(12);
  x[0] = -5.0 + 0.5e-3 * 10.0;  // within 1e-3 of the box width (10) of the bound
  x[3] = 5.0 - 2e-3 * 10.0;     // just outside the tolerance: not listed
  x[5] = -5.0 + 2e-3 * 10.0;    // the same on the lower side
  const double fx = f.evaluate_batch({x})[0].fitness;
  const BoundDiagnostics d = diagnose_bounds(f, x, fx, true);
  ASSERT_EQ(d.active.size(), 1u);
  EXPECT_EQ(d.active[0].name, "x_1");
  EXPECT_EQ(d.active[0].side, "lower");
  EXPECT_FALSE(d.active[0].binds);
  EXPECT_GT(d.active[0].inward_fitness, fx);
}

// Without probing, the listing costs nothing and says nothing about binding.
TEST(BoundDiagnostics, UnprobedListingSpendsNoEvaluationAndLeavesBindsNull) {
  const auto f = test::sphere_beyond_upper_bound();
  const BoundDiagnostics d = diagnose_bounds(f, Point(12, 5.0), 1.0, false);
  EXPECT_EQ(d.active.size(), 12u);
  EXPECT_EQ(d.evaluations, 0);
  const auto j = to_json(d);
  EXPECT_TRUE(j["binding"].is_null());
  EXPECT_TRUE(j["variables"][0]["binds"].is_null());
}

// A designer run end to end: a local method on the vertex problem ends on the corner, and the
// diagnostics in its result say so.
TEST(BoundDiagnostics, CobylaOnTheVertexProblemEndsOnTheCornerWithEveryBoundBinding) {
  const auto f = test::sphere_beyond_upper_bound();
  auto cobyla = DesignerRegistry::instance().make("nlopt:LN_COBYLA", YAML::Node(), "test");
  const DesignResult r = cobyla->design(f, Budget{400, 0}, 1);
  const BoundDiagnostics d = diagnose_bounds(f, r.best_x, r.best.fitness, true);
  EXPECT_GE(d.active.size(), 10u);
  for (const auto& b : d.active) EXPECT_TRUE(b.binds && b.side == "upper") << b.name;
}

}  // namespace
}  // namespace ismc

namespace ismc {
namespace {

// The paper's design problem (acceptance 1 on a shorter horizon, at the paper's 1e-4 s step):
// the vertex C1 = 100, K = 15000 of the paper box, where every strong designer of the default
// suite ends, is a local maximum in every coordinate: all 12 variables on a bound, each binding.
// The horizon is the first 1 s of the 10 s trajectory (the full one is 10 x slower; COBYLA's
// 420-evaluation design on it ends here too, see results/suites/default). On 1 s every inward
// step of 1 % of the width lowers f, by 1e-4 to 1e-2 relative; on 0.3 s C1_3 and K_1 do not
// bind yet (the rotation and heave terms have not built up), so the horizon is the shortest
// that shows the full vertex property.
TEST(BoundDiagnostics, PaperProblemVertexIsOnAllTwelveBoundsEachBindingOnA1sHorizon) {
  const Scenario s = load_scenario("experiments/scenarios/paper.yaml", {"trajectory.duration=1"});
  const DesignSpace space = paper_box("task-ismc");
  const FitnessEvaluator fitness(s, space);
  const BatchEvaluator batch(fitness, 2);
  Point v(12);
  for (int i = 0; i < 12; ++i) v[i] = i < 6 ? 100.0 : 15000.0;
  const Evaluation ev = batch.evaluate_batch({v})[0];
  ASSERT_TRUE(ev.ok()) << ev.reason;
  const BoundDiagnostics d = diagnose_bounds(batch, v, ev.fitness, true);
  ASSERT_EQ(d.active.size(), 12u);
  EXPECT_NE(bound_warning(d, 12).find("12 of 12"), std::string::npos);
  for (const auto& b : d.active) {
    EXPECT_TRUE(b.binds) << b.name << ": inward " << b.inward_fitness << " vs " << ev.fitness;
    EXPECT_EQ(b.side, b.index < 6 ? "lower" : "upper") << b.name;
  }
}

}  // namespace
}  // namespace ismc
