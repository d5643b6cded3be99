#include "plants/mujoco/mjcf.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/model/stewart_model.hpp"
#include "core/util/format.hpp"
#include "core/util/version.hpp"

namespace ismc::mujoco {
namespace {

// Massless legs cannot be given to MuJoCo (a moving body needs positive mass and inertia): they
// become bodies this light, whose weight (1e-5 N in all) is far below the statics tolerance.
constexpr double kMasslessMass = 1e-7, kMasslessInertia = 1e-9;

// numbers that read back as exactly the scenario's: the model is the scenario's, to the bit
std::string vec(const Vec3& v) {
  return format_round_trip(v.x()) + " " + format_round_trip(v.y()) + " " + format_round_trip(v.z());
}
std::string quat(const Mat3& R) {
  const Eigen::Quaterniond q(R);
  return format_round_trip(q.w()) + " " + format_round_trip(q.x()) + " " +
         format_round_trip(q.y()) + " " + format_round_trip(q.z());
}

std::string inertial(const LegBodyParams& b, double sign, bool massless) {
  const double m = massless ? kMasslessMass : b.mass;
  const double it = massless ? kMasslessInertia : b.inertia_transverse;
  const double ia = massless ? kMasslessInertia : b.inertia_axial;
  return "<inertial pos=\"0 0 " + format_round_trip(sign * b.com_offset) + "\" mass=\"" +
         format_round_trip(m) + "\" diaginertia=\"" + format_round_trip(it) + " " +
         format_round_trip(it) + " " + format_round_trip(ia) + "\"/>";
}

}  // namespace

LegFrames leg_frames(const LoopScenario& s) {
  const StewartModel model(s.plant_params());
  LegFrames f;
  f.home_pose << 0, 0, s.trajectory.h0, 0, 0, 0;
  PoseKinematics k;
  model.kinematics(f.home_pose, k);
  for (int i = 0; i < kLegs; ++i) {
    const Vec3 n = k.n[i];
    Vec3 x = Vec3::UnitZ().cross(n);
    if (x.norm() < 1e-6) x = Vec3::UnitX();  // a vertical leg: any horizontal axis
    x.normalize();
    Mat3 R;
    R.col(0) = x;
    R.col(1) = n.cross(x);
    R.col(2) = n;
    f.base_rotation[i] = R;
    f.home_length[i] = k.q[i];
  }
  return f;
}

int substeps(double step) {
  return std::max(1, static_cast<int>(std::ceil(step / kMaxMujocoStep - 1e-9)));
}

std::string mjcf(const LoopScenario& s, const MjcfOptions& o) {
  const ModelParams P = s.plant_params();
  const StewartModel model(P);
  const LegFrames f = leg_frames(s);
  const bool ml = P.massless_legs;
  const double h = s.simulation.step / substeps(s.simulation.step);
  // Constraint softness. MuJoCo's reference acceleration for a violated constraint is
  // a_ref = -b v - k r with b = 2 / (d tc), k = 1 / (d^2 tc^2 zeta^2); a fraction (1 - d) of the
  // free acceleration is left unresisted. With d = 0.9999 (the largest MuJoCo allows) and
  // tc = 2 h (the smallest that stays stable with MuJoCo's "refsafe"), the steady violation under
  // a load of acceleration a is (1 - d) a / k ~ 4e-12 a m: the platform joints hold to far below
  // the 1 um leg-length quantum, and critical damping (zeta = 1) removes integration drift within
  // a few steps (measured: docs/plant_mujoco.md).
  const double tc = o.solref_timeconst > 0 ? o.solref_timeconst : 2.0 * h;
  const std::string solref = format_round_trip(tc) + " " + format_round_trip(o.solref_dampratio);
  const std::string solimp =
      format_round_trip(o.solimp) + " " + format_round_trip(o.solimp) + " 0.001 0.5 2";

  std::ostringstream x;
  x << "<!-- ismc " << kVersion << ": the Stewart platform of scenario '" << s.name
    << "' as a MuJoCo multibody (plant.engine: mujoco).\n"
    << "     Generated from the resolved scenario; legs: lower body on a universal joint (two\n"
    << "     hinges), upper body on a slide joint driven by a motor (the leg force), platform on "
       "a\n"
    << "     free joint, closed to each leg by a connect constraint. Open it in MuJoCo's viewer.\n"
    << "     The Coulomb friction term is applied by ismc as a force on each slide joint. -->\n";
  x << "<mujoco model=\"ismc-stewart-" << s.name << "\">\n";
  x << "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n";
  // Contacts play no part in the platform: disabled. Newton solves the equality-only problem
  // exactly in one iteration; the tolerance only stops it.
  x << "  <option timestep=\"" << format_round_trip(h) << "\" gravity=\"0 0 "
    << format_round_trip(-P.gravity) << "\" integrator=\"" << o.integrator
    << "\" solver=\"Newton\" iterations=\"20\" tolerance=\"1e-12\" jacobian=\"dense\">\n"
    << "    <flag contact=\"disable\"/>\n  </option>\n";
  x << "  <default>\n    <geom contype=\"0\" conaffinity=\"0\" group=\"1\"/>\n"
    << "    <equality solref=\"" << solref << "\" solimp=\"" << solimp << "\"/>\n  </default>\n";
  x << "  <worldbody>\n";
  x << "    <geom name=\"base\" type=\"cylinder\" size=\"" << format_round_trip(P.base_radius)
    << " 0.01\" pos=\"0 0 -0.01\" rgba=\"0.5 0.5 0.5 1\"/>\n";
  for (int i = 0; i < kLegs; ++i) {
    const std::string id = std::to_string(i + 1);
    const double L = f.home_length[i];
    x << "    <body name=\"lower_" << id << "\" pos=\"" << vec(model.geometry().base[i])
      << "\" quat=\"" << quat(f.base_rotation[i]) << "\">\n"
      << "      <joint name=\"base_" << id << "_hinge_1\" type=\"hinge\" axis=\"1 0 0\"/>\n"
      << "      <joint name=\"base_" << id << "_hinge_2\" type=\"hinge\" axis=\"0 1 0\"/>\n"
      << "      " << inertial(P.lower_leg, 1.0, ml) << "\n"
      << "      <geom type=\"capsule\" fromto=\"0 0 0 0 0 " << format_round_trip(0.6 * L)
      << "\" size=\"0.03\" rgba=\"0.2 0.4 0.8 1\"/>\n"
      << "      <body name=\"upper_" << id << "\" pos=\"0 0 " << format_round_trip(L) << "\">\n"
      << "        <joint name=\"leg_" << id << "\" type=\"slide\" axis=\"0 0 1\" damping=\""
      << format_round_trip(P.friction.viscous) << "\"/>\n"
      << "        " << inertial(P.upper_leg, -1.0, ml) << "\n"
      << "        <geom type=\"capsule\" fromto=\"0 0 " << format_round_trip(-0.6 * L)
      << " 0 0 0\" size=\"0.02\" rgba=\"0.8 0.4 0.2 1\"/>\n"
      << "      </body>\n    </body>\n";
  }
  x << "    <body name=\"platform\" pos=\"" << vec(f.home_pose.head<3>()) << "\">\n"
    << "      <freejoint name=\"platform\"/>\n"
    << "      <inertial pos=\"0 0 0\" mass=\"" << format_round_trip(P.platform_mass)
    << "\" diaginertia=\"" << vec(P.platform_inertia) << "\"/>\n"
    << "      <geom type=\"cylinder\" size=\"" << format_round_trip(P.platform_radius)
    << " 0.01\" rgba=\"0.3 0.7 0.3 0.8\"/>\n    </body>\n";
  x << "  </worldbody>\n  <equality>\n";
  for (int i = 0; i < kLegs; ++i) {
    const std::string id = std::to_string(i + 1);
    x << "    <connect name=\"platform_joint_" << id << "\" body1=\"upper_" << id
      << "\" body2=\"platform\" anchor=\"0 0 0\"/>\n";
  }
  x << "  </equality>\n  <actuator>\n";
  for (int i = 0; i < kLegs; ++i) {
    const std::string id = std::to_string(i + 1);
    x << "    <motor name=\"leg_" << id << "\" joint=\"leg_" << id << "\" gear=\"1\"/>\n";
  }
  x << "  </actuator>\n</mujoco>\n";
  return x.str();
}

}  // namespace ismc::mujoco
