// The lock-step evaluator (docs/performance.md#lock-step-evaluation): every candidate's result is
// its single evaluation's (the kernel's one lane) bit for bit, failing ones included, whatever its
// batch, lane, thread count and instruction set; and where the loop is smooth it agrees with the
// scalar closed loop (an evaluator on SimdSet::none runs ClosedLoop::run) to
// test::kScalarTolerance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>

#include "core/design/fitness.hpp"
#include "core/io/scenario.hpp"
#include "core/sim/lockstep.hpp"
#include "core/util/errors.hpp"
#include "tests/evaluation_checks.hpp"

namespace ismc {
namespace {

// 64 random task-ismc candidates of a wide box on the quick scenario: the large switching gains
// with thin boundary layers drive legs out of their range, so some lanes fail part-way.
struct LockstepBatch : ::testing::Test {
  Scenario s = load_scenario("experiments/scenarios/quick.yaml");
  std::unique_ptr<FitnessEvaluator> f;
  std::vector<Point> xs;
  void SetUp() override {
    if (simd_set() == SimdSet::none) GTEST_SKIP() << "this build has no lock-step evaluator";
    std::string space = "{space: [";
    for (int i = 1; i <= 6; ++i)
      space += "{name: C1_" + std::to_string(i) + ", lower: 0, upper: 3000}, ";
    for (int i = 1; i <= 6; ++i)
      space += "{name: K_" + std::to_string(i) + ", lower: 0, upper: 3.0e6}, ";
    s.design =
        design_section_from(YAML::Load(space + "{name: phi, lower: 0, upper: 2}]}"), s.source);
    f = std::make_unique<FitnessEvaluator>(s, design_space_of(s.design, "task-ismc"));
    std::mt19937_64 rng(20261214);
    for (int c = 0; c < 64; ++c) {
      Point x;
      for (const auto& v : f->space().variables)
        x.push_back(std::uniform_real_distribution<double>(v.lower, v.upper)(rng));
      xs.push_back(x);
    }
  }
};

using test::same_bits;

// A pack gives every candidate its single evaluation's bits (the kernel's one lane), failing
// candidates included. (These wide-box candidates chatter: thin boundary layers and large
// switching gains make their runs sensitive to rounding, so against ClosedLoop::run, which calls
// the C library's sine, cosine and tanh where the kernel computes its own within 2 ulp, they
// differ by up to 16 % in a term (tv_tau) and fail at other times. The scalar path is compared to
// tolerance where the loop is smooth: the control-hold test below,
// tests/sim/test_run_controller.cpp.)
TEST_F(LockstepBatch, AgreesWithItsSingleEvaluationsBitsOnEveryTermOfEveryCandidate) {
  ASSERT_EQ(f->evaluator().rfind("lock-step", 0), 0u) << f->evaluator();
  const std::vector<Evaluation> fast = f->evaluate_batch(xs, 1);
  int failed = 0;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const Evaluation ref = f->evaluate(xs[i]);
    EXPECT_TRUE(same_bits(fast[i], ref)) << "candidate " << i;
    failed += !ref.reason.empty();
  }
  // the batch exercises both kinds of lane
  RecordProperty("failed_lanes", failed);
  EXPECT_GE(failed, 4);
  EXPECT_LE(failed, 60);
}

TEST_F(LockstepBatch, ACandidatesResultDependsOnNeitherItsBatchNorItsLaneNorTheThreadCount) {
  const std::vector<Evaluation> whole = f->evaluate_batch(xs, 1);
  // the same candidates reversed and cut into batches of 1, 2, 3, ... on 2 threads
  std::vector<int> order(xs.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(xs.size() - 1 - i);
  std::size_t at = 0;
  for (int size = 1; at < order.size(); ++size) {
    std::vector<Point> batch;
    for (std::size_t j = at; j < std::min(order.size(), at + size); ++j)
      batch.push_back(xs[order[j]]);
    const std::vector<Evaluation> part = f->evaluate_batch(batch, 2);
    for (std::size_t j = 0; j < part.size(); ++j)
      EXPECT_TRUE(same_bits(part[j], whole[order[at + j]])) << "candidate " << order[at + j];
    at += batch.size();
  }
}

// Several plants (fitness.perturbations, one with its own measurement chain) and the worst case
// over them: a lane that fails on the first plant ends there, as on the scalar path.
TEST_F(LockstepBatch, AgreesOnASetOfPlantsWithTheirOwnMeasurementChainsAndTheWorstCase) {
  s.fitness = fitness_config_from(
      YAML::Load("{aggregate: worst, perturbations: [{platform_mass_factor: 1.4}, "
                 "{platform_mass_factor: 0.8, measurement: {length_quantization: 1.0e-5}}]}"),
      s);
  const FitnessEvaluator plants(s, design_space_of(s.design, "task-ismc"));
  ASSERT_EQ(plants.evaluator().rfind("lock-step", 0), 0u) << plants.evaluator();
  const std::vector<Point> some(xs.begin(), xs.begin() + 20);
  const std::vector<Evaluation> fast = plants.evaluate_batch(some, 2);
  int failed = 0;
  for (std::size_t i = 0; i < some.size(); ++i) {
    const Evaluation ref = plants.evaluate(some[i]);  // the kernel's one lane
    EXPECT_TRUE(same_bits(fast[i], ref))
        << "candidate " << i << ": " << fast[i].reason << " / " << ref.reason;
    failed += !ref.reason.empty();
  }
  EXPECT_GE(failed, 1);
  EXPECT_LT(failed, 20);
}

// Control sampled every 4 steps, with and without the hold compensation of the model terms.
TEST_F(LockstepBatch, AgreesWithControlHeldOverSeveralStepsWithAndWithoutHoldCompensation) {
  for (bool hold : {true, false}) {
    s.simulation.control_every = 4;
    s.simulation.hold_compensation = hold;
    const FitnessEvaluator held(s, design_space_of(s.design, "task-ismc"));
    const FitnessEvaluator held_scalar(s, design_space_of(s.design, "task-ismc"), SimdSet::none);
    // gains of the paper box's size, which the slower sampling still stabilises
    std::vector<Point> some;
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int c = 0; c < 12; ++c) {
      Point x;
      for (int i = 0; i < 6; ++i) x.push_back(100 + 300 * u(rng));
      for (int i = 0; i < 6; ++i) x.push_back(5000 + 10000 * u(rng));
      x.push_back(0.5 + 1.5 * u(rng));
      some.push_back(x);
    }
    const std::vector<Evaluation> fast = held.evaluate_batch(some, 1);
    int ok = 0;
    for (std::size_t i = 0; i < some.size(); ++i) {
      const Evaluation ref = held.evaluate(some[i]);  // the kernel's one lane
      EXPECT_TRUE(same_bits(fast[i], ref))
          << "hold " << hold << " candidate " << i << ": " << fast[i].reason;
      ok += ref.reason.empty();
      const Evaluation scalar_ref = held_scalar.evaluate(some[i]);
      ASSERT_EQ(ref.reason.empty(), scalar_ref.reason.empty()) << scalar_ref.reason;
      if (ref.reason.empty())
        EXPECT_TRUE(test::within_tolerance(ref, scalar_ref))
            << "hold " << hold << " candidate " << i;
    }
    EXPECT_GE(ok, 6) << "hold " << hold;
  }
}

TEST_F(LockstepBatch, EveryInstructionSetGivesTheSameBits) {
  const ClosedLoop loop(s);
  const LockstepLoop lanes(loop, "task-ismc");
  std::vector<IsmcGains> gains(13);  // not a multiple of any width: every group size occurs
  std::mt19937_64 rng(5);
  for (auto& g : gains) {
    for (int i = 0; i < 6; ++i) {
      g.C1[i] = std::uniform_real_distribution<double>(0, 3000)(rng);
      g.K[i] = std::uniform_real_distribution<double>(0, 3e6)(rng);
    }
    g.phi = std::uniform_real_distribution<double>(0, 2)(rng);
  }
  const SimdSet widest = simd_set();
  const std::vector<SimulationResult> ref = lanes.run(gains, SimdSet::sse2);
  for (SimdSet set : {SimdSet::avx2, SimdSet::avx512}) {
    if (static_cast<int>(set) > static_cast<int>(widest)) continue;
    const std::vector<SimulationResult> r = lanes.run(gains, set);
    for (std::size_t i = 0; i < gains.size(); ++i) {
      const Metrics &a = ref[i].metrics, &b = r[i].metrics;
      EXPECT_EQ(r[i].reason(), ref[i].reason()) << to_string(set) << " candidate " << i;
      EXPECT_EQ(r[i].failure.kind, ref[i].failure.kind);
      EXPECT_EQ(r[i].failure.leg, ref[i].failure.leg);
      EXPECT_EQ(r[i].failure.value, ref[i].failure.value);
      EXPECT_EQ(r[i].failure.time, ref[i].failure.time);
      EXPECT_EQ(r[i].t_end, ref[i].t_end);
      EXPECT_EQ(b.c_s, a.c_s);
      EXPECT_EQ(b.unmatched, a.unmatched);
      EXPECT_EQ(b.tv_u1, a.tv_u1);
      EXPECT_EQ(b.rmse, a.rmse);
      EXPECT_EQ(b.force_peak, a.force_peak);
      EXPECT_EQ(b.samples, a.samples);
    }
  }
}

TEST(Lockstep, ServesEveryControllerWithNoiseOnTheClosedFormPlantAndSaysWhyNotOtherwise) {
  Scenario s = load_scenario("experiments/scenarios/quick.yaml");
  if (simd_set() == SimdSet::none) GTEST_SKIP() << "this build has no lock-step evaluator";
  s.measurement.length_noise = 1e-6;
  for (const char* c : {"task-ismc", "smc", "ctc", "hybrid-ismc", "pid"})
    EXPECT_EQ(lockstep_unsupported(s, c), "") << c;
  EXPECT_NE(lockstep_unsupported(s, "lqr").find("not lqr"), std::string::npos);
  s.measurement.exact = true;  // the true state for the controller: served too
  EXPECT_EQ(lockstep_unsupported(s, "pid"), "");
  s = load_scenario("experiments/scenarios/quick.yaml");
  s.design =
      design_section_from(YAML::Load("{space: [{name: K_1, lower: 100, upper: 1.0e5}]}"), s.source);
  const FitnessEvaluator hybrid(s, design_space_of(s.design, "hybrid-ismc"));
  EXPECT_EQ(hybrid.evaluator().rfind("lock-step", 0), 0u) << hybrid.evaluator();
  s.fitness = fitness_config_from(YAML::Load("{factors: [unmatched_true]}"), s);
  const FitnessEvaluator truth(s, design_space_of(s.design, "hybrid-ismc"));
  EXPECT_EQ(truth.evaluator().rfind("scalar (lock-step not used: it does not compute", 0), 0u)
      << truth.evaluator();
}

TEST(Lockstep, IsmcSimdNarrowsTheInstructionSetAndABadValueNamesTheVariable) {
  ::setenv("ISMC_SIMD", "none", 1);
  EXPECT_EQ(simd_set(), SimdSet::none);
  ::setenv("ISMC_SIMD", "neon", 1);
  try {
    simd_set();
    ADD_FAILURE() << "ISMC_SIMD=neon accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ISMC_SIMD has value 'neon'"), std::string::npos);
  }
  ::unsetenv("ISMC_SIMD");
}

// A single run computes its reference in blocks of 1024 samples (LockstepLoop::Reference::
// in_blocks, what run_controller and so `ismc simulate` use); an evaluator computes it whole, once.
// The runs are the same bit for bit, metrics and logged series, on 10 s of the quick scenario
// (3,334 samples: four blocks, the last part-filled), with control held over 3 steps and hold
// compensation, for both ISM laws, on the one lane and on the widest pack.
TEST(LockstepReference, ARunsBlocksGiveTheWholeReferencesRunBitForBit) {
  if (simd_set() == SimdSet::none) GTEST_SKIP() << "this build has no lock-step evaluator";
  Scenario s = load_scenario("experiments/scenarios/quick.yaml");
  s.simulation.control_every = 3;
  s.simulation.hold_compensation = true;
  const ClosedLoop loop(s);
  for (const char* law : {"task-ismc", "hybrid-ismc"}) {
    const LockstepLoop whole(loop, law, 10.0, LockstepLoop::Reference::whole);
    const LockstepLoop blocks(loop, law, 10.0, LockstepLoop::Reference::in_blocks);
    LaneParameters p;
    ASSERT_TRUE(whole.parameters(s.controllers.at(law), {}, nullptr, p)) << law;
    const SimulationResult a = whole.run_one(p, 1), b = blocks.run_one(p, 1);
    ASSERT_TRUE(a.ok()) << law << ": " << a.reason();
    EXPECT_EQ(a.metrics.samples, 3334) << law;
    EXPECT_EQ(to_json(b.metrics).dump(), to_json(a.metrics).dump()) << law;
    EXPECT_EQ(b.t_end, a.t_end);
    ASSERT_EQ(b.series.t.size(), a.series.t.size());
    EXPECT_TRUE(b.series.t == a.series.t);
    EXPECT_TRUE(b.series.Xd == a.series.Xd) << law << ": the reference differs";
    EXPECT_TRUE(b.series.X == a.series.X && b.series.tau == a.series.tau) << law;
    const std::vector<LaneParameters> three(3, p);
    const std::vector<SimulationResult> pa = whole.run(three, simd_set()),
                                        pb = blocks.run(three, simd_set());
    for (int i = 0; i < 3; ++i)
      EXPECT_EQ(to_json(pb[i].metrics).dump(), to_json(a.metrics).dump()) << law << " lane " << i;
    EXPECT_EQ(to_json(pa[2].metrics).dump(), to_json(a.metrics).dump()) << law;
  }
}

}  // namespace
}  // namespace ismc
