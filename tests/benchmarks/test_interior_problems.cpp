// The design problems with interior optima (issue 11 item 6, acceptance 1;
// docs/design_problems.md), checked on the committed suite results/suites/interior: the best design
// of each problem is recomputed from the problem as the suite file defines it (the committed
// fitness is reproduced), fewer than half of its variables sit on a bound, and more than half have
// their slice maximum inside the box. The paper problem's vertex is the opposite case
// (test_bound_diagnostics.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "benchmarks/harness/suite.hpp"
#include "core/design/batch.hpp"
#include "core/design/bound_diagnostics.hpp"
#include "core/design/landscape.hpp"
#include "core/io/scenario.hpp"

namespace ismc {
namespace {

namespace fs = std::filesystem;

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return nlohmann::json::parse(ss.str());
}

// The finished run of `problem` with the highest fitness (the first of equal ones in path order).
fs::path best_run(const std::string& problem) {
  const fs::path root = fs::path("results/suites/interior/runs") / problem;
  std::vector<fs::path> results;
  if (fs::exists(root))
    for (const auto& e : fs::recursive_directory_iterator(root))
      if (e.path().filename() == "result.json") results.push_back(e.path());
  std::sort(results.begin(), results.end());
  fs::path best;
  double f = -1;
  for (const auto& p : results) {
    const double v = read_json(p).at("fitness").get<double>();
    if (v > f) f = v, best = p.parent_path();
  }
  return best;
}

// The fitness results/suites/interior/reevaluation.csv gives the run in `dir`
// (runs/<problem>/<designer, ':' as '_'>/seed-<k>); NaN if it has no row for it.
double reevaluated(const fs::path& dir) {
  const std::string seed = dir.filename().string().substr(5);
  const std::string designer = dir.parent_path().filename().string();
  const std::string problem = dir.parent_path().parent_path().filename().string();
  std::ifstream in("results/suites/interior/reevaluation.csv");
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) f.push_back(c);
    if (f.size() < 5) continue;
    std::replace(f[1].begin(), f[1].end(), ':', '_');
    if (f[0] == problem && f[1] == designer && f[2] == seed) return std::stod(f[4]);
  }
  return std::nan("");
}

class InteriorProblem : public ::testing::TestWithParam<std::string> {};

TEST_P(InteriorProblem, BestCommittedDesignHasFewerThanHalfOnBoundsAndInteriorSliceMaxima) {
  const fs::path dir = best_run(GetParam());
  ASSERT_FALSE(dir.empty()) << "no committed run of " << GetParam();
  const auto r = read_json(dir / "result.json");
  DesignSpace space;
  space.controller = r.at("controller").get<std::string>();
  Point x;
  for (const auto& v : r.at("space")) {
    const std::string name = v.at("name").get<std::string>();
    space.variables.push_back(
        parse_variable(name, v.at("lower").get<double>(), v.at("upper").get<double>()));
    x.push_back(r.at("best").at(name).get<double>());
  }
  const int n = space.dimension();
  ASSERT_GE(n, 2);
  // the problem as the suite file defines it (scenario and overrides)
  const bench::SuiteSpec suite = bench::load_suite("benchmarks/suites/interior.yaml");
  const auto p = std::find_if(suite.problems.begin(), suite.problems.end(),
                              [](const auto& q) { return q.name == GetParam(); });
  ASSERT_NE(p, suite.problems.end());
  const Scenario s = load_scenario(p->scenario_file, p->sets);
  const FitnessEvaluator f(s, space);
  const BatchEvaluator batch(f, 2);
  const Evaluation e = batch.evaluate_batch({x})[0];
  ASSERT_TRUE(e.ok()) << e.reason;
  // the committed result is reproduced by its own resolved scenario: bit for bit as the suite's
  // re-evaluation by this evaluator recorded it (reevaluation.csv), and to 1e-6 of the fitness the
  // run recorded (made by evaluator version 1, whose C library sines the kernel's own replaced:
  // the suite's largest change is 6.9e-9)
  EXPECT_EQ(e.fitness, reevaluated(dir)) << dir;
  EXPECT_NEAR(e.fitness, r.at("fitness").get<double>(), 1e-6 * e.fitness) << dir;
  const BoundDiagnostics d = diagnose_bounds(batch, x, e.fitness, true);
  EXPECT_LT(2 * static_cast<int>(d.active.size()), n)
      << dir << ": " << d.active.size() << " on a bound";
  int interior = 0;
  std::string which;
  for (const auto& sl : slices_through(f, x, 5, 2))
    if (sl.interior_max) {
      ++interior;
      which += " " + sl.variable;
    }
  EXPECT_GT(2 * interior, n) << dir << ": interior slice maxima:" << which;
}

INSTANTIATE_TEST_SUITE_P(Committed, InteriorProblem,
                         ::testing::Values("tracking-chattering", "robust"), [](const auto& info) {
                           std::string n = info.param;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

}  // namespace
}  // namespace ismc
