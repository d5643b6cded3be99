// The claims' verdict rules (issue 11 acceptance 4, issue 16 "behaviour with no test" item 6):
// each rule at its boundary, and the claims table on constructed inputs, where moving one number
// across a rule's boundary changes that claim's verdict and no other.
#include <gtest/gtest.h>

#include "core/control/gains.hpp"
#include "experiments/reproduction/reproduction.hpp"
#include "experiments/reproduction/verdict_rules.hpp"
#include "tests/cli_support.hpp"

namespace ismc::repro {
namespace {

TEST(VerdictRules, RuleAPerAxisAtItsBoundaries) {
  EXPECT_EQ(axes_verdict(6), kReproduced);
  EXPECT_EQ(axes_verdict(5), kReproduced);
  EXPECT_EQ(axes_verdict(4), kPartly);
  EXPECT_EQ(axes_verdict(3), kPartly);
  EXPECT_EQ(axes_verdict(2), kNotReproduced);
  EXPECT_EQ(axes_verdict(0), kNotReproduced);
  EXPECT_EQ(axes_verdict(10, 12), kReproduced);
  EXPECT_EQ(axes_verdict(9, 12), kPartly);
  EXPECT_EQ(axes_verdict(6, 12), kPartly);
  EXPECT_EQ(axes_verdict(5, 12), kNotReproduced);
}

TEST(VerdictRules, RuleBPartsAndRuleCMagnitude) {
  EXPECT_EQ(parts_verdict(3, 3), kReproduced);
  EXPECT_EQ(parts_verdict(2, 3), kPartly);
  EXPECT_EQ(parts_verdict(1, 3), kPartly);
  EXPECT_EQ(parts_verdict(0, 3), kNotReproduced);
  EXPECT_EQ(magnitude_verdict(true, true), kReproduced);
  EXPECT_EQ(magnitude_verdict(true, false), kPartly);
  EXPECT_EQ(magnitude_verdict(false, false), kNotReproduced);
}

TEST(VerdictRules, RuleMWordsAsNumbers) {
  EXPECT_FALSE(smaller(0.951, 1.0));  // within 5 %: equal
  EXPECT_TRUE(smaller(0.949, 1.0));
  EXPECT_FALSE(smaller(1.2, 1.0));
  EXPECT_TRUE(much_smaller(0.1, 1.0));
  EXPECT_FALSE(much_smaller(0.1001, 1.0));
  EXPECT_TRUE(at_most_slightly_bigger(2.0, 1.0));
  EXPECT_FALSE(at_most_slightly_bigger(2.001, 1.0));
}

// A reproduction with constructed metrics, every claim in a known state.
Reproduction constructed() {
  Reproduction r;
  r.scenario.simulation.step = 1e-3;
  r.scenario.simulation.control_every = 1;
  auto run = [](const std::string& label, double mse, double tv_u1, double tv_tau, double effort,
                double unmatched) {
    ControllerRun c;
    c.label = label;
    Metrics& m = c.result.metrics;
    m.mse = Vec6::Constant(mse);
    m.tv_u1 = tv_u1;
    m.tv_tau = tv_tau;
    m.effort = effort;
    m.unmatched = unmatched;
    m.samples = 1000;
    m.force_rms = 2000;
    m.control_energy = 1e7;
    return c;
  };
  r.runs = {run("pid", 1e-6, 0, 1e5, 0, 0), run("smc", 1e-8, 2e5, 2e5, 1e6, 0),
            run("task-ismc (paper gains)", 1e-12, 1e5, 1e5, 1e6, 10.0),
            run("task-ismc (GA gains)", 1e-12, 5e4, 5e4, 1e6, 10.0),
            run("hybrid-ismc (paper gains)", 1.5e-12, 1e4, 1e4, 1e5, 0.5)};
  const Vec6 c = paper_C1(), k = paper_K();
  for (int i = 0; i < 6; ++i) r.design.result.best_x.push_back(c[i]);
  for (int i = 0; i < 6; ++i) r.design.result.best_x.push_back(k[i]);
  r.timing = {1.0, 1.0, 1.5, 100};
  r.eq21.max_abs = Vec6::Constant(100);
  return r;
}

Metrics& metrics(Reproduction& r, const std::string& label) {
  for (auto& c : r.runs)
    if (c.label == label) return c.result.metrics;
  throw std::runtime_error(label);
}

std::vector<std::string> verdicts(const Reproduction& r) {
  std::vector<std::string> v;
  for (const auto& c : assess_claims(r)) v.push_back(c.verdict);
  return v;
}

// Claim 9 compares a leg-space u_m with a task-space one: rule D makes it not comparable.
TEST(Claims, ElevenClaimsAllReproducedOnTheConstructedCaseButClaim9IsNotComparable) {
  const auto v = verdicts(constructed());
  ASSERT_GE(v.size(), 11u);
  for (std::size_t i = 0; i < v.size(); ++i)
    EXPECT_EQ(v[i], i == 8 ? kNotComparable : kReproduced) << "claim " << i + 1;
}

// Move one number across one rule's boundary; only that claim's verdict may change.
void expect_only_change(const Reproduction& r, std::size_t claim, const std::string& verdict) {
  const auto base = verdicts(constructed()), v = verdicts(r);
  ASSERT_EQ(v.size(), base.size());
  for (std::size_t i = 0; i < v.size(); ++i)
    EXPECT_EQ(v[i], i + 1 == claim ? verdict : base[i]) << "claim " << i + 1;
}

TEST(Claims, HybridMseTwiceAsBigIsSlightlyButTwoAxesBeyondMakeClaim3Partly) {
  Reproduction r = constructed();
  Metrics& h = metrics(r, "hybrid-ismc (paper gains)");
  h.mse = Vec6::Constant(2e-12);  // exactly 2x: still "slightly"
  expect_only_change(r, 3, kReproduced);
  h.mse[0] = h.mse[1] = 2.01e-12;  // 4 of 6 axes at most slightly bigger
  // claim 7 uses claim 3's measure ("reasonable performance"), so it drops too
  const auto v = verdicts(r);
  EXPECT_EQ(v[2], kPartly);
  EXPECT_EQ(v[6], kPartly);
  EXPECT_EQ(v[0], kReproduced);
}

TEST(Claims, SwitchingEffortWithinFivePercentIsNotLessAndClaim4TurnsPartly) {
  Reproduction r = constructed();
  metrics(r, "hybrid-ismc (paper gains)").tv_u1 = 0.951e5;  // TV of u1 equal within 5 %
  expect_only_change(r, 4, kPartly);
  metrics(r, "hybrid-ismc (paper gains)").tv_u1 = 0.949e5;
  expect_only_change(r, 4, kReproduced);
}

TEST(Claims, TotalLegForceDoesNotDecideTheEffortClaim) {
  Reproduction r = constructed();
  metrics(r, "hybrid-ismc (paper gains)").control_energy = 2e7;  // total twice the task-space's
  metrics(r, "hybrid-ismc (paper gains)").force_rms = 4000;
  expect_only_change(r, 4, kReproduced);
}

TEST(Claims, UnmatchedInTwoSpacesIsNotComparableWhateverTheRatio) {
  Reproduction r = constructed();
  metrics(r, "hybrid-ismc (paper gains)").unmatched = 1.01;  // 9.9x smaller
  expect_only_change(r, 9, kNotComparable);
  metrics(r, "hybrid-ismc (paper gains)").unmatched = 100;  // 10x bigger
  expect_only_change(r, 9, kNotComparable);
}

// Claim 2 ("much better") under rule C as claim 9 was: the magnitude (10x) in 5 of 6 axes is
// reproduced; the direction only (9.9x) partly; worse in 2 axes (smaller in 4 of 6) not.
TEST(Claims, Claim2JudgesDirectionAndMagnitudeOverTheAxes) {
  Reproduction r = constructed();
  Metrics& h = metrics(r, "hybrid-ismc (paper gains)");
  // (claims 3 and 7 compare the hybrid with the task-space ISMC: they change too)
  h.mse = Vec6::Constant(1e-9);  // exactly 10x below SMC's 1e-8: "much"
  EXPECT_EQ(verdicts(r)[1], kReproduced);
  h.mse = Vec6::Constant(1.01e-9);  // 9.9x: better, not much better
  EXPECT_EQ(verdicts(r)[1], kPartly);
  h.mse[0] = 1e-9;  // much smaller in 1 axis, smaller in all: still partly
  EXPECT_EQ(verdicts(r)[1], kPartly);
  h.mse[4] = h.mse[5] = 2e-8;  // worse in 2 axes: smaller in 4 of 6, not the direction
  EXPECT_EQ(verdicts(r)[1], kNotReproduced);
}

// In how many GA seeds each verdict holds: seed 1 is the GA's own design (every claim as
// reported), seed 2 tracks worse than SMC in every axis (claim 1 fails there, and only claim 1:
// claim 8 compares chattering), seed 3 has three gains 21 % off the paper's (claim 6 partly).
TEST(Claims, VerdictsAreCountedOverTheGaSeedsAndOnlyTheGaClaimsDependOnThem) {
  Reproduction r = constructed();
  const Metrics& own = metrics(r, "task-ismc (GA gains)");
  SeedDesign same{1, r.design.result.best_x, 0.2, own};
  SeedDesign worse = same;
  worse.seed = 2;
  worse.metrics.mse = Vec6::Constant(2e-8);  // SMC's is 1e-8
  SeedDesign off = same;
  off.seed = 3;
  for (int i = 0; i < 3; ++i) off.x[i] *= 1.21;
  r.ga_seeds = {same, worse, off};
  const std::vector<int> holds = verdict_holds_over_seeds(r);
  ASSERT_EQ(holds.size(), 11u);
  for (std::size_t i = 0; i < holds.size(); ++i)
    EXPECT_EQ(holds[i], i == 0 || i == 5 ? 2 : 3) << "claim " << i + 1;
  EXPECT_EQ(assess_claims(r, &worse)[0].verdict, kPartly);  // still beats PID: 6 of 12
  EXPECT_EQ(assess_claims(r, &off)[5].verdict, kPartly);
  EXPECT_EQ(assess_claims(r)[0].verdict, kReproduced);  // the reproduction's own design
}

// Rule G's chance level by hand: box [0, 100] for three gains with targets 50, 90, 200:
// [40, 60] -> 20/100; [72, 108] cut at 100 -> 28/100; [160, 240] outside -> 0. Sum 0.48.
TEST(VerdictRules, ChanceLevelOfTheSameGainsIsTheBoxFractionWithinTwentyPercent) {
  EXPECT_DOUBLE_EQ(chance_matches({0, 0, 0}, {100, 100, 100}, {50, 90, 200}), 0.48);
  EXPECT_NEAR(chance_matches({0}, {100}, {50}, 0.1), 0.1, 1e-15);
  // the paper box (C1 in [0, 100], K in [5000, 15000]... as in the paper scenario) is checked in
  // the report; here a K box [5000, 15000] around a target 10000: [8000, 12000] -> 0.4
  EXPECT_DOUBLE_EQ(chance_matches({5000}, {15000}, {10000}), 0.4);
}

TEST(Claims, ForwardKinematicsCostDecidesClaim10) {
  Reproduction r = constructed();
  r.timing.hybrid_us = 1.95;  // within 5 % of task law + FK = 2: not cheaper
  expect_only_change(r, 10, kNotReproduced);
}

TEST(Claims, ThreeAxesWithPerturbationAboveKMakeClaim11Partly) {
  Reproduction r = constructed();
  const Vec6 k = paper_K();
  r.eq21.max_abs[0] = k[0];  // K_x = bound: holds
  expect_only_change(r, 11, kReproduced);
  r.eq21.max_abs[0] = k[0] + 1;
  r.eq21.max_abs[1] = k[1] + 1;
  r.eq21.max_abs[2] = k[2] + 1;
  expect_only_change(r, 11, kPartly);
}

TEST(Claims, GaChatteringEqualToThePaperGainsIsNotAReduction) {
  Reproduction r = constructed();
  metrics(r, "task-ismc (GA gains)").tv_u1 = 0.96e5;
  metrics(r, "task-ismc (GA gains)").tv_tau = 0.96e5;
  expect_only_change(r, 8, kNotReproduced);
}

TEST(Claims, GaGainsMoreThanTwentyPercentOffInThreeGainsMakeClaim6Partly) {
  Reproduction r = constructed();
  for (int i = 0; i < 3; ++i) r.design.result.best_x[i] *= 1.21;
  expect_only_change(r, 6, kPartly);
}

// The report prints the rules and the extended claims table; the phi study runs in quick mode.
TEST(Claims, QuickReportPrintsTheRulesElevenClaimsAndThePhiStudy) {
  test::TempDir dir;
  const auto r = test::run_cli("reproduce --quick --quiet --no-plots --out " + dir.file("q"));
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string md = test::slurp(dir.file("q/REPORT.md"));
  for (const auto& rule : verdict_rule_text()) EXPECT_NE(md.find(rule), std::string::npos) << rule;
  for (const char* s : {"## Where the optimum lies", "## Verdict rules",
                        "## The boundary layer: where the controller slides", "| 11 |",
                        "0 (sign law)", "unmatched at lower"})
    EXPECT_NE(md.find(s), std::string::npos) << s;
  const std::string phi = test::slurp(dir.file("q/phi_study.csv"));
  EXPECT_EQ(std::count(phi.begin(), phi.end(), '\n'), 1 + 2 * 5);  // header + 2 controllers x 5
  const std::string claims = test::slurp(dir.file("q/claims.csv"));
  EXPECT_EQ(std::count(claims.begin(), claims.end(), '\n'), 1 + 11);
}

}  // namespace
}  // namespace ismc::repro
