// The evaluator's choice of path pinned to its rules (issue 25 item 7): `ismc design` prints
// FitnessEvaluator::evaluator(), and a suite's timings depend on it. Lock-step serves every
// controller on the closed-form plant, with the measurement chain (sensor noise included) or the
// exact measurement, on every plant of fitness.perturbations, unless a fitness factor needs the
// true perturbation; anything else is the scalar path with the first reason. Each case sits at
// the edge a one-line slip would move (the smallest noise is still lock-step, the second plant's
// chain counts too, an odd batch fills a last partial pack, ISMC_SIMD may name the widest set).
#include <gtest/gtest.h>

#include <cstdlib>

#include "core/design/fitness.hpp"
#include "core/io/scenario.hpp"
#include "core/sim/lockstep.hpp"

namespace ismc {
namespace {

struct PinnedEvaluator : ::testing::Test {
  Scenario s = load_scenario("experiments/scenarios/quick.yaml");
  void SetUp() override {
    if (simd_set() == SimdSet::none) GTEST_SKIP() << "this build has no lock-step evaluator";
  }
  std::string path(SimdSet simd = SimdSet::sse2) const {
    return FitnessEvaluator(s, paper_box("task-ismc"), simd).evaluator();
  }
};

constexpr const char* kScalar = "scalar (lock-step not used: ";

// sse2 packs 2 doubles, avx2 4, avx512 8: the lane count printed is the set's.
TEST_F(PinnedEvaluator, TheQuickTaskIsmcProblemIsOnTheLockStepPathWithTheSetsLaneCount) {
  EXPECT_EQ(path(SimdSet::sse2), "lock-step (sse2, 2 lanes)");
  if (simd_set() >= SimdSet::avx2) {
    EXPECT_EQ(path(SimdSet::avx2), "lock-step (avx2, 4 lanes)");
  }
  if (simd_set() >= SimdSet::avx512) {
    EXPECT_EQ(path(SimdSet::avx512), "lock-step (avx512, 8 lanes)");
  }
  EXPECT_EQ(lanes_of(SimdSet::none), 1);
  EXPECT_EQ(lanes_of(SimdSet::sse2), 2);
  EXPECT_EQ(lanes_of(SimdSet::avx2), 4);
  EXPECT_EQ(lanes_of(SimdSet::avx512), 8);
  // the unit MPI ranks share a batch in (core/parallel/mpi_batch.hpp): the pack, or one point
  EXPECT_EQ(FitnessEvaluator(s, paper_box("task-ismc"), SimdSet::sse2).pack_width(), 2);
  EXPECT_EQ(FitnessEvaluator(s, paper_box("task-ismc"), SimdSet::none).pack_width(), 1);
  s.fitness = fitness_config_from(YAML::Load("{factors: [c_s, unmatched_true]}"), s);
  EXPECT_EQ(FitnessEvaluator(s, paper_box("task-ismc"), SimdSet::sse2).pack_width(), 1);
}

TEST_F(PinnedEvaluator, NoInstructionSetIsTheScalarPathWithItsReasonAndTheExactMeasurementIsNot) {
  EXPECT_EQ(path(SimdSet::none), std::string(kScalar) +
                                     "the instruction set is none (ISMC_SIMD, or asked for the "
                                     "scalar path))");
  // measurement.exact (the true state for the controller) is the kernel's too
  s.measurement.exact = true;
  EXPECT_EQ(path(), "lock-step (sse2, 2 lanes)");
}

// Sensor noise, down to the smallest positive double, stays on the lock-step path, and a noisy
// candidate's lock-step result is its scalar one.
TEST_F(PinnedEvaluator, SensorNoiseOfAnySizeOnLengthsOrRatesStaysLockStep) {
  s.measurement.length_noise = 5e-324;  // the smallest positive double
  EXPECT_EQ(path(), "lock-step (sse2, 2 lanes)");
  s.measurement.length_noise = 0.0;
  s.measurement.rate_noise = 5e-324;
  EXPECT_EQ(path(), "lock-step (sse2, 2 lanes)");
  s.measurement.length_noise = 1e-6;
  s.measurement.rate_noise = 1e-4;
  const FitnessEvaluator f(s, paper_box("task-ismc"), SimdSet::sse2);
  const Point x{117, 113, 87, 155, 157, 150, 7983, 7218, 13074, 6563, 8468, 6739, 1.0};
  const Evaluation fast = f.evaluate_batch({x}, 1)[0], ref = f.evaluate(x);
  EXPECT_EQ(fast.terms, ref.terms);
  EXPECT_EQ(fast.fitness, ref.fitness);
}

// Each plant of the perturbation list has its own measurement chain on the kernel: the second
// plant's exact measurement changes the evaluation, which stays lock-step and the one-lane
// evaluation's bit for bit.
TEST_F(PinnedEvaluator, EveryPlantOfThePerturbationListKeepsItsOwnMeasurementChain) {
  const auto evaluate = [&](const char* second) {
    s.fitness = fitness_config_from(
        YAML::Load(std::string("{aggregate: worst, perturbations: [{platform_mass_factor: 1.4}, "
                               "{platform_mass_factor: 0.8, measurement: {length_noise: 1.0e-6, "
                               "exact: ") +
                   second + "}}]}"),
        s);
    const FitnessEvaluator f(s, paper_box("task-ismc"), SimdSet::sse2);
    EXPECT_EQ(f.evaluator(), "lock-step (sse2, 2 lanes)");
    Point x;  // the middle of the paper box
    for (std::size_t i = 0; i < f.space().lower().size(); ++i)
      x.push_back(0.5 * (f.space().lower()[i] + f.space().upper()[i]));
    const Evaluation one = f.evaluate(x);
    const Evaluation pack = f.evaluate_batch({x, x}, 1)[1];
    EXPECT_EQ(one.terms, pack.terms);
    EXPECT_EQ(one.reason, "");
    return one.terms;
  };
  EXPECT_NE(evaluate("false"), evaluate("true"));
}

// Every controller is lock-step; a factor that needs the true perturbation is scalar, naming it.
TEST_F(PinnedEvaluator, EveryControllerIsLockStepAndUnmatchedTrueIsScalarNamingIt) {
  s.design =
      design_section_from(YAML::Load("{space: [{name: K_1, lower: 100, upper: 1.0e5}]}"), s.source);
  for (const char* c : {"task-ismc", "smc", "hybrid-ismc"}) {
    const FitnessEvaluator f(s, design_space_of(s.design, c), SimdSet::sse2);
    EXPECT_EQ(f.evaluator(), "lock-step (sse2, 2 lanes)") << c;
  }
  s.fitness = fitness_config_from(YAML::Load("{factors: [c_s, unmatched_true]}"), s);
  const FitnessEvaluator truth(s, design_space_of(s.design, "hybrid-ismc"), SimdSet::sse2);
  EXPECT_EQ(truth.evaluator(),
            std::string(kScalar) + "it does not compute unmatched_true (a fitness factor))");
}

// A batch of 4 on 2 lanes with the second candidate out of the box: it is refused without a run
// (its reason names the variable), the other 3 fill one full pack and one half pack, and each is
// the scalar evaluation of its own point, in input order.
TEST_F(PinnedEvaluator, AnOddNumberOfRunnableCandidatesFillsALastPartialPackInInputOrder) {
  s.design = design_section_from(YAML::Load("{space: [{name: C1_1, lower: 100, upper: 400}, {name: "
                                            "K_1, lower: 5000, upper: 15000}]}"),
                                 s.source);
  const FitnessEvaluator f(s, design_space_of(s.design, "task-ismc"), SimdSet::sse2);
  const Point a{100, 15000}, out{99, 15000}, b{150, 15000}, c{400, 5000};  // 99 < C1_1's 100
  const std::vector<Evaluation> ev = f.evaluate_batch({a, out, b, c}, 1);
  ASSERT_EQ(ev.size(), 4u);
  EXPECT_EQ(ev[1].reason.rfind("out of bounds: C1_1 = 99", 0), 0u) << ev[1].reason;
  EXPECT_EQ(ev[1].fitness, 0.0);
  const Point* runnable[] = {&a, &b, &c};
  const int at[] = {0, 2, 3};
  for (int k = 0; k < 3; ++k) {
    const Evaluation ref = f.evaluate(*runnable[k]);  // the kernel's one lane
    ASSERT_TRUE(ref.ok()) << ref.reason;
    EXPECT_TRUE(ev[at[k]].ok()) << "candidate " << at[k] << ": " << ev[at[k]].reason;
    EXPECT_GT(ev[at[k]].fitness, 0.0) << "candidate " << at[k];
    EXPECT_EQ(ev[at[k]].fitness, ref.fitness) << "candidate " << at[k];
    EXPECT_EQ(ev[at[k]].terms, ref.terms) << "candidate " << at[k];
  }
  EXPECT_NE(ev[0].fitness, ev[2].fitness);  // the three designs differ, so order is visible
  EXPECT_NE(ev[2].fitness, ev[3].fitness);
}

// ISMC_SIMD may name the widest set this machine and build have (not only narrower ones).
TEST_F(PinnedEvaluator, IsmcSimdAcceptsTheWidestSetItselfAndNarrowsToANamedOne) {
  const SimdSet widest = simd_set();
  ::setenv("ISMC_SIMD", to_string(widest).c_str(), 1);
  EXPECT_EQ(simd_set(), widest);
  ::setenv("ISMC_SIMD", "sse2", 1);
  EXPECT_EQ(simd_set(), SimdSet::sse2);
  ::unsetenv("ISMC_SIMD");
}

}  // namespace
}  // namespace ismc
