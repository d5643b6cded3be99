#include "designers/ga/ga_operators.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace ismc::ga {
namespace {

double uniform01(Rng& rng) { return std::uniform_real_distribution<double>(0.0, 1.0)(rng); }

std::vector<double> normalise(std::vector<double> e, int n_parents) {
  const double sum = std::accumulate(e.begin(), e.end(), 0.0);
  for (double& v : e) v = sum > 0 ? v * n_parents / sum : static_cast<double>(n_parents) / e.size();
  return e;
}

}  // namespace

GenerationPlan plan_generation(int population, int elite, double crossover_fraction) {
  GenerationPlan p;
  p.elite = std::min(elite, population);
  p.crossover = static_cast<int>(std::lround(crossover_fraction * (population - p.elite)));
  p.mutation = population - p.elite - p.crossover;
  return p;
}

std::vector<int> fittest(const std::vector<double>& fitness, int n) {
  std::vector<int> idx(fitness.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) { return fitness[a] > fitness[b]; });
  idx.resize(std::min<std::size_t>(idx.size(), static_cast<std::size_t>(n)));
  return idx;
}

std::vector<double> scale_rank(const std::vector<double>& fitness, int n_parents) {
  const std::vector<int> order = fittest(fitness, static_cast<int>(fitness.size()));
  std::vector<double> e(fitness.size());
  for (std::size_t r = 0; r < order.size(); ++r) e[order[r]] = 1.0 / std::sqrt(r + 1.0);
  return normalise(e, n_parents);
}

std::vector<double> scale_proportional(const std::vector<double>& fitness, int n_parents) {
  std::vector<double> e(fitness.size());
  for (std::size_t i = 0; i < e.size(); ++i) e[i] = std::max(0.0, fitness[i]);
  return normalise(e, n_parents);
}

std::vector<double> scale_top(const std::vector<double>& fitness, int n_parents,
                              double top_fraction) {
  const int n = std::max(1, static_cast<int>(std::lround(top_fraction * fitness.size())));
  std::vector<double> e(fitness.size(), 0.0);
  for (int i : fittest(fitness, n)) e[i] = 1.0;
  return normalise(e, n_parents);
}

std::vector<int> select_stochastic_uniform(const std::vector<double>& expectation, int n,
                                           Rng& rng) {
  // wheel of cumulative expectation scaled to [0, 1]; n pointers 1/n apart, one random offset
  std::vector<double> wheel(expectation.size());
  std::partial_sum(expectation.begin(), expectation.end(), wheel.begin());
  const double total = wheel.back();
  for (double& w : wheel) w /= total;
  std::vector<int> parents;
  parents.reserve(n);
  const double step = 1.0 / n;
  double position = uniform01(rng) * step;
  std::size_t lowest = 0;
  for (int i = 0; i < n; ++i) {
    while (lowest + 1 < wheel.size() && position >= wheel[lowest]) ++lowest;
    parents.push_back(static_cast<int>(lowest));
    position += step;
  }
  return parents;
}

std::vector<int> select_roulette(const std::vector<double>& expectation, int n, Rng& rng) {
  std::vector<double> wheel(expectation.size());
  std::partial_sum(expectation.begin(), expectation.end(), wheel.begin());
  std::vector<int> parents;
  for (int i = 0; i < n; ++i) {
    const double r = uniform01(rng) * wheel.back();
    const auto it = std::upper_bound(wheel.begin(), wheel.end(), r);
    parents.push_back(
        static_cast<int>(std::min<std::ptrdiff_t>(it - wheel.begin(), wheel.size() - 1)));
  }
  return parents;
}

std::vector<int> select_tournament(const std::vector<double>& expectation, int n, int size,
                                   Rng& rng) {
  std::uniform_int_distribution<int> pick(0, static_cast<int>(expectation.size()) - 1);
  std::vector<int> parents;
  for (int i = 0; i < n; ++i) {
    int best = pick(rng);
    for (int k = 1; k < size; ++k) {
      const int c = pick(rng);
      if (expectation[c] > expectation[best]) best = c;
    }
    parents.push_back(best);
  }
  return parents;
}

Point crossover_scattered(const Point& p1, const Point& p2, Rng& rng) {
  Point c(p1.size());
  for (std::size_t i = 0; i < c.size(); ++i) c[i] = uniform01(rng) < 0.5 ? p1[i] : p2[i];
  return c;
}

Point crossover_single_point(const Point& p1, const Point& p2, Rng& rng) {
  const int n = static_cast<int>(p1.size());
  const int cut = std::uniform_int_distribution<int>(1, std::max(1, n - 1))(rng);
  Point c = p1;
  for (int i = cut; i < n; ++i) c[i] = p2[i];
  return c;
}

Point crossover_two_point(const Point& p1, const Point& p2, Rng& rng) {
  const int n = static_cast<int>(p1.size());
  std::uniform_int_distribution<int> d(0, n);
  int a = d(rng), b = d(rng);
  if (a > b) std::swap(a, b);
  Point c = p1;
  for (int i = a; i < b; ++i) c[i] = p2[i];
  return c;
}

Point crossover_intermediate(const Point& p1, const Point& p2, double ratio, Rng& rng) {
  Point c(p1.size());
  for (std::size_t i = 0; i < c.size(); ++i)
    c[i] = p1[i] + uniform01(rng) * ratio * (p2[i] - p1[i]);
  return c;
}

Point crossover_arithmetic(const Point& p1, const Point& p2, Rng& rng) {
  const double a = uniform01(rng);
  Point c(p1.size());
  for (std::size_t i = 0; i < c.size(); ++i) c[i] = a * p1[i] + (1 - a) * p2[i];
  return c;
}

Point mutate_uniform(const Point& x, double rate, const std::vector<double>& lo,
                     const std::vector<double>& hi, Rng& rng) {
  Point c = x;
  for (std::size_t i = 0; i < c.size(); ++i)
    if (uniform01(rng) < rate) c[i] = lo[i] + uniform01(rng) * (hi[i] - lo[i]);
  return c;
}

Point mutate_gaussian(const Point& x, double scale, double shrink, int generation, int generations,
                      const std::vector<double>& lo, const std::vector<double>& hi, Rng& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  const double s = scale * (1.0 - shrink * generation / std::max(1, generations));
  Point c = x;
  for (std::size_t i = 0; i < c.size(); ++i)
    c[i] = std::min(hi[i], std::max(lo[i], c[i] + s * (hi[i] - lo[i]) * normal(rng)));
  return c;
}

Point mutate_adaptive_feasible(const Point& x, double step, const std::vector<double>& lo,
                               const std::vector<double>& hi, Rng& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Point dir(x.size());
  double norm = 0;
  for (double& d : dir) {
    d = normal(rng);
    norm += d * d;
  }
  norm = std::sqrt(norm);
  // the largest feasible multiple of the step along dir (box constraints)
  double t = step;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double di = dir[i] / norm * (hi[i] - lo[i]);
    if (di > 0) t = std::min(t, (hi[i] - x[i]) / di);
    if (di < 0) t = std::min(t, (lo[i] - x[i]) / di);
  }
  t *= uniform01(rng);
  Point c = x;
  for (std::size_t i = 0; i < x.size(); ++i)
    c[i] = std::min(hi[i], std::max(lo[i], x[i] + t * dir[i] / norm * (hi[i] - lo[i])));
  return c;
}

}  // namespace ismc::ga
