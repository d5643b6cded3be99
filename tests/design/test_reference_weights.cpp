// Both controllers on one scale (issue 23 acceptance 4, in part): with fitness.reference the
// weights are the terms of the named controller, whichever controller is designed, so the fitness
// of the task-space and the hybrid ISMC on one problem come from the same reference terms. And the
// hybrid ISMC's own design space (C1, K in N per leg, phi), designed like any other.
#include <gtest/gtest.h>

#include <cmath>

#include "core/design/design_run.hpp"
#include "core/design/fitness.hpp"
#include "core/io/scenario.hpp"

namespace ismc {
namespace {

double product_fitness(const Evaluation& e, const std::vector<int>& index,
                       const std::vector<double>& w) {
  double nll = 0;
  for (std::size_t j = 0; j < w.size(); ++j) nll += std::pow(e.terms[index[j]] / w[j], 2);
  return std::exp(-nll);
}

TEST(ReferenceWeights, TwoControllersOnOneProblemAreScoredAgainstTheSameReferenceTerms) {
  Scenario s = load_scenario("experiments/scenarios/quick.yaml");
  // the task-space ISMC at the scenario's (the paper's) gains, as its own evaluator sees them
  const FitnessEvaluator own_task(s, paper_box("task-ismc"));
  const FitnessEvaluator own_hybrid(s, paper_box("hybrid-ismc"));
  // by default each controller is normalised at its own gains: the weights differ
  EXPECT_NE(own_task.weights(), own_hybrid.weights());

  s.fitness = fitness_config_from(YAML::Load("{reference: {controller: task-ismc}}"), s);
  const FitnessEvaluator task(s, paper_box("task-ismc"));
  const FitnessEvaluator hybrid(s, hybrid_box("hybrid-ismc"));
  EXPECT_EQ(task.reference_terms(), hybrid.reference_terms());
  EXPECT_EQ(task.weights(), hybrid.weights());
  // the reference terms are the task-space ISMC's own reference run (computed independently)
  EXPECT_EQ(hybrid.reference_terms(), own_task.reference_terms());
  EXPECT_EQ(hybrid.weights(), own_task.weights());
  // each fitness is the product over the common weights; the task-space ISMC at its reference
  // gains scores exp(-2), the hybrid at its own gains does not (it is scored on that scale)
  const std::vector<int> idx{0, 1};  // c_s, unmatched
  const Evaluation t = task.evaluate_reference(), h = hybrid.evaluate_reference();
  ASSERT_TRUE(t.ok() && h.ok()) << t.reason << h.reason;
  EXPECT_NEAR(t.fitness, std::exp(-2.0), 1e-12);
  EXPECT_NEAR(h.fitness, product_fitness(h, idx, task.weights()), 1e-15);
  EXPECT_NEAR(h.fitness, product_fitness(h, idx, own_task.weights()), 1e-15);
  EXPECT_NE(h.fitness, own_hybrid.evaluate_reference().fitness);  // (that one is exp(-2))
  // and a designed point of the hybrid is scored the same way
  const Point x{50, 50, 50, 50, 50, 50, 8000, 8000, 8000, 8000, 8000, 8000, 0.5};
  const Evaluation hx = hybrid.evaluate(x);
  ASSERT_TRUE(hx.ok()) << hx.reason;
  EXPECT_NEAR(hx.fitness, product_fitness(hx, idx, own_task.weights()), 1e-15);
}

TEST(ReferenceWeights, ParametersOverrideTheScenarioEntryAndBadInputIsRefused) {
  Scenario s = load_scenario("experiments/scenarios/quick.yaml");
  s.fitness = fitness_config_from(
      YAML::Load("{reference: {controller: task-ismc, parameters: {phi: 0.5}}}"), s);
  const FitnessEvaluator with_phi(s, paper_box("hybrid-ismc"));
  Scenario t = load_scenario("experiments/scenarios/quick.yaml");
  t.controllers.merge("task-ismc", YAML::Load("{phi: 0.5}"), t.source);
  const FitnessEvaluator own(t, paper_box("task-ismc"));
  EXPECT_EQ(with_phi.weights(), own.weights());
  // written back in the resolved scenario (and only when given)
  EXPECT_EQ(fitness_yaml(s.fitness)["reference"]["controller"].as<std::string>(), "task-ismc");
  EXPECT_EQ(fitness_yaml(s.fitness)["reference"]["parameters"]["phi"].as<double>(), 0.5);
  EXPECT_FALSE(fitness_yaml(t.fitness)["reference"].IsDefined());

  const auto refused = [&](const std::string& yaml, const std::string& key) {
    try {
      fitness_config_from(YAML::Load(yaml), s);
      ADD_FAILURE() << yaml << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("quick.yaml"), std::string::npos) << e.what();
    }
  };
  refused("{reference: {controller: nope}}", "fitness.reference.controller");
  refused("{reference: {gains: paper}}", "fitness.reference.gains");
  refused("{reference: {}}", "fitness.reference.controller");
  refused("{reference: task-ismc}", "fitness.reference");
  refused("{reference: {controller: task-ismc, parameters: {phi: -1}}}",
          "fitness.reference.parameters.phi");
}

// The hybrid's space: 13 variables (C1, K in N per leg, phi), the hybrid under design unless
// design.controller says otherwise; a short design beats the hybrid's reference gains (the
// eq. 43-44 gains reused, phi = 1), on the hybrid's own scale and on the task-space ISMC's.
TEST(HybridDesign, TheHybridsSpaceIsDesignedAndItsBestBeatsItsReferenceGains) {
  const DesignSpace space =
      design_space_of(design_section_from(YAML::Load("{space: hybrid}"), "f"), "task-ismc");
  EXPECT_EQ(space.controller, "hybrid-ismc");
  ASSERT_EQ(space.dimension(), 13);
  EXPECT_EQ(space.variables[12].name, "phi");
  EXPECT_EQ(space.variables[6].lower, 500.0);
  EXPECT_EQ(design_space_of(
                design_section_from(YAML::Load("{space: hybrid, controller: task-ismc}"), "f"), "x")
                .controller,
            "task-ismc");

  for (const std::string fitness : {"{}", "{reference: {controller: task-ismc}}"}) {
    Scenario s = load_scenario("experiments/scenarios/quick.yaml");
    s.design = design_section_from(YAML::Load("{space: hybrid}"), s.source);
    s.fitness = fitness_config_from(YAML::Load(fitness), s);
    DesignRequest req;
    req.designer = "nlopt:LN_SBPLX";
    req.budget = {60, 0};
    req.seed = 1;
    const DesignOutcome o = run_design(s, req);
    ASSERT_TRUE(o.result.best.ok()) << o.result.best.reason;
    EXPECT_EQ(o.result_json["controller"], "hybrid-ismc");
    RecordProperty("best_" + std::to_string(fitness.size()), std::to_string(o.result.best.fitness));
    RecordProperty("reference_" + std::to_string(fitness.size()),
                   std::to_string(o.reference.fitness));
    EXPECT_GT(o.result.best.fitness, o.reference.fitness) << fitness;
  }
}

}  // namespace
}  // namespace ismc
