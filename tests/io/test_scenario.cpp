// Scenario files (docs/scenarios.md#bad-input): the shipped scenarios load, bad input is refused
// with exit code 2 and a message naming the file, the key, the value and what is allowed (through
// the `ismc` CLI and through load_scenario), --set overrides work, the resolved YAML round-trips,
// and `ismc dynamics` prints the documented JSON.
//
// CLI tests run $ISMC_BIN (set by CTest); tests run with the repository root as working directory.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/wait.h>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "core/io/scenario.hpp"
#include "core/model/stewart_model.hpp"
#include "core/sim/plant_engine.hpp"
#include "core/util/errors.hpp"
#include "tests/cli_support.hpp"
#include "tests/message_checks.hpp"

namespace ismc {
namespace {

namespace fs = std::filesystem;

using test::CliResult;
using test::slurp;
using test::TempDir;

// Runs `$ISMC_BIN <args>` and captures exit code, stdout and stderr.
test::CliResult run_ismc(const std::string& args) {
  const char* bin = std::getenv("ISMC_BIN");
  if (!bin || !*bin) {
    ADD_FAILURE() << "ISMC_BIN is not set (run the tests through ctest)";
    return {};
  }
  return test::run_cli(args);
}

const char* kHomeArgs = "dynamics --pose 0 0 1.5 0 0 0";

std::string repo_file(const std::string& rel) {
  EXPECT_TRUE(fs::exists(rel)) << rel << " not found; tests must run from the repository root (cwd "
                               << fs::current_path() << ")";
  return rel;
}

// ---------------------------------------------------------------- bad input cases

struct BadCase {
  const char* name;
  const char* yaml;
  const char* key;                   // full dotted key the message must name
  std::vector<std::string> values;   // the message must contain one of these as a token
  std::vector<std::string> allowed;  // the message must contain all of these
};

const BadCase kBadCases[] = {
    {"UnknownKey",
     "model:\n  platfrom: 40\n",
     "model.platfrom",
     {"40"},
     {"allowed", "platform", "platform_radius"}},
    {"WrongType",
     "model:\n  platform: {mass: \"heavy\"}\n",
     "model.platform.mass",
     {"heavy"},
     {"allowed", "number"}},
    {"NegativeMass",
     "model:\n  lower_leg: {mass: -4}\n",
     "model.lower_leg.mass",
     {"-4"},
     {"allowed", "> 0"}},
    {"UnknownPlantEngine",
     "plant: {engine: bullet}\n",
     "plant.engine",
     {"bullet"},
     {"allowed", "closed-form", "mujoco"}},
    {"ZeroStep", "simulation: {step: 0}\n", "simulation.step", {"0"}, {"allowed", "(0, 0.1"}},
    {"NegativeStep",
     "simulation: {step: -1e-4}\n",
     "simulation.step",
     {"-1e-4", "-0.0001"},
     {"allowed", "(0, 0.1"}},
    {"NaNMass",
     "model:\n  platform: {mass: .nan}\n",
     "model.platform.mass",
     {".nan", "nan", "NaN"},
     {"allowed", "> 0"}},
    // h0 = 0 puts the platform in the base plane: refused, naming trajectory.h0
    {"StartPoseAtH0Zero",
     "trajectory: {h0: 0}\n",
     "trajectory.h0",
     {"0"},
     {"allowed", "start pose"}},
    // z(0) = h0 + 0.02 sin(pi/24) = 0 exactly: every leg horizontal, J_X singular
    {"SingularStartPose",
     "trajectory: {h0: -0.0026105238444010313}\n",
     "trajectory.h0",
     {"-0.0026105238444010313", "-0.0026105238444", "-0.00261052384440103"},
     {"allowed", "cond(J_X)", "simulation.max_jacobian_condition"}},
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

void expect_names_everything(const std::string& msg, const std::string& file, const BadCase& c) {
  test::expect_names_file_key_value_allowed(msg, file, c.key, c.values, c.allowed);
}

class BadInputCli : public ::testing::TestWithParam<BadCase> {};
class BadInputLibrary : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadInputCli, ExitCode2AndMessageNamesFileKeyValueAllowed) {
  const BadCase& c = GetParam();
  TempDir dir;
  const std::string path = dir.write(std::string(c.name) + ".yaml", c.yaml);
  const CliResult r = run_ismc(std::string(kHomeArgs) + " --scenario '" + path + "'");
  EXPECT_EQ(r.code, 2) << "stderr:\n" << r.err;
  EXPECT_TRUE(r.out.empty()) << "nothing may be printed on stdout for bad input:\n" << r.out;
  expect_names_everything(r.err, path, c);
}

TEST_P(BadInputLibrary, LoadScenarioThrowsInputErrorNamingFileKeyValueAllowed) {
  const BadCase& c = GetParam();
  TempDir dir;
  const std::string path = dir.write(std::string(c.name) + ".yaml", c.yaml);
  try {
    (void)load_scenario(path);
    ADD_FAILURE() << "load_scenario accepted:\n" << c.yaml;
  } catch (const InputError& e) {
    expect_names_everything(e.what(), path, c);
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected ismc::InputError, got another exception: " << e.what();
  }
}

std::string case_name(const ::testing::TestParamInfo<BadCase>& info) { return info.param.name; }

INSTANTIATE_TEST_SUITE_P(Scenario, BadInputCli, ::testing::ValuesIn(kBadCases), case_name);
INSTANTIATE_TEST_SUITE_P(Scenario, BadInputLibrary, ::testing::ValuesIn(kBadCases), case_name);

// A build without an optional plant engine: asking for it names the Debian package and the CMake
// option (the registry of such a build, as plants/unavailable.cpp fills it).
TEST(Scenario, PlantEngineNotBuiltNamesPackageAndOption) {
  PlantEngineRegistry r;
  r.add_unavailable("mujoco", {"libmujoco-dev", "ISMC_WITH_MUJOCO"});
  try {
    r.require("mujoco", "s.yaml: key 'plant.engine'");
    ADD_FAILURE() << "an engine that was not built was accepted";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    for (const char* part :
         {"s.yaml", "plant.engine", "'mujoco'", "libmujoco-dev", "-DISMC_WITH_MUJOCO=ON"})
      EXPECT_NE(msg.find(part), std::string::npos) << part << " missing from: " << msg;
  }
  EXPECT_NO_THROW(PlantEngineRegistry::instance().require("closed-form", "s.yaml"));
}

// plant.engine is written only when not the default: closed-form outputs are as before the key
TEST(Scenario, PlantEngineResolvedOnlyWhenNotTheDefaultAndReadsBack) {
  const YAML::Node closed_form = resolved_yaml(default_scenario());
  EXPECT_FALSE(closed_form["plant"]);
  EXPECT_EQ(parse_scenario(YAML::Clone(closed_form), "resolved").plant.engine, "closed-form");
  if (!PlantEngineRegistry::instance().built("mujoco")) return;
  const YAML::Node mujoco = resolved_yaml(default_scenario({"plant.engine=mujoco"}));
  EXPECT_EQ(mujoco["plant"]["engine"].as<std::string>(), "mujoco");
  EXPECT_EQ(parse_scenario(YAML::Clone(mujoco), "resolved").plant.engine, "mujoco");
}

TEST(Scenario, StartPoseConditionAtH0ZeroIsPrinted) {
  // which check refuses h0 = 0 (singularity or leg length) is visible in the test log
  Scenario s = default_scenario();
  s.trajectory.h0 = 0.0;
  const StewartModel model(s.model);
  PoseKinematics k;
  model.kinematics(PaperTrajectory(s.trajectory).at(0.0).X, k);
  Eigen::JacobiSVD<Mat6> svd(k.JX);
  const double cond = svd.singularValues()[0] / svd.singularValues()[5];
  std::cout << "[ h0=0 ] cond(J_X) at the start pose = " << cond << ", legs " << k.q.transpose()
            << " m\n";
  EXPECT_LT(k.q.maxCoeff(), s.simulation.leg_length_min);  // so the pose must be refused
}

// ---------------------------------------------------------------- shipped scenarios

TEST(Scenario, ShippedScenariosLoadInLibrary) {
  const Scenario paper = load_scenario(repo_file("experiments/scenarios/paper.yaml"));
  EXPECT_EQ(paper.name, "paper");
  EXPECT_EQ(paper.source, "experiments/scenarios/paper.yaml");
  EXPECT_DOUBLE_EQ(paper.model.platform_mass, 32.0);
  EXPECT_DOUBLE_EQ(paper.perturbation.friction.viscous, 20.0);
  EXPECT_DOUBLE_EQ(paper.simulation.step, 1e-4);
  EXPECT_DOUBLE_EQ(paper.trajectory.duration, 10.0);
  const Scenario quick = load_scenario(repo_file("experiments/scenarios/quick.yaml"));
  EXPECT_EQ(quick.name, "quick");
  EXPECT_DOUBLE_EQ(quick.trajectory.duration, 1.0);
  EXPECT_DOUBLE_EQ(quick.simulation.step, 1e-3);
  EXPECT_EQ(quick.simulation.log_every, 1);
}

TEST(Scenario, ShippedScenariosLoadInCli) {
  for (const char* f : {"experiments/scenarios/paper.yaml", "experiments/scenarios/quick.yaml"}) {
    const CliResult r = run_ismc(std::string(kHomeArgs) + " --scenario " + repo_file(f));
    EXPECT_EQ(r.code, 0) << f << ": " << r.err;
    const auto j = nlohmann::json::parse(r.out, nullptr, false);
    ASSERT_FALSE(j.is_discarded()) << "not JSON:\n" << r.out;
    EXPECT_EQ(j.value("scenario", std::string()), f);
  }
}

// ---------------------------------------------------------------- --set and resolved YAML

std::vector<double> forces(const CliResult& r) {
  const auto j = nlohmann::json::parse(r.out, nullptr, false);
  if (j.is_discarded() || !j.contains("leg_forces")) {
    ADD_FAILURE() << "no leg_forces in output:\n" << r.out << "\nstderr:\n" << r.err;
    return {};
  }
  return j["leg_forces"].get<std::vector<double>>();
}

TEST(Scenario, SetOverrideChangesStaticLegForces) {
  const std::string paper = repo_file("experiments/scenarios/paper.yaml");
  const CliResult base = run_ismc(std::string(kHomeArgs) + " --scenario " + paper);
  const CliResult heavy =
      run_ismc(std::string(kHomeArgs) + " --scenario " + paper + " --set model.platform.mass=40");
  ASSERT_EQ(base.code, 0) << base.err;
  ASSERT_EQ(heavy.code, 0) << heavy.err;
  const auto f0 = forces(base), f1 = forces(heavy);
  ASSERT_EQ(f0.size(), 6u);
  ASSERT_EQ(f1.size(), 6u);
  // same model built in the library with mass 40
  ModelParams P;
  P.platform_mass = 40.0;
  const StewartModel model(P);
  PoseKinematics k;
  model.kinematics((Vec6() << 0, 0, 1.5, 0, 0, 0).finished(), k);
  const Vec6 expected = model.inverse_dynamics(k, Vec6::Zero(), Vec6::Zero());
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(f0[i], 93.138, 1e-3);
    EXPECT_NEAR(f1[i], expected[i], 1e-9);
    EXPECT_GT(f1[i], f0[i] + 10.0);
  }
  // massless legs: static force scales with the platform mass, 53.666 N * 40/32
  const CliResult ml =
      run_ismc(std::string(kHomeArgs) + " --massless-legs --set model.platform.mass=40");
  ASSERT_EQ(ml.code, 0) << ml.err;
  for (double f : forces(ml)) EXPECT_NEAR(f, 53.666 * 40.0 / 32.0, 2e-3);
  // the library applies the same override
  EXPECT_DOUBLE_EQ(load_scenario(paper, {"model.platform.mass=40"}).model.platform_mass, 40.0);
  // a bad --set value is refused like a bad file value, and blamed on the flag that brought it
  const CliResult bad = run_ismc(std::string(kHomeArgs) + " --set model.platform.mass=-1");
  EXPECT_EQ(bad.code, 2);
  test::expect_names_file_key_value_allowed(bad.err, "--set 'model.platform.mass=-1'",
                                            "model.platform.mass", {"-1"}, {"a number > 0"});
  EXPECT_EQ(bad.err.find("<defaults>"), std::string::npos) << bad.err;
}

void expect_same(const Scenario& a, const Scenario& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.controller, b.controller);
  const ModelParams &m = a.model, &n = b.model;
  EXPECT_EQ(m.base_radius, n.base_radius);
  EXPECT_EQ(m.platform_radius, n.platform_radius);
  EXPECT_EQ(m.base_angles_deg, n.base_angles_deg);
  EXPECT_EQ(m.platform_angles_deg, n.platform_angles_deg);
  EXPECT_EQ(m.platform_mass, n.platform_mass);
  EXPECT_EQ(m.platform_inertia, n.platform_inertia);
  for (auto [x, y] :
       {std::pair{&m.lower_leg, &n.lower_leg}, std::pair{&m.upper_leg, &n.upper_leg}}) {
    EXPECT_EQ(x->mass, y->mass);
    EXPECT_EQ(x->com_offset, y->com_offset);
    EXPECT_EQ(x->inertia_transverse, y->inertia_transverse);
    EXPECT_EQ(x->inertia_axial, y->inertia_axial);
  }
  EXPECT_EQ(m.massless_legs, n.massless_legs);
  EXPECT_EQ(m.gravity, n.gravity);
  EXPECT_EQ(m.friction.viscous, n.friction.viscous);
  EXPECT_EQ(m.friction.coulomb, n.friction.coulomb);
  EXPECT_EQ(m.friction.coulomb_velocity, n.friction.coulomb_velocity);
  EXPECT_EQ(a.perturbation.platform_mass_factor, b.perturbation.platform_mass_factor);
  EXPECT_EQ(a.perturbation.platform_inertia_factor, b.perturbation.platform_inertia_factor);
  EXPECT_EQ(a.perturbation.leg_mass_factor, b.perturbation.leg_mass_factor);
  EXPECT_EQ(a.perturbation.friction.viscous, b.perturbation.friction.viscous);
  EXPECT_EQ(a.perturbation.friction.coulomb, b.perturbation.friction.coulomb);
  EXPECT_EQ(a.perturbation.friction.coulomb_velocity, b.perturbation.friction.coulomb_velocity);
  EXPECT_EQ(a.trajectory.h0, b.trajectory.h0);
  EXPECT_EQ(a.trajectory.gamma0, b.trajectory.gamma0);
  EXPECT_EQ(a.trajectory.duration, b.trajectory.duration);
  EXPECT_EQ(a.simulation.step, b.simulation.step);
  EXPECT_EQ(a.simulation.control_every, b.simulation.control_every);
  EXPECT_EQ(a.simulation.leg_length_min, b.simulation.leg_length_min);
  EXPECT_EQ(a.simulation.leg_length_max, b.simulation.leg_length_max);
  EXPECT_EQ(a.simulation.max_jacobian_condition, b.simulation.max_jacobian_condition);
  EXPECT_EQ(a.simulation.log_every, b.simulation.log_every);
  EXPECT_EQ(a.measurement.exact, b.measurement.exact);
  EXPECT_EQ(a.measurement.length_quantization, b.measurement.length_quantization);
  EXPECT_EQ(a.measurement.length_noise, b.measurement.length_noise);
  EXPECT_EQ(a.measurement.rate_noise, b.measurement.rate_noise);
  EXPECT_EQ(a.measurement.seed, b.measurement.seed);
  EXPECT_EQ(a.measurement.fk_iterations, b.measurement.fk_iterations);
  EXPECT_EQ(a.measurement.fk_tolerance, b.measurement.fk_tolerance);
  EXPECT_EQ(a.measurement.fk_failure_residual, b.measurement.fk_failure_residual);
  EXPECT_EQ(a.fk.max_iterations, b.fk.max_iterations);
  EXPECT_EQ(a.fk.tolerance, b.fk.tolerance);
  // every field the schema knows, including the plugin sections (controllers, fitness, design),
  // which the resolved YAML writes with their defaults filled in (so their raw nodes may differ:
  // the user's {} against the explicit defaults). Compared as text with 17 digits, after one
  // load/emit cycle so that only the values count, not block/flow style.
  auto text = [](const Scenario& s) { return to_yaml(YAML::Load(to_yaml(resolved_yaml(s)))); };
  EXPECT_EQ(text(a), text(b));
}

TEST(Scenario, ResolvedYamlRoundTripsExactly) {
  // non-default values that need all 17 digits to survive
  const std::vector<std::string> sets = {
      "name=roundtrip",
      "model.platform.mass=40.123456789012345",
      "model.platform.inertia=[2.1, 2.2000000000000002, 4.3]",
      "model.lower_leg.com_offset=0.16666666666666666",
      "model.upper_leg.inertia_transverse=0.7000000000000001",
      "model.massless_legs=true",
      "model.friction.viscous=3.3",
      "perturbation.leg_mass_factor=1.0999999999999999",
      "trajectory.gamma0=0.3333333333333333",
      "trajectory.h0=1.55",
      "simulation.step=2.5e-5",
      "simulation.control_every=4",
      "measurement.exact=true",
      "measurement.seed=123456789012",
      "forward_kinematics.max_iterations=7",
  };
  const Scenario s = load_scenario(repo_file("experiments/scenarios/paper.yaml"), sets);
  ASSERT_EQ(s.model.platform_mass, 40.123456789012345);  // the overrides took effect
  ASSERT_EQ(s.trajectory.gamma0, 0.3333333333333333);
  ASSERT_EQ(s.measurement.seed, 123456789012u);
  ASSERT_TRUE(s.model.massless_legs);

  // in memory
  const Scenario s2 = parse_scenario(resolved_yaml(s), "<resolved>");
  expect_same(s, s2);
  // through text on disk
  TempDir dir;
  const std::string path = dir.write("resolved.yaml", to_yaml(resolved_yaml(s)));
  const Scenario s3 = load_scenario(path);
  expect_same(s, s3);
  EXPECT_EQ(s3.source, path);
}

// ---------------------------------------------------------------- dynamics JSON

TEST(Scenario, DynamicsJsonHasDocumentedFields) {
  const CliResult r = run_ismc(kHomeArgs);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out, nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << "not JSON:\n" << r.out;
  for (const char* key : {"leg_lengths", "leg_forces", "M", "G", "J"})
    ASSERT_TRUE(j.contains(key)) << "missing " << key << " in\n" << r.out;

  const auto q = j["leg_lengths"].get<std::vector<double>>();
  ASSERT_EQ(q.size(), 6u);
  for (double v : q) EXPECT_NEAR(v, 1.538590, 1e-6);
  const auto f = j["leg_forces"].get<std::vector<double>>();
  ASSERT_EQ(f.size(), 6u);
  for (double v : f) EXPECT_NEAR(v, 93.138, 1e-3);
  const auto G = j["G"].get<std::vector<double>>();
  ASSERT_EQ(G.size(), 6u);

  const auto M = j["M"].get<std::vector<std::vector<double>>>();
  const auto J = j["J"].get<std::vector<std::vector<double>>>();
  ASSERT_EQ(M.size(), 6u);
  ASSERT_EQ(J.size(), 6u);
  for (int i = 0; i < 6; ++i) {
    ASSERT_EQ(M[i].size(), 6u);
    ASSERT_EQ(J[i].size(), 6u);
  }
  // same numbers as the library, at full precision
  const StewartModel model{ModelParams{}};
  PoseKinematics k;
  model.kinematics((Vec6() << 0, 0, 1.5, 0, 0, 0).finished(), k);
  const Mat6 Mm = model.mass_matrix(k);
  const Vec6 Gm = model.gravity(k);
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(G[i], Gm[i], 1e-12 * Gm.cwiseAbs().maxCoeff());
    for (int c = 0; c < 6; ++c) {
      EXPECT_NEAR(M[i][c], Mm(i, c), 1e-12 * Mm.cwiseAbs().maxCoeff());
      EXPECT_NEAR(M[i][c], M[c][i], 1e-12 * Mm.cwiseAbs().maxCoeff());
      EXPECT_NEAR(J[i][c], k.JX(i, c), 1e-15);
    }
    // q_dot = J X_dot: at home the z column is n_z = 1.5 / |l_i| (independent of the library)
    EXPECT_NEAR(J[i][2], 1.5 / q[i], 1e-12);
  }
  // G_z = dV/dz of the potential energy, by hand. At home every leg leans by the same angle: base
  // and platform joints 15 deg apart on radii 0.8 and 0.5 m, horizontal run r^2 = 0.89 - 0.8 cos
  // 15, rise 1.5 m, q^2 = r^2 + 1.5^2. Centre heights: platform z; lower body c_l z/q; upper body
  // z - c_u z/q; d(z/q)/dz = r^2/q^3. So G_z = g (m_p + 6 m_u + 6 (m_l c_l - m_u c_u) r^2/q^3)
  // = 9.81 (32 + 24 + 6 (4 x 0.15 - 4 x 0.75) r^2/q^3) = 544.81 N.
  const double r2 = 0.89 - 0.8 * std::cos(15.0 * kPi / 180.0);
  const double qh = std::sqrt(r2 + 2.25);
  const double Gz = 9.81 * (32.0 + 24.0 + 6.0 * (4.0 * 0.15 - 4.0 * 0.75) * r2 / std::pow(qh, 3));
  EXPECT_NEAR(Gz, 544.81, 5e-3);
  EXPECT_NEAR(q[0], qh, 1e-6);
  EXPECT_NEAR(G[2], Gz, 1e-9 * Gz);
}

TEST(Scenario, DynamicsRejectsNonFinitePoseFlag) {
  const CliResult r = run_ismc("dynamics --pose 0 0 nan 0 0 0");
  EXPECT_EQ(r.code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("--pose"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace ismc
