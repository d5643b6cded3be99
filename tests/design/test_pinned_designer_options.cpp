// Designer options added in 0.2 pinned to what their names mean (issue 25 item 7): each GA
// operator name (scaling, selection, crossover, mutation; MATLAB R2010 ga's fitscaling*,
// selection*, crossover*, mutation*) selects the operator of that name, seen in the first
// generation's children; random_start draws the start point from the seed's generator, coordinate
// after coordinate, and without it the start is the box centre; and each designer's uses_seed
// claim is the one its options imply. A swapped enum entry or case label, or a dropped `!`, fails
// here.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "core/design/design_run.hpp"
#include "core/design/designer_registry.hpp"
#include "tests/registry_support.hpp"
#include "tests/test_functions.hpp"

namespace ismc {
namespace {

struct Generations {
  std::vector<Point> parents, children;  // generation 0 (the initial population) and 1
  std::vector<double> parent_fitness;
};

// One GA generation of 20 on the 12-D shifted sphere in [-5, 5]^12 (no two fitnesses tie).
Generations first_generation(const std::string& options, std::uint64_t seed = 3) {
  const auto f = test::shifted_sphere();
  auto ga = DesignerRegistry::instance().make(
      "ga", YAML::Load("{population: 20, generations: 1, " + options + "}"), "test");
  DesignLog log(false);
  ga->design(f, Budget{40, 0}, seed, &log);
  Generations g;
  EXPECT_EQ(log.records.size(), 40u);
  for (const auto& r : log.records) {
    if (r.iteration == 0) {
      g.parents.push_back(r.x);
      g.parent_fitness.push_back(r.eval.fitness);
    } else {
      g.children.push_back(r.x);
    }
  }
  return g;
}

// How many children are an exact copy of each parent.
std::vector<int> copies(const Generations& g) {
  std::vector<int> n(g.parents.size(), 0);
  for (const Point& c : g.children)
    for (std::size_t p = 0; p < g.parents.size(); ++p) n[p] += c == g.parents[p];
  return n;
}

// Parents by fitness, best first.
std::vector<int> ranking(const Generations& g) {
  std::vector<int> idx(g.parents.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = static_cast<int>(i);
  std::sort(idx.begin(), idx.end(),
            [&](int a, int b) { return g.parent_fitness[a] > g.parent_fitness[b]; });
  return idx;
}

// Whether `test(p, q)` holds for some ordered pair of parents.
bool some_pair(const Generations& g, const std::function<bool(const Point&, const Point&)>& test) {
  for (const Point& p : g.parents)
    for (const Point& q : g.parents)
      if (test(p, q)) return true;
  return false;
}

// child = p[0, a) q[a, b) p[b, n) for some 0 <= a <= b <= n (single point: b = n).
bool two_point_of(const Point& c, const Point& p, const Point& q, bool single) {
  const int n = static_cast<int>(c.size());
  int a = 0;
  while (a < n && c[a] == p[a]) ++a;
  int b = a;
  while (b < n && c[b] == q[b]) ++b;
  if (single) return b == n;
  for (int i = b; i < n; ++i)
    if (c[i] != p[i]) return false;
  return true;
}

// Without crossover or mutation children, a generation is copies of the selected parents, so
// each parent's number of copies is its expectation's floor or ceiling (stochastic uniform).
// Rank scaling: expectation 20 r^-1/2 / sum_{j=1..20} j^-1/2 = 20 r^-1/2 / 7.5953, so the best
// (r = 1) has 2.633 (2 or 3 copies) and the worst (r = 20) 0.589 (0 or 1).
TEST(PinnedGaOptions, RankScalingWithStochasticUniformSelectionCopiesTheFloorOrCeiling) {
  const Generations g =
      first_generation("elite: 0, crossover_fraction: 0, mutation: uniform, mutation_rate: 0");
  ASSERT_EQ(g.children.size(), 20u);
  const std::vector<int> n = copies(g), r = ranking(g);
  double sum = 0;
  for (int j = 1; j <= 20; ++j) sum += 1 / std::sqrt(j);
  ASSERT_NEAR(sum, 7.5953, 1e-4);
  int total = 0;
  for (int k = 0; k < 20; ++k) {
    const double e = 20 / std::sqrt(k + 1.0) / sum;
    EXPECT_GE(n[r[k]], std::floor(e)) << "rank " << k + 1 << " expectation " << e;
    EXPECT_LE(n[r[k]], std::ceil(e)) << "rank " << k + 1 << " expectation " << e;
    total += n[r[k]];
  }
  EXPECT_EQ(total, 20);  // every child is a copy of a parent (mutation rate 0)
}

// Top scaling, top_fraction 0.25: the round(0.25 x 20) = 5 fittest share the 20 selections
// equally, expectation 4 each, so stochastic uniform selection copies each exactly 4 times.
TEST(PinnedGaOptions, TopScalingCopiesEachOfTheFiveFittestFourTimes) {
  const Generations g = first_generation(
      "elite: 0, crossover_fraction: 0, mutation_rate: 0, scaling: top, top_fraction: 0.25");
  const std::vector<int> n = copies(g), r = ranking(g);
  for (int k = 0; k < 20; ++k) EXPECT_EQ(n[r[k]], k < 5 ? 4 : 0) << "rank " << k + 1;
}

// Proportional scaling on fitness exp(-f) with f spread over tens: the best parent's fitness
// outweighs the rest together, expectation above 19, so it fills 19 or 20 of the 20 places.
TEST(PinnedGaOptions, ProportionalScalingGivesTheBestNearlyEveryPlace) {
  const Generations g =
      first_generation("elite: 0, crossover_fraction: 0, mutation_rate: 0, scaling: proportional");
  const std::vector<int> n = copies(g), r = ranking(g);
  double rest = 0;
  for (int k = 1; k < 20; ++k) rest += g.parent_fitness[r[k]];
  const double e_best = 20 * g.parent_fitness[r[0]] / (g.parent_fitness[r[0]] + rest);
  ASSERT_GT(e_best, 19.0);
  EXPECT_GE(n[r[0]], 19);
}

// Tournament of 200 (of 20 individuals, drawn with replacement): the best is in every
// tournament with probability 1 - 0.95^200 > 1 - 4e-5, so every place is the best's.
TEST(PinnedGaOptions, ALargeTournamentSelectsTheBestEveryTime) {
  const Generations g = first_generation(
      "elite: 0, crossover_fraction: 0, mutation_rate: 0, selection: tournament, "
      "tournament_size: 200");
  EXPECT_EQ(copies(g)[ranking(g)[0]], 20);
}

// The elite: with elite 2 and nothing else changing (mutation rate 0, no crossover), the first
// two children are the two fittest parents, best first.
TEST(PinnedGaOptions, TheElitesAreTheFittestBestFirst) {
  const Generations g = first_generation("elite: 2, crossover_fraction: 0, mutation_rate: 0");
  const std::vector<int> r = ranking(g);
  EXPECT_EQ(g.children[0], g.parents[r[0]]);
  EXPECT_EQ(g.children[1], g.parents[r[1]]);
}

// Crossover children (elite 0, crossover fraction 1: all 20), by the operator's own form:
//   scattered:    each gene from one of two parents, mixed (not one cut)
//   single_point: p[0, a) q[a, n)
//   two_point:    p[0, a) q[a, b) p[b, n), not always one cut
//   intermediate: p + u_i ratio (q - p), u_i in [0, 1) per gene: with ratio 0.5, within the half
//                 of each gene's interval next to p, not on one line
//   arithmetic:   a p + (1 - a) q with one a for every gene
TEST(PinnedGaOptions, EachCrossoverNameMakesChildrenOfThatForm) {
  auto children = [](const std::string& name, const std::string& more = "") {
    return first_generation("elite: 0, crossover_fraction: 1, crossover: " + name + more);
  };
  auto single = [](const Point& c) {
    return [&c](const Point& p, const Point& q) { return two_point_of(c, p, q, true); };
  };
  auto segment = [](const Point& c) {
    return [&c](const Point& p, const Point& q) { return two_point_of(c, p, q, false); };
  };
  auto on_line = [](const Point& c) {
    return [&c](const Point& p, const Point& q) {
      const double a = (c[0] - q[0]) / (p[0] - q[0]);
      if (!(a >= 0 && a <= 1)) return false;
      for (std::size_t i = 0; i < c.size(); ++i)
        if (std::abs(c[i] - (a * p[i] + (1 - a) * q[i])) > 1e-9) return false;
      return true;
    };
  };
  auto near_half = [](const Point& c) {
    return [&c](const Point& p, const Point& q) {
      for (std::size_t i = 0; i < c.size(); ++i) {
        const double t = (c[i] - p[i]) / (q[i] - p[i]);
        if (!(t >= 0 && t <= 0.5)) return false;
      }
      return true;
    };
  };
  auto genewise = [](const Generations& g, const Point& c) {
    for (std::size_t i = 0; i < c.size(); ++i) {
      bool found = false;
      for (const Point& p : g.parents) found = found || c[i] == p[i];
      if (!found) return false;
    }
    return true;
  };

  Generations g = children("scattered");
  ASSERT_EQ(g.children.size(), 20u);
  int mixed = 0;
  for (const Point& c : g.children) {
    EXPECT_TRUE(genewise(g, c));
    mixed += !some_pair(g, segment(c));
  }
  EXPECT_GT(mixed, 10);  // a fair coin per gene is rarely one or two cuts

  g = children("single_point");
  for (const Point& c : g.children) EXPECT_TRUE(some_pair(g, single(c)));

  g = children("two_point");
  int two_cuts = 0;
  for (const Point& c : g.children) {
    EXPECT_TRUE(some_pair(g, segment(c)));
    two_cuts += !some_pair(g, single(c));
  }
  EXPECT_GT(two_cuts, 0);

  g = children("intermediate", ", intermediate_ratio: 0.5");
  for (const Point& c : g.children) {
    EXPECT_TRUE(some_pair(g, near_half(c)));
    EXPECT_FALSE(some_pair(g, on_line(c)));
    EXPECT_FALSE(genewise(g, c));
  }

  g = children("arithmetic");
  for (const Point& c : g.children) {
    EXPECT_TRUE(some_pair(g, on_line(c)));
    EXPECT_FALSE(genewise(g, c));
  }
}

// Mutation children (elite 0, crossover fraction 0: all 20):
//   uniform, rate 1:   every gene redrawn, so no gene of a child is a parent's
//   gaussian:          sigma = scale (1 - shrink g / G) x width; shrink 1 at g = G = 1 is sigma 0,
//                      so every child is a copy; shrink 0.5 moves every gene
//   adaptive_feasible: a step of at most adaptive_step x the box along one direction: with step
//                      0.1 each child is within 0.1 of a parent in box units, every gene moved
TEST(PinnedGaOptions, EachMutationNameMovesGenesAsItsMatlabNamesake) {
  const std::string none = "elite: 0, crossover_fraction: 0, ";
  Generations g = first_generation(none + "mutation: uniform, mutation_rate: 1");
  for (const Point& c : g.children)
    for (std::size_t i = 0; i < c.size(); ++i)
      for (const Point& p : g.parents) EXPECT_NE(c[i], p[i]);

  g = first_generation(none + "mutation: gaussian, gaussian_scale: 1, gaussian_shrink: 1");
  int copied = 0;
  for (int n : copies(g)) copied += n;
  EXPECT_EQ(copied, 20);
  g = first_generation(none + "mutation: gaussian, gaussian_scale: 1, gaussian_shrink: 0.5");
  copied = 0;
  for (int n : copies(g)) copied += n;
  EXPECT_EQ(copied, 0);

  g = first_generation(none + "mutation: adaptive_feasible, adaptive_step: 0.1");
  for (const Point& c : g.children) {
    double nearest = INFINITY;
    bool all_moved = false;
    for (const Point& p : g.parents) {
      double d2 = 0;
      bool moved = true;
      for (std::size_t i = 0; i < c.size(); ++i) {
        d2 += std::pow((c[i] - p[i]) / 10.0, 2);
        moved = moved && c[i] != p[i];
      }
      if (std::sqrt(d2) < nearest) {
        nearest = std::sqrt(d2);
        all_moved = moved;
      }
    }
    EXPECT_LE(nearest, 0.1 + 1e-12);
    EXPECT_GT(nearest, 0.0);
    EXPECT_TRUE(all_moved);
  }
}

// The first point a design evaluates.
Point first_point(const std::string& designer, const std::string& options, std::uint64_t seed) {
  const auto f = test::shifted_sphere();
  auto d = DesignerRegistry::instance().make(designer, YAML::Load(options), "test");
  DesignLog log(false);
  d->design(f, Budget{5, 0}, seed, &log);
  return log.records.empty() ? Point{} : log.records.front().x;
}

// random_start: the start is -5 + 10 u_i with u_1, u_2, ... the seed's mt19937_64 uniform [0, 1)
// draws in coordinate order; without it the start is the box centre 0. The local designers that
// offer it say they use the seed exactly when it is on.
TEST(PinnedDesignerOptions, RandomStartIsTheSeedsUniformDrawAndOtherwiseTheBoxCentre) {
  const auto names = test::every_designer();
  std::vector<std::string> local{"compass"};
  if (std::find(names.begin(), names.end(), "nlopt:LN_COBYLA") != names.end())
    local.push_back("nlopt:LN_COBYLA");
  for (const std::string& name : local) {
    for (std::uint64_t seed : {5u, 977u}) {
      Rng rng(seed);
      std::uniform_real_distribution<double> u(0.0, 1.0);
      Point expected(12);
      for (double& v : expected) v = -5.0 + u(rng) * 10.0;
      // within 1e-12: COBYLA hands back its start after its own rescaling (ulps off)
      const Point start = first_point(name, "{random_start: true}", seed);
      ASSERT_EQ(start.size(), 12u) << name;
      for (int i = 0; i < 12; ++i) EXPECT_NEAR(start[i], expected[i], 1e-12) << name << " x_" << i;
      EXPECT_EQ(first_point(name, "{}", seed), Point(12, 0.0)) << name;
    }
    EXPECT_TRUE(DesignerRegistry::instance()
                    .make(name, YAML::Load("{random_start: true}"), "test")
                    ->uses_seed())
        << name;
    EXPECT_FALSE(DesignerRegistry::instance().make(name, YAML::Node(), "test")->uses_seed())
        << name;
  }
}

// The uses_seed claims a suite relies on (one run for a seed-independent designer): the GA and
// random search draw from the seed; DIRECT_L is deterministic even with random_start off, and
// CRS2 is a random global method.
TEST(PinnedDesignerOptions, UsesSeedClaimsOfTheGlobalAndPopulationDesigners) {
  auto claims = [](const std::string& name) {
    return DesignerRegistry::instance().make(name, YAML::Node(), "test")->uses_seed();
  };
  EXPECT_TRUE(claims("ga"));
  EXPECT_TRUE(claims("random"));
  EXPECT_FALSE(claims("analytic"));
  const auto names = test::every_designer();
  if (std::find(names.begin(), names.end(), "nlopt:GN_DIRECT_L") != names.end()) {
    EXPECT_FALSE(claims("nlopt:GN_DIRECT_L"));
    EXPECT_TRUE(claims("nlopt:GN_CRS2_LM"));
  }
}

}  // namespace
}  // namespace ismc
