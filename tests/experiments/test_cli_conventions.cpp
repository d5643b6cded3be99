// Smaller command-line conventions (issue 15, item 6): --help shows defaults, `bench micro` with
// one repetition reports its value.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "tests/cli_support.hpp"

namespace ismc {
namespace {

TEST(CliConventions, HelpShowsTheDefaults) {
  const auto r = test::run_cli("bench scaling --help");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("--scenario TEXT=experiments/scenarios/paper.yaml"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("--max-threads INT:POSITIVE=2"), std::string::npos) << r.out;
  const auto d = test::run_cli("design --help");
  EXPECT_NE(d.out.find("--budget INT=420"), std::string::npos) << d.out;
}

TEST(CliConventions, MicroBenchmarkWithOneRepetitionReportsItsValue) {
  if (!std::filesystem::exists(std::filesystem::path(std::getenv("ISMC_BIN")).parent_path() /
                               "../benchmarks/bench_model"))
    GTEST_SKIP() << "built without the Google Benchmark binaries (ISMC_BUILD_BENCHMARKS=OFF)";
  test::TempDir dir;
  const auto r = test::run_cli("bench micro --repetitions 1 --filter BM_InverseKinematics --out " +
                               dir.file("m"));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(test::slurp(dir.file("m/micro.json")));
  ASSERT_EQ(j.size(), 1u) << j.dump();
  EXPECT_EQ(j[0]["name"], "BM_InverseKinematics");
  EXPECT_GT(j[0]["median_real_time"].get<double>(), 0.0);
  EXPECT_EQ(j[0]["repetitions"], 1);
}

}  // namespace
}  // namespace ismc
