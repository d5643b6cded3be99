#pragma once
// A scenario: everything one experiment needs, loaded from YAML with every key validated
// (docs/scenarios.md). Defaults are the paper's; the resolved scenario is written beside results.
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "core/io/schema.hpp"
#include "core/model/model_params.hpp"
#include "core/model/trajectory.hpp"

namespace ismc {

struct SimulationParams {
  double step = 1e-4;           // s, RK4 step
  int control_every = 1;        // control sampled and held every this many steps
  double leg_length_min = 1.0;  // m, a run stops outside [min, max]
  double leg_length_max = 2.2;  // m
  double max_jacobian_condition = 1e3;
  int log_every = 10;           // keep every n-th control sample in the time series
  Vec6 initial_offset = Vec6::Zero();  // plant starts at X_d(0) + offset (0: on the trajectory)
  // Sampled-data treatment of the zero-order hold: the feed-forward acceleration is the mean of
  // X_ddot_d over the hold and task-space model terms are evaluated at the predicted mid-hold
  // state. Off: the textbook law evaluated at the sample (an O(dt) hold error enters s).
  bool hold_compensation = true;
  double control_period() const { return step * control_every; }
};

struct MeasurementParams {
  bool exact = false;              // true: the controller sees the true state
  double length_quantization = 1e-6;  // m (0: none)
  double length_noise = 0.0;       // m, std of Gaussian noise on leg lengths
  double rate_noise = 0.0;         // m/s, std of Gaussian noise on leg rates
  std::uint64_t seed = 1;          // noise generator seed
  int fk_iterations = 2;           // Newton iterations per sample, warm-started
  double fk_tolerance = 1e-12;     // m
  double fk_failure_residual = 1e-4;  // m, a larger FK residual stops the run
};

struct FkSolverParams {  // standalone forward kinematics (CLI, tests)
  int max_iterations = 50;
  double tolerance = 1e-12;  // m
};

// Copies are deep: yaml-cpp nodes are references, so the copy constructor and assignment clone
// the raw sections instead of aliasing them (a change to one copy never shows in another).
struct Scenario {
  Scenario() = default;
  Scenario(const Scenario& o);
  Scenario& operator=(const Scenario& o);

  std::string name = "paper";
  std::string source = "<defaults>";  // file it was read from
  ModelParams model;                  // nominal model (what the controller knows)
  Perturbation perturbation;          // plant = perturbed(model, perturbation)
  TrajectoryParams trajectory;
  SimulationParams simulation;
  MeasurementParams measurement;
  FkSolverParams fk;
  std::string controller = "task-ismc";
  YAML::Node controllers{YAML::NodeType::Map};  // per-controller parameters, validated by each
  YAML::Node fitness{YAML::NodeType::Map};      // validated by the fitness evaluator
  YAML::Node design{YAML::NodeType::Map};       // validated by the design problem / designers

  bool perturbed_plant = true;        // false: the plant is the nominal model
  ModelParams plant_params() const {
    return perturbed_plant ? perturbed(model, perturbation) : model;
  }
};

// Load and validate; `overrides` are "key.path=value" strings applied before validation.
Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides = {});
// Defaults with overrides (no file).
Scenario default_scenario(const std::vector<std::string>& overrides = {});
// Validate a YAML tree as a scenario; `file` is used in messages.
Scenario parse_scenario(YAML::Node root, const std::string& file);
// The fully resolved scenario as YAML.
YAML::Node resolved_yaml(const Scenario& s);

// ---- schema (shared by reader and writer) ----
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
  v.field("h0", p.h0, any_finite());
  v.field("gamma0", p.gamma0, closed(-1.5, 1.5));
  v.field("duration", p.duration, positive());
}
template <class V>
void visit(V& v, SimulationParams& p) {
  v.field("step", p.step, Range{0.0, 0.1, true, false});
  v.field("control_every", p.control_every, closed(1, 1e6));
  v.field("leg_length_min", p.leg_length_min, nonnegative());
  v.field("leg_length_max", p.leg_length_max, positive());
  v.field("max_jacobian_condition", p.max_jacobian_condition, Range{1.0, INFINITY, true, false});
  v.field("log_every", p.log_every, closed(1, 1e9));
  v.field("initial_offset", p.initial_offset, closed(-0.5, 0.5));
  v.field("hold_compensation", p.hold_compensation);
}
template <class V>
void visit(V& v, MeasurementParams& p) {
  v.field("exact", p.exact);
  v.field("length_quantization", p.length_quantization, nonnegative());
  v.field("length_noise", p.length_noise, nonnegative());
  v.field("rate_noise", p.rate_noise, nonnegative());
  v.field("seed", p.seed);
  v.field("fk_iterations", p.fk_iterations, closed(1, 1000));
  v.field("fk_tolerance", p.fk_tolerance, positive());
  v.field("fk_failure_residual", p.fk_failure_residual, positive());
}
template <class V>
void visit(V& v, FkSolverParams& p) {
  v.field("max_iterations", p.max_iterations, closed(1, 10000));
  v.field("tolerance", p.tolerance, positive());
}

}  // namespace ismc
