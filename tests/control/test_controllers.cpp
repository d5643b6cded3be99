// Controller registry and parameter validation (issue 3 acceptance 6).
#include <gtest/gtest.h>

#include <cmath>

#include "core/control/controller_registry.hpp"
#include "core/control/gains.hpp"
#include "core/control/sliding_surface.hpp"
#include "core/design/scenario.hpp"
#include "core/io/scenario.hpp"
#include "tests/cli_support.hpp"
#include "tests/message_checks.hpp"

namespace ismc {
namespace {

TEST(Controllers, RegistryKnowsThePaperControllers) {
  const auto names = ControllerRegistry::instance().names();
  for (const char* n : {"pid", "ctc", "smc", "task-ismc", "hybrid-ismc"})
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
}

TEST(Controllers, UnknownControllerExits2AndListsKnownOnes) {
  test::TempDir dir;
  const auto r = test::run_cli(
      "simulate --scenario experiments/scenarios/quick.yaml "
      "--controller lqr --out " +
      dir.path.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("'lqr'"), std::string::npos) << r.err;
  for (const char* n : {"pid", "ctc", "smc", "task-ismc", "hybrid-ismc"})
    EXPECT_NE(r.err.find(n), std::string::npos) << r.err;
}

// The message names the source (the override that brought the value, not the file, which is
// good by itself), the key, the value (as a token outside the key and the allowed text) and what
// is allowed.
void expect_refused(const std::string& set, const std::string& key,
                    const std::vector<std::string>& values,
                    const std::vector<std::string>& allowed) {
  try {
    load_scenario("experiments/scenarios/quick.yaml", {set});
    FAIL() << set << " was accepted";
  } catch (const InputError& e) {
    test::expect_names_file_key_value_allowed(e.what(), "--set '" + set + "'", key, values,
                                              allowed);
    EXPECT_EQ(std::string(e.what()).find("quick.yaml"), std::string::npos) << e.what();
  }
}

TEST(Controllers, NegativeSurfaceGainRefused) {
  expect_refused("controllers.task-ismc.C1=[1, 2, 3, -4, 5, 6]", "controllers.task-ismc.C1[3]",
                 {"-4"}, {"a number >= 0"});
}
// phi = 0 is allowed: the discontinuous sign law s/|s| (issue 11, the phi study)
TEST(Controllers, NegativeBoundaryLayerRefused) {
  expect_refused("controllers.hybrid-ismc.phi=-0.5", "controllers.hybrid-ismc.phi", {"-0.5"},
                 {"a number >= 0"});
}
TEST(Controllers, WrongLengthGainVectorRefused) {
  expect_refused("controllers.smc.K=[1, 2, 3]", "controllers.smc.K", {"[1, 2, 3]"},
                 {"a list of 6 numbers (or one number), each a number >= 0"});
}
TEST(Controllers, NonPositiveDerivativeGainRefused) {
  expect_refused("controllers.ctc.Kd=-400", "controllers.ctc.Kd", {"-400"},
                 {"a list of 6 numbers (or one number), each a number > 0"});
}
TEST(Controllers, NegativeIntegralRatioRefused) {
  expect_refused("controllers.pid.ki_ratio=-1", "controllers.pid.ki_ratio", {"-1"},
                 {"a number >= 0"});
}
TEST(Controllers, UnknownParameterRefusedWithAllowedKeys) {
  expect_refused("controllers.task-ismc.gain=3", "controllers.task-ismc.gain", {"3"},
                 {"C1, C2, K, Kd, Kp, phi"});
}
TEST(Controllers, UnknownControllerSectionRefused) {
  expect_refused("controllers.lqr.Q=1", "controllers.lqr", {"{Q: 1}", "Q: 1"},
                 {"ctc, hybrid-ismc, pid, smc, task-ismc"});
}
TEST(Controllers, ScalarGainBroadcastsToAllAxes) {
  const Scenario s = load_scenario("experiments/scenarios/quick.yaml", {"controllers.smc.K=500"});
  const YAML::Node r = s.controllers.yaml();
  for (int i = 0; i < 6; ++i) EXPECT_EQ(r["smc"]["K"][i].as<double>(), 500.0);
}

// ---------------------------------------------------------------- the integral sliding surface

// An error linear in time, e = a + b t, e_dot = b, sampled every dt from t = 0 (the first update
// has dt = 0, as in the controllers). The integrals are left-endpoint sums (the sample's own term
// enters at the next sample): I1 = sum dt e_dot = b t exactly, and
//   I2 = sum_{j<k} dt (Kp (a + b j dt) + Kd b) = Kp a t + Kd b t + Kp b t (t - dt) / 2,
// so s = C2 I2 with the left-endpoint value; the trapezoidal rule would give Kp b t^2 / 2 in the
// last term, C2 Kp b t dt / 2 more.
TEST(SlidingSurface, ErrorLinearInTimeGivesTheLeftEndpointIntegral) {
  const Vec6 C1 = (Vec6() << 117, 113, 87, 155, 157, 150).finished();
  const Vec6 C2 = (Vec6() << 1, 2, 3, 0.5, 1, 1).finished();
  const Vec6 Kp = Vec6::Constant(4e4), Kd = (Vec6() << 400, 300, 200, 100, 50, 10).finished();
  const Vec6 a = (Vec6() << 1e-3, -2e-3, 3e-4, 0, 5e-3, -1e-3).finished();
  const Vec6 b = (Vec6() << 0.1, 0.02, -0.05, 0.3, 0, -0.2).finished();
  const double dt = 1e-3;
  IntegralSlidingSurface surface;
  surface.configure(C1, C2, Kp, Kd);
  surface.reset(a, b);
  for (int k = 0; k <= 50; ++k) {
    const double t = k * dt;
    const Vec6 s = surface.update(a + t * b, b, k == 0 ? 0.0 : dt);
    const Vec6 I2 =
        Kp.cwiseProduct(a) * t + Kd.cwiseProduct(b) * t + Kp.cwiseProduct(b) * (t * (t - dt) / 2);
    const Vec6 expected = C2.cwiseProduct(I2);
    for (int i = 0; i < 6; ++i)
      EXPECT_NEAR(s[i], expected[i], 1e-12 * (1 + std::abs(expected[i])))
          << "k=" << k << " i=" << i;
  }
}

// ---------------------------------------------------------------- hybrid-ismc at a hand-set state

// The hybrid law (paper eq. 22-38) at two hand-set samples, built from the model's inverse
// dynamics (checked against the Lagrangian reference in test_dynamics.cpp):
//   e = q_d - q_meas, e_dot = J_X(X_d) X_dot_d - q_dot_meas,
//   tau0 = ID_N(X_d, X_dot_d, X_ddot_d + J_X(X_d)^-1 (Kp e + Kd e_dot))   (ID linear in X_ddot),
//   s    = 0 at the first sample, then C1 (e - e0 - dt e_dot0) + C2 (e_dot - e_dot0 + dt (Kp e0 +
//   Kd e_dot0)), u1   = K s / (|s| + phi).
TEST(HybridIsmc, LawAtHandSetStatesMatchesTheFormula) {
  const Scenario s = load_scenario(
      "experiments/scenarios/quick.yaml",
      {"controllers.hybrid-ismc.Kp=[4e4, 3e4, 2e4, 1e4, 5e3, 6e3]",
       "controllers.hybrid-ismc.Kd=[400, 300, 200, 100, 50, 60]",
       "controllers.hybrid-ismc.C1=[117, 113, 87, 155, 157, 150]",
       "controllers.hybrid-ismc.C2=[1, 2, 3, 1, 0.5, 1]", "controllers.hybrid-ismc.phi=0.002"});
  const StewartModel nominal(s.model);
  auto c = make_controller(s, nominal, "hybrid-ismc");
  const double dt = s.simulation.step * s.simulation.control_every;
  const Vec6 Kp = (Vec6() << 4e4, 3e4, 2e4, 1e4, 5e3, 6e3).finished();
  const Vec6 Kd = (Vec6() << 400, 300, 200, 100, 50, 60).finished();
  const Vec6 C1 = (Vec6() << 117, 113, 87, 155, 157, 150).finished();
  const Vec6 C2 = (Vec6() << 1, 2, 3, 1, 0.5, 1).finished();
  const Vec6 K = paper_K();
  const double phi = 0.002;

  TrajectoryPoint ref[2];
  ref[0] = {(Vec6() << 0.01, -0.02, 1.5, 0.01, 0.02, -0.03).finished(),
            (Vec6() << 0.1, 0.05, -0.02, 0.1, -0.2, 0.3).finished(),
            (Vec6() << 1, -2, 0.5, 3, -1, 2).finished()};
  ref[1] = {ref[0].X + dt * ref[0].Xd, ref[0].Xd + dt * ref[0].Xdd, ref[0].Xdd};
  const Vec6 dq[2] = {(Vec6() << 1e-3, -2e-3, 5e-4, 0, 1e-3, -1e-3).finished(),
                      (Vec6() << 2e-3, -1e-3, 0, 1e-3, 0, -2e-3).finished()};
  const Vec6 dqd[2] = {(Vec6() << 0.01, 0, -0.02, 0.03, 0, 0.01).finished(),
                       (Vec6() << 0, 0.02, 0.01, -0.01, 0.02, 0).finished()};
  Vec6 e0, ed0;
  for (int k = 0; k < 2; ++k) {
    PoseKinematics kd;
    nominal.kinematics(ref[k].X, kd);
    Measurement m;
    m.q = kd.q - dq[k];
    m.qd = kd.JX * ref[k].Xd - dqd[k];
    if (k == 0) c->reset(m, ref[k]);
    const Vec6 tau = c->control(k * dt, m, ref[k]);
    const Vec6 e = dq[k], ed = dqd[k];
    const Vec6 acc = ref[k].Xdd + kd.JX.fullPivLu().solve(Kp.cwiseProduct(e) + Kd.cwiseProduct(ed));
    const Vec6 tau0 = nominal.inverse_dynamics(kd, ref[k].Xd, acc);
    Vec6 sv = Vec6::Zero();
    if (k == 0) {
      e0 = e;
      ed0 = ed;
    } else {
      sv = C1.cwiseProduct(e - e0 - dt * ed0) +
           C2.cwiseProduct(ed - ed0 + dt * (Kp.cwiseProduct(e0) + Kd.cwiseProduct(ed0)));
    }
    const Vec6 u1 = K.cwiseProduct(sv / (sv.norm() + phi));
    const ControlSignals& sig = c->signals();
    const double scale = tau0.cwiseAbs().maxCoeff();
    EXPECT_LT((sig.e - e).cwiseAbs().maxCoeff(), 1e-12) << "k=" << k;
    EXPECT_LT((sig.ed - ed).cwiseAbs().maxCoeff(), 1e-12) << "k=" << k;
    EXPECT_LT((sig.u0 - tau0).cwiseAbs().maxCoeff(), 1e-9 * scale) << "k=" << k;
    EXPECT_LT((sig.s - sv).cwiseAbs().maxCoeff(), 1e-9 * (1 + sv.norm())) << "k=" << k;
    EXPECT_LT((sig.u1 - u1).cwiseAbs().maxCoeff(), 1e-9 * K.maxCoeff()) << "k=" << k;
    EXPECT_LT((tau - tau0 - u1).cwiseAbs().maxCoeff(), 1e-9 * (scale + K.maxCoeff())) << "k=" << k;
    if (k == 1) {
      EXPECT_GT(u1.cwiseAbs().maxCoeff(), 0.1 * K.minCoeff());  // not vacuous
    }
  }
}

}  // namespace
}  // namespace ismc
