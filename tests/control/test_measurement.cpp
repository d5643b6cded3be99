// The measurement chain with its imperfections on (core/control/measurement.cpp; issue 16):
// quantisation of the leg lengths, the seeded Gaussian noise's statistics and reproducibility,
// and thread-count independence of noisy closed-loop evaluations. Every shipped scenario has the
// noise off, so this path is not exercised elsewhere.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/control/measurement.hpp"
#include "core/design/batch.hpp"
#include "core/io/scenario.hpp"
#include "core/model/stewart_model.hpp"
#include "tests/test_support.hpp"

namespace ismc {
namespace {

struct Truth {
  PlantState x;
  PoseKinematics k;
};

std::vector<Truth> random_states(const StewartModel& model, int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Truth> out(n);
  for (auto& s : out) {
    s.x.X = test::random_pose(rng);
    s.x.Xd = test::random_vec(rng, 0.2, 0.2);
    model.kinematics(s.x.X, s.k);
  }
  return out;
}

MeasurementParams params(double quantization, double length_noise, double rate_noise,
                         std::uint64_t seed = 1) {
  MeasurementParams p;
  p.length_quantization = quantization;
  p.length_noise = length_noise;
  p.rate_noise = rate_noise;
  p.seed = seed;
  p.fk_iterations = 50;  // these tests check the sensors, not the estimator's convergence
  return p;
}

// Without noise, the measured length is the multiple of the step nearest to the true length;
// rates pass unchanged.
TEST(Measurement, QuantisedLengthIsTheNearestMultipleOfTheStep) {
  const StewartModel model{ModelParams{}};
  for (double step : {1e-6, 1e-4, 3e-3}) {
    MeasurementChain chain(model.geometry(), params(step, 0, 0));
    const auto states = random_states(model, 200, 7);
    chain.reset(states.front().x.X);
    double worst = 0;
    for (const auto& s : states) {
      const Measurement& m = chain.sample(0.0, s.x, s.k);
      for (int i = 0; i < kLegs; ++i) {
        const double n = m.q[i] / step;
        EXPECT_NEAR(n, std::round(n), 1e-6) << "step " << step;
        EXPECT_LE(std::abs(m.q[i] - s.k.q[i]), 0.5 * step * (1 + 1e-9)) << "step " << step;
        worst = std::max(worst, std::abs(m.q[i] - s.k.q[i]));
        EXPECT_EQ(m.qd[i], (s.k.JX * s.x.Xd)[i]);
      }
    }
    EXPECT_GT(worst, 0.4 * step) << "the readings are not rounded at step " << step;
  }
}

// Gaussian noise of std sigma on every leg length and rate: the sample mean and std of the
// reading errors over 6 x 4000 draws agree with 0 and sigma within 5 standard errors
// (sigma / sqrt(N) for the mean, sigma / sqrt(2 N) for the std), neighbouring draws are
// uncorrelated, and the same seed repeats the sequence after reset while another seed does not.
TEST(Measurement, SeededNoiseHasItsStatedMeanStdAndRepeatsWithTheSeed) {
  const StewartModel model{ModelParams{}};
  const double sl = 2e-5, sr = 3e-4;
  const auto states = random_states(model, 4000, 8);
  auto errors = [&](std::uint64_t seed, bool twice) {
    MeasurementChain chain(model.geometry(), params(0, sl, sr, seed));
    std::vector<double> dl, dr;
    for (int pass = 0; pass < (twice ? 2 : 1); ++pass) {
      chain.reset(states.front().x.X);
      dl.clear();
      dr.clear();
      for (const auto& s : states) {
        const Measurement& m = chain.sample(0.0, s.x, s.k);
        const Vec6 qd = s.k.JX * s.x.Xd;
        for (int i = 0; i < kLegs; ++i) {
          dl.push_back(m.q[i] - s.k.q[i]);
          dr.push_back(m.qd[i] - qd[i]);
        }
      }
    }
    return std::make_pair(dl, dr);
  };
  const auto [dl, dr] = errors(42, false);
  for (const auto& [d, sigma, what] :
       {std::tuple{&dl, sl, "length"}, std::tuple{&dr, sr, "rate"}}) {
    const double n = static_cast<double>(d->size());
    double mean = 0, sq = 0, lag = 0;
    for (double v : *d) mean += v / n;
    for (double v : *d) sq += (v - mean) * (v - mean) / (n - 1);
    for (std::size_t i = 1; i < d->size(); ++i) lag += (*d)[i] * (*d)[i - 1] / (n - 1);
    const double sd = std::sqrt(sq);
    EXPECT_LT(std::abs(mean), 5 * sigma / std::sqrt(n)) << what;
    EXPECT_LT(std::abs(sd - sigma), 5 * sigma / std::sqrt(2 * n)) << what << " std " << sd;
    EXPECT_LT(std::abs(lag) / (sigma * sigma), 5 / std::sqrt(n)) << what << " lag-1 correlation";
  }
  EXPECT_EQ(errors(42, true), errors(42, false));  // reset() restarts the seeded sequence
  EXPECT_NE(errors(43, false).first, dl);
}

// Noise on, 1 and 2 threads: bit-identical evaluations (each run seeds its own generator), and the
// noise changes the result (it is applied).
TEST(Measurement, NoisyEvaluationsAreIdenticalWithOneAndTwoThreads) {
  const std::vector<std::string> noisy{"measurement.length_noise=2e-6",
                                       "measurement.rate_noise=1e-4", "measurement.seed=9",
                                       "trajectory.duration=0.3"};
  const Scenario s = load_scenario("experiments/scenarios/quick.yaml", noisy);
  const Scenario quiet =
      load_scenario("experiments/scenarios/quick.yaml", {"trajectory.duration=0.3"});
  const FitnessEvaluator f(s, extended_box("task-ismc"));
  const FitnessEvaluator f_quiet(quiet, extended_box("task-ismc"));
  std::vector<Point> pts;
  std::mt19937_64 rng(3);
  for (int k = 0; k < 4; ++k) {
    Point x(f.space().dimension());
    for (int i = 0; i < f.space().dimension(); ++i) {
      const auto& v = f.space().variables[i];
      x[i] = v.lower + (v.upper - v.lower) * std::uniform_real_distribution<double>(0, 1)(rng);
    }
    pts.push_back(x);
  }
  const auto one = BatchEvaluator(f, 1).evaluate_batch(pts);
  const auto two = BatchEvaluator(f, 2).evaluate_batch(pts);
  const auto off = BatchEvaluator(f_quiet, 2).evaluate_batch(pts);
  ASSERT_EQ(one.size(), pts.size());
  for (std::size_t k = 0; k < pts.size(); ++k) {
    EXPECT_TRUE(one[k].ok()) << one[k].reason;
    EXPECT_EQ(one[k].terms, two[k].terms) << k;
    EXPECT_EQ(one[k].fitness, two[k].fitness) << k;
    EXPECT_NE(one[k].terms, off[k].terms) << k << ": the noise changed nothing";
  }
}

}  // namespace
}  // namespace ismc
