// Pictures where a user would rather look (issue 26 item 4): `--plot` on simulate, design and
// landscape, and `ismc plot DIR` on any of their folders or a suite's, write the figures
// docs/outputs.md#figures lists as PNG files; a folder that holds none of ismc's outputs is
// refused with exit 2 naming it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/cli_support.hpp"

namespace ismc {
namespace {

// A PNG file: its 8-byte signature, and more than a blank canvas's few hundred bytes.
void expect_png(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  ASSERT_TRUE(in) << path << " was not written";
  char head[8] = {};
  in.read(head, 8);
  EXPECT_EQ(std::string(head, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << path;
  EXPECT_GT(std::filesystem::file_size(path), 5000u) << path;
}

TEST(Plots, SimulateDesignAndLandscapeDrawTheirFiguresWithPlot) {
  test::TempDir dir;
  const auto sim = test::run_cli(
      "simulate --quiet --plot --scenario experiments/scenarios/quick.yaml --duration 0.1 --out " +
      dir.file("sim"));
  ASSERT_EQ(sim.code, 0) << sim.err;
  for (const char* f : {"tracking_error.png", "sliding.png", "switching.png"})
    expect_png(dir.file(std::string("sim/") + f));

  const auto d = test::run_cli(
      "design --quiet --plot --scenario experiments/scenarios/first-design.yaml --designer random "
      "--budget 8 --out " +
      dir.file("d"));
  ASSERT_EQ(d.code, 0) << d.err;
  expect_png(dir.file("d/convergence.png"));

  const auto l = test::run_cli("landscape --quiet --plot --design " + dir.file("d") +
                               " --set trajectory.duration=0.05 --points 3 --map 2 --rows K "
                               "--columns K --out " +
                               dir.file("l"));
  ASSERT_EQ(l.code, 0) << l.err;
  for (const char* f : {"slices_fitness.png", "slices_deviation.png", "slices_chattering.png"})
    expect_png(dir.file(std::string("l/") + f));
}

TEST(Plots, PlotDrawsASuiteFolderAndRefusesAFolderWithoutOutputs) {
  test::TempDir dir;
  const std::string suite =
      dir.write("suite.yaml",
                "name: p\nbudget: 8\nseeds: [1, 2]\nthreads: 1\n"
                "designers: [random]\nproblems:\n  - {name: first, scenario: " +
                    test::repo_file("experiments/scenarios/first-design.yaml") + "}\n");
  ASSERT_EQ(
      test::run_cli("bench suite --quiet --no-plots --suite " + suite + " --out " + dir.file("s"))
          .code,
      0);
  ASSERT_FALSE(std::filesystem::exists(dir.file("s/convergence_first.png")));
  const auto p = test::run_cli("plot " + dir.file("s"));
  ASSERT_EQ(p.code, 0) << p.err;
  expect_png(dir.file("s/convergence_first.png"));
  expect_png(dir.file("s/ecdf_first.png"));
  EXPECT_NE(p.out.find("convergence_first.png"), std::string::npos) << p.out;

  std::filesystem::create_directory(dir.file("empty"));
  const auto empty = test::run_cli("plot " + dir.file("empty"));
  EXPECT_EQ(empty.code, 2) << empty.err;
  EXPECT_NE(empty.err.find("DIR has value '" + dir.file("empty") +
                           "': it holds none of their files; allowed: a folder of `ismc "
                           "simulate`"),
            std::string::npos)
      << empty.err;
  const auto missing = test::run_cli("plot " + dir.file("nothing"));
  EXPECT_EQ(missing.code, 2) << missing.err;
  EXPECT_NE(missing.err.find("no such folder"), std::string::npos) << missing.err;
}

}  // namespace
}  // namespace ismc
