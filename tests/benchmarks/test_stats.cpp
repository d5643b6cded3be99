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

// Reference p-values from SciPy 1.10.1: scipy.stats.mannwhitneyu(a, b, method="exact") without
// ties, and scipy.stats.permutation_test((a, b), U, permutation_type="independent",
// n_resamples=np.inf) of the U statistic with ties (every split enumerated).
TEST(Stats, RankSumExactPMatchesScipyWithoutTies) {
  // 3 vs 3: U = 2; the null counts of U = 0..9 are 1 1 2 3 3 3 3 2 1 1 (C(6, 3) = 20 splits), so
  // p = 2 P(U <= 2) = 2 x 4 / 20 = 0.4
  const RankSum t = rank_sum_test({1.1, 2.5, 3.9}, {2.0, 4.2, 5.7});
  EXPECT_DOUBLE_EQ(t.u, 2.0);
  EXPECT_NEAR(t.p, 0.4, 1e-12);
  EXPECT_EQ(t.method, RankSumMethod::exact);
  EXPECT_NEAR(t.p_min, 0.1, 1e-12);  // 2 / 20: no 3 vs 3 comparison reaches 0.05
  // 10 vs 10, complete separation (U = 0): p = 2 / C(20, 10) = 2 / 184756, where the normal
  // approximation would give 1.57e-4
  std::vector<double> lo, hi;
  for (int i = 1; i <= 10; ++i) {
    lo.push_back(i);
    hi.push_back(10 + i);
  }
  const RankSum s = rank_sum_test(lo, hi);
  EXPECT_DOUBLE_EQ(s.u, 0.0);
  EXPECT_NEAR(s.p, 1.082508822446903e-05, 1e-12);
  EXPECT_NEAR(s.p, s.p_min, 1e-18);
  EXPECT_LT(s.z, 0);
  const RankSum back = rank_sum_test(hi, lo);  // symmetric
  EXPECT_DOUBLE_EQ(back.u, 100.0);
  EXPECT_NEAR(back.p, s.p, 1e-18);
  EXPECT_GT(back.z, 0);
  // 4 vs 5, U = 3
  const RankSum u = rank_sum_test({0.3, 0.1, 0.7, 0.2}, {0.5, 0.9, 0.4, 0.8, 0.6});
  EXPECT_DOUBLE_EQ(u.u, 3.0);
  EXPECT_NEAR(u.p, 0.1111111111111111, 1e-12);
}

TEST(Stats, RankSumWithTiesIsThePermutationPOfScipy) {
  // a = {1, 2, 2, 3}, b = {2, 3, 4}. Sorted: 1a 2a 2a 2b 3a 3b 4b; midranks 1, 3, 3, 3, 5.5, 5.5,
  // 7. R1 = 12.5, U = 2.5; of the 35 splits, 7 have a midrank sum <= 12.5, so p = 14 / 35 = 0.4
  const RankSum t = rank_sum_test({1, 2, 2, 3}, {2, 3, 4});
  EXPECT_DOUBLE_EQ(t.u, 2.5);
  EXPECT_NEAR(t.p, 0.4, 1e-12);
  EXPECT_EQ(t.method, RankSumMethod::permutation);
  // the z of the tie-corrected normal approximation still says the direction:
  // var = 4 * 3 / 12 * (8 - 30 / 42) = 7.285714, z = (2.5 - 6) / sqrt(var) = -1.296678
  EXPECT_NEAR(t.z, -1.2966775039, 1e-9);
  const RankSum f = rank_sum_test({1, 2, 2, 3, 5}, {2, 3, 4, 4, 6, 7});
  EXPECT_DOUBLE_EQ(f.u, 6.5);
  EXPECT_NEAR(f.p, 0.12554112554112554, 1e-12);
  const RankSum ten = rank_sum_test({0.2, 0.2, 0.3, 0.3, 0.3, 0.4, 0.5, 0.5, 0.6, 0.7},
                                    {0.3, 0.5, 0.5, 0.6, 0.6, 0.7, 0.7, 0.8, 0.9, 0.9});
  EXPECT_DOUBLE_EQ(ten.u, 16.5);
  EXPECT_NEAR(ten.p, 0.010013206607633851, 1e-12);
  // all equal: no evidence either way
  const RankSum e = rank_sum_test({1, 1}, {1, 1, 1});
  EXPECT_DOUBLE_EQ(e.p, 1.0);
  EXPECT_DOUBLE_EQ(e.z, 0.0);
}

TEST(Stats, RankSumBeyondTheExactSizeIsTheNormalApproximation) {
  // 51 vs 50 (101 pooled > kExactRankSumSize), complete separation: U = 0, mu = 1275,
  // var = 51 * 50 / 12 * 102 = 21675, z = -1275 / sqrt(21675) = -8.660254, p = erfc(|z| / sqrt 2)
  std::vector<double> a, b;
  for (int i = 0; i < 51; ++i) a.push_back(i);
  for (int i = 0; i < 50; ++i) b.push_back(100 + i);
  const RankSum t = rank_sum_test(a, b);
  EXPECT_EQ(t.method, RankSumMethod::normal);
  EXPECT_DOUBLE_EQ(t.u, 0.0);
  EXPECT_NEAR(t.z, -1275 / std::sqrt(21675.0), 1e-12);
  EXPECT_NEAR(t.p, std::erfc(1275 / std::sqrt(21675.0) / std::sqrt(2.0)), 1e-30);
  // at exactly kExactRankSumSize pooled runs the exact distribution is still used
  a.pop_back();
  EXPECT_EQ(rank_sum_test(a, b).method, RankSumMethod::exact);
}

TEST(Stats, MedianIntervalIsBetweenOrderStatisticsWithItsBinomialCoverage) {
  // n = 10: [x_(2), x_(9)], coverage 1 - 2 (1 + 10) / 1024 = 1002 / 1024; j = 3 would give
  // 1 - 2 * 56 / 1024 = 0.89 < 0.95
  const std::vector<double> v{0.1, 0.4, 0.35, 0.8, 0.5, 0.45, 0.2, 0.6, 0.55, 0.3};
  const Interval iv = median_interval(v);
  EXPECT_DOUBLE_EQ(iv.lo, 0.2);
  EXPECT_DOUBLE_EQ(iv.hi, 0.6);
  EXPECT_DOUBLE_EQ(iv.coverage, 1002.0 / 1024);
  // n = 6: only [min, max] reaches 95 % (1 - 2 / 64 = 0.96875)
  const Interval six = median_interval({6, 1, 5, 2, 4, 3});
  EXPECT_DOUBLE_EQ(six.lo, 1.0);
  EXPECT_DOUBLE_EQ(six.hi, 6.0);
  EXPECT_DOUBLE_EQ(six.coverage, 62.0 / 64);
  // n = 5 cannot reach 95 %: [min, max] with its coverage 1 - 2 / 32 = 0.9375, stated
  const Interval five = median_interval({5, 1, 4, 2, 3});
  EXPECT_DOUBLE_EQ(five.lo, 1.0);
  EXPECT_DOUBLE_EQ(five.hi, 5.0);
  EXPECT_DOUBLE_EQ(five.coverage, 0.9375);
  // n = 20 at 95 %: j = 6, coverage 1 - 2 P(B <= 5) = 1 - 2 * 21700 / 1048576 = 0.958611
  std::vector<double> twenty;
  for (int i = 1; i <= 20; ++i) twenty.push_back(i);
  const Interval t = median_interval(twenty);
  EXPECT_DOUBLE_EQ(t.lo, 6.0);
  EXPECT_DOUBLE_EQ(t.hi, 15.0);
  EXPECT_NEAR(t.coverage, 1 - 2 * 21700.0 / 1048576, 1e-15);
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
// identical copy at seed 2 as an older suite might have left). Rank-sum by hand (exact, SciPy's
// values):
//   ga {0.3, 0.5, 0.4} vs random {0.1, 0.2, 0.35}: U = 8, p = 2 x 2 / 20 = 0.2, A12 = 8/9
//   ga vs de {0.45, 0.6, 0.5} (0.5 tied):        U = 1.5, permutation p = 0.3, A12 = 1.5/9
//   random vs de:                                  U = 0, p = 2 / 20 = 0.1, A12 = 0
// Holm over these 3 tests: 0.1 x 3 = 0.3; 0.2 x 2 = 0.4; 0.3 x 1 -> running max 0.4. With 3 runs
// each no pair can reach p < 0.05 at all (the smallest p is 0.1), which the summary says, and
// compass (0.9, one run) is in no test: counted three times it would "beat" everyone.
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
  EXPECT_EQ(line,
            "problem,designer_a,designer_b,n_a,n_b,u,z,p,p_holm,a12,a_better,method,p_min,"
            "significant");
  struct Expect {
    const char *a, *b;
    double u, p, p_holm, a12;
    const char* method;
  };
  const Expect want[] = {{"ga", "random", 8, 0.2, 0.4, 8.0 / 9, "exact"},
                         {"ga", "de", 1.5, 0.3, 0.4, 1.5 / 9, "permutation"},
                         {"random", "de", 0, 0.1, 0.3, 0, "exact"}};
  int rows = 0;
  while (std::getline(in, line)) {
    std::vector<std::string> c;
    std::istringstream r(line);
    for (std::string x; std::getline(r, x, ',');) c.push_back(x);
    ASSERT_EQ(c.size(), 14u) << line;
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
    EXPECT_EQ(c[11], w.method) << line;
    EXPECT_NEAR(std::stod(c[12]), 0.1, 1e-12) << line;
    EXPECT_EQ(c[13], "0") << line;
  }
  EXPECT_EQ(rows, 3);

  const std::string fixed = test::slurp(out + "/fixed_budget.csv");
  EXPECT_NE(fixed.find("p,compass,1,0.9,"), std::string::npos) << fixed;
  EXPECT_NE(fixed.find("p,ga,3,0.4,"), std::string::npos) << fixed;
  // the history evaluates one design twice: 1 distinct point; one of the two variables on a
  // bound in every run; the interval of 3 runs is [min, max] with coverage 1 - 2 / 8 = 0.75
  EXPECT_NE(fixed.find("p,ga,3,0.4,0.35,0.45,0.5,0.3,0.5,0.75,1,0,1,1,,2\n"), std::string::npos)
      << fixed;
  EXPECT_NE(fixed.find("p,compass,1,0.9,0.9,0.9,0.9,0.9,0.9,,0,0,1,1,,2\n"), std::string::npos)
      << fixed;
  const std::string md = test::slurp(out + "/summary.md");
  for (const char* s :
       {"p_Holm", "A12", "interval of the median (coverage)", "(one run)", "[0.3, 0.5] (75 %)",
        "the lowest coverage is 75 %", "smallest p these sample sizes allow is 0.1",
        "left out of the tests", "- (cannot reach significance)", "| 0.4 |"})
    EXPECT_NE(md.find(s), std::string::npos) << s;
  // no p_Holm below 0.05 here: nothing in bold, no designer named better
  EXPECT_EQ(md.find("**0."), std::string::npos) << md;
  EXPECT_EQ(md.find("| ga |\n"), std::string::npos) << md;
}

// A designer that uses the seed but ends on the same best design with the same fitness at all
// 10 seeds (as MLSL did on the robust problem) is one run: (=) in the table, in no test. With
// it counted 10 times, ga vs mlsl would be a "significant" win (U = 100 at 10 vs 10, p =
// 2 / 184756). ga vs de is a real test: ga {0.30 .. 0.39} above de {0.20 .. 0.29}, U = 100,
// p = 1.0825e-5, Holm over one test: the same, significant, ga better.
TEST(SuiteSummary, ADesignerWhoseSeedsAllGiveTheSameBestIsCountedOnce) {
  test::TempDir dir;
  const std::string out = dir.file("suite");
  for (int s = 1; s <= 10; ++s) {
    write_run(out, "ga", s, 0.3 + 0.01 * (s - 1));
    write_run(out, "de", s, 0.2 + 0.01 * (s - 1));
    write_run(out, "mlsl", s, 0.224227);
  }
  SuiteSpec spec;
  spec.name = "t";
  spec.budget = 2;
  spec.seeds = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  spec.designers = {"ga", "mlsl", "de"};
  spec.problems = {{"p", "none.yaml", {}, {}, {true, true, true}}};
  summarise_suite(spec, out);
  const std::string ranks = test::slurp(out + "/ranksum.csv");
  EXPECT_EQ(ranks.find("mlsl"), std::string::npos) << ranks;
  EXPECT_NE(ranks.find("p,ga,de,10,10,100,"), std::string::npos) << ranks;
  EXPECT_NE(ranks.find(",exact,1.08251e-05,1\n"), std::string::npos) << ranks;
  const std::string fixed = test::slurp(out + "/fixed_budget.csv");
  EXPECT_NE(fixed.find("p,mlsl,1,0.224227,"), std::string::npos) << fixed;
  EXPECT_NE(fixed.find(",1,10,1,1,,2\n"), std::string::npos) << fixed;  // same best at 10 seeds
  const std::string md = test::slurp(out + "/summary.md");
  for (const char* s : {"| mlsl (=) | 1 (10 seeds) |", "seed-independent in effect",
                        "| ga | de | 10 | 10 | 100 |", "| ga |\n", "(97.9 %)"})
    EXPECT_NE(md.find(s), std::string::npos) << s << "\n" << md;
  // one seed different: ten independent runs again
  write_run(out, "mlsl", 7, 0.23);
  summarise_suite(spec, out);
  EXPECT_NE(test::slurp(out + "/ranksum.csv").find("p,ga,mlsl,10,10,"), std::string::npos);
}

}  // namespace
}  // namespace ismc::bench
