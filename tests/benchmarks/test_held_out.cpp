// Held-out validation (issue 23 acceptance 1): a problem names held-out instances (another
// trajectory, another plant, another measurement chain); the design runs on the training
// scenario only, and the suite reports per designer the fitness on the held-out instances.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <set>

#include "benchmarks/harness/suite.hpp"
#include "benchmarks/harness/suite_heldout.hpp"
#include "core/design/design_run.hpp"
#include "core/design/fitness.hpp"
#include "core/io/scenario.hpp"
#include "tests/cli_support.hpp"
#include "tests/run_files.hpp"

namespace ismc::bench {
namespace {

const std::string kQuick = test::repo_file("experiments/scenarios/quick.yaml");

std::string suite_text(const std::string& held_out) {
  return R"(name: held-out-test
budget: 8
seeds: [1, 2]
threads: 1
designers: [random, "nlopt:LN_SBPLX"]
problems:
  - name: quick
    scenario: )" +
         kQuick + R"(
    set: ["trajectory.duration=0.3", "design.nlopt.random_start=true"]
    held_out: )" +
         held_out + "\n";
}

const std::string kInstances = R"([
      {name: smaller-phase, set: ["trajectory.scale=0.8", "trajectory.phase=0.7"]},
      {name: heavy, set: ["perturbation.platform_mass_factor=1.4", "perturbation.friction.viscous=60"]},
      {name: noisy, set: ["measurement.length_noise=1.0e-6", "measurement.seed=11"]}])";

TEST(HeldOut, DesignsNeverSeeTheHeldOutInstancesWhichAreReportedPerDesigner) {
  test::TempDir dir;
  const SuiteSpec spec = load_suite(dir.write("suite.yaml", suite_text(kInstances)));
  ASSERT_EQ(spec.problems[0].held_out.size(), 3u);
  const std::string out = dir.file("out");
  EXPECT_EQ(run_suite(spec, out, false), 4);

  const SuiteProblem& p = spec.problems[0];
  const Scenario training = load_scenario(p.scenario_file, p.sets);
  const FitnessEvaluator train(training, design_space_of(training.design, "task-ismc"));
  HeldOutSet held(p);
  std::vector<std::unique_ptr<FitnessEvaluator>> instances;
  for (std::size_t i = 0; i < p.held_out.size(); ++i) {
    const Scenario sc = held.scenario(i);
    instances.push_back(
        std::make_unique<FitnessEvaluator>(sc, design_space_of(sc.design, sc.controller)));
  }
  std::ifstream csv(out + "/held_out.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header + "\n", held_out_csv_header());
  int rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_EQ(rows, 4);  // one per run

  for (const std::string d : {"random", "nlopt_LN_SBPLX"})
    for (int seed : {1, 2}) {
      const std::string run = out + "/runs/quick/" + d + "/seed-" + std::to_string(seed);
      const auto names = train.space().names();
      const auto log =
          parse_history_csv(test::slurp(run + "/history.csv"), "h", names, fitness_term_names());
      ASSERT_FALSE(log.empty());
      // every logged evaluation is the training scenario's (its terms exactly), and none is a
      // held-out instance's (each instance gives other terms at the same point)
      for (const auto& r : log) {
        const Evaluation t = train.evaluate(r.x);
        EXPECT_EQ(t.terms, r.eval.terms) << d << " seed " << seed << " evaluation " << r.index;
        for (std::size_t i = 0; i < instances.size(); ++i)
          EXPECT_NE(instances[i]->evaluate(r.x).terms, r.eval.terms)
              << d << " seed " << seed << " evaluation " << r.index << " instance " << i;
      }
      // the held-out fitness of the run's best design, recomputed independently
      const auto result = nlohmann::json::parse(test::slurp(run + "/result.json"));
      const auto cached = nlohmann::json::parse(test::slurp(run + "/held_out.json"));
      Point best;
      for (const auto& n : names) best.push_back(result["best"][n].get<double>());
      double mean = 0;
      for (std::size_t i = 0; i < instances.size(); ++i) {
        const double f = instances[i]->evaluate(best).fitness;
        EXPECT_EQ(cached["fitness"][i].get<double>(), f) << d << " instance " << i;
        EXPECT_NEAR(cached["reference"][i].get<double>(), std::exp(-2.0), 1e-12);
        mean += f / instances.size();
      }
      // (a short SBPLX run may end at a design whose fitness underflows to 0 on every scenario)
      if (d == std::string("random")) {
        EXPECT_GT(mean, 0.0);
        EXPECT_NE(mean, result["fitness"].get<double>());
      }
    }
  // a cache is kept only for the evaluator version that wrote it: a changed fitness under this
  // version is read back as it stands (the cache is used), the same file marked version 1 (or
  // with no version, as version 1 wrote them) is recomputed
  {
    const std::string run = out + "/runs/quick/random/seed-1";
    const auto result = nlohmann::json::parse(test::slurp(run + "/result.json"));
    auto cached = nlohmann::json::parse(test::slurp(run + "/held_out.json"));
    EXPECT_EQ(cached["evaluator_version"], kEvaluatorVersion);
    const std::vector<double> right = cached["fitness"].get<std::vector<double>>();
    std::vector<double> planted(right.size(), 0.25);
    cached["fitness"] = planted;
    std::ofstream(run + "/held_out.json") << cached.dump();
    EXPECT_EQ(HeldOutSet(p).of_run(run, result).fitness, planted);
    for (const bool drop : {false, true}) {
      auto old = cached;
      if (drop)
        old.erase("evaluator_version");
      else
        old["evaluator_version"] = 1;
      std::ofstream(run + "/held_out.json") << old.dump();
      EXPECT_EQ(HeldOutSet(p, "held_out.json", 2).of_run(run, result).fitness, right);
      const auto rewritten = nlohmann::json::parse(test::slurp(run + "/held_out.json"));
      EXPECT_EQ(rewritten["evaluator_version"], kEvaluatorVersion);
      EXPECT_EQ(rewritten["fitness"].get<std::vector<double>>(), right);
    }
  }
  // the summary's section names the instances and has a row per designer
  const std::string md = test::slurp(out + "/summary.md");
  EXPECT_NE(md.find("### Held-out validation"), std::string::npos) << md;
  EXPECT_NE(md.find("`smaller-phase`"), std::string::npos);
  EXPECT_NE(md.find("| random | 2 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| nlopt:LN_SBPLX | 2 |"), std::string::npos) << md;
  EXPECT_NE(md.find("designs score below the reference gains out of sample"), std::string::npos);
}

TEST(HeldOut, BadInstancesAreRefusedBeforeAnyRun) {
  test::TempDir dir;
  const auto refused = [&](const std::string& instances, const std::string& what) {
    try {
      load_suite(dir.write("bad.yaml", suite_text(instances)));
      ADD_FAILURE() << instances << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("problems[0].held_out"), std::string::npos) << e.what();
    }
  };
  refused("[{name: same, set: [\"trajectory.duration=0.3\"]}]", "is the training scenario");
  refused("[{name: a, set: [\"trajectory.scale=3\"]}]", "trajectory.scale");
  refused(
      "[{name: a, set: [\"trajectory.scale=0.9\"]}, {name: a, set: [\"trajectory.scale=0.8\"]}]",
      "distinct instance names");
  refused("[{name: a, set: [\"design.space=extended\"]}]", "design space");
  refused("[{name: a}]", "key.path=value");
  refused("{name: a}", "a non-empty list of {name, set}");
  refused("[{name: a, draw: {seed: 1.5}}]", "an integer >= 0");
  refused("[{name: a, draw: {sed: 1}}]", "sed");
}

// A plant drawn from the uncertainty set by a seed (issue 23 item 2): the same seed gives the
// same overrides, another seed others; every value within its stated range; and the instances
// the suite file names with `draw` are those overrides, followed by the instance's own.
TEST(HeldOut, PlantDrawsAreSeededWithinTheUncertaintySetAndBecomeInstances) {
  const std::map<std::string, std::pair<double, double>> range{
      {"perturbation.platform_mass_factor", {0.8, 1.4}},
      {"perturbation.platform_inertia_factor", {0.8, 1.4}},
      {"perturbation.leg_mass_factor", {0.9, 1.2}},
      {"perturbation.friction.viscous", {0, 60}},
      {"perturbation.friction.coulomb", {0, 15}},
      {"measurement.length_quantization", {1e-6, 1e-5}},
      {"measurement.fk_iterations", {1, 3}}};
  std::set<std::string> masses;
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    const auto sets = plant_draw(seed);
    EXPECT_EQ(sets, plant_draw(seed));
    ASSERT_EQ(sets.size(), range.size());
    for (const auto& s : sets) {
      const auto eq = s.find('=');
      const std::string key = s.substr(0, eq);
      ASSERT_TRUE(range.count(key)) << s;
      const double v = std::stod(s.substr(eq + 1));
      EXPECT_GE(v, range.at(key).first) << s;
      EXPECT_LE(v, range.at(key).second) << s;
    }
    masses.insert(sets[0]);
  }
  EXPECT_EQ(masses.size(), 50u);  // every seed its own plant
  test::TempDir dir;
  const SuiteSpec spec = load_suite(dir.write(
      "draws.yaml", suite_text("[{name: d1, draw: {seed: 1}}, {name: d2, draw: {seed: 2}, set: "
                               "[\"trajectory.kind=step-hold\"]}]")));
  const auto& h = spec.problems[0].held_out;
  ASSERT_EQ(h.size(), 2u);
  EXPECT_EQ(h[0].sets, plant_draw(1));
  auto second = plant_draw(2);
  second.push_back("trajectory.kind=step-hold");
  EXPECT_EQ(h[1].sets, second);
}

}  // namespace
}  // namespace ismc::bench
