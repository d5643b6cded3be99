// Leg actuator dynamics (issue 23 acceptance 3): the first-order force lag against its closed
// form, the force and rate limits, the scenario key plant.actuator (validated, off by default so
// that every committed result is unchanged) and the closed loop with the lag unmodelled.
#include <gtest/gtest.h>

#include <cmath>

#include "core/design/fitness.hpp"
#include "core/io/scenario.hpp"
#include "core/model/actuator.hpp"
#include "core/sim/lockstep.hpp"
#include "core/sim/simulation.hpp"
#include "tests/cli_support.hpp"

namespace ismc {
namespace {

ActuatorParams lag(double bandwidth, double force_limit = 0, double rate_limit = 0) {
  ActuatorParams p;
  p.model = ActuatorModel::first_order;
  p.bandwidth = bandwidth;
  p.force_limit = force_limit;
  p.rate_limit = rate_limit;
  return p;
}

// A step of commanded force on a locked leg (the lag does not depend on the leg's motion):
// F(t) = u (1 - exp(-t / T)), so after one time constant 63.2 % of the step, whatever the step
// size, since each held step is solved exactly.
TEST(Actuator, StepResponseIsTheFirstOrderClosedFormAfterOneTimeConstant) {
  const ActuatorParams p = lag(20.0);
  const double T = p.time_constant();
  EXPECT_NEAR(T, 1.0 / (2 * M_PI * 20.0), 1e-18);
  for (int steps : {1, 7, 100, 1000}) {
    LegActuators a(p);
    a.reset(Vec6::Zero());
    Vec6 u;
    u << 1000, -500, 250, 2000, -3000, 1;
    for (int n = 0; n < steps; ++n) a.step(u, T / steps);
    for (int i = 0; i < 6; ++i)
      EXPECT_NEAR(a.force()[i], u[i] * (1 - std::exp(-1.0)), 1e-6 * std::abs(u[i]))
          << steps << " steps, leg " << i + 1;
    EXPECT_NEAR(a.force()[0], 632.1205588, 1e-6);
  }
  // the force the plant gets over a step is the step's mean: u (1 - T/h (1 - exp(-h/T))) from rest
  LegActuators a(p);
  a.reset(Vec6::Zero());
  const double h = 0.5 * T;
  const Vec6 mean = a.step(Vec6::Constant(100.0), h);
  EXPECT_NEAR(mean[0], 100.0 * (1 - (T / h) * (1 - std::exp(-h / T))), 1e-10);
}

// The command is clipped to the force limit before the lag: a 5000 N command on a 2000 N leg
// goes to 2000 N (63.2 % of it after T), never beyond.
TEST(Actuator, ForceLimitClipsTheCommandAndTheForceNeverExceedsIt) {
  const ActuatorParams p = lag(20.0, 2000.0);
  const double T = p.time_constant();
  LegActuators a(p);
  a.reset(Vec6::Zero());
  Vec6 u = Vec6::Constant(5000.0);
  u[1] = -5000.0;
  u[2] = 1500.0;  // inside the limit: unaffected
  for (int n = 0; n < 100; ++n) a.step(u, T / 100);
  EXPECT_NEAR(a.force()[0], 2000.0 * (1 - std::exp(-1.0)), 1e-6 * 2000.0);
  EXPECT_NEAR(a.force()[1], -2000.0 * (1 - std::exp(-1.0)), 1e-6 * 2000.0);
  EXPECT_NEAR(a.force()[2], 1500.0 * (1 - std::exp(-1.0)), 1e-6 * 1500.0);
  for (int n = 0; n < 2000; ++n) {
    a.step(u, T / 100);
    EXPECT_LE(a.force().cwiseAbs().maxCoeff(), 2000.0);
  }
  EXPECT_NEAR(a.force()[0], 2000.0 * (1 - std::exp(-21.0)), 1e-6 * 2000.0);  // 21 T in all
  // a leg starts in steady state at its first command, clipped too
  a.reset(Vec6::Constant(-9000.0));
  EXPECT_EQ(a.force()[3], -2000.0);
}

// With a rate limit below the lag's initial rate u/T the force ramps at the limit.
TEST(Actuator, RateLimitRampsTheForceAtTheLimit) {
  const ActuatorParams p = lag(20.0, 0.0, 1.0e4);  // 1000 N / T = 1.26e5 N/s > 1e4 N/s
  LegActuators a(p);
  a.reset(Vec6::Zero());
  const double h = 1e-4;
  Vec6 mean;
  for (int n = 0; n < 100; ++n) mean = a.step(Vec6::Constant(1000.0), h);
  EXPECT_NEAR(a.force()[0], 1.0e4 * 0.01, 1e-9);  // 100 N after 10 ms
  EXPECT_NEAR(mean[0], 1.0e4 * (0.01 - 0.5 * h), 1e-9);
}

// plant.actuator: default off (resolved scenario without the key); a bad value is refused with
// the file, the key, the value and what is allowed.
TEST(Actuator, ScenarioKeyIsOffByDefaultAndValidated) {
  const Scenario s = load_scenario("experiments/scenarios/quick.yaml");
  EXPECT_FALSE(s.plant.actuator.enabled());
  EXPECT_FALSE(resolved_yaml(s)["plant"].IsDefined());
  const Scenario on =
      load_scenario("experiments/scenarios/quick.yaml",
                    {"plant.actuator={model: first-order, bandwidth: 30, force_limit: 5000}"});
  EXPECT_TRUE(on.plant.actuator.enabled());
  EXPECT_EQ(on.plant.actuator.bandwidth, 30.0);
  EXPECT_EQ(resolved_yaml(on)["plant"]["actuator"]["force_limit"].as<double>(), 5000.0);
  EXPECT_FALSE(resolved_yaml(on)["plant"]["engine"].IsDefined() &&
               resolved_yaml(on)["plant"]["engine"].as<std::string>() != "closed-form");
  const auto refused = [](const std::string& set, const std::string& key,
                          const std::string& allowed) {
    try {
      load_scenario("experiments/scenarios/quick.yaml", {set});
      ADD_FAILURE() << set << " was accepted";
    } catch (const InputError& e) {
      const std::string m = e.what();
      // the value came from the override, which the message blames (issue 22)
      EXPECT_NE(m.find("--set '" + set + "'"), std::string::npos) << m;
      EXPECT_NE(m.find(key), std::string::npos) << m;
      EXPECT_NE(m.find(allowed), std::string::npos) << m;
    }
  };
  refused("plant.actuator.bandwidth=-5", "plant.actuator.bandwidth", "-5");
  refused("plant.actuator.bandwidth=0", "plant.actuator.bandwidth", "0");
  refused("plant.actuator.force_limit=-1", "plant.actuator.force_limit", "-1");
  refused("plant.actuator.model=second-order", "plant.actuator.model", "first-order");
  refused("plant.actuator.tau=3", "plant.actuator.tau", "bandwidth");
}

TEST(Actuator, BadValueExitsWithCode2AndNamesTheKey) {
  test::TempDir dir;
  const auto r = test::run_cli(
      "simulate --scenario experiments/scenarios/quick.yaml --set "
      "plant.actuator.bandwidth=-1 --out " +
      dir.file("sim"));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("sim")));
  EXPECT_NE(r.err.find("plant.actuator.bandwidth"), std::string::npos) << r.err;
}

// In the closed loop the controller commands force and the plant gets the lagged force: a slow
// actuator degrades tracking, a fast one (1 kHz) is close to the ideal force source; the lock-step
// evaluator (no actuator model) hands such a problem to the scalar path and says why.
TEST(Actuator, ClosedLoopWithTheLagUnmodelledTracksWorseTheSlowerTheLeg) {
  auto rmse = [](const std::string& set) {
    std::vector<std::string> sets;
    if (!set.empty()) sets.push_back(set);
    const Scenario s = load_scenario("experiments/scenarios/quick.yaml", sets);
    const ClosedLoop loop(s);
    auto c = make_controller(s, loop.nominal());
    const SimulationResult r = loop.run(*c);
    EXPECT_TRUE(r.ok()) << set << ": " << r.reason();
    return r.metrics.rmse.norm();
  };
  const double ideal = rmse("");
  const double fast = rmse("plant.actuator={model: first-order, bandwidth: 1000}");
  const double slow = rmse("plant.actuator={model: first-order, bandwidth: 50}");
  EXPECT_GT(slow, 100 * ideal);  // about 3000x on this 1 ms loop
  EXPECT_LT(std::abs(fast - ideal), std::abs(slow - ideal));
  EXPECT_NE(fast, ideal);

  const Scenario s = load_scenario("experiments/scenarios/quick.yaml",
                                   {"plant.actuator={model: first-order, bandwidth: 20}"});
  // the lock-step evaluator runs the same lag (tests/sim/test_lockstep_laws.cpp checks its bits)
  EXPECT_EQ(lockstep_unsupported(s, "task-ismc"), "");
}

}  // namespace
}  // namespace ismc
