#include "core/model/plant.hpp"

namespace ismc {
namespace {

struct Deriv {
  Vec6 dX, dXd;
};

Deriv derivative(const StewartModel& model, const PlantState& s, const Vec6& tau, double t,
                 PoseKinematics& k, const Disturbance* dist, bool kinematics_ready = false) {
  if (!kinematics_ready) model.kinematics(s.X, k);
  const Vec6 w = dist ? (*dist)(t, s) : Vec6::Zero();
  return {s.Xd, model.forward_dynamics(k, s.Xd, tau, w)};
}

PlantState advance(const PlantState& s, const Deriv& d, double h) {
  return {s.X + h * d.dX, s.Xd + h * d.dXd};
}

}  // namespace

PlantState rk4_step(const StewartModel& model, const PlantState& s, const Vec6& tau, double t,
                    double h, PoseKinematics& k, const Disturbance* dist) {
  const Deriv k1 = derivative(model, s, tau, t, k, dist, true);
  const Deriv k2 = derivative(model, advance(s, k1, 0.5 * h), tau, t + 0.5 * h, k, dist);
  const Deriv k3 = derivative(model, advance(s, k2, 0.5 * h), tau, t + 0.5 * h, k, dist);
  const Deriv k4 = derivative(model, advance(s, k3, h), tau, t + h, k, dist);
  PlantState out;
  out.X = s.X + (h / 6.0) * (k1.dX + 2.0 * k2.dX + 2.0 * k3.dX + k4.dX);
  out.Xd = s.Xd + (h / 6.0) * (k1.dXd + 2.0 * k2.dXd + 2.0 * k3.dXd + k4.dXd);
  model.kinematics(out.X, k);
  return out;
}

}  // namespace ismc
