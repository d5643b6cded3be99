// Controller registry and parameter validation (issue 3 acceptance 6).
#include <gtest/gtest.h>

#include "core/io/scenario.hpp"
#include "core/control/controller_registry.hpp"
#include "tests/cli_support.hpp"

namespace ismc {
namespace {

TEST(Controllers, RegistryKnowsThePaperControllers) {
  const auto names = ControllerRegistry::instance().names();
  for (const char* n : {"pid", "ctc", "smc", "task-ismc", "hybrid-ismc"})
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
}

TEST(Controllers, UnknownControllerExits2AndListsKnownOnes) {
  test::TempDir dir;
  const auto r = test::run_cli("simulate --scenario experiments/scenarios/quick.yaml "
                               "--controller lqr --out " + dir.path.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("'lqr'"), std::string::npos) << r.err;
  for (const char* n : {"pid", "ctc", "smc", "task-ismc", "hybrid-ismc"})
    EXPECT_NE(r.err.find(n), std::string::npos) << r.err;
}

void expect_refused(const std::string& set, const std::string& key, const std::string& value,
                    const std::string& allowed) {
  try {
    load_scenario("experiments/scenarios/quick.yaml", {set});
    FAIL() << set << " was accepted";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("experiments/scenarios/quick.yaml"), std::string::npos) << msg;
    EXPECT_NE(msg.find(key), std::string::npos) << msg;
    EXPECT_NE(msg.find(value), std::string::npos) << msg;
    EXPECT_NE(msg.find(allowed), std::string::npos) << msg;
  }
}

TEST(Controllers, NegativeSurfaceGainRefused) {
  expect_refused("controllers.task-ismc.C1=[1, 2, 3, -4, 5, 6]", "controllers.task-ismc.C1[3]",
                 "-4", ">= 0");
}
TEST(Controllers, ZeroBoundaryLayerRefused) {
  expect_refused("controllers.hybrid-ismc.phi=0", "controllers.hybrid-ismc.phi", "0", "> 0");
}
TEST(Controllers, WrongLengthGainVectorRefused) {
  expect_refused("controllers.smc.K=[1, 2, 3]", "controllers.smc.K", "[1, 2, 3]",
                 "a list of 6 numbers");
}
TEST(Controllers, NonPositiveDerivativeGainRefused) {
  expect_refused("controllers.ctc.Kd=-400", "controllers.ctc.Kd", "-400", "> 0");
}
TEST(Controllers, NegativeIntegralRatioRefused) {
  expect_refused("controllers.pid.ki_ratio=-1", "controllers.pid.ki_ratio", "-1", ">= 0");
}
TEST(Controllers, UnknownParameterRefusedWithAllowedKeys) {
  expect_refused("controllers.task-ismc.gain=3", "controllers.task-ismc.gain", "gain", "phi");
}
TEST(Controllers, UnknownControllerSectionRefused) {
  expect_refused("controllers.lqr.Q=1", "controllers.lqr", "lqr", "task-ismc");
}
TEST(Controllers, ScalarGainBroadcastsToAllAxes) {
  const Scenario s = load_scenario("experiments/scenarios/quick.yaml", {"controllers.smc.K=500"});
  const YAML::Node r = validate_controllers(s);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(r["smc"]["K"][i].as<double>(), 500.0);
}

}  // namespace
}  // namespace ismc
