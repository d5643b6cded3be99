// One typed configuration (issue: typed end to end). Every scenario and suite file of the
// repository loads into types with every section validated, the resolved scenario written from
// the types reads back to itself, and every committed design run's scenario.yaml, loaded into
// types and written back, gives the fingerprint its fingerprint.json recorded: the resolved file
// is written from the types exactly as it was written from the YAML before.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "benchmarks/harness/suite.hpp"
#include "core/design/design_section.hpp"
#include "core/design/designer_registry.hpp"
#include "core/design/fitness.hpp"
#include "core/io/run_folder.hpp"
#include "core/io/scenario.hpp"
#include "core/util/errors.hpp"
#include "core/util/schema.hpp"
#include "core/util/text_file.hpp"

namespace ismc {
namespace {
namespace fs = std::filesystem;

std::vector<std::string> files_under(const std::string& dir, const std::string& name_or_ext) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file() &&
        (e.path().filename() == name_or_ext || e.path().extension() == name_or_ext))
      out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

// Written from the types, read back, written again: the same text and the same fingerprint.
void expect_fixed_point(const Scenario& s, const std::string& what) {
  const std::string once = to_yaml(resolved_yaml(s));
  const Scenario back = parse_scenario(YAML::Load(once), what);
  EXPECT_EQ(to_yaml(resolved_yaml(back)), once) << what;
  const DesignRequest req = design_request_of(s.design);
  EXPECT_EQ(design_fingerprint(back, req).values, design_fingerprint(s, req).values) << what;
}

TEST(TypedConfiguration, EveryScenarioFileLoadsAndItsResolvedFormReadsBackToItself) {
  const auto files = files_under("experiments/scenarios", ".yaml");
  ASSERT_GE(files.size(), 4u);
  for (const auto& f : files) expect_fixed_point(load_scenario(f), f);
}

TEST(TypedConfiguration, EverySuiteFileLoadsWithEveryProblemValidatedAtLoad) {
  int problems = 0;
  for (const auto& f : files_under("benchmarks/suites", ".yaml")) {
    if (f.find("/python/") != std::string::npos) continue;  // needs the Python designers
    const bench::SuiteSpec spec = bench::load_suite(f);
    for (const auto& p : spec.problems) {
      expect_fixed_point(load_scenario(p.scenario_file, p.sets), f + " problem " + p.name);
      ++problems;
    }
  }
  EXPECT_GE(problems, 10);
}

// A design section is parsed with every designer family's options when it is loaded, so a bad
// option of a family that is not the one run is refused by load_scenario itself.
TEST(TypedConfiguration, LoadingRefusesABadOptionOfAFamilyThatIsNotRun) {
  try {
    load_scenario("experiments/scenarios/quick.yaml", {"design.nlopt.xtol_rel=-1"});
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("design.nlopt.xtol_rel"), std::string::npos) << e.what();
  }
}

// A family's options are checked against its schema at load; what depends on the sub-algorithm
// waits until that designer is built: a pagmo_mo population that suits moead but not nsga2 (a
// multiple of 4) loads, and building nsga2 with it is refused.
TEST(TypedConfiguration, AFamilysSubAlgorithmChecksWaitForTheDesignerThatIsBuilt) {
  bool built = false;
  for (const auto& d : DesignerRegistry::instance().list()) built = built || d.name == "pagmo_mo";
  if (!built) GTEST_SKIP() << "pagmo_mo: this build has no pagmo";
  const Scenario s =
      load_scenario("experiments/scenarios/quick.yaml", {"design.pagmo_mo.population=15"});
  try {
    make_designer(s.design, "pagmo_mo:nsga2", s.source);
    FAIL() << "nsga2 accepted a population of 15";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("population"), std::string::npos) << e.what();
  }
}

// The evaluator version a fingerprint.json records ("1" if it predates the key).
std::string recorded_evaluator_version(const std::string& file) {
  const auto j = nlohmann::json::parse(read_text_file(file));
  const auto& v = j.at("values");
  return v.contains(kEvaluatorVersionKey) ? v.at(kEvaluatorVersionKey).get<std::string>() : "1";
}

// Every committed design run: its scenario.yaml, typed and written back, is the run its
// fingerprint.json records (so a resume over the committed suites is accepted as the same run).
TEST(TypedConfiguration, EveryCommittedRunReadsBackToTheFingerprintItRecorded) {
  int runs = 0, older = 0;
  for (const auto& fp : files_under("results", "fingerprint.json")) {
    const std::string dir = fs::path(fp).parent_path().string();
    // compact suites keep no scenario.yaml; the Python suite's runs name designers that only a
    // Python process registers (tests/python covers them)
    if (!fs::exists(dir + "/scenario.yaml") || dir.find("suites/python/") != std::string::npos)
      continue;
    Scenario s;
    try {
      s = load_scenario(dir + "/scenario.yaml");
    } catch (const InputError& e) {
      ADD_FAILURE() << dir << ": " << e.what();
      continue;
    }
    Fingerprint now = design_fingerprint(s, design_request_of(s.design));
    // a run of an older evaluator (the suites re-evaluated, not re-run, at a re-baselining:
    // results/suites/README.md) is refused naming both versions, and is otherwise the same run
    const std::string recorded = recorded_evaluator_version(fp);
    if (recorded != std::to_string(kEvaluatorVersion)) {
      EXPECT_EQ(run_folder_conflict(dir, now).rfind("its runs were scored by evaluator version " +
                                                        recorded + ", this ismc's is " +
                                                        std::to_string(kEvaluatorVersion),
                                                    0),
                0u)
          << dir;
      now.values[kEvaluatorVersionKey] = recorded;
      ++older;
    }
    EXPECT_EQ(run_folder_conflict(dir, now), "") << dir;
    ++runs;
  }
  EXPECT_GE(runs, 100);  // 139 when this test was written
  RecordProperty("runs_of_an_older_evaluator", older);
}

}  // namespace
}  // namespace ismc
