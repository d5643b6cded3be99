// Pareto utilities of multi-objective design (issue 24 acceptance 1, docs/multi_objective.md):
// the hypervolume of hand-built 2-D and 3-D sets against hand-computed values, unchanged by
// dominated, duplicate and out-of-reference points; the non-dominated filter on a set with ties;
// and pagmo's own hypervolume (WFG / HV3D in libpagmo) as an independent second computation.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/design/front.hpp"
#include "core/design/pareto.hpp"
#include "core/util/errors.hpp"

#ifdef ISMC_TEST_WITH_PAGMO
#include <pagmo/utils/hypervolume.hpp>
#endif

namespace ismc {
namespace {

TEST(Pareto, DominanceIsStrictInOneObjectiveAndWeakInAll) {
  EXPECT_TRUE(dominates({1, 2}, {1, 3}));
  EXPECT_TRUE(dominates({1, 2}, {2, 3}));
  EXPECT_FALSE(dominates({1, 2}, {1, 2}));  // equal: neither dominates
  EXPECT_FALSE(dominates({1, 3}, {2, 2}));  // a trade-off
  EXPECT_FALSE(dominates({NAN, 0}, {1, 1}));
  EXPECT_FALSE(dominates({0, 0}, {NAN, 1}));
}

TEST(Pareto, NonDominatedFilterOnASetWithTiesDuplicatesAndNaN) {
  const std::vector<ObjectiveVector> p{
      {1, 2},    // 0: kept
      {1, 2},    // 1: duplicate of 0: left out (the first stands for both)
      {1, 3},    // 2: tie in f1, worse f2: dominated by 0
      {2, 1},    // 3: kept
      {0.5, 5},  // 4: kept (best f1)
      {2, 1},    // 5: duplicate of 3
      {NAN, 0},  // 6: NaN: never kept
      {3, 0.5},  // 7: kept (best f2)
      {2, 2},    // 8: dominated by 0 and 3
  };
  EXPECT_EQ(non_dominated(p), (std::vector<std::size_t>{0, 3, 4, 7}));
  EXPECT_TRUE(non_dominated({}).empty());
  EXPECT_EQ(non_dominated({{5, 5}}), (std::vector<std::size_t>{0}));
}

TEST(Pareto, HypervolumeOfA2dSetIsTheHandComputedArea) {
  // boxes [1,4]x[3,4], [2,4]x[2,4], [3,4]x[1,4]: strips 3x1 + 2x1 + 1x1 = 6
  const ObjectiveVector r{4, 4};
  const std::vector<ObjectiveVector> front{{1, 3}, {2, 2}, {3, 1}};
  EXPECT_DOUBLE_EQ(hypervolume(front, r), 6.0);
  // dominated, duplicate, outside and on-the-reference points add nothing
  auto more = front;
  more.insert(more.end(), {{3, 3}, {2, 2}, {1, 3}, {0.5, 5}, {4, 0}, {5, 1}, {3.5, 3.5}});
  EXPECT_DOUBLE_EQ(hypervolume(more, r), 6.0);
  // a point adding its own box: (0, 3.5) adds [0,1]x[3.5,4] = 0.5
  more.push_back({0, 3.5});
  EXPECT_DOUBLE_EQ(hypervolume(more, r), 6.5);
  EXPECT_DOUBLE_EQ(hypervolume({}, r), 0.0);
  EXPECT_DOUBLE_EQ(hypervolume({{0, 0}}, r), 16.0);
}

TEST(Pareto, HypervolumeOfA3dSetIsTheHandComputedVolume) {
  // inclusion-exclusion: |A| = 3*3*1 = 9, |B| = 2*2*3 = 12, |C| = 1*3*2 = 6,
  // |AB| = 2*2*1 = 4, |AC| = 1*3*1 = 3, |BC| = 1*2*2 = 4, |ABC| = 1*2*1 = 2: 18
  const ObjectiveVector r{4, 4, 4};
  const std::vector<ObjectiveVector> set{{1, 1, 3}, {2, 2, 1}, {3, 1, 2}};
  EXPECT_DOUBLE_EQ(hypervolume({set[0], set[1]}, r), 17.0);
  EXPECT_DOUBLE_EQ(hypervolume(set, r), 18.0);
  auto more = set;
  more.insert(more.end(), {{2, 2, 1}, {3, 3, 3}, {1, 1, 3.5}, {0, 0, 4}, {3, 2, 2}});
  EXPECT_DOUBLE_EQ(hypervolume(more, r), 18.0);
  EXPECT_DOUBLE_EQ(hypervolume({{0, 0, 0}}, r), 64.0);
}

TEST(Pareto, HypervolumeRefusesPointsOfAnotherDimension) {
  EXPECT_THROW(hypervolume({{1, 2, 3}}, {4, 4}), std::invalid_argument);
  EXPECT_THROW(hypervolume({}, {}), std::invalid_argument);
}

#ifdef ISMC_TEST_WITH_PAGMO
// Random sets on and off a front, against pagmo::hypervolume (an independent implementation).
TEST(Pareto, HypervolumeAgreesWithPagmoOnRandomSets) {
  std::mt19937_64 rng(24);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int m : {2, 3, 4}) {
    for (int trial = 0; trial < 5; ++trial) {
      std::vector<ObjectiveVector> pts;
      for (int k = 0; k < 40; ++k) {
        ObjectiveVector p(m);
        double norm = 0;
        for (double& v : p) {
          v = u(rng);
          norm += v * v;
        }
        // half on the unit sphere's positive part (a concave front), half above it
        const double scale = k % 2 ? 1.0 / std::sqrt(norm) : 1.0;
        for (double& v : p) v = std::min(v * scale, 0.999);
        pts.push_back(p);
      }
      const ObjectiveVector r(m, 1.0);
      const double theirs = pagmo::hypervolume(pts, true).compute(r);
      EXPECT_NEAR(hypervolume(pts, r), theirs, 1e-12 * theirs) << m << " objectives";
    }
  }
}
#endif

// The front of a design's log: penalised and non-finite records left out, the first of equal
// objectives kept, sorted by the first objective; the hypervolume after every iteration.
EvaluationRecord record(long index, int iteration, std::vector<double> objectives,
                        std::string reason = "") {
  EvaluationRecord r;
  r.index = index;
  r.iteration = iteration;
  r.x = {static_cast<double>(index)};
  r.eval.objectives = std::move(objectives);
  r.eval.reason = std::move(reason);
  r.eval.fitness = r.eval.reason.empty() ? 0.5 : 0.0;
  return r;
}

TEST(Pareto, FrontOfALogAndItsHypervolumeAfterEveryIteration) {
  const std::vector<EvaluationRecord> h{record(0, 0, {3, 3}), record(1, 0, {0, 0}, "run failed"),
                                        record(2, 0, {2, 2}), record(3, 1, {1, 3}),
                                        record(4, 1, {2, 2}), record(5, 1, {INFINITY, 0}),
                                        record(6, 2, {3, 1}), record(7, 2, {5, 5})};
  const auto front = pareto_front(h);
  ASSERT_EQ(front.size(), 3u);
  EXPECT_EQ(front[0]->index, 3);
  EXPECT_EQ(front[1]->index, 2);  // not 4, its duplicate
  EXPECT_EQ(front[2]->index, 6);
  const auto trace = hypervolume_trace(h, {4, 4});
  ASSERT_EQ(trace.size(), 3u);
  EXPECT_EQ(trace[0].evaluations, 3);
  EXPECT_DOUBLE_EQ(trace[0].hypervolume, 4.0);  // (2,2) alone
  EXPECT_DOUBLE_EQ(trace[1].hypervolume, 5.0);  // + (1,3): [1,2]x[3,4]
  EXPECT_DOUBLE_EQ(trace[2].hypervolume, 6.0);  // + (3,1)
  EXPECT_EQ(trace[2].front_size, 3);
  // front.csv reads back exactly
  const std::string csv = front_csv(h, {"x"}, {"f1", "f2"});
  const auto rows = parse_front_csv(csv, "front.csv", {"x"}, {"f1", "f2"});
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1].index, 2);
  EXPECT_EQ(rows[1].objectives, (std::vector<double>{2, 2}));
  EXPECT_THROW(parse_front_csv(csv, "front.csv", {"y"}, {"f1", "f2"}), InputError);
}

}  // namespace
}  // namespace ismc
