// Suite statistics (issue 11 acceptance 5, issue 16 "behaviour with no test" item 5): quantiles,
// the rank-sum test with and without ties, Holm's correction, A12, the bootstrap interval, the
// fixed-target ECDF, and the suite summary built from run files, against values worked out by
// hand (the working is in the comments).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "benchmarks/harness/stats.hpp"
#include "benchmarks/harness/suite.hpp"
#include "tests/cli_support.hpp"

namespace ismc::bench {
namespace {

TEST(Stats, QuantileInterpolatesLinearlyBetweenOrderStatistics) {
  // {1, 2, 3, 4} (given unsorted): position q (n - 1) = 0.75, 1.5, 2.25
  const std::vector<double> v{4, 1, 3, 2};
  EXPECT_DOUBLE_EQ(quantile(v, 0.25), 1.75);
  EXPECT_DOUBLE_EQ(quantile(v, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile(v, 0.75), 3.25);
  EXPECT_DOUBLE_EQ(quantile(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile(v, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(quantile({7.0}, 0.3), 7.0);
}

TEST(Stats, RankSumWithoutTies) {
  // a = {1, 2, 3} below b = {4, 5, 6}: R1 = 6, U = 6 - 3 * 4 / 2 = 0; mu = 4.5,
  // var = 9/12 * 7 = 5.25, z = -4.5 / sqrt(5.25) = -1.963961, p = erfc(|z| / sqrt 2) = 0.0495346
  const RankSum t = rank_sum_test({1, 2, 3}, {4, 5, 6});
  EXPECT_DOUBLE_EQ(t.u, 0.0);
  EXPECT_NEAR(t.z, -1.9639610121, 1e-9);
  EXPECT_NEAR(t.p, 0.0495346134, 1e-9);
  const RankSum s = rank_sum_test({4, 5, 6}, {1, 2, 3});  // symmetric
  EXPECT_DOUBLE_EQ(s.u, 9.0);
  EXPECT_NEAR(s.z, 1.9639610121, 1e-9);
  EXPECT_NEAR(s.p, t.p, 1e-15);
}

TEST(Stats, RankSumWithTiesUsesMidranksAndTheTieCorrectedVariance) {
  // a = {1, 2, 2, 3}, b = {2, 3, 4}. Sorted: 1a 2a 2a 2b 3a 3b 4b; midranks 1, 3, 3,
  // 3, 5.5, 5.5, 7. R1 = 1 + 3 + 3 + 5.5 = 12.5, U = 12.5 - 10 = 2.5. Ties: t = 3 and t = 2,
  // sum(t^3 - t) = 30; var = 4 * 3 / 12 * (8 - 30 / 42) = 7.285714, z = (2.5 - 6) / sqrt(var) =
  // -1.296678, p = 0.194742.
  const RankSum t = rank_sum_test({1, 2, 2, 3}, {2, 3, 4});
  EXPECT_DOUBLE_EQ(t.u, 2.5);
  EXPECT_NEAR(t.z, -1.2966775039, 1e-9);
  EXPECT_NEAR(t.p, 0.1947421728, 1e-9);
  // all equal: no evidence either way
  const RankSum e = rank_sum_test({1, 1}, {1, 1, 1});
  EXPECT_DOUBLE_EQ(e.p, 1.0);
  EXPECT_DOUBLE_EQ(e.z, 0.0);
}

TEST(Stats, A12CountsWinsAndHalfTies) {
  // pairs of {1, 2, 2, 3} over {2, 3, 4}: 3 > 2 (1), 2 = 2 twice (0.5 each), 3 = 3 (0.5): 2.5 / 12
  EXPECT_DOUBLE_EQ(a12({1, 2, 2, 3}, {2, 3, 4}), 2.5 / 12);
  EXPECT_DOUBLE_EQ(a12({1, 2, 2, 3}, {2, 3, 4}), rank_sum_test({1, 2, 2, 3}, {2, 3, 4}).u / 12);
  EXPECT_DOUBLE_EQ(a12({5, 6}, {1, 2}), 1.0);
  EXPECT_DOUBLE_EQ(a12({1, 1}, {1}), 0.5);
}

TEST(Stats, HolmMultipliesByRemainingCountAndKeepsTheAdjustedValuesMonotone) {
  // sorted 0.005 (x4 = 0.02), 0.01 (x3 = 0.03), 0.03 (x2 = 0.06), 0.04 (x1 = 0.04 -> max 0.06)
  const std::vector<double> adj = holm({0.01, 0.04, 0.03, 0.005});
  ASSERT_EQ(adj.size(), 4u);
  EXPECT_DOUBLE_EQ(adj[0], 0.03);
  EXPECT_DOUBLE_EQ(adj[1], 0.06);
  EXPECT_DOUBLE_EQ(adj[2], 0.06);
  EXPECT_DOUBLE_EQ(adj[3], 0.02);
  EXPECT_DOUBLE_EQ(holm({0.6, 0.7})[0], 1.0);  // capped
}

TEST(Stats, BootstrapMedianIntervalIsSeededAndMatchesTheResamplingDistribution) {
  // {0, 1}: resampled medians are 0, 0.5, 1 with probabilities 1/4, 1/2, 1/4, so the 2.5 % and
  // 97.5 % points of 2000 resamples are 0 and 1 (a miss has probability far below 1e-100).
  const Interval a = bootstrap_median_ci({0, 1}, 1);
  EXPECT_DOUBLE_EQ(a.lo, 0.0);
  EXPECT_DOUBLE_EQ(a.hi, 1.0);
  const Interval c = bootstrap_median_ci({3, 3, 3}, 5);
  EXPECT_DOUBLE_EQ(c.lo, 3.0);
  EXPECT_DOUBLE_EQ(c.hi, 3.0);
  // 10 values: inside the range, around the median, identical for the same seed
  const std::vector<double> v{0.1, 0.4, 0.35, 0.8, 0.5, 0.45, 0.2, 0.6, 0.55, 0.3};
  const Interval x = bootstrap_median_ci(v, 7), y = bootstrap_median_ci(v, 7);
  EXPECT_EQ(x.lo, y.lo);
  EXPECT_EQ(x.hi, y.hi);
  EXPECT_LE(x.lo, quantile(v, 0.5));
  EXPECT_GE(x.hi, quantile(v, 0.5));
  EXPECT_LT(x.lo, x.hi);
  EXPECT_GE(x.lo, 0.1);
  EXPECT_LE(x.hi, 0.8);
}

TEST(Stats, FixedTargetFractionCountsRunTargetPairs) {
  // f_best = 1 (-ln = 0); runs at -ln f = 0.3 (reach deltas 2, 1, 0.5) and 1.5 (reaches 2):
  // 4 of 8 pairs; a failed run (f = 0) reaches none.
  const std::vector<double> deltas{2, 1, 0.5, 0.2};
  EXPECT_DOUBLE_EQ(fixed_target_fraction({std::exp(-0.3), std::exp(-1.5)}, 1.0, deltas), 0.5);
  EXPECT_DOUBLE_EQ(fixed_target_fraction({0.0, std::exp(-0.3)}, 1.0, deltas), 3.0 / 8);
}

// --- the suite summary from run files ------------------------------------------------------

void write_run(const std::string& out, const std::string& designer, int seed, double f) {
  const std::string dir = out + "/runs/p/" + designer + "/seed-" + std::to_string(seed);
  std::filesystem::create_directories(dir);
  nlohmann::json j;
  j["fitness"] = f;
  // x_1 on its lower bound, x_2 inside
  j["best"] = {{"x_1", 0.0}, {"x_2", 0.5}};
  j["space"] = {{{"name", "x_1"}, {"lower", 0.0}, {"upper", 1.0}},
                {{"name", "x_2"}, {"lower", 0.0}, {"upper", 1.0}}};
  j["wall_time_s"] = 1.0;
  j["evaluations"] = 2;
  std::ofstream(dir + "/result.json") << j.dump(2);
  std::ofstream(dir + "/history.csv")
      << "index,iteration,x_1,x_2,fitness\n0,0,0,0.5," << f / 2 << "\n1,0,0,0.5," << f << "\n";
}

// Three designers that use the seed and one that does not (its run at seed 1 only, plus an
// identical copy at seed 2 as an older suite might have left). Rank-sum by hand:
//   ga {0.3, 0.5, 0.4} vs random {0.1, 0.2, 0.35}: U = 8, p = 0.126630, A12 = 8/9
//   ga vs de {0.45, 0.6, 0.5} (0.5 tied):        U = 1.5, p = 0.184039, A12 = 1.5/9
//   random vs de:                                  U = 0, p = 0.0495346, A12 = 0
// Holm over these 3 tests: 0.0495346 x 3 = 0.148604; 0.126630 x 2 = 0.253261; 0.184039 x 1 ->
// running max 0.253261. So random vs de is significant raw but not after the correction, and
// compass (0.9, one run) is in no test: counted three times it would "beat" everyone at p = 0.05.
TEST(SuiteSummary, SeedIndependentDesignerIsOneRunInNoTestAndPValuesAreHolmCorrected) {
  test::TempDir dir;
  const std::string out = dir.file("suite");
  const std::vector<double> ga{0.3, 0.5, 0.4}, rnd{0.1, 0.2, 0.35}, de{0.45, 0.6, 0.5};
  for (int s = 1; s <= 3; ++s) {
    write_run(out, "ga", s, ga[s - 1]);
    write_run(out, "random", s, rnd[s - 1]);
    write_run(out, "de", s, de[s - 1]);
  }
  write_run(out, "compass", 1, 0.9);
  write_run(out, "compass", 2, 0.9);
  SuiteSpec spec;
  spec.name = "t";
  spec.budget = 2;
  spec.seeds = {1, 2, 3};
  spec.designers = {"ga", "random", "compass", "de"};
  spec.problems = {{"p", "none.yaml", {}, {}, {true, true, false, true}}};
  summarise_suite(spec, out);

  const std::string ranks = test::slurp(out + "/ranksum.csv");
  EXPECT_EQ(ranks.find("compass"), std::string::npos) << ranks;
  std::istringstream in(ranks);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "problem,designer_a,designer_b,n_a,n_b,u,z,p,p_holm,a12,a_better");
  struct Expect {
    const char *a, *b;
    double u, p, p_holm, a12;
  };
  const Expect want[] = {{"ga", "random", 8, 0.12663045795, 0.2532609159, 8.0 / 9},
                         {"ga", "de", 1.5, 0.18403862720, 0.2532609159, 1.5 / 9},
                         {"random", "de", 0, 0.04953461344, 0.1486038403, 0}};
  int rows = 0;
  while (std::getline(in, line)) {
    std::vector<std::string> c;
    std::istringstream r(line);
    for (std::string x; std::getline(r, x, ',');) c.push_back(x);
    ASSERT_EQ(c.size(), 11u) << line;
    ASSERT_LT(rows, 3) << line;
    const Expect& w = want[rows++];
    EXPECT_EQ(c[1], w.a);
    EXPECT_EQ(c[2], w.b);
    EXPECT_EQ(c[3], "3");
    EXPECT_EQ(c[4], "3");
    EXPECT_NEAR(std::stod(c[5]), w.u, 1e-12) << line;
    EXPECT_NEAR(std::stod(c[7]), w.p, 1e-5) << line;
    EXPECT_NEAR(std::stod(c[8]), w.p_holm, 1e-5) << line;
    EXPECT_NEAR(std::stod(c[9]), w.a12, 1e-5) << line;
  }
  EXPECT_EQ(rows, 3);

  const std::string fixed = test::slurp(out + "/fixed_budget.csv");
  EXPECT_NE(fixed.find("p,compass,1,0.9,"), std::string::npos) << fixed;
  EXPECT_NE(fixed.find("p,ga,3,0.4,"), std::string::npos) << fixed;
  // one of the two variables on a bound in every run
  EXPECT_NE(fixed.find(",1,1,,2\n"), std::string::npos) << fixed;
  const std::string md = test::slurp(out + "/summary.md");
  for (const char* s :
       {"p_Holm", "A12", "95 % CI of the median", "(one run)", "0.148604", "left out of the tests"})
    EXPECT_NE(md.find(s), std::string::npos) << s;
  // no p_Holm below 0.05 here: nothing in bold
  EXPECT_EQ(md.find("**0."), std::string::npos) << md;
}

}  // namespace
}  // namespace ismc::bench
