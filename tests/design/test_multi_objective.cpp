// Multi-objective designers (issue 24 acceptance 2 and the registry-wide checks for
// multi-objective designers, docs/multi_objective.md#designers): NSGA-II on ZDT1 reaches a stated
// fraction of the true front's hypervolume on each of 10 seeds; the weighted-sum baseline's
// optima lie on the convex part of a front with a concave part, which only Chebyshev reaches;
// every multi-objective designer keeps its budget and bounds, logs every evaluation, is
// bit-identical at 1 and 2 threads, depends on its seed, and refuses a single-objective problem.
#include <gtest/gtest.h>

#include <cmath>

#include "core/design/design_run.hpp"
#include "core/design/designer_registry.hpp"
#include "core/design/front.hpp"
#include "core/design/pareto.hpp"
#include "tests/mo_test_functions.hpp"
#include "tests/registry_support.hpp"
#include "tests/test_functions.hpp"

namespace ismc {
namespace {

struct MoRun {
  DesignResult result;
  DesignLog log{false};
};

MoRun run(const std::string& name, const Objective& f, long budget, std::uint64_t seed,
          const std::string& options = "") {
  MoRun r;
  auto d = DesignerRegistry::instance().make(
      name, options.empty() ? YAML::Node() : YAML::Load(options), "test");
  r.result = d->design(f, Budget{budget, 0}, seed, &r.log);
  return r;
}

double front_hypervolume(const MoRun& r, const std::vector<double>& reference) {
  std::vector<ObjectiveVector> values;
  for (const auto* rec : pareto_front(r.log.records)) values.push_back(rec->eval.objectives);
  return hypervolume(values, reference);
}

bool built(const std::string& family) {
  for (const auto& d : DesignerRegistry::instance().list())
    if (d.name == family) return true;
  return false;
}

// Acceptance 2: NSGA-II (population 40, Deb's mutation settings: probability 1/n, eta_m 20) on
// 30-variable ZDT1 at 10000 evaluations reaches 95 % of the true front's hypervolume 2/3
// (reference (1, 1)) on every one of seeds 1..10 (measured: at least 0.985; 0.947 at 6000).
TEST(MultiObjective, Nsga2ReachesNinetyFivePercentOfZdt1sFrontHypervolumeOnTenSeeds) {
  if (!built("pagmo_mo")) GTEST_SKIP() << "pagmo not built";
  const auto f = test::zdt1(30);
  double worst = 1;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const MoRun r = run("pagmo_mo:nsga2", f, 10000, seed,
                        "{population: 40, nsga2: {m: 0.0333333333, eta_m: 20}}");
    EXPECT_EQ(r.result.evaluations, 10000);

    const double fraction = front_hypervolume(r, f.reference_point()) / test::kZdt1FrontHypervolume;
    EXPECT_GE(fraction, 0.95) << "seed " << seed;
    EXPECT_LE(fraction, 1.0 + 1e-12) << "seed " << seed << ": above the true front";
    worst = std::min(worst, fraction);
  }
  std::cout << "NSGA-II on ZDT1 (30 variables, 10000 evaluations): worst fraction of the true "
               "front's hypervolume over 10 seeds "
            << worst << "\n";
}

// The optimum each weight vector's run found (details.optima), with every weight positive (a
// zero weight gives only weakly Pareto-optimal points).
std::vector<std::vector<double>> interior_optima(const MoRun& r) {
  std::vector<std::vector<double>> out;
  for (const auto& o : r.result.details.at("optima")) {
    const auto w = o.at("weights").get<std::vector<double>>();
    if (w[0] > 0 && w[1] > 0) out.push_back(o.at("objectives").get<std::vector<double>>());
  }
  return out;
}

// Acceptance 2: the weighted-sum baseline's optima lie on the true front's convex part (f1 in
// [0.5, 1], or the end point f1 = 0): a weighted sum of a concave piece has no interior minimum.
// Chebyshev reaches the concave part (0, 0.5) too.
TEST(MultiObjective, WeightedSumOptimaLieOnTheConvexPartOfTheFrontChebyshevAlsoOnTheConcave) {
  const auto f = test::wavy(3);
  const MoRun ws = run("scalarised:compass", f, 11 * 300, 1, "{divisions: 10}");
  const auto ws_optima = interior_optima(ws);
  ASSERT_EQ(ws_optima.size(), 9u);
  int convex = 0, end = 0;
  for (const auto& o : ws_optima) {
    EXPECT_NEAR(o[1], test::wavy_front(o[0]), 1e-6) << "off the front at f1 = " << o[0];
    EXPECT_TRUE(o[0] < 1e-6 || o[0] > 0.5) << "on the concave part at f1 = " << o[0];
    convex += o[0] > 0.5;
    end += o[0] < 1e-6;
  }
  EXPECT_GE(convex, 3);  // the sweep spreads over the convex part, not one point
  EXPECT_GE(end, 1);
  const MoRun ch = run("scalarised:compass", f, 11 * 300, 1, "{divisions: 10, method: chebyshev}");
  int concave = 0;
  for (const auto& o : interior_optima(ch)) {
    EXPECT_NEAR(o[1], test::wavy_front(o[0]), 1e-4) << "off the front at f1 = " << o[0];
    concave += o[0] > 0.05 && o[0] < 0.45;
  }
  EXPECT_GE(concave, 2) << "Chebyshev reaches the concave part";
  EXPECT_GT(front_hypervolume(ch, f.reference_point()), front_hypervolume(ws, f.reference_point()));
}

TEST(MultiObjective, LatticeWeightsSplitTheBudgetAndSumToOne) {
  const auto f = test::wavy(3);
  const MoRun r =
      run("scalarised:random", f, 100, 2, "{divisions: 4, options: {random: {batch: 5}}}");
  const auto& optima = r.result.details.at("optima");
  ASSERT_EQ(optima.size(), 5u);  // (1,0), (0.75,0.25), ..., (0,1)
  long used = 0;
  for (std::size_t k = 0; k < optima.size(); ++k) {
    const auto w = optima[k].at("weights").get<std::vector<double>>();
    EXPECT_DOUBLE_EQ(w[0], 1.0 - 0.25 * k);
    EXPECT_DOUBLE_EQ(w[0] + w[1], 1.0);
    EXPECT_EQ(optima[k].at("evaluations").get<long>(), 20);
    used += optima[k].at("evaluations").get<long>();
  }
  EXPECT_EQ(used, 100);
  EXPECT_EQ(r.result.evaluations, 100);
}

// Every multi-objective designer, from the registry: budget kept, every evaluation logged in
// order and inside the box, the same evaluations at 1 and 2 threads, others at another seed.
TEST(MultiObjective, EveryMultiObjectiveDesignerKeepsItsBudgetIsThreadIndependentAndSeeded) {
  const auto names = test::every_multi_objective_designer();
  EXPECT_GE(names.size(), 3u);  // scalarised:{ga,random,compass}, and pagmo_mo's four if built
  for (const std::string& d : names) {
    SCOPED_TRACE(d);
    for (long budget : {1L, 37L, 100L}) {
      const MoRun r = run(d, test::zdt1(4), budget, 3);
      EXPECT_LE(r.result.evaluations, budget);
      ASSERT_EQ(static_cast<long>(r.log.records.size()), r.result.evaluations);
      for (std::size_t i = 0; i < r.log.records.size(); ++i) {
        EXPECT_EQ(r.log.records[i].index, static_cast<long>(i));
        for (double x : r.log.records[i].x) {
          EXPECT_GE(x, 0.0);
          EXPECT_LE(x, 1.0);
        }
        EXPECT_EQ(r.log.records[i].eval.objectives.size(), 2u);
      }
    }
    const auto points = [&](int threads, std::uint64_t seed) {
      const MoRun r = run(d, test::zdt1(4, threads), 100, seed);
      std::vector<std::vector<double>> out;
      for (const auto& rec : r.log.records) {
        out.push_back(rec.x);
        out.back().insert(out.back().end(), rec.eval.objectives.begin(), rec.eval.objectives.end());
        out.back().push_back(rec.iteration);
      }
      return out;
    };
    const auto one = points(1, 5);
    EXPECT_GT(one.size(), 50u);
    EXPECT_EQ(one, points(2, 5));
    const bool seeded = DesignerRegistry::instance().make(d, YAML::Node(), "test")->uses_seed();
    if (seeded) {
      EXPECT_NE(one, points(1, 6));
    } else {
      EXPECT_EQ(one, points(1, 6));
    }
  }
}

TEST(MultiObjective, AMultiObjectiveDesignerRefusesASingleObjectiveProblem) {
  const auto f = test::shifted_sphere();
  for (const std::string& d : test::every_multi_objective_designer()) {
    auto designer = DesignerRegistry::instance().make(d, YAML::Node(), "test");
    DesignLog log(false);
    try {
      designer->design(f, Budget{50, 0}, 1, &log);
      ADD_FAILURE() << d << " ran on a single-objective problem";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("fitness.objectives"), std::string::npos) << e.what();
    }
    EXPECT_TRUE(log.records.empty()) << d << ": evaluated before refusing";
  }
}

// ZDT1 as a problem of three objectives (names only: nothing may evaluate it).
class ThreeObjectiveNames : public ForwardingObjective {
 public:
  using ForwardingObjective::ForwardingObjective;
  const std::vector<std::string>& objective_names() const override { return names_; }
  std::vector<Evaluation> evaluate_batch(const std::vector<Point>&) const override {
    ADD_FAILURE() << "evaluated";
    return {};
  }

 private:
  std::vector<std::string> names_{"f1", "f2", "f3"};
};

// MOEA/D gives each individual a weight vector; on the 'grid' it needs a population of
// C(H + 2, 2) for 3 objectives (pagmo refused any other only after evaluating the population),
// and with any weights at least one individual per objective. Refused before any evaluation,
// naming the designer, the key and the grid sizes nearest the population.
TEST(MultiObjective, MoeadRefusesAPopulationItsWeightsCannotHoldBeforeAnyEvaluation) {
  if (!built("pagmo_mo")) GTEST_SKIP() << "pagmo not built";
  const auto zdt = test::zdt1(4);
  const ThreeObjectiveNames three(zdt);
  const auto why = [&](const std::string& options, const Objective& f) {
    return DesignerRegistry::instance()
        .make("pagmo_mo:moead", YAML::Load(options), "s.yaml")
        ->explain_unsupported(f);
  };
  const std::string grid = why("{population: 20}", three);
  EXPECT_NE(grid.find("s.yaml: key 'design.pagmo_mo.population' has value '20'"), std::string::npos)
      << grid;
  EXPECT_NE(grid.find("designer 'pagmo_mo:moead'"), std::string::npos) << grid;
  EXPECT_NE(grid.find("allowed: 15 or 21"), std::string::npos) << grid;
  for (const char* fine : {"{population: 21}", "{population: 15}",
                           "{population: 20, moead: {weight_generation: random}}"})
    EXPECT_EQ(why(fine, three), "") << fine;
  EXPECT_EQ(why("{population: 20}", zdt), "");  // two objectives: every population is a grid
  const std::string few = why("{population: 2, moead: {weight_generation: random}}", three);
  EXPECT_NE(few.find("allowed: at least the number of objectives (3)"), std::string::npos) << few;

  DesignLog log(false);
  EXPECT_THROW(DesignerRegistry::instance()
                   .make("pagmo_mo:moead", YAML::Node(), "s.yaml")
                   ->design(three, Budget{100, 0}, 1, &log),
               InputError);
  EXPECT_TRUE(log.records.empty());
}

TEST(MultiObjective, BadOptionsAreRefusedBeforeAnyEvaluation) {
  const auto refused = [](const std::string& name, const std::string& options,
                          const std::string& words) {
    try {
      DesignerRegistry::instance().make(name, YAML::Load(options), "s.yaml");
      ADD_FAILURE() << name << " " << options << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  refused("scalarised:ga", "{method: sum}", "method");
  refused("scalarised:ga", "{divisions: 0}", "divisions");
  refused("scalarised:ga", "{options: {ga: {population: 1}}}", "population");
  refused("scalarised:ga", "{options: {random: {batch: 0}}}",
          "design.scalarised.options.random.batch");
  refused("scalarised:ga", "{options: {nosuch: {}}}", "design.scalarised.options.nosuch");
  refused("scalarised:nosuch", "{}", "nosuch");
  if (built("pagmo_mo")) {
    refused("scalarised:pagmo_mo:nsga2", "{}", "single-objective");
    refused("pagmo_mo:nsga2", "{population: 10}", "multiple of 4");
    refused("pagmo_mo:maco", "{population: 20, maco: {ker: 30}}", "maco.ker");
    refused("pagmo_mo:spea2", "{}", "spea2");
  }
}

}  // namespace
}  // namespace ismc
