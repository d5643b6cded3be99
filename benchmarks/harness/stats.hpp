#pragma once
// Small statistics for benchmark summaries: quantiles, the Mann-Whitney rank-sum test.
#include <vector>

namespace ismc::bench {

// Linear-interpolation quantile (q in [0, 1]) of a non-empty sample.
double quantile(std::vector<double> v, double q);

struct RankSum {
  double u = 0;   // Mann-Whitney U of the first sample
  double z = 0;   // normal approximation with tie correction
  double p = 1;   // two-sided p-value
};
// Two-sided Mann-Whitney U test of a against b.
RankSum rank_sum_test(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace ismc::bench
