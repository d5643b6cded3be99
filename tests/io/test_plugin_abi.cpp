// A designer plugin carries the plugin ABI it was built against: a plugin of this ismc's ABI is
// loaded and runs; one built for another ABI, or one without an ABI, is refused at load with
// exit 2 naming both versions, before its entry point runs and before anything is written.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/design/plugin_abi.hpp"
#include "tests/cli_support.hpp"

namespace ismc {
namespace {

const std::string kSame = ISMC_TEST_PLUGIN_SAME_ABI;
const std::string kOther = ISMC_TEST_PLUGIN_OTHER_ABI;
const std::string kNone = ISMC_TEST_PLUGIN_NO_ABI;

std::string design_args(const std::string& plugin, const std::string& out) {
  return "design --plugin " + plugin +
         " --designer abi-probe --scenario experiments/scenarios/quick.yaml --budget 1 --quiet "
         "--out " +
         out;
}

TEST(PluginAbi, APluginOfThisAbiIsListedAndRuns) {
  const auto list = test::run_cli("designers --plugin " + kSame);
  EXPECT_EQ(list.code, 0) << list.err;
  EXPECT_NE(list.out.find("abi-probe"), std::string::npos) << list.out;
  test::TempDir dir;
  const auto r = test::run_cli(design_args(kSame, dir.file("out")));
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir.file("out/result.json")));
}

TEST(PluginAbi, APluginBuiltForAnotherAbiIsRefusedNamingBothVersions) {
  const std::string theirs = "plugin ABI " + std::to_string(kPluginAbi + 1);
  const std::string ours = "plugin ABI " + std::to_string(kPluginAbi);
  for (const bool design : {false, true}) {
    test::TempDir dir;
    const std::string args =
        design ? design_args(kOther, dir.file("out")) : "designers --plugin " + kOther;
    const auto r = test::run_cli(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(kOther), std::string::npos) << r.err;  // the plugin
    EXPECT_NE(r.err.find(theirs), std::string::npos) << r.err;  // the ABI it was built for
    EXPECT_NE(r.err.find("(ismc 99.0.0)"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(ours + ";"), std::string::npos) << r.err;  // this program's
    EXPECT_NE(r.err.find("allowed: a plugin rebuilt against this ismc"), std::string::npos)
        << r.err;
    EXPECT_EQ(r.out.find("abi-probe"), std::string::npos) << r.out;  // its entry never ran
    EXPECT_FALSE(std::filesystem::exists(dir.file("out")));
  }
}

TEST(PluginAbi, APluginWithoutAnAbiIsRefused) {
  const auto r = test::run_cli("designers --plugin " + kNone);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("carries no plugin ABI version"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("has plugin ABI " + std::to_string(kPluginAbi)), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("abi-probe"), std::string::npos) << r.out;
}

// Issue 26 item 5: a design folder records its plugins (plugins.json), so `design --resume` and
// `simulate --design` on it need no --plugin; without the record the designer is unknown, and
// the message says how to load a plugin.
TEST(PluginRecord, ADesignFolderRecordsItsPluginsSoResumeAndSimulateNeedNoFlag) {
  test::TempDir dir;
  const std::string out = dir.file("out");
  ASSERT_EQ(test::run_cli(design_args(kSame, out)).code, 0);
  const std::string record = test::slurp(out + "/plugins.json");
  EXPECT_NE(record.find(std::filesystem::canonical(kSame).string()), std::string::npos) << record;
  const auto resumed = test::run_cli("design --resume " + out);
  EXPECT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("is finished"), std::string::npos) << resumed.err;
  const auto sim = test::run_cli("simulate --quiet --design " + out + " --duration 0.05 --out " +
                                 dir.file("sim"));
  EXPECT_EQ(sim.code, 0) << sim.err;
  std::filesystem::remove(out + "/plugins.json");
  const auto without = test::run_cli("design --resume " + out);
  EXPECT_EQ(without.code, 2) << without.err;
  EXPECT_NE(without.err.find("design.abi-probe"), std::string::npos) << without.err;
  EXPECT_NE(without.err.find("load its library with --plugin FILE"), std::string::npos)
      << without.err;
  // a plugin's designer named without its plugin: the message says how to load one
  const auto unknown = test::run_cli(
      "design --designer abi-probe --scenario experiments/scenarios/quick.yaml --budget 1 --out " +
      dir.file("other"));
  EXPECT_EQ(unknown.code, 2) << unknown.err;
  EXPECT_NE(unknown.err.find("unknown designer 'abi-probe'"), std::string::npos) << unknown.err;
  EXPECT_NE(unknown.err.find("load its library with --plugin FILE"), std::string::npos)
      << unknown.err;
}

// A suite file given without a folder part (`--suite suite.yaml`) naming `plugins: [lib.so]`
// beside it: the plugin is that file (dlopen would look a bare name up on its search path).
TEST(PluginRecord, ASuitePluginWithoutAFolderPartIsTheFileBesideTheSuite) {
  test::TempDir dir;
  std::filesystem::copy_file(kSame, dir.file("libprobe.so"));
  dir.write("suite.yaml",
            "name: plugin-here\nbudget: 1\nseeds: [1]\nthreads: 1\n"
            "plugins: [libprobe.so]\ndesigners: [abi-probe]\nproblems:\n"
            "  - {name: quick, scenario: " +
                test::repo_file("experiments/scenarios/quick.yaml") + "}\n");
  const char* bin = std::getenv("ISMC_BIN");
  ASSERT_NE(bin, nullptr);
  const std::string cmd = "cd " + dir.path.string() + " && " + bin +
                          " bench suite --quiet --no-plots --suite suite.yaml --out out 2>" +
                          dir.file("err");
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << test::slurp(dir.file("err"));
  EXPECT_TRUE(std::filesystem::exists(dir.file("out/runs/quick/abi-probe/seed-1/result.json")));
  EXPECT_NE(test::slurp(dir.file("out/runs/quick/abi-probe/seed-1/plugins.json"))
                .find(dir.file("libprobe.so")),
            std::string::npos);
}

}  // namespace
}  // namespace ismc
