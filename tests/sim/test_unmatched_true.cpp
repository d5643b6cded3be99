// The true unmatched perturbation (issue 23 acceptance 2): P_C applied to the simulator's true
// lumped perturbation is zero to rounding on this plant, whose every model error enters through
// the input channel, and the projection of a synthetic unmatched perturbation has the value
// computed by hand. The fitness term unmatched_true sits beside today's estimate `unmatched`.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/design/design_run.hpp"
#include "core/design/fitness.hpp"
#include "core/io/scenario.hpp"
#include "core/sim/simulation.hpp"
#include "core/sim/unmatched.hpp"

namespace ismc {
namespace {

Mat6 random_input_matrix(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Mat6 A;
  for (int i = 0; i < 36; ++i) A.data()[i] = u(rng);
  return A * A.transpose() + 0.5 * Mat6::Identity();  // invertible, not diagonal
}

// Matched: d = [0; d2] for any B, C1, C2 projects to zero (only rounding remains).
TEST(UnmatchedTrue, ProjectorAnnihilatesAMatchedPerturbation) {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const Mat6 B = random_input_matrix(rng);
    Vec6 C1, C2;
    for (int i = 0; i < 6; ++i) {
      C1[i] = 400 * (u(rng) + 1);
      C2[i] = 0.5 + (u(rng) + 1);
    }
    Vec12 d = Vec12::Zero();
    for (int i = 6; i < 12; ++i) d[i] = 100 * u(rng);
    const Vec12 pd = unmatched_projector(C1, C2, B) * d;
    EXPECT_LT(pd.norm(), 1e-12 * d.norm()) << "trial " << trial;
  }
}

// Unmatched, by hand: with C1 = 2, C2 = 1 on every axis, P_C = [[I, 0], [-2 I, 0]] whatever B, so
// d = [d1; d2] with d1 = (3, 0, 0, 0, 0, 4) projects to [d1; -2 d1], of norm 5 sqrt(5).
TEST(UnmatchedTrue, ProjectionOfASyntheticUnmatchedPerturbationHasTheHandValue) {
  std::mt19937_64 rng(7);
  const Mat6 B = random_input_matrix(rng);
  Vec12 d;
  d << 3, 0, 0, 0, 0, 4, 10, -20, 30, -40, 50, -60;
  const Vec12 pd = unmatched_projector(Vec6::Constant(2), Vec6::Constant(1), B) * d;
  EXPECT_NEAR(pd.norm(), 5 * std::sqrt(5.0), 1e-12);
  EXPECT_NEAR(pd[0], 3, 1e-12);
  EXPECT_NEAR(pd[6], -6, 1e-12);
  EXPECT_NEAR(pd[11], -8, 1e-12);
  // summed over samples: two samples at dt = 0.5 give 0.5 * 5 sqrt(5) * 2; |d| likewise
  TruePerturbationSum sum(0.5);
  TruePerturbation p;
  p.d = d;
  p.B = B;
  sum.add(p, Vec6::Constant(2), Vec6::Constant(1));
  sum.add(p, Vec6::Constant(2), Vec6::Constant(1));
  EXPECT_NEAR(sum.unmatched(), 5 * std::sqrt(5.0), 1e-12);
  EXPECT_NEAR(sum.total(), d.norm(), 1e-12);
}

// On the perturbed plant (heavier platform and legs, friction the model lacks) the true lumped
// perturbation is large, and its unmatched part vanishes to rounding for both ISM controllers,
// task space and joint space; today's estimate (measurement-chain mismatch) does not.
TEST(UnmatchedTrue, VanishesToRoundingOnTheMatchedPlantWhileTodaysEstimateDoesNot) {
  for (const std::string controller : {"task-ismc", "hybrid-ismc"}) {
    const Scenario s = load_scenario("experiments/scenarios/quick.yaml");
    const ClosedLoop loop(s);
    auto c = make_controller(s, loop.nominal(), controller);
    RunOptions opt;
    opt.true_perturbation = true;
    const SimulationResult r = loop.run(*c, opt);
    ASSERT_TRUE(r.ok()) << controller << ": " << r.reason();
    // the perturbation is there: sum |d| dt of order the platform's weight error (25 % of g)
    EXPECT_GT(r.metrics.perturbation_true, 0.5) << controller;
    EXPECT_LT(r.metrics.unmatched_true, 1e-11 * r.metrics.perturbation_true) << controller;
    EXPECT_GT(r.metrics.unmatched, 1e3 * r.metrics.unmatched_true) << controller;
    // not asked for: not computed, the run otherwise identical
    auto c2 = make_controller(s, loop.nominal(), controller);
    const SimulationResult plain = loop.run(*c2);
    EXPECT_EQ(plain.metrics.unmatched_true, 0.0);
    EXPECT_EQ(plain.metrics.unmatched, r.metrics.unmatched);
    EXPECT_EQ(plain.metrics.c_s, r.metrics.c_s);
  }
}

// With an actuator lag the applied force differs from the command: the perturbation grows, and it
// is still matched (it enters through the legs).
TEST(UnmatchedTrue, TheActuatorLagIsMatchedToo) {
  const Scenario s = load_scenario("experiments/scenarios/quick.yaml",
                                   {"plant.actuator={model: first-order, bandwidth: 50}"});
  const Scenario ideal = load_scenario("experiments/scenarios/quick.yaml");
  RunOptions opt;
  opt.true_perturbation = true;
  const ClosedLoop loop(s), loop0(ideal);
  auto c = make_controller(s, loop.nominal());
  auto c0 = make_controller(ideal, loop0.nominal());
  const SimulationResult r = loop.run(*c, opt), r0 = loop0.run(*c0, opt);
  ASSERT_TRUE(r.ok() && r0.ok()) << r.reason() << r0.reason();
  EXPECT_GT(r.metrics.perturbation_true, r0.metrics.perturbation_true);
  EXPECT_LT(r.metrics.unmatched_true, 1e-11 * r.metrics.perturbation_true);
}

// As a fitness factor: the evaluator takes the scalar path and says so, the term is the run's
// metric, and it is 0 (not computed) when no factor names it.
TEST(UnmatchedTrue, AsAFactorTheEvaluatorUsesTheScalarPathAndSaysWhy) {
  Scenario s = load_scenario("experiments/scenarios/quick.yaml");
  const auto& names = fitness_term_names();
  const std::size_t k = std::find(names.begin(), names.end(), "unmatched_true") - names.begin();
  ASSERT_LT(k, names.size());
  s.fitness =
      fitness_config_from(YAML::Load("{factors: [c_s, unmatched_true], weights: [0, 1]}"), s);
  const FitnessEvaluator f(s, paper_box("task-ismc"));
  EXPECT_NE(f.evaluator().find("scalar"), std::string::npos) << f.evaluator();
  EXPECT_NE(f.evaluator().find("unmatched_true"), std::string::npos) << f.evaluator();
  const Point x{100, 100, 100, 100, 100, 100, 15000, 15000, 15000, 15000, 15000, 15000};
  const Evaluation e = f.evaluate(x);
  ASSERT_TRUE(e.ok()) << e.reason;
  EXPECT_LT(e.terms[k], 1e-11);
  EXPECT_GT(e.terms[k], 0.0);  // rounding, not a skipped computation
  const auto batch = f.evaluate_batch({x}, 1);
  EXPECT_EQ(batch[0].terms, e.terms);
  // the unit weight makes the factor exp(-(1e-12)^2) = 1: the fitness is c_s's alone
  EXPECT_NEAR(e.fitness, std::exp(-std::pow(e.terms[0] / f.weights()[0], 2)), 1e-15);

  s.fitness = fitness_config_from(YAML::Load("{factors: [c_s, unmatched]}"), s);
  const Evaluation plain = FitnessEvaluator(s, paper_box("task-ismc")).evaluate(x);
  EXPECT_EQ(plain.terms[k], 0.0);
}

}  // namespace
}  // namespace ismc

namespace ismc {
namespace {

// A history.csv written before unmatched_true existed (committed suites, runs to resume) still
// reads: its rows get the term as 0, as any run that does not compute it.
TEST(UnmatchedTrue, HistoriesWithoutTheTermStillRead) {
  const auto& terms = fitness_term_names();
  ASSERT_EQ(terms.back(), "unmatched_true");
  const std::vector<std::string> older(terms.begin(), terms.end() - 1);
  const std::vector<std::string> vars{"K_1"};
  std::vector<EvaluationRecord> h(1);
  h[0].x = {5000};
  h[0].eval.fitness = 0.25;
  h[0].eval.terms.assign(older.size(), 0.5);
  const std::string text = history_csv(h, vars, older);
  const auto read = parse_history_csv(text, "old.csv", vars, terms);
  ASSERT_EQ(read.size(), 1u);
  ASSERT_EQ(read[0].eval.terms.size(), terms.size());
  EXPECT_EQ(read[0].eval.terms[0], 0.5);
  EXPECT_EQ(read[0].eval.terms.back(), 0.0);
  EXPECT_EQ(read[0].eval.fitness, 0.25);
  // another header is still refused
  EXPECT_THROW(parse_history_csv(text, "old.csv", {"K_2"}, terms), InputError);
}

}  // namespace
}  // namespace ismc
