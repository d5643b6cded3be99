// Vector fitness (issue 24 item 1, docs/multi_objective.md#objectives): the objectives of a
// multi-objective problem are the terms of the same evaluation (no second simulation), u1_rms is
// the RMS of the switching part u1 over legs and time of the run itself, and the default
// reference point is twice the objectives at the scenario's own gains.
#include <gtest/gtest.h>

#include <cmath>

#include "core/design/batch.hpp"
#include "core/design/design_run.hpp"
#include "core/design/fitness.hpp"
#include "core/design/front.hpp"
#include "core/design/objectives.hpp"
#include "core/io/scenario.hpp"
#include "core/sim/run_controller.hpp"
#include "core/sim/simulation.hpp"
#include "core/util/errors.hpp"
#include "tests/registry_support.hpp"

namespace ismc {
namespace {

Scenario quick_with(const std::string& objectives) {
  Scenario s = load_scenario("experiments/scenarios/quick.yaml");
  s.fitness = fitness_config_from(YAML::Load("{objectives: " + objectives + "}"), s);
  return s;
}

TEST(Objectives, U1RmsIsTheRmsOfTheRunsOwnSwitchingPartOverLegsAndTime) {
  const Scenario s = quick_with("[u1_rms, deviation, rmse_x]");
  const FitnessEvaluator fitness(s, design_space_of(s.design, s.controller));
  const ObjectiveSet set(fitness.config().objectives, s);
  const Evaluation e = fitness.evaluate_reference();
  ASSERT_TRUE(e.ok()) << e.reason;
  const std::vector<double> o = set.of(e);
  // the same run, logged at every control sample: sqrt(sum_k sum_i u1_ki^2 / (6 N))
  const ClosedLoop loop(s);
  RunOptions opt;
  opt.log = true;
  const SimulationResult r = run_controller(loop, s.controller, opt);
  ASSERT_TRUE(r.ok());
  double sum = 0;
  for (const Vec6& u : r.series.u1) sum += u.squaredNorm();
  const double rms = std::sqrt(sum / (6.0 * r.series.u1.size()));
  EXPECT_GT(rms, 0.0);
  EXPECT_NEAR(o[0], rms, 1e-12 * rms);
  // the others are the evaluation's own terms
  const auto& names = fitness_term_names();
  const auto term = [&](const char* n) {
    return e.terms[std::find(names.begin(), names.end(), n) - names.begin()];
  };
  EXPECT_EQ(o[1], term("deviation"));
  EXPECT_EQ(o[2], term("rmse_x"));
  EXPECT_EQ(o[2], r.metrics.rmse[0]);
  EXPECT_EQ(set.names(), (std::vector<std::string>{"u1_rms", "deviation", "rmse_x"}));
  EXPECT_EQ(objective_unit("u1_rms"), "N");
  EXPECT_EQ(objective_unit("rmse_x"), "m");
}

// An objective that counts the batches it evaluates.
class Counting : public Objective {
 public:
  explicit Counting(const BatchEvaluator& b) : b_(b) {}
  int dimension() const override { return b_.dimension(); }
  const std::vector<std::string>& variable_names() const override { return b_.variable_names(); }
  const std::vector<double>& lower() const override { return b_.lower(); }
  const std::vector<double>& upper() const override { return b_.upper(); }
  const std::vector<std::string>& term_names() const override { return b_.term_names(); }
  int residual_count() const override { return b_.residual_count(); }
  std::vector<Evaluation> evaluate_batch(const std::vector<Point>& p) const override {
    ++batches;
    points += static_cast<long>(p.size());
    return b_.evaluate_batch(p);
  }
  mutable long batches = 0, points = 0;

 private:
  const BatchEvaluator& b_;
};

TEST(Objectives, TheObjectivesComeFromTheSameEvaluationAsTheScalarFitness) {
  const Scenario s = quick_with("[deviation, {name: chattering, reference: 5.0e+4}]");
  const FitnessEvaluator fitness(s, design_space_of(s.design, s.controller));
  const BatchEvaluator batch(fitness, 2);
  const Counting counting(batch);
  const MultiObjectiveProblem multi(fitness, s.source);
  const VectorObjective vector(counting, multi.set, multi.reference);
  const std::vector<Point> points{
      {117, 113, 150, 155, 157, 150, 7983, 7218, 13074, 6563, 8468, 6739},
      {300, 300, 300, 300, 300, 300, 9000, 9000, 9000, 9000, 9000, 9000}};
  const std::vector<Evaluation> ev = vector.evaluate_batch(points);
  EXPECT_EQ(counting.batches, 1);  // one evaluation per point, nothing simulated again
  EXPECT_EQ(counting.points, 2);
  for (std::size_t k = 0; k < ev.size(); ++k) {
    const Evaluation alone = fitness.evaluate(points[k]);
    EXPECT_EQ(ev[k].fitness, alone.fitness);
    ASSERT_EQ(ev[k].objectives.size(), 2u);
    EXPECT_EQ(ev[k].objectives[0], alone.terms[4]);  // deviation
    EXPECT_EQ(ev[k].objectives[1], alone.terms[2]);  // chattering
  }
  // the reference point: twice the deviation at the scenario's own gains; the chattering given
  const Evaluation own = fitness.evaluate_reference();
  ASSERT_EQ(multi.reference.size(), 2u);
  EXPECT_EQ(multi.reference[0], 2 * own.terms[4]);
  EXPECT_EQ(multi.reference[1], 5.0e4);
  EXPECT_EQ(vector.objective_names(), (std::vector<std::string>{"deviation", "chattering"}));
  // a penalised point has +inf objectives (never on a front)
  Evaluation failed;
  failed.reason = "run failed";
  failed.terms.assign(fitness_term_names().size(), 1.0);
  for (double v : multi.set.of(failed)) EXPECT_EQ(v, INFINITY);
}

TEST(Objectives, ASingleObjectiveProblemHasNone) {
  const Scenario s = load_scenario("experiments/scenarios/quick.yaml");
  const FitnessEvaluator fitness(s, design_space_of(s.design, s.controller));
  const MultiObjectiveProblem multi(fitness, s.source);
  EXPECT_TRUE(multi.set.empty());
  EXPECT_TRUE(multi.reference.empty());
  EXPECT_TRUE(BatchEvaluator(fitness, 1).objective_names().empty());
}

TEST(Objectives, ObjectivesAreValidatedWithTheirKey) {
  const auto refused = [](const std::string& yaml, const std::string& words) {
    try {
      objectives_from(YAML::Load(yaml), "s.yaml", "fitness.objectives");
      ADD_FAILURE() << yaml << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  refused("[deviation]", "key 'fitness.objectives' has value");
  refused("deviation", "2 to 4 objectives");
  refused("[deviation, effort, c_s, unmatched, chattering]", "2 to 4 objectives");
  refused("[deviation, tracking]", "key 'fitness.objectives[1]' has value 'tracking'");
  refused("[deviation, {name: effort, weight: 2}]", "weight");
  refused("[deviation, {reference: 2}]", "fitness.objectives[1].name");
  refused("[deviation, [effort]]", "fitness.objectives[1]");
  refused("[effort, effort]", "each objective once");
  const auto specs = objectives_from(YAML::Load("[deviation, {name: u1_rms, reference: 3}]"),
                                     "s.yaml", "fitness.objectives");
  ASSERT_EQ(specs.size(), 2u);
  EXPECT_EQ(specs[1].name, "u1_rms");
  EXPECT_EQ(specs[1].reference, 3.0);
  // written back as read
  const auto again = objectives_from(objectives_yaml(specs), "resolved.yaml", "fitness.objectives");
  EXPECT_EQ(again[0].name, "deviation");
  EXPECT_EQ(again[1].reference, 3.0);
}

// Resumable like the others: every multi-objective designer, given the first evaluations of its
// run as the log of an interrupted one, asks for those points again and ends with the same
// history and front (the logged evaluations' objectives recomputed from their terms).
TEST(Objectives, EveryMultiObjectiveDesignerResumesFromAPartialLogToTheSameFront) {
  Scenario s = quick_with("[deviation, chattering]");
  s.trajectory.duration = 0.2;
  for (const std::string& d : test::every_multi_objective_designer()) {
    SCOPED_TRACE(d);
    DesignRequest req;
    req.designer = d;
    req.budget = {40, 0};
    req.seed = 2;
    s.design = design_section_from(
        YAML::Load(d.rfind("pagmo_mo:", 0) == 0 ? "{pagmo_mo: {population: 8}}"
                                                : "{scalarised: {divisions: 3}}"),
        s.source);
    const DesignOutcome full = run_design(s, req);
    ASSERT_EQ(full.history.size(), 40u);
    ASSERT_FALSE(full.front_csv.empty());
    // the log as history.csv keeps it (objectives and residuals are not logged)
    const auto vars = full.result_json["space"];
    std::vector<std::string> names;
    for (const auto& v : vars) names.push_back(v["name"]);
    const auto logged = parse_history_csv(history_csv(full.history, names, fitness_term_names()),
                                          "history.csv", names, fitness_term_names());
    req.replay.assign(logged.begin(), logged.begin() + 19);
    const DesignOutcome resumed = run_design(s, req);
    EXPECT_EQ(resumed.front_csv, full.front_csv);
    EXPECT_EQ(resumed.hypervolume_csv, full.hypervolume_csv);
    ASSERT_EQ(resumed.history.size(), full.history.size());
    for (std::size_t k = 0; k < full.history.size(); ++k) {
      EXPECT_EQ(resumed.history[k].x, full.history[k].x) << k;
      EXPECT_EQ(resumed.history[k].eval.objectives, full.history[k].eval.objectives) << k;
    }
  }
}

}  // namespace
}  // namespace ismc
