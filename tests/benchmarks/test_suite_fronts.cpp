// Benchmarking fronts in suites (issue 24 item 4): the median attainment surface and the
// normalised hypervolume against hand-computed values; a multi-objective suite's hypervolume
// table against a hypervolume computed here, by a sweep of its own, from the runs' histories.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "benchmarks/harness/suite_fronts.hpp"
#include "tests/cli_support.hpp"

namespace ismc::bench {
namespace {

constexpr double kInf = INFINITY;

// Three runs' points (minimised): A {(1,3), (2,2), (3,1)}, B {(1.5,2.5), (2.5,0.5)}, C {(4,4)},
// and in A a dominated point and a penalised one, which change nothing.
std::vector<FrontRun> three_runs() {
  return {{1, {{1, 3}, {2, 2}, {3, 1}, {3, 3}, {kInf, kInf}}},
          {2, {{1.5, 2.5}, {2.5, 0.5}}},
          {3, {{4, 4}}}};
}

TEST(SuiteFronts, AttainmentSurfacesAreTheHandComputedStaircases) {
  using P = std::vector<ObjectiveVector>;
  // attained by one run: the union's front
  EXPECT_EQ(attainment_surface(three_runs(), 1), (P{{1, 3}, {1.5, 2.5}, {2, 2}, {2.5, 0.5}}));
  // by two: at f1 = 1.5 A reaches 3 and B 2.5, so 3 is the second best; then 2.5 (B at 2: 2.5,
  // A: 2), 2 (A 2, B 0.5), 1 (A 1, B 0.5); at 4 C adds 4, and the second best stays 1
  EXPECT_EQ(attainment_surface(three_runs(), 2), (P{{1.5, 3}, {2, 2.5}, {2.5, 2}, {3, 1}}));
  // by all three: only from C's point on
  EXPECT_EQ(attainment_surface(three_runs(), 3), (P{{4, 4}}));
  EXPECT_TRUE(attainment_surface(three_runs(), 4).empty());
}

TEST(SuiteFronts, NormalisedHypervolumeUsesTheFixedIdealAndNadirAndTheBudget) {
  const FrontNormalisation n{{0, 0}, {1e-4, 1e6}};
  // (0.5, 0.5) normalised: a quarter of the box; then a point beyond the nadir in f1 and a
  // penalised one, which add nothing; then (0.25, 0.75): 0.25 x 0.25 more
  const FrontRun r{1, {{0.5e-4, 0.5e6}, {2e-4, 0.1e6}, {kInf, kInf}, {0.25e-4, 0.25e6}}};
  EXPECT_DOUBLE_EQ(normalised_hypervolume(r, 1, n), 0.25);
  EXPECT_DOUBLE_EQ(normalised_hypervolume(r, 3, n), 0.25);
  EXPECT_DOUBLE_EQ(normalised_hypervolume(r, 4, n), 0.75 * 0.75);
  EXPECT_DOUBLE_EQ(normalised_hypervolume(r, 100, n), 0.75 * 0.75);
  EXPECT_EQ(normalised_hypervolume(FrontRun{}, 10, n), 0.0);
}

// The hypervolume of 2-D points against (1, 1), written here: the front (sorted by f1, each
// point lower in f2 than every earlier one), then the strips between consecutive f1 values.
double swept_area(std::vector<std::pair<double, double>> pts) {
  std::sort(pts.begin(), pts.end());
  std::vector<std::pair<double, double>> front;
  for (const auto& p : pts)
    if (p.first < 1 && p.second < 1 && (front.empty() || p.second < front.back().second))
      front.push_back(p);
  double area = 0;
  for (std::size_t i = 0; i < front.size(); ++i) {
    const double next = i + 1 < front.size() ? front[i + 1].first : 1.0;
    area += (next - front[i].first) * (1 - front[i].second);
  }
  return area;
}

std::vector<std::map<std::string, std::string>> csv_rows(const std::string& path) {
  std::istringstream in(test::slurp(path));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  {
    std::istringstream h(line);
    for (std::string c; std::getline(h, c, ',');) header.push_back(c);
  }
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    std::istringstream r(line);
    std::map<std::string, std::string> row;
    std::size_t i = 0;
    for (std::string c; std::getline(r, c, ',') && i < header.size(); ++i) row[header[i]] = c;
    rows.push_back(row);
  }
  return rows;
}

TEST(SuiteFronts, AMultiObjectiveSuitesHypervolumeIsTheRunsHistoriesHypervolume) {
  test::TempDir dir;
  const std::string suite = dir.write(
      "suite.yaml",
      "name: mo\nbudget: 24\nseeds: [1, 2]\nthreads: 2\ndesigners: [\"pagmo_mo:nsga2\", random]\n"
      "problems:\n  - {name: quick, scenario: " +
          test::repo_file("experiments/scenarios/quick.yaml") +
          ",\n     set: [\"fitness.objectives=[deviation, chattering]\", "
          "\"design.pagmo_mo.population=8\"],\n"
          "     front: {ideal: [0, 0], nadir: [1.0e-4, 1.0e6]}}\n");
  const auto r =
      test::run_cli("bench suite --quiet --no-plots --suite " + suite + " --out " + dir.file("o"));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto hv = csv_rows(dir.file("o/hypervolume.csv"));
  ASSERT_EQ(hv.size(), 2u * 2u * 3u);  // designers x seeds x budgets 6, 12, 24
  int checked = 0;
  for (const auto& row : hv) {
    const std::string folder = row.at("designer") == "random" ? "random" : "pagmo_mo_nsga2";
    const auto history =
        csv_rows(dir.file("o/runs/quick/" + folder + "/seed-" + row.at("seed") + "/history.csv"));
    const long budget = std::stol(row.at("evaluations"));
    std::vector<std::pair<double, double>> pts;
    for (long i = 0; i < budget && i < static_cast<long>(history.size()); ++i)
      if (history[i].at("reason").empty() || history[i].at("reason") == "\"\"")
        pts.emplace_back(std::stod(history[i].at("deviation")) / 1e-4,
                         std::stod(history[i].at("chattering")) / 1e6);
    EXPECT_NEAR(std::stod(row.at("hypervolume")), swept_area(pts), 1e-9)
        << row.at("designer") << " seed " << row.at("seed") << " at " << budget;
    ++checked;
  }
  EXPECT_EQ(checked, 12);
  const std::string md = test::slurp(dir.file("o/summary.md"));
  EXPECT_NE(md.find("#### Hypervolume at 24 evaluations"), std::string::npos) << md;
  EXPECT_NE(md.find("on the hypervolume at 24 evaluations"), std::string::npos);
  EXPECT_EQ(md.find("on the final best fitness"), std::string::npos);  // no scalar tables
  EXPECT_EQ(csv_rows(dir.file("o/attainment.csv")).empty(), false);
  // the median attainment front of 2 runs is attained by 1 of them
  EXPECT_EQ(csv_rows(dir.file("o/attainment.csv")).front().at("attained_by"), "1");
}

TEST(SuiteFronts, AFrontNormalisationIsCheckedAgainstTheObjectives) {
  test::TempDir dir;
  auto suite_with = [&](const std::string& front, const std::string& set) {
    return dir.write("s.yaml",
                     "name: mo\nbudget: 4\nseeds: [1]\nthreads: 1\n"
                     "designers: [random]\nproblems:\n  - {name: q, scenario: " +
                         test::repo_file("experiments/scenarios/quick.yaml") + ", set: [" + set +
                         "], front: " + front + "}\n");
  };
  const std::string mo = "\"fitness.objectives=[deviation, chattering]\"";
  for (const auto& [front, set, words] :
       std::vector<std::tuple<std::string, std::string, std::string>>{
           {"{ideal: [0], nadir: [1]}", mo, "one value per objective (2)"},
           {"{ideal: [0, 0], nadir: [1, 0]}", mo, "each value above the ideal's"},
           {"{ideal: [0, 0], nadir: [1, 1]}", "", "only for a problem with fitness.objectives"},
           {"{ideal: [0, 0], nadir: [1, 1], lo: 2}", mo, "lo"}}) {
    const auto r = test::run_cli("bench suite --quiet --no-plots --max-runs 0 --suite " +
                                 suite_with(front, set) + " --out " + dir.file("o"));
    EXPECT_EQ(r.code, 2) << front << r.err;
    EXPECT_NE(r.err.find("problems[0].front."), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(words), std::string::npos) << front << ": " << r.err;
  }
}

}  // namespace
}  // namespace ismc::bench
