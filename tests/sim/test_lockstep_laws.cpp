// The lock-step evaluator for every controller (docs/performance.md#lock-step-evaluation): 64
// random candidates of each law, with and without sensor noise, on the massless-leg and the full
// model, on a set of plants with their own measurement chains, with control held over several
// steps, and with lagging, force- and rate-limited leg actuators. Every term of every candidate
// must be its single evaluation's (the kernel's plain one lane) bit for bit whatever the lane count
// (1, 2, 4, 8), the order of the batch or the thread count. (Against the scalar closed loop,
// ClosedLoop::run, these wide-box candidates are not comparable beyond a few per cent: many
// chatter, so rounding moves their runs; tests/sim/test_run_controller.cpp compares the two where
// the loop is smooth.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>

#include "core/control/controller_registry.hpp"
#include "core/design/fitness.hpp"
#include "core/io/scenario.hpp"
#include "core/sim/lockstep.hpp"
#include "tests/evaluation_checks.hpp"

namespace ismc {
namespace {

using test::same_bits;
using test::same_run;
// Where two evaluations differ: the terms that do, with their relative difference.
std::string difference(const Evaluation& a, const Evaluation& b) {
  std::string out = "'" + a.reason + "' / '" + b.reason + "'";
  for (std::size_t t = 0; t < std::min(a.terms.size(), b.terms.size()); ++t)
    if (a.terms[t] != b.terms[t])
      out += "; " + fitness_term_names()[t] + " " + std::to_string(a.terms[t]) + " vs " +
             std::to_string(b.terms[t]) + " (rel " +
             std::to_string(std::abs(a.terms[t] - b.terms[t]) / std::abs(b.terms[t])) + ")";
  return out;
}

// A box per controller wide enough that some candidates drive legs out of range.
std::string box_of(const std::string& controller) {
  auto vec = [](const char* name, double lo, double hi) {
    std::string out;
    for (int i = 1; i <= 6; ++i)
      out += "{name: " + std::string(name) + "_" + std::to_string(i) +
             ", lower: " + std::to_string(lo) + ", upper: " + std::to_string(hi) + "}, ";
    return out;
  };
  if (controller == "task-ismc" || controller == "hybrid-ismc")
    return "{space: [" + vec("C1", 0, 1500) + vec("K", 0, 2.0e5) + vec("Kp", 5e3, 8e4) +
           "{name: phi, lower: 0, upper: 2}]}";
  if (controller == "smc")
    return "{space: [" + vec("Lambda", 50, 800) + vec("K", 0, 4.0e5) +
           "{name: phi, lower: 0, upper: 2}]}";
  if (controller == "ctc") return "{space: [" + vec("Kp", 1e3, 2e5) + vec("Kd", 5, 1500) + "]}";
  // pid at this 1 ms sample: its paper gains are unstable here (the FK fails at 6 ms)
  return "{space: [" + vec("Kp", 10, 2000) + vec("Kd", 1, 60) +
         "{name: ki_ratio, lower: 0, upper: 20}]}";
}

const char* const kLaws[] = {"task-ismc", "smc", "ctc", "hybrid-ismc", "pid"};

// The configurations every law is run in.
struct Config {
  const char* name;
  bool noise, massless, plants;
  int control_every;
  bool hold;
  bool actuator = false;  // a 60 Hz lag with force and rate limits (plant.actuator)
  bool exact = false;     // measurement.exact: the true state for the controller
};
const Config kConfigs[] = {
    {"full model, no noise", false, false, false, 1, true},
    {"full model, noise", true, false, false, 1, true},
    {"massless legs, noise", true, true, false, 1, true},
    {"two plants with their own noisy chains, worst case", true, false, true, 1, true},
    {"control every 4 steps, hold compensation, noise", true, false, false, 4, true},
    {"control every 4 steps, no hold compensation, noise", true, false, false, 4, false},
    {"actuators: 60 Hz lag, force and rate limits, noise", true, false, false, 1, true, true},
    {"exact measurement", false, false, false, 1, true, false, true},
};

Scenario scenario_of(const Config& c, const std::string& controller) {
  Scenario s = load_scenario("experiments/scenarios/quick.yaml");
  s.model.massless_legs = c.massless;
  s.measurement.exact = c.exact;
  if (c.noise) {
    s.measurement.length_noise = 3e-7;
    s.measurement.rate_noise = 2e-5;
    s.measurement.seed = 17;
  }
  // weights given: no reference run at the scenario's own gains
  // and no |s(0)| limit (smc starts off its surface)
  s.fitness = fitness_config_from(YAML::Load("{weights: [1.0e-3, 1.0e5], s0_limit: 1.0e9}"), s);
  if (c.plants)
    s.fitness = fitness_config_from(
        YAML::Load("{weights: [1.0e-3, 1.0e5], s0_limit: 1.0e9, aggregate: worst, perturbations: "
                   "[{platform_mass_factor: 1.3}, {platform_mass_factor: 0.8, measurement: "
                   "{length_noise: 6.0e-7, rate_noise: 1.0e-5, seed: 5}}]}"),
        s);
  if (c.actuator) {
    ActuatorParams& a = s.plant.actuator;
    a.model = ActuatorModel::first_order;
    a.bandwidth = 60;
    a.force_limit = 4000;
    a.rate_limit = 4.0e5;
  }
  s.simulation.control_every = c.control_every;
  s.simulation.hold_compensation = c.hold;
  s.design = design_section_from(YAML::Load(box_of(controller)), s.source);
  return s;
}

std::vector<Point> candidates(const FitnessEvaluator& f, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Point> xs;
  for (int c = 0; c < 64; ++c) {
    Point x;
    for (const auto& v : f.space().variables)
      x.push_back(std::uniform_real_distribution<double>(v.lower, v.upper)(rng));
    xs.push_back(x);
  }
  return xs;
}

class LockstepLaws : public ::testing::TestWithParam<const char*> {};

TEST_P(LockstepLaws, EveryTermOfEveryCandidateIsTheOneLanesBitsAtEveryLaneCountOrderAndThreads) {
  if (simd_set() == SimdSet::none) GTEST_SKIP() << "this build has no lock-step evaluator";
  const std::string controller = GetParam();
  int ok_total = 0, failed_total = 0;
  std::string last_reason;
  for (const Config& c : kConfigs) {
    SCOPED_TRACE(controller + ", " + c.name);
    const Scenario s = scenario_of(c, controller);
    const DesignSpace space = design_space_of(s.design, controller);
    const FitnessEvaluator widest(s, space);
    ASSERT_EQ(widest.evaluator().rfind("lock-step", 0), 0u) << widest.evaluator();
    const std::vector<Point> xs = candidates(widest, 20261216);
    // the reference: single evaluations, one candidate at a time on the plain one lane
    std::vector<Evaluation> ref;
    for (const Point& x : xs) ref.push_back(widest.evaluate(x));
    for (std::size_t i = 0; i < xs.size(); ++i) {
      const Evaluation& e = ref[i];
      (e.reason.empty() ? ok_total : failed_total) += 1;
      if (!e.reason.empty()) last_reason = e.reason;
    }
    // one pack of the widest set, on 1 thread
    const std::vector<Evaluation> packed = widest.evaluate_batch(xs, 1);
    for (std::size_t i = 0; i < xs.size(); ++i)
      EXPECT_TRUE(same_bits(packed[i], ref[i]))
          << "candidate " << i << ": " << difference(packed[i], ref[i]);
    // every narrower set, the batch shuffled, on 2 threads; and one lane at a time
    std::vector<int> order(xs.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
    std::shuffle(order.begin(), order.end(), std::mt19937_64(3));
    for (SimdSet set : {SimdSet::sse2, SimdSet::avx2, SimdSet::avx512}) {
      if (static_cast<int>(set) > static_cast<int>(simd_set())) {
        std::cout << "[ skipped  ] " << to_string(set) << ": not on this machine or build\n";
        continue;
      }
      const FitnessEvaluator f(s, space, set);
      std::vector<Point> shuffled;
      for (int i : order) shuffled.push_back(xs[i]);
      const std::vector<Evaluation> part = f.evaluate_batch(shuffled, 2);
      for (std::size_t j = 0; j < order.size(); ++j)
        EXPECT_TRUE(same_bits(part[j], ref[order[j]]))
            << to_string(set) << " candidate " << order[j];
    }
    // a batch of one on SSE2 (a pack with a padding lane)
    const FitnessEvaluator one(s, space, SimdSet::sse2);
    for (std::size_t i = 0; i < xs.size(); i += 7) {
      const std::vector<Evaluation> lone = one.evaluate_batch({xs[i]}, 1);
      EXPECT_TRUE(same_bits(lone[0], ref[i])) << "one lane, candidate " << i;
    }
  }
  // the boxes exercise both running and failing lanes (pid, unstable at this 1 ms sample for
  // larger gains, runs to the end in about a quarter of them)
  RecordProperty("ok_runs", ok_total);
  RecordProperty("failed_runs", failed_total);
  EXPECT_GE(ok_total, 64) << controller << " " << last_reason;
  EXPECT_GE(failed_total, 1) << controller;
}

INSTANTIATE_TEST_SUITE_P(EveryController, LockstepLaws, ::testing::ValuesIn(kLaws),
                         [](const auto& info) {
                           std::string n = info.param;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

// A slot's value at the scenario's own parameters.
template <class P>
double read_slot(const ControllerPrototype& proto, const ParameterSlot& slot) {
  P p;
  EXPECT_TRUE(parameters_as(proto, {}, nullptr, p, nullptr));
  return *reinterpret_cast<const double*>(reinterpret_cast<const char*>(&p) + slot.offset);
}
double value_of(const ControllerPrototype& proto, const std::string& controller,
                const ParameterSlot& slot) {
  if (controller == "smc") return read_slot<SmcGains>(proto, slot);
  if (controller == "ctc") return read_slot<PdGains>(proto, slot);
  if (controller == "pid") return read_slot<PidGains>(proto, slot);
  return read_slot<IsmcGains>(proto, slot);
}

// Acceptance of the kernel's parameter coverage: a field of a controller's parameter struct that
// the kernel ignored would leave its result unchanged when the field changes. Every bindable
// parameter of every law is moved by 20 % (or to 0.5 from 0) at a stable design, and the
// lock-step result must move with it, as the scalar loop's does.
TEST(LockstepLaws, EveryParameterOfEveryLawChangesTheKernelsResult) {
  if (simd_set() == SimdSet::none) GTEST_SKIP() << "this build has no lock-step evaluator";
  int checked = 0;
  for (const std::string controller : kLaws) {
    // 50 ms at the paper's 0.1 ms step, where every law is stable at its scenario parameters
    Scenario s = load_scenario("experiments/scenarios/quick.yaml");
    s.simulation.step = 1e-4;
    s.trajectory.duration = 0.05;
    s.measurement.length_noise = 3e-7;
    s.measurement.rate_noise = 2e-5;
    s.fitness = fitness_config_from(YAML::Load("{weights: [1.0e-3, 1.0e5], s0_limit: 1.0e9}"), s);
    const auto proto = s.controllers.share(controller);
    for (const ParameterSlot& slot : proto->slots()) {
      SCOPED_TRACE(controller + "." + slot.name);
      s.design = design_section_from(
          YAML::Load("{space: [{name: " + slot.name + ", lower: 0, upper: 1.0e9}]}"), s.source);
      const FitnessEvaluator f(s, design_space_of(s.design, controller));
      const double v0 = value_of(*proto, controller, slot);
      const double v1 = v0 > 0 ? 1.2 * v0 : 0.5;
      const std::vector<Evaluation> moved = f.evaluate_batch({{v0}, {v1}}, 1);
      EXPECT_EQ(moved[0].reason, "");
      EXPECT_TRUE(same_bits(moved[0], f.evaluate({v0})));
      EXPECT_TRUE(same_bits(moved[1], f.evaluate({v1})));
      EXPECT_NE(moved[0].terms, moved[1].terms) << "the kernel ignores " << slot.name;
      ++checked;
    }
  }
  // task-ismc and hybrid-ismc 31 each (Kp, Kd, C1, C2, K: 6 each, phi), smc 13, ctc 12, pid 13
  EXPECT_EQ(checked, 31 + 13 + 12 + 31 + 13);
}

// The counted one-lane kernel (core/sim/one_lane.hpp) shares no lane code with xsimd: a
// plain double per operation. Its result equal to a SIMD lane's, bit for bit, for every law in
// every single-plant configuration, shows that the kernel computes a lane from its values alone
// (no operation depends on the lane type); and its count shows the work each law does. The
// counted kernel and the plain one lane without FMA instructions (what a processor without FMA
// runs) are built without them: their fused multiply-adds are the C library's fma, the SIMD
// lanes' the FMA instructions, and single evaluations' (run_one) the FMA build of the one lane.
TEST(LockstepLaws, TheCountedOneLaneKernelGivesEverySimdLanesBitsForEveryLaw) {
  if (simd_set() == SimdSet::none) GTEST_SKIP() << "this build has no lock-step evaluator";
  int compared = 0, failed = 0;
  for (const std::string controller : kLaws)
    for (const Config& c : kConfigs) {
      if (c.plants) continue;  // one loop per plant: the single-plant cases cover the kernel
      SCOPED_TRACE(controller + ", " + c.name);
      const Scenario s = scenario_of(c, controller);
      const DesignSpace space = design_space_of(s.design, controller);
      const FitnessEvaluator f(s, space);
      const ClosedLoop loop(s);
      const LockstepLoop packs(loop, controller);
      const auto proto = s.controllers.share(controller);
      const std::vector<int> bound = proto->bind(space.names(), controller, "", "design.space");
      ASSERT_EQ(bound.size(), space.variables.size());
      const std::vector<Point> xs = candidates(f, 20261217);
      std::vector<LaneParameters> lanes;
      for (std::size_t i = 0; i < xs.size(); i += 8) {
        LaneParameters p;
        ASSERT_TRUE(packs.parameters(*proto, bound, xs[i].data(), p));
        lanes.push_back(p);
      }
      const std::vector<SimulationResult> simd = packs.run(lanes, simd_set());
      for (std::size_t i = 0; i < lanes.size(); ++i) {
        SimulationResult one;
        const lockstep::OperationCount n = packs.count_operations(lanes[i], &one);
        EXPECT_TRUE(same_run(one, simd[i])) << "candidate " << i << ": '" << one.reason()
                                            << "' against '" << simd[i].reason() << "'";
        const SimulationResult generic = packs.run_one_without_fma(lanes[i]);
        EXPECT_TRUE(same_run(generic, simd[i])) << "candidate " << i << " without FMA";
        EXPECT_TRUE(same_run(packs.run_one(lanes[i]), simd[i])) << "candidate " << i;
        EXPECT_GT(n.add, 0);
        EXPECT_GT(n.fma, n.mul);  // most multiplications are fused with an addition
        EXPECT_EQ(n.samples, simd[i].metrics.samples);
        // sensor noise: 12 normal draws per control sample (a length and a rate per leg); a
        // run that fails at a sample has drawn for it without counting it
        if (simd[i].ok()) EXPECT_EQ(n.normal, c.noise ? 12 * n.samples : 0);
        failed += !simd[i].ok();
        ++compared;
      }
    }
  EXPECT_EQ(compared, 5 * 7 * 8);
  EXPECT_GE(failed, 1);
}

// The count of a control step follows the kernel's structure. Per step of the paper scenario's
// task-space ISMC (control every step, the model terms at the mid-hold pose), the kinematics with
// their 3 sines and 3 cosines are computed 4 times by RK4 (3 stages and the new state), once per
// Newton iteration of the estimator and once at the mid-hold pose: 3 (5 + fk_iterations) sines.
// The differences of a 200-step and a 100-step run give one step's count without the start. A
// third iteration is not run: after two the residual is below fk_tolerance (1e-12) at every step,
// and a pack stops iterating when no lane goes on.
TEST(LockstepLaws, TheCountedKernelsSinesPerStepFollowItsStructure) {
  if (simd_set() == SimdSet::none) GTEST_SKIP() << "this build has no lock-step evaluator";
  for (int iterations : {1, 2, 3}) {
    SCOPED_TRACE("fk_iterations " + std::to_string(iterations));
    lockstep::OperationCount n[2];
    for (int r = 0; r < 2; ++r) {
      Scenario s = load_scenario("experiments/scenarios/paper.yaml");
      s.measurement.fk_iterations = iterations;
      s.trajectory.duration = 0.01 * (r + 1);
      const ClosedLoop loop(s);
      const LockstepLoop packs(loop, "task-ismc");
      LaneParameters p;
      ASSERT_TRUE(packs.parameters(*s.controllers.share("task-ismc"), {}, nullptr, p));
      SimulationResult result;
      n[r] = packs.count_operations(p, &result);
      ASSERT_TRUE(result.ok()) << result.reason();
      EXPECT_EQ(n[r].steps, 100 * (r + 1));
      EXPECT_EQ(n[r].samples, 100 * (r + 1));
    }
    EXPECT_EQ(n[1].sin - n[0].sin, 100 * 3 * (5 + std::min(iterations, 2)));
    EXPECT_EQ(n[1].cos, n[1].sin);
    // the condition check every 10 steps is decided by the kernel's own bound, far below the
    // limit of 1e3 here: the scalar estimate is not asked
    EXPECT_EQ(n[1].rcond, 0);
    EXPECT_EQ(n[1].normal, 0);  // no sensor noise
    EXPECT_GT(n[1].add - n[0].add, 0);
  }
}

}  // namespace
}  // namespace ismc
