#include "benchmarks/harness/stats.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

namespace ismc::bench {

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double pos = q * (v.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - lo) * (v[hi] - v[lo]);
}

RankSum rank_sum_test(const std::vector<double>& a, const std::vector<double>& b) {
  RankSum r;
  const std::size_t n1 = a.size(), n2 = b.size(), n = n1 + n2;
  if (n1 == 0 || n2 == 0) return r;
  std::vector<std::pair<double, int>> all;
  for (double x : a) all.push_back({x, 0});
  for (double x : b) all.push_back({x, 1});
  std::sort(all.begin(), all.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  // average ranks over ties, and the tie correction term
  std::vector<double> rank(n);
  double tie_term = 0;
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i;
    while (j + 1 < n && all[j + 1].first == all[i].first) ++j;
    const double avg = 0.5 * (i + j) + 1.0;
    for (std::size_t k = i; k <= j; ++k) rank[k] = avg;
    const double t = static_cast<double>(j - i + 1);
    tie_term += t * t * t - t;
    i = j + 1;
  }
  double r1 = 0;
  for (std::size_t k = 0; k < n; ++k)
    if (all[k].second == 0) r1 += rank[k];
  r.u = r1 - n1 * (n1 + 1) / 2.0;
  const double mu = n1 * n2 / 2.0;
  const double var = n1 * n2 / 12.0 * ((n + 1) - tie_term / (n * (n - 1.0)));
  if (var <= 0) return r;
  r.z = (r.u - mu) / std::sqrt(var);
  r.p = std::erfc(std::abs(r.z) / std::sqrt(2.0));
  return r;
}

std::vector<double> holm(const std::vector<double>& p) {
  const std::size_t m = p.size();
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return p[a] < p[b]; });
  std::vector<double> out(m);
  double running = 0;
  for (std::size_t k = 0; k < m; ++k) {
    running = std::max(running, std::min(1.0, static_cast<double>(m - k) * p[order[k]]));
    out[order[k]] = running;
  }
  return out;
}

double a12(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.empty() || b.empty()) return 0.5;
  double wins = 0;
  for (double x : a)
    for (double y : b) wins += x > y ? 1.0 : (x == y ? 0.5 : 0.0);
  return wins / (static_cast<double>(a.size()) * b.size());
}

Interval bootstrap_median_ci(const std::vector<double>& v, std::uint64_t seed, int resamples,
                             double level) {
  Interval iv;
  if (v.empty()) return iv;
  // the engine's raw output (fully specified by the standard), not a distribution (whose
  // algorithm is the library's choice): the same interval with every standard library
  std::mt19937_64 rng(seed);
  std::vector<double> medians, sample(v.size());
  medians.reserve(resamples);
  for (int r = 0; r < resamples; ++r) {
    for (auto& x : sample) x = v[rng() % v.size()];
    medians.push_back(quantile(sample, 0.5));
  }
  iv.lo = quantile(medians, 0.5 * (1 - level));
  iv.hi = quantile(medians, 1 - 0.5 * (1 - level));
  return iv;
}

double fixed_target_fraction(const std::vector<double>& values, double f_best,
                             const std::vector<double>& deltas) {
  long hit = 0, pairs = 0;
  for (double v : values)
    for (double delta : deltas) {
      ++pairs;
      if (f_best > 0 && v > 0 && -std::log(v) <= -std::log(f_best) + delta) ++hit;
    }
  return pairs ? static_cast<double>(hit) / pairs : 0.0;
}

}  // namespace ismc::bench
