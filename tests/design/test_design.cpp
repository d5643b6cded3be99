// The fitness evaluator, the designer wrapper and `ismc design` (issue 4 acceptance 1, 4, 5, 7).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/design/batch.hpp"
#include "core/design/design_run.hpp"
#include "core/design/designer_registry.hpp"
#include "core/design/scenario.hpp"
#include "core/io/scenario.hpp"
#include "core/sim/lockstep.hpp"
#include "core/sim/run_controller.hpp"
#include "tests/cli_support.hpp"
#include "tests/message_checks.hpp"
#include "tests/registry_support.hpp"
#include "tests/test_functions.hpp"

namespace ismc {
namespace {

// result.json without the fields that legitimately differ between runs (wall times, threads)
nlohmann::json comparable_result(const std::string& path) {
  nlohmann::json j = nlohmann::json::parse(test::slurp(path));
  j.erase("wall_time_s");
  j.erase("threads");
  return j;
}
// history.csv without its last column (wall time)
std::vector<std::string> comparable_history(const std::string& path) {
  std::vector<std::string> rows;
  std::istringstream in(test::slurp(path));
  for (std::string line; std::getline(in, line);) rows.push_back(line.substr(0, line.rfind(',')));
  return rows;
}

TEST(Design, SameSeedSameResultsWithOneAndTwoThreads) {
  for (const std::string& d : test::every_designer()) {
    test::TempDir dir;
    for (int threads : {1, 2}) {
      const auto r =
          test::run_cli("design --scenario experiments/scenarios/quick.yaml --designer '" + d +
                        "'" + " --budget 45 --seed 7 --quiet --threads " + std::to_string(threads) +
                        " --out " + dir.file("t" + std::to_string(threads)));
      ASSERT_EQ(r.code, 0) << d << ": " << r.err;
    }
    EXPECT_EQ(comparable_result(dir.file("t1/result.json")),
              comparable_result(dir.file("t2/result.json")))
        << d;
    const auto h1 = comparable_history(dir.file("t1/history.csv"));
    EXPECT_GT(h1.size(), 1u) << d;
    EXPECT_EQ(h1, comparable_history(dir.file("t2/history.csv"))) << d;
  }
}

TEST(Design, NoDesignerExceedsItsBudgetAndEveryEvaluationIsLogged) {
  const auto f = test::shifted_sphere();
  for (const std::string& d : test::every_designer()) {
    for (long budget : {1L, 37L, 100L}) {
      auto designer = DesignerRegistry::instance().make(d, YAML::Node(), "test");
      DesignLog log(false);
      if (!designer->explain_unsupported(f).empty()) {  // analytic: no closed-loop fitness
        EXPECT_THROW(designer->design(f, Budget{budget, 0}, 3, &log), InputError) << d;
        EXPECT_TRUE(log.records.empty()) << d;
        continue;
      }
      const DesignResult r = designer->design(f, Budget{budget, 0}, 3, &log);
      EXPECT_LE(r.evaluations, budget) << d;
      EXPECT_EQ(static_cast<long>(log.records.size()), r.evaluations) << d;
      for (std::size_t i = 0; i < log.records.size(); ++i) {
        EXPECT_EQ(log.records[i].index, static_cast<long>(i));
        for (int k = 0; k < f.dimension(); ++k) {
          EXPECT_GE(log.records[i].x[k], f.lower()[k]) << d;
          EXPECT_LE(log.records[i].x[k], f.upper()[k]) << d;
        }
      }
    }
  }
}

// The sphere without residuals, for a least-squares designer to refuse.
class NoResiduals : public ForwardingObjective {
 public:
  using ForwardingObjective::ForwardingObjective;
  int residual_count() const override { return 0; }
  std::vector<Evaluation> evaluate_batch(const std::vector<Point>& points) const override {
    return inner_.evaluate_batch(points);
  }
};

// A designer that cannot serve a problem says so before it runs (issue 22 item 2): design()
// refuses the problem with an InputError naming the designer and the reason, evaluating nothing,
// and the designer serves the problems it can (the quick scenario's design problem).
TEST(Design, ADesignerRefusesAProblemItCannotServeBeforeAnyEvaluation) {
  const auto sphere = test::shifted_sphere();
  const NoResiduals bare(sphere);
  const DesignProblem quick(load_scenario("experiments/scenarios/quick.yaml"), 1);
  struct Case {
    std::string designer;
    const Objective* refused;
    std::string reason;
  };
  std::vector<Case> cases{{"analytic", &sphere, "needs the closed-loop fitness"}};
  const auto names = test::every_designer();
  if (std::find(names.begin(), names.end(), "ceres") != names.end())
    cases.push_back({"ceres", &bare, "needs residuals; the objective has none"});
  for (const Case& c : cases) {
    auto designer = DesignerRegistry::instance().make(c.designer, YAML::Node(), "test");
    DesignLog log(false);
    try {
      designer->design(*c.refused, Budget{50, 0}, 1, &log);
      ADD_FAILURE() << c.designer << " ran";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind("designer '" + c.designer + "' " + c.reason, 0), 0u) << what;
    }
    EXPECT_TRUE(log.records.empty()) << c.designer << ": evaluated before refusing";
    EXPECT_EQ(designer->explain_unsupported(quick.batch), "") << c.designer;
  }
}

TEST(Design, WallTimeBudgetStopsTheDesign) {
  const auto f = test::shifted_sphere();
  auto designer = DesignerRegistry::instance().make("random", YAML::Load("{batch: 1}"), "test");
  const DesignResult r = designer->design(f, Budget{100000000, 0.05}, 3);
  EXPECT_EQ(r.termination, Termination::wall_time);
  EXPECT_LT(r.evaluations, 100000000);
}

Point paper_point() { return {117, 113, 87, 155, 157, 150, 7983, 7218, 13074, 6563, 8468, 6739}; }

struct QuickFitness : ::testing::Test {
  Scenario s = load_scenario("experiments/scenarios/quick.yaml");
};

// The fitness terms are the closed-loop run's own: c_s is sum dt |s_k| over the logged sliding
// variable and the unmatched term is the run's metric; the default weights are those two values
// at the scenario's gains, and explicit weights enter as f = exp(-(c_s/w1)^2 - (u_m/w2)^2).
TEST_F(QuickFitness, TermsAreTheRunsSlidingVariableSumAndUnmatchedTermWeightedAsStated) {
  const ClosedLoop loop(s);
  RunOptions opt;
  opt.log = true;
  const SimulationResult run = run_controller(loop, "task-ismc", opt);
  ASSERT_TRUE(run.ok()) << run.reason();
  ASSERT_EQ(s.simulation.log_every, 1);
  const double dt = s.simulation.step * s.simulation.control_every;
  double c_s = 0;
  for (const Vec6& sk : run.series.s) c_s += dt * sk.norm();
  EXPECT_GT(c_s, 0.0);
  const double u_m = run.metrics.unmatched;
  EXPECT_GT(u_m, 0.0);

  // the extended box: the paper's own C1_3 = 87 lies outside its stated box [100, 400]
  const FitnessEvaluator f(s, extended_box("task-ismc"));
  ASSERT_EQ(f.weights().size(), 2u);
  EXPECT_NEAR(f.weights()[0], c_s, 1e-12 * c_s);
  EXPECT_NEAR(f.weights()[1], u_m, 1e-12 * u_m);
  const Evaluation e = f.evaluate(paper_point());
  ASSERT_TRUE(e.ok()) << e.reason;
  EXPECT_NEAR(e.terms[0], c_s, 1e-12 * c_s);
  EXPECT_NEAR(e.terms[1], u_m, 1e-12 * u_m);
  EXPECT_NEAR(e.fitness, std::exp(-2.0), 1e-12);
  EXPECT_NE(FitnessEvaluator(s, paper_box("task-ismc"))
                .evaluate(paper_point())
                .reason.find("out of bounds: C1_3 = 87 outside [100, 400]"),
            std::string::npos);

  s.fitness = fitness_config_from(YAML::Load("{weights: [0.02, 0.6]}"), s);
  const Evaluation w = FitnessEvaluator(s, extended_box("task-ismc")).evaluate(paper_point());
  const double nll = std::pow(c_s / 0.02, 2) + std::pow(u_m / 0.6, 2);
  EXPECT_NEAR(w.neg_log_fitness(), nll, 1e-12 * nll);
  EXPECT_NEAR(w.residuals[0], c_s / 0.02, 1e-12 * c_s / 0.02);
}

TEST_F(QuickFitness, BadCandidatesScoreZeroWithReasonAndTheBatchGoesOn) {
  s.design = design_section_from(YAML::Load("{space: [{name: Kp_1, lower: 1, upper: 1.0e12}, "
                                            "{name: Kd_1, lower: -10, upper: 1000}]}"),
                                 s.source);
  const FitnessEvaluator f(s, design_space_of(s.design, "task-ismc"));
  const BatchEvaluator batch(f, 2);
  const std::vector<Point> pts{{4e4, 400},   // fine
                               {4e4, 2000},  // out of bounds
                               {NAN, 400},   // non-finite
                               {4e4, -5},    // invalid parameter (Kd must be > 0)
                               {1e12, 400},  // diverges at a 1e-3 s step
                               {4e4, 400}};
  const auto ev = batch.evaluate_batch(pts);
  ASSERT_EQ(ev.size(), pts.size());
  EXPECT_TRUE(ev[0].ok()) << ev[0].reason;
  EXPECT_GT(ev[0].fitness, 0);
  EXPECT_NE(ev[1].reason.find("out of bounds: Kd_1 = 2000"), std::string::npos) << ev[1].reason;
  EXPECT_NE(ev[2].reason.find("non-finite"), std::string::npos) << ev[2].reason;
  EXPECT_NE(ev[3].reason.find("invalid controller parameters"), std::string::npos) << ev[3].reason;
  EXPECT_NE(ev[4].reason.find("run failed"), std::string::npos) << ev[4].reason;
  EXPECT_LT(ev[4].t_end, 1.0);
  for (int i = 1; i <= 4; ++i) EXPECT_EQ(ev[i].fitness, 0.0) << i;
  EXPECT_EQ(ev[5].fitness, ev[0].fitness);  // the batch went on, deterministically
}

TEST_F(QuickFitness, ReachingSurfaceOffsetIsPenalised) {
  // smc starts off its surface when the plant starts off the trajectory: |s(0)| > limit
  s.simulation.initial_offset << 0.001, 0, 0, 0, 0, 0;
  s.design = design_section_from(
      YAML::Load("{controller: smc, space: [{name: Lambda_1, lower: 50, upper: 200}]}"), s.source);
  const FitnessEvaluator f(s, design_space_of(s.design, "task-ismc"));
  const Evaluation e = f.evaluate({117});
  EXPECT_EQ(e.fitness, 0.0);
  EXPECT_NE(e.reason.find("|s(0)|"), std::string::npos) << e.reason;
}

// Each listed perturbation is a plant of its own: a heavier platform changes the terms, the mean
// over two is the mean of their terms and the worst case their maximum.
TEST_F(QuickFitness, PerturbationListChangesTheTermsMeanAndWorstAggregateThem) {
  const Point x = paper_point();
  auto terms = [&](const std::string& perturbations, const std::string& aggregate) {
    s.fitness =
        fitness_config_from(YAML::Load("{perturbations: " + perturbations +
                                       ", aggregate: " + aggregate + ", weights: [0.02, 0.6]}"),
                            s);
    const Evaluation e = FitnessEvaluator(s, extended_box("task-ismc")).evaluate(x);
    EXPECT_TRUE(e.ok()) << perturbations << ": " << e.reason;
    return e.terms;
  };
  const auto light = terms("[{platform_mass_factor: 1.0}]", "mean");
  const auto heavy = terms("[{platform_mass_factor: 1.5}]", "mean");
  const auto mean = terms("[{platform_mass_factor: 1.0}, {platform_mass_factor: 1.5}]", "mean");
  const auto worst = terms("[{platform_mass_factor: 1.0}, {platform_mass_factor: 1.5}]", "worst");
  ASSERT_EQ(light.size(), fitness_term_names().size());
  // the heavier platform is a different plant: c_s changes by more than 1 % (the unmatched term,
  // set mostly by the measurement chain, changes by 0.2 %)
  EXPECT_GT(std::abs(heavy[0] - light[0]), 0.01 * light[0]);
  EXPECT_NE(heavy[1], light[1]);
  for (std::size_t j = 0; j < light.size(); ++j) {
    const double scale = std::max(std::abs(light[j]), std::abs(heavy[j]));
    EXPECT_NEAR(mean[j], 0.5 * (light[j] + heavy[j]), 1e-12 * scale) << fitness_term_names()[j];
    EXPECT_NEAR(worst[j], std::max(light[j], heavy[j]), 1e-12 * scale) << fitness_term_names()[j];
  }
}

// A plant of the list may carry its own measurement chain: the same plant seen through 10 um
// quantisation is a different evaluation (more chattering) from the scenario's 1 um, and the
// entry without one keeps the scenario's; an unknown measurement key is refused with its path.
TEST_F(QuickFitness, PerturbationEntryMeasurementReplacesTheScenariosChain) {
  const Point x = paper_point();
  auto terms = [&](const std::string& perturbations) {
    s.fitness = fitness_config_from(
        YAML::Load("{perturbations: " + perturbations + ", weights: [0.02, 0.6]}"), s);
    const Evaluation e = FitnessEvaluator(s, extended_box("task-ismc")).evaluate(x);
    EXPECT_TRUE(e.ok()) << perturbations << ": " << e.reason;
    return e.terms;
  };
  const auto fine = terms("[{platform_mass_factor: 1.0}]");
  const auto same =
      terms("[{platform_mass_factor: 1.0, measurement: {length_quantization: 1.0e-6}}]");
  const auto coarse =
      terms("[{platform_mass_factor: 1.0, measurement: {length_quantization: 1.0e-5}}]");
  EXPECT_EQ(fine, same);
  // chattering (TV of u1) grows with the quantisation step
  EXPECT_GT(coarse[2], 2.0 * fine[2]);
  try {
    // refused when the section is parsed (at load), before any evaluator exists
    fitness_config_from(
        YAML::Load("{perturbations: [{measurement: {length_quantisation: 1.0e-5}}]}"), s);
    ADD_FAILURE() << "an unknown measurement key was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(
        std::string(e.what()).find("fitness.perturbations[0].measurement.length_quantisation"),
        std::string::npos)
        << e.what();
  }
}

std::string expect_exit2(const std::string& args, const std::vector<std::string>& needles) {
  test::TempDir dir;
  const auto r = test::run_cli(args + " --out " + dir.file("o") + " --quiet");
  EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
  for (const auto& n : needles) EXPECT_NE(r.err.find(n), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("o/result.json")));
  return r.err;
}

TEST(DesignCli, UnknownDesignerListsKnownOnes) {
  const std::string err = expect_exit2(
      "design --scenario experiments/scenarios/quick.yaml --designer simplex", {"'simplex'"});
  for (const char* d : {"ga", "random", "analytic", "compass"})
    EXPECT_TRUE(test::contains_token(test::without(err, "simplex"), d)) << d << ": " << err;
}
TEST(DesignCli, NonPositiveBudgetRefused) {
  expect_exit2("design --scenario experiments/scenarios/quick.yaml --budget 0",
               {"--budget", "'0'", ">= 1"});
}
TEST(DesignCli, NonPositiveThreadsRefused) {
  expect_exit2("design --scenario experiments/scenarios/quick.yaml --threads 0",
               {"--threads", "'0'", ">= 1"});
}
TEST(DesignCli, EmptyBoxRefused) {
  expect_exit2("design --scenario experiments/scenarios/quick.yaml --set 'design.space=[]'",
               {"--set 'design.space=[]'", "design.space", "non-empty list"});
}
TEST(DesignCli, InvertedBoxRefused) {
  expect_exit2(
      "design --scenario experiments/scenarios/quick.yaml "
      "--set 'design.space=[{name: K_1, lower: 9000, upper: 5000}]'",
      {"--set 'design.space=[{name: K_1", "design.space[0].lower", "9000",
       "<= design.space[0].upper"});
}
TEST(DesignCli, UnknownDesignSectionKeyRefused) {
  const std::string err = expect_exit2(
      "design --scenario experiments/scenarios/quick.yaml --set design.gaa.population=3",
      {"--set 'design.gaa.population=3'", "design.gaa", "allowed keys in 'design'"});
  // the value and the known section `ga` named by themselves, not only inside the key
  const std::string rest = test::without(err, "design.gaa");
  EXPECT_TRUE(test::contains_token(rest, "population: 3")) << err;
  EXPECT_TRUE(test::contains_token(rest, "ga")) << err;
}
// `ismc design` says which path evaluates (issue 26 item 5): the hybrid on the lock-step path
// when this build has it, the unmatched_true factor on the scalar path with the reason.
TEST(DesignCli, DesignPrintsItsEvaluator) {
  test::TempDir dir;
  const auto fast = test::run_cli(
      "design --scenario experiments/scenarios/quick.yaml --designer random --budget 4 "
      "--set controller=hybrid-ismc --set 'design.space=[{name: K_1, lower: 500, upper: 50000}]' "
      "--out " +
      dir.file("a"));
  ASSERT_EQ(fast.code, 0) << fast.err;
  const std::string expected =
      simd_set() == SimdSet::none ? "design: evaluator scalar" : "design: evaluator lock-step";
  EXPECT_NE(fast.err.find(expected), std::string::npos) << fast.err;
  const auto scalar = test::run_cli(
      "design --scenario experiments/scenarios/quick.yaml --designer random --budget 4 "
      "--set 'fitness.factors=[c_s, unmatched_true]' --out " +
      dir.file("b"));
  ASSERT_EQ(scalar.code, 0) << scalar.err;
  EXPECT_NE(scalar.err.find("design: evaluator scalar (lock-step not used: it does not compute "
                            "unmatched_true"),
            std::string::npos)
      << scalar.err;
}
TEST(DesignCli, DesignersListsEveryDesignerWithDescription) {
  const auto r = test::run_cli("designers");
  ASSERT_EQ(r.code, 0);
  for (const auto& d : DesignerRegistry::instance().list())
    EXPECT_NE(r.out.find(d.name + (d.takes_algorithm ? ":ALG  " : "  ") + d.description),
              std::string::npos)
        << d.name;
}

}  // namespace
}  // namespace ismc
