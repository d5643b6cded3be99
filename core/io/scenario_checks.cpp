#include "core/io/scenario_checks.hpp"
#include "core/util/format.hpp"

#include <sstream>

#include "core/model/stewart_model.hpp"
#include "core/util/messages.hpp"

namespace ismc {
namespace {}  // namespace

void check_scenario(const Scenario& s) {
  const std::string& f = s.source;
  const SimulationParams& sim = s.simulation;
  if (!(sim.leg_length_min < sim.leg_length_max))
    throw InputError(bad_value(f, "simulation.leg_length_min",
                               format_number(sim.leg_length_min, digits::check),
                               "a number below simulation.leg_length_max (" +
                                   format_number(sim.leg_length_max, digits::check) + ")"));
  // the start pose must be a regular configuration inside the leg limits
  const StewartModel model(s.model);
  PoseKinematics k;
  const Vec6 X0 = PaperTrajectory(s.trajectory).at(0.0).X;
  model.kinematics(X0, k);
  Eigen::JacobiSVD<Mat6> svd(k.JX);
  const double smin = svd.singularValues()[5];
  const double cond = smin > 0 ? svd.singularValues()[0] / smin : INFINITY;
  if (!(cond < sim.max_jacobian_condition))
    throw InputError(bad_value(
        f, "trajectory.h0", format_number(s.trajectory.h0, digits::check),
        "a start pose with cond(J_X) below "
        "simulation.max_jacobian_condition (" +
            format_number(sim.max_jacobian_condition, digits::check) + ")",
        "the start pose is singular (cond(J_X) = " + format_number(cond, digits::check) + ")"));
  for (int i = 0; i < kLegs; ++i) {
    if (k.q[i] < sim.leg_length_min || k.q[i] > sim.leg_length_max)
      throw InputError(bad_value(f, "trajectory.h0", format_number(s.trajectory.h0, digits::check),
                                 "a start pose with legs in [simulation.leg_length_min, "
                                 "simulation.leg_length_max] = [" +
                                     format_number(sim.leg_length_min, digits::check) + ", " +
                                     format_number(sim.leg_length_max, digits::check) + "] m",
                                 "leg " + std::to_string(i + 1) + " starts at length " +
                                     format_number(k.q[i], digits::check) + " m"));
  }
}

}  // namespace ismc
