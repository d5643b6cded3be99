#pragma once
// Physical parameters of the Stewart platform (docs/model.md#geometry, paper Table I), and the
// perturbation that turns the nominal model into the simulated plant (paper eq. 8-9).
#include <string>

#include "core/util/types.hpp"

namespace ismc {

struct LegBodyParams {
  double mass = 4.0;                 // kg
  double com_offset = 0.15;          // m, along the leg axis from this body's joint
  double inertia_transverse = 0.03;  // kg m^2 about the centre of mass, perpendicular to the leg
  double inertia_axial = 0.002;      // kg m^2 (spin is neglected, kept for completeness)
};

struct FrictionParams {
  double viscous = 0.0;            // c_v, N s/m
  double coulomb = 0.0;            // F_c, N
  double coulomb_velocity = 1e-3;  // v_eps, m/s (tanh smoothing)
};

struct ModelParams {
  double base_radius = 0.8;      // m
  double platform_radius = 0.5;  // m
  // Joint angles on their circles (Table I), degrees.
  Vec6 base_angles_deg = (Vec6() << 30, 90, 150, 210, 270, 330).finished();
  Vec6 platform_angles_deg = (Vec6() << 15, 105, 135, 225, 255, 345).finished();
  double platform_mass = 32.0;                      // kg
  Vec3 platform_inertia = Vec3(2.0, 2.0, 4.0);      // kg m^2, platform frame, about centre
  LegBodyParams lower_leg{4.0, 0.15, 0.03, 0.002};  // offset from the base joint
  LegBodyParams upper_leg{4.0, 0.75, 0.75, 0.018};  // offset from the platform joint
  bool massless_legs = false;
  double gravity = 9.81;    // m/s^2, acting along -z
  FrictionParams friction;  // actuator friction (none in the nominal model)
};

// Plant = nominal scaled by these factors, plus actuator friction (docs/model.md#perturbation).
struct Perturbation {
  double platform_mass_factor = 1.25;
  double platform_inertia_factor = 1.25;
  double leg_mass_factor = 1.10;
  FrictionParams friction{20.0, 5.0, 1e-3};
};

// The plant's parameters: nominal with the perturbation applied.
inline ModelParams perturbed(const ModelParams& nominal, const Perturbation& d) {
  ModelParams p = nominal;
  p.platform_mass *= d.platform_mass_factor;
  p.platform_inertia *= d.platform_inertia_factor;
  // leg inertias scale with leg mass (same shape, heavier material)
  for (LegBodyParams* leg : {&p.lower_leg, &p.upper_leg}) {
    leg->mass *= d.leg_mass_factor;
    leg->inertia_transverse *= d.leg_mass_factor;
    leg->inertia_axial *= d.leg_mass_factor;
  }
  p.friction = d.friction;
  return p;
}

}  // namespace ismc
