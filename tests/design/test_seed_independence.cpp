// Designer::uses_seed (issue 6 suites): a designer that says it does not use the seed gives the
// same evaluations, in the same order, at two seeds, so a suite may run it once for every seed.
// The check must be able to fail: designers that do use the seed give different evaluations.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "core/design/design_run.hpp"
#include "core/design/designer_registry.hpp"
#include "core/io/scenario.hpp"
#include "tests/registry_support.hpp"

namespace ismc {
namespace {

using test::every_designer;

bool uses_seed(const std::string& name) {
  return DesignerRegistry::instance().make(name, YAML::Node(), "test")->uses_seed();
}

// Every evaluated point and its fitness, in order, on the quick scenario.
std::vector<std::vector<double>> evaluations(const std::string& name, std::uint64_t seed,
                                             const std::string& design_section = "{}") {
  Scenario sc = load_scenario("experiments/scenarios/quick.yaml");
  sc.design = design_section_from(YAML::Load(design_section), sc.source);
  DesignRequest req;
  req.designer = name;
  req.budget = {40, 0};
  req.seed = seed;
  const DesignOutcome o = run_design(sc, req);
  std::vector<std::vector<double>> out;
  for (const auto& r : o.history) {
    out.push_back(r.x);
    out.back().push_back(r.eval.fitness);
  }
  return out;
}

TEST(SeedIndependence, DesignersThatDoNotUseTheSeedGiveTheSameEvaluationsAtTwoSeeds) {
  int checked = 0;
  for (const auto& name : every_designer()) {
    if (uses_seed(name)) continue;
    ++checked;
    const auto a = evaluations(name, 1), b = evaluations(name, 977);
    ASSERT_FALSE(a.empty()) << name;
    EXPECT_EQ(a, b) << name << " says it does not use the seed";
  }
  EXPECT_GE(checked, 4);  // analytic and compass at least, with ipopt, ceres, nlopt:LN_* if built
}

// The converse: a designer that says it uses the seed gives different evaluations at two seeds
// (a deterministic designer counted once per seed would be pseudo-replication in the suite
// statistics; GN_DIRECT_L was one).
TEST(SeedIndependence, DesignersThatUseTheSeedGiveDifferentEvaluationsAtTwoSeeds) {
  int checked = 0;
  for (const auto& name : every_designer()) {
    if (!uses_seed(name)) continue;
    ++checked;
    EXPECT_NE(evaluations(name, 1), evaluations(name, 977)) << name << " says it uses the seed";
  }
  EXPECT_GE(checked, 2);  // ga and random at least
}

TEST(SeedIndependence, TheCheckTellsSeedUsersApart) {
  for (const char* name : {"ga", "random"}) {
    ASSERT_TRUE(uses_seed(name)) << name;
    EXPECT_NE(evaluations(name, 1), evaluations(name, 977)) << name;
  }
}

// random_start (issue 11: each seed an independent run): a local designer then draws its start
// point from the box by the seed, says it uses the seed, and two seeds give different runs while
// one seed gives the same run twice; a fixed start with random_start is refused.
TEST(SeedIndependence, RandomStartMakesLocalDesignersSeedDependent) {
  const std::string section =
      "{compass: {random_start: true}, nlopt: {random_start: true}, ipopt: {random_start: true}, "
      "ceres: {random_start: true}}";
  int checked = 0;
  for (const auto& name : every_designer()) {
    if (uses_seed(name)) continue;
    // no start point: deterministic by nature, one run in a suite whatever the options
    if (name == "analytic" || name == "nlopt:GN_DIRECT_L") continue;
    const std::string family = name.substr(0, name.find(':'));
    ++checked;
    const YAML::Node options = YAML::Load(section)[family];
    ASSERT_TRUE(options.IsDefined()) << name << ": a seed-independent family without random_start";
    EXPECT_TRUE(DesignerRegistry::instance().make(name, options, "test")->uses_seed()) << name;
    const auto a = evaluations(name, 1, section), b = evaluations(name, 977, section);
    ASSERT_FALSE(a.empty()) << name;
    EXPECT_NE(a.front(), b.front()) << name << ": the start point does not follow the seed";
    EXPECT_EQ(a, evaluations(name, 1, section)) << name << ": one seed, two different runs";
  }
  EXPECT_GE(checked, 1);  // compass at least, with ipopt, ceres, nlopt:LN_* if built
  Scenario sc = load_scenario("experiments/scenarios/quick.yaml");
  sc.design = design_section_from(
      YAML::Load("{compass: {random_start: true}, nlopt: {random_start: true, start: [1]}}"),
      sc.source);
  DesignRequest req;
  req.designer = "nlopt:LN_COBYLA";
  req.budget = {10, 0};
  const auto names = every_designer();
  if (std::find(names.begin(), names.end(), req.designer) != names.end()) {
    EXPECT_THROW(run_design(sc, req), InputError);
  }
}

}  // namespace
}  // namespace ismc
