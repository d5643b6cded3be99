#pragma once
// The simulated plant: perturbed Stewart model integrated by fixed-step RK4 with leg forces held
// constant over the step (zero-order hold).
#include <functional>

#include "core/model/stewart_model.hpp"

namespace ismc {

struct PlantState {
  Vec6 X = Vec6::Zero();
  Vec6 Xd = Vec6::Zero();
};

// External generalised force w_ext(t, state), e.g. a constructed matched disturbance for tests.
using Disturbance = std::function<Vec6(double t, const PlantState&)>;

// One RK4 step of length h from time t with leg forces tau held.
// `k` is the caller's workspace (one per thread): on entry it must hold the kinematics of s.X
// (the first stage reuses them), on return it holds those of the new state.
PlantState rk4_step(const StewartModel& model, const PlantState& s, const Vec6& tau, double t,
                    double h, PoseKinematics& k, const Disturbance* disturbance = nullptr);

}  // namespace ismc
