#pragma once
// The MJCF model of the plant, generated from the scenario (docs/plant_mujoco.md): the perturbed
// geometry, masses, centres of mass and inertias; viscous friction as slide-joint damping (the
// Coulomb term is applied as a force each step, mujoco_plant.cpp); gravity; the scenario's step.
// The model is written at the home pose X = (0, 0, h0, 0, 0, 0), where every `connect`
// constraint holds exactly (MuJoCo takes the constraint's second anchor from that pose).
#include <array>
#include <string>

#include "core/model/kinematics.hpp"
#include "core/sim/scenario.hpp"

namespace ismc::mujoco {

// Constraint softness and integrator (chosen in mjcf.cpp, justified there and in the docs).
struct MjcfOptions {
  double solref_timeconst = 0.0;  // s; 0: twice the step (MuJoCo's stiffest stable value)
  double solref_dampratio = 1.0;
  double solimp = 0.9999;  // constraint impedance d (dmin = dmax): MuJoCo's stiffest
  std::string integrator = "RK4";
};

// Where the generated model puts each leg: its base frame and its length at the home pose.
struct LegFrames {
  std::array<Mat3, kLegs> base_rotation;  // R0_i: z along the home leg axis, x horizontal
  std::array<double, kLegs> home_length;  // L0_i: slide joint at 0 <=> leg length L0_i, m
  Vec6 home_pose = Vec6::Zero();
};

LegFrames leg_frames(const LoopScenario& s);

// MuJoCo steps the plant at most this long: the platform joints' drift grows with the square of
// the step (2.6e-7 m at 1e-4 s, 2.6e-5 m at 1e-3 s over 1 s of closed loop), and only up to
// 1e-4 s does it stay below the 1 um leg-length quantum. A longer scenario step is split into
// this many equal MuJoCo steps, the leg forces held over all of them.
inline constexpr double kMaxMujocoStep = 1e-4;
int substeps(double step);
// MJCF text for the scenario's plant (perturbed if the scenario says so).
std::string mjcf(const LoopScenario& s, const MjcfOptions& o = {});

}  // namespace ismc::mujoco
