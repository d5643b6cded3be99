#pragma once
// Small statistics for benchmark summaries: quantiles, the Mann-Whitney rank-sum test, Holm's
// step-down correction, the Vargha-Delaney A12 effect size, seeded bootstrap intervals for the
// median, and the COCO-style fixed-target fraction behind the suite ECDFs.
#include <cstdint>
#include <vector>

namespace ismc::bench {

// Linear-interpolation quantile (q in [0, 1]) of a non-empty sample (R's type 7).
double quantile(std::vector<double> v, double q);

struct RankSum {
  double u = 0;  // Mann-Whitney U of the first sample
  double z = 0;  // normal approximation with tie correction
  double p = 1;  // two-sided p-value
};
// Two-sided Mann-Whitney U test of a against b (normal approximation, no continuity correction,
// tie-corrected variance).
RankSum rank_sum_test(const std::vector<double>& a, const std::vector<double>& b);

// Holm's step-down adjustment of a family of p-values, in input order: sort ascending, multiply
// the k-th smallest (0-based) by (m - k), keep the running maximum, cap at 1.
std::vector<double> holm(const std::vector<double>& p);

// Vargha-Delaney A12 = P(a > b) + P(a = b)/2 over all pairs (0.5: no effect; 1: a always larger).
double a12(const std::vector<double>& a, const std::vector<double>& b);

struct Interval {
  double lo = 0, hi = 0;
};
// Percentile bootstrap interval for the median (level e.g. 0.95) from `resamples` resamples
// drawn by a seeded engine: the same data and seed give the same interval on every machine.
Interval bootstrap_median_ci(const std::vector<double>& v, std::uint64_t seed, int resamples = 2000,
                             double level = 0.95);

// Fixed-target ECDF value (COCO style, on -ln f): the fraction of (run, target) pairs with
// -ln v <= -ln f_best + delta, over runs' best-so-far values v and the targets' deltas.
double fixed_target_fraction(const std::vector<double>& values, double f_best,
                             const std::vector<double>& deltas);

}  // namespace ismc::bench
