#pragma once
// Operators of MATLAB R2010's `ga` (Global Optimization Toolbox), written for maximisation of the
// fitness. Each is a plain function of its inputs and the generator, so each is unit-tested alone.
#include <string>
#include <vector>

#include "core/design/evaluation.hpp"
#include "core/util/rng.hpp"

namespace ismc::ga {

// Composition of one generation (MATLAB: elites, round(xfrac (N - elite)) crossover children,
// the rest mutation children; parents needed = 2 x crossover + mutation).
struct GenerationPlan {
  int elite = 0, crossover = 0, mutation = 0;
  int parents() const { return 2 * crossover + mutation; }
};
GenerationPlan plan_generation(int population, int elite, double crossover_fraction);

// Fitness scaling: expectation (expected number of times selected) per individual, summing to
// n_parents. Rank: 1/sqrt(rank), rank 1 the fittest (fitscalingrank). Proportional: fitness
// itself (fitscalingprop). Top: the best `top_fraction` share equally (fitscalingtop).
std::vector<double> scale_rank(const std::vector<double>& fitness, int n_parents);
std::vector<double> scale_proportional(const std::vector<double>& fitness, int n_parents);
std::vector<double> scale_top(const std::vector<double>& fitness, int n_parents,
                              double top_fraction);

// Selection: indices of n parents. Stochastic uniform lays n equally spaced pointers (one random
// offset) over the expectation wheel (selectionstochunif); roulette spins n times; tournament
// takes the best of `size` random individuals by expectation.
std::vector<int> select_stochastic_uniform(const std::vector<double>& expectation, int n, Rng& rng);
std::vector<int> select_roulette(const std::vector<double>& expectation, int n, Rng& rng);
std::vector<int> select_tournament(const std::vector<double>& expectation, int n, int size,
                                   Rng& rng);

// Crossover of two parents into one child.
Point crossover_scattered(const Point& p1, const Point& p2, Rng& rng);  // gene-wise coin
Point crossover_single_point(const Point& p1, const Point& p2, Rng& rng);
Point crossover_two_point(const Point& p1, const Point& p2, Rng& rng);
Point crossover_intermediate(const Point& p1, const Point& p2, double ratio, Rng& rng);
Point crossover_arithmetic(const Point& p1, const Point& p2, Rng& rng);

// Mutation of one parent into one child.
// Uniform: each gene with probability `rate` is redrawn uniformly in its bounds (mutationuniform).
Point mutate_uniform(const Point& x, double rate, const std::vector<double>& lo,
                     const std::vector<double>& hi, Rng& rng);
// Gaussian: add N(0, sigma) per gene, sigma = scale (1 - shrink g/G) (hi - lo) (mutationgaussian),
// then clip to the bounds.
Point mutate_gaussian(const Point& x, double scale, double shrink, int generation, int generations,
                      const std::vector<double>& lo, const std::vector<double>& hi, Rng& rng);
// Adaptive feasible (mutationadaptfeasible, simplified to a box): a random direction with step
// `step` times the box size, shortened to stay feasible; the step adapts per generation.
Point mutate_adaptive_feasible(const Point& x, double step, const std::vector<double>& lo,
                               const std::vector<double>& hi, Rng& rng);

// Indices of the `n` fittest (stable: earlier index wins ties).
std::vector<int> fittest(const std::vector<double>& fitness, int n);

}  // namespace ismc::ga
