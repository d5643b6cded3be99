// `ismc export SUITE_DIR` (issue 26 acceptance 3): one CSV row per run of a committed suite, with
// the columns a user reads in pandas, and values that agree with the run files read another way.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <sstream>

#include "tests/cli_support.hpp"

namespace ismc {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> c;
  std::istringstream r(line);
  for (std::string x; std::getline(r, x, ',');) c.push_back(x);
  return c;
}

TEST(Export, ACommittedSuiteGivesOneRowPerRunWithEveryColumn) {
  const std::string suite = test::repo_file("results/suites/interior");
  long runs = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(suite + "/runs"))
    runs += e.path().filename() == "result.json";
  ASSERT_GT(runs, 400);
  const auto r = test::run_cli("export " + suite);
  ASSERT_EQ(r.code, 0) << r.err;
  std::istringstream in(r.out);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> head = split(line);
  std::map<std::string, std::size_t> col;
  for (std::size_t i = 0; i < head.size(); ++i) col[head[i]] = i;
  for (const char* c :
       {"problem", "designer", "seed", "fitness", "deviation", "chattering", "rmse_x", "unmatched",
        "evaluations", "distinct_points", "termination", "on_bounds", "wall_time_s", "K_1", "K_6"})
    EXPECT_TRUE(col.count(c)) << c << " in " << line;
  long rows = 0;
  bool found = false;
  while (std::getline(in, line)) {
    const auto c = split(line);
    ASSERT_EQ(c.size(), head.size()) << line;
    ++rows;
    if (c[col["problem"]] == "tracking-chattering" && c[col["designer"]] == "ga" &&
        c[col["seed"]] == "1") {
      found = true;
      // the run's result.json: fitness 0.2590141592849381, 420 evaluations, generation limit;
      // its history.csv has 90 distinct K vectors among its 420 rows (counted with Python's
      // csv module); K_1 of the best design 23802.230558266503; no variable on a bound
      EXPECT_DOUBLE_EQ(std::stod(c[col["fitness"]]), 0.2590141592849381);
      EXPECT_EQ(c[col["evaluations"]], "420");
      EXPECT_EQ(c[col["distinct_points"]], "90");
      EXPECT_EQ(c[col["termination"]], "max_generations");
      EXPECT_EQ(c[col["on_bounds"]], "0");
      EXPECT_DOUBLE_EQ(std::stod(c[col["K_1"]]), 23802.230558266503);
    }
  }
  EXPECT_EQ(rows, runs);
  EXPECT_TRUE(found);
}

TEST(Export, AFolderWithoutRunsIsRefusedWithExit2) {
  test::TempDir dir;
  const auto r = test::run_cli("export " + dir.file(""));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("has no runs/ folder"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("SUITE_DIR"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace ismc
