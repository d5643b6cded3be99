// Designer::uses_seed (issue 6 suites): a designer that says it does not use the seed gives the
// same evaluations, in the same order, at two seeds, so a suite may run it once for every seed.
// The check must be able to fail: designers that do use the seed give different evaluations.
#include <gtest/gtest.h>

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
std::vector<std::vector<double>> evaluations(const std::string& name, std::uint64_t seed) {
  static const Scenario sc = load_scenario("experiments/scenarios/quick.yaml");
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

TEST(SeedIndependence, TheCheckTellsSeedUsersApart) {
  for (const char* name : {"ga", "random"}) {
    ASSERT_TRUE(uses_seed(name)) << name;
    EXPECT_NE(evaluations(name, 1), evaluations(name, 977)) << name;
  }
}

}  // namespace
}  // namespace ismc
