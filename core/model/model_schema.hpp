#pragma once
// The schema of the model's parameter structs (geometry, bodies, friction, perturbation,
// trajectory, standalone forward kinematics): one visit() per struct, shared by reader and writer.
#include "core/model/model_params.hpp"
#include "core/model/trajectory.hpp"
#include "core/util/schema.hpp"

namespace ismc {

struct FkSolverParams {  // standalone forward kinematics (CLI, tests)
  int max_iterations = 50;
  double tolerance = 1e-12;  // m
};

template <class V>
void visit(V& v, LegBodyParams& p) {
  v.field("mass", p.mass, positive());
  v.field("com_offset", p.com_offset, nonnegative());
  v.field("inertia_transverse", p.inertia_transverse, nonnegative());
  v.field("inertia_axial", p.inertia_axial, nonnegative());
}
template <class V>
void visit(V& v, FrictionParams& p) {
  v.field("viscous", p.viscous, nonnegative());
  v.field("coulomb", p.coulomb, nonnegative());
  v.field("coulomb_velocity", p.coulomb_velocity, positive());
}
struct PlatformBody {
  double* mass;
  Vec3* inertia;
};
template <class V>
void visit(V& v, PlatformBody& p) {
  v.field("mass", *p.mass, positive());
  v.field("inertia", *p.inertia, positive());
}
template <class V>
void visit(V& v, ModelParams& p) {
  v.field("base_radius", p.base_radius, positive());
  v.field("platform_radius", p.platform_radius, positive());
  v.field("base_joint_angles_deg", p.base_angles_deg, closed(-360, 360));
  v.field("platform_joint_angles_deg", p.platform_angles_deg, closed(-360, 360));
  PlatformBody body{&p.platform_mass, &p.platform_inertia};
  v.section("platform", body);
  v.section("lower_leg", p.lower_leg);
  v.section("upper_leg", p.upper_leg);
  v.field("massless_legs", p.massless_legs);
  v.field("gravity", p.gravity, nonnegative());
  v.section("friction", p.friction);
}
template <class V>
void visit(V& v, Perturbation& p) {
  v.field("platform_mass_factor", p.platform_mass_factor, positive());
  v.field("platform_inertia_factor", p.platform_inertia_factor, positive());
  v.field("leg_mass_factor", p.leg_mass_factor, positive());
  v.section("friction", p.friction);
}
template <class V>
void visit(V& v, TrajectoryParams& p) {
  v.field("kind", p.kind, trajectory_kind_choices());
  v.field("h0", p.h0, any_finite());
  v.field("gamma0", p.gamma0, closed(-1.5, 1.5));
  v.field("duration", p.duration, positive());
  v.field("scale", p.scale, closed(0.0, 1.5));
  v.field("phase", p.phase, closed(-2 * kPi, 2 * kPi));
  v.field("rise", p.rise, positive());
  v.field("hold", p.hold, nonnegative());
  v.field("seed", p.seed);
  v.field("bandwidth", p.bandwidth, closed(1e-3, 50.0));
  v.field("components", p.components, closed(1, 100));
}
template <class V>
void visit(V& v, FkSolverParams& p) {
  v.field("max_iterations", p.max_iterations, closed(1, 10000));
  v.field("tolerance", p.tolerance, positive());
}

}  // namespace ismc
