// `ismc reproduce --quick` end to end (issue 6 acceptance 1): REPORT.md has every section, its
// tables parse, every figure is a valid non-empty PNG.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <regex>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/design/pareto.hpp"
#include "core/sim/plant_engine.hpp"
#include "core/util/format.hpp"
#include "tests/cli_support.hpp"

namespace ismc {
namespace {

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (std::size_t i = 1; i < line.size(); ++i) {
    if (line[i] == '|') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += line[i];
    }
  }
  for (auto& c : out) {
    c.erase(0, c.find_first_not_of(' '));
    c.erase(c.find_last_not_of(' ') + 1);
  }
  return out;
}

// Every Markdown table under each "## " heading, checked for consistent column counts.
std::map<std::string, std::vector<Table>> tables(const std::string& md) {
  std::map<std::string, std::vector<Table>> out;
  std::istringstream in(md);
  std::string line, section;
  Table* t = nullptr;
  bool separator_seen = false;
  while (std::getline(in, line)) {
    if (line.rfind("## ", 0) == 0) section = line.substr(3);
    if (line.rfind("|", 0) != 0) {
      t = nullptr;
      continue;
    }
    if (!t) {
      out[section].push_back({cells(line), {}});
      t = &out[section].back();
      separator_seen = false;
      continue;
    }
    if (!separator_seen) {
      EXPECT_TRUE(std::regex_match(line, std::regex("\\|(-+\\|)+"))) << line;
      EXPECT_EQ(cells(line).size(), t->header.size()) << line;
      separator_seen = true;
      continue;
    }
    t->rows.push_back(cells(line));
    EXPECT_EQ(t->rows.back().size(), t->header.size()) << section << ": " << line;
  }
  return out;
}

bool is_png(const std::string& path) {
  const std::string data = test::slurp(path);
  return data.size() > 1000 && data.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0;
}

TEST(Reproduce, QuickReportHasEverySectionParsableTablesAndValidFigures) {
  test::TempDir dir;
  const auto r = test::run_cli("reproduce --quick --quiet --out " + dir.file("paper"));
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string md = test::slurp(dir.file("paper/REPORT.md"));
  for (const char* section :
       {"## Geometry used", "## Designed gains", "## Tracking: per-axis mean square error",
        "## Control effort", "## Figures", "## The paper's claims",
        "## What the paper leaves open: the uncertainty term u_m",
        "## Landscape: 1-D fitness slices through the GA design",
        "## Deviations from the paper, and why"})
    EXPECT_NE(md.find(section), std::string::npos) << section;

  const auto t = tables(md);
  ASSERT_EQ(t.at("Geometry used").at(0).rows.size(), 6u);
  ASSERT_EQ(t.at("Designed gains").at(0).rows.size(), 13u);  // 12 gains + fitness
  const auto& mse = t.at("Tracking: per-axis mean square error").at(0);
  std::set<std::string> controllers;
  for (const auto& row : mse.rows) {
    controllers.insert(row[0]);
    for (int a = 1; a <= 6; ++a) {
      // a number and nothing else, finite and positive (stod alone accepts "nan", "inf", "1x")
      std::size_t used = 0;
      double v = NAN;
      EXPECT_NO_THROW(v = std::stod(row[a], &used)) << row[0];
      EXPECT_EQ(used, row[a].size()) << row[0] << ": '" << row[a] << "'";
      EXPECT_TRUE(std::isfinite(v) && v > 0) << row[0] << " axis " << a << ": '" << row[a] << "'";
    }
  }
  for (const char* c : {"pid", "smc", "task-ismc (paper gains)", "task-ismc (GA gains)",
                        "hybrid-ismc (paper gains)", "ctc"})
    EXPECT_TRUE(controllers.count(c)) << c;
  EXPECT_EQ(t.at("Control effort").at(0).rows.size(), mse.rows.size());
  const auto& claims = t.at("The paper's claims").at(0);
  EXPECT_GE(claims.rows.size(), 6u);
  // the verdict cell is one of the verdict words, in bold, and nothing else
  const std::set<std::string> verdicts{"**reproduced**", "**partly**", "**not reproduced**",
                                       "**not comparable**"};
  for (const auto& row : claims.rows)
    EXPECT_TRUE(verdicts.count(row[3])) << row[1] << ": " << row[3];
  EXPECT_EQ(t.at("What the paper leaves open: the uncertainty term u_m").at(0).rows.size(), 4u);
  EXPECT_EQ(t.at("Landscape: 1-D fitness slices through the GA design").at(0).rows.size(), 12u);

  // the comparison and the claims again on the MuJoCo plant (when this build has it)
  if (PlantEngineRegistry::instance().built("mujoco")) {
    const auto& mj = t.at("The comparison on the MuJoCo plant");
    ASSERT_EQ(mj.size(), 2u);
    ASSERT_EQ(mj[0].rows.size(), mse.rows.size());
    for (std::size_t i = 0; i < mse.rows.size(); ++i) {
      const auto& row = mj[0].rows[i];
      EXPECT_EQ(row[0], mse.rows[i][0]);
      for (int a = 1; a <= 6; ++a) EXPECT_NO_THROW(std::stod(row[a])) << row[0];
      // a run that fails on one plant fails on the other (quick mode's pid does, on both)
      const bool ok = row[8] == "ok";
      EXPECT_EQ(ok, mse.rows[i][7] == "ok") << row[0] << ": " << row[8];
      // RMSE ratio "min-max" of MuJoCo to closed-form: the two plants agree to within 25 %
      const double lo = std::stod(row[7].substr(0, row[7].find('-')));
      const double hi = std::stod(row[7].substr(row[7].find('-') + 1));
      if (ok) {
        EXPECT_GT(lo, 0.75) << row[0];
        EXPECT_LT(hi, 1.25) << row[0];
      }
    }
    EXPECT_EQ(mj[1].rows.size(), claims.rows.size());
    for (const auto& row : mj[1].rows)
      EXPECT_TRUE(
          std::regex_search(row[3], std::regex("reproduced|partly|not reproduced|not comparable")))
          << row[1];
    EXPECT_NE(test::slurp(dir.file("paper/plant.mjcf.xml")).find("<connect"), std::string::npos);
  }

  // every figure the report links exists and is a PNG
  const std::regex link("\\]\\(([a-z0-9_]+\\.png)\\)");
  int figures = 0;
  for (auto it = std::sregex_iterator(md.begin(), md.end(), link); it != std::sregex_iterator();
       ++it) {
    EXPECT_TRUE(is_png(dir.file("paper/" + (*it)[1].str()))) << (*it)[1];
    ++figures;
  }
  EXPECT_EQ(figures, 6 + 2 + 6 + 1);
  EXPECT_TRUE(std::filesystem::exists(dir.file("paper/scenario.yaml")));
  EXPECT_TRUE(std::filesystem::exists(dir.file("paper/design/history.csv")));
}

}  // namespace
}  // namespace ismc

namespace ismc {
namespace {

// The report's sections beyond the paper (issue 23 item 5): the true unmatched perturbation is 0
// on this matched plant while the estimate is not; the paper's gains track worse the slower the
// legs, and 20 Hz legs stop the run (docs/model.md#actuators); the designed hybrid's table is the
// committed controllers suite's medians; missing fronts folders are said to be missing.
TEST(Reproduce, QuickReportSaysWhatLiesBeyondThePaper) {
  test::TempDir dir;
  const auto r =
      test::run_cli("reproduce --quick --quiet --no-plots --fronts-suite " + dir.file("no-fronts") +
                    " --all-fronts " + dir.file("no-all") + " --out " + dir.file("paper"));
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string md = test::slurp(dir.file("paper/REPORT.md"));
  const auto t = tables(md);
  const auto& um = t.at("The true unmatched perturbation").at(0);
  ASSERT_EQ(um.rows.size(), 2u);
  for (const auto& row : um.rows) {
    EXPECT_GT(std::stod(row[2]), 0.0) << row[0];  // the estimate
    EXPECT_EQ(row[3], "0") << row[0];             // the true term
  }
  const auto& act = t.at("The paper's gains on lagging actuators").at(0);
  ASSERT_EQ(act.rows.size(), 5u);
  EXPECT_EQ(act.rows[0][0], "ideal");
  EXPECT_EQ(act.rows[0][1], "finished");
  for (std::size_t i = 1; i < 4; ++i) {
    EXPECT_EQ(act.rows[i][1], "finished") << act.rows[i][0];
    EXPECT_GT(std::stod(act.rows[i][2]), std::stod(act.rows[i - 1][2])) << act.rows[i][0];
  }
  EXPECT_EQ(act.rows[4][0], "20 Hz");
  EXPECT_EQ(act.rows[4][1].rfind("stopped: ", 0), 0u) << act.rows[4][1];
  const auto& hybrid = t.at("Both controllers designed, on one scale").at(0);
  ASSERT_EQ(hybrid.rows.size(), 6u);
  EXPECT_EQ(hybrid.rows[0][0], "task-ismc");
  EXPECT_EQ(hybrid.rows[0][1], "ga");
  EXPECT_EQ(hybrid.rows[0][3], "0.2094");  // results/suites/controllers/summary.md's GA median
  EXPECT_NE(md.find("(No committed fronts suite in `" + dir.file("no-fronts")), std::string::npos);
  EXPECT_NE(md.find("(No committed fronts of the four controllers in `" + dir.file("no-all")),
            std::string::npos);
}

// The (deviation, tv_tau) points of a front.csv.
std::vector<ObjectiveVector> front_points(const std::string& file) {
  std::istringstream in(test::slurp(file));
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> head =
      cells("|" + std::regex_replace(line, std::regex(","), "|") + "|");
  const auto col = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(head.begin(), head.end(), name) - head.begin());
  };
  const std::size_t dev = col("deviation"), tv = col("tv_tau");
  EXPECT_LT(tv, head.size()) << file;
  std::vector<ObjectiveVector> out;
  while (std::getline(in, line)) {
    const auto c = cells("|" + std::regex_replace(line, std::regex(","), "|") + "|");
    out.push_back({std::stod(c.at(dev)), std::stod(c.at(tv))});
  }
  return out;
}

// The four controllers' committed fronts (results/fronts/all-controllers, issue 24 item 5): the
// hypervolumes benchmarks/fronts/all_controllers.py (Python) wrote in summary.json are those
// ismc's own hypervolume (core/design/pareto.hpp) gives the front.csv files, per seed (the
// median) and pooled over the seeds, and the report's section shows them.
TEST(Reproduce, TheFourControllersFrontsSummaryIsTheHypervolumeOfItsFrontFiles) {
  const std::string dir = test::repo_file("results/fronts/all-controllers");
  const auto j = nlohmann::json::parse(test::slurp(dir + "/summary.json"));
  const ObjectiveVector ref = {j["reference"][0].get<double>(), j["reference"][1].get<double>()};
  const double box = ref[0] * ref[1];
  ASSERT_EQ(j["controllers"].size(), 4u);
  for (const auto& [controller, v] : j["controllers"].items()) {
    std::vector<ObjectiveVector> pooled;
    std::vector<double> per_seed;
    for (const auto& seed : j["seeds"]) {
      const auto pts = front_points(dir + "/" + controller + "/seed-" +
                                    std::to_string(seed.get<int>()) + "/front.csv");
      per_seed.push_back(hypervolume(pts, ref) / box);
      for (const auto& p : pts)
        if (p[0] < ref[0] && p[1] < ref[1]) pooled.push_back(p);
    }
    std::sort(per_seed.begin(), per_seed.end());
    const std::size_t n = per_seed.size();
    const double median = n % 2 ? per_seed[n / 2] : 0.5 * (per_seed[n / 2 - 1] + per_seed[n / 2]);
    EXPECT_NEAR(median, v["hypervolume_median"].get<double>(), 1e-12) << controller;
    EXPECT_NEAR(hypervolume(pooled, ref) / box, v["pooled_hypervolume"].get<double>(), 1e-12)
        << controller;
    EXPECT_EQ(static_cast<int>(non_dominated(pooled).size()), v["pooled_points"].get<int>())
        << controller;
  }
  test::TempDir tmp;
  const auto r = test::run_cli("reproduce --quick --quiet --no-plots --out " + tmp.file("paper"));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto t = tables(test::slurp(tmp.file("paper/REPORT.md")));
  const auto& four = t.at("Four controllers, front against front").at(0);
  ASSERT_EQ(four.rows.size(), 4u);
  for (const auto& row : four.rows)
    EXPECT_EQ(row[1],
              format_number(j["controllers"][row[0]]["hypervolume_median"].get<double>(), 4))
        << row[0];
}

}  // namespace
}  // namespace ismc
