#pragma once
// The measurement chain (docs/model.md#measurement-chain): leg-length sensors (quantisation,
// optional seeded Gaussian noise), leg-rate sensors, and the task-space estimate by warm-started
// Newton forward kinematics:
//   X_hat from q_meas (at most fk_iterations per sample), X_hat_dot = J_X(X_hat)^-1 q_dot_meas.
// This is where unmatched uncertainty enters task space (paper §V).
#include "core/control/measurement_params.hpp"
#include "core/model/plant.hpp"
#include "core/util/rng.hpp"

namespace ismc {

struct Measurement {
  double t = 0.0;
  Vec6 q, qd;            // measured leg lengths (m) and rates (m/s)
  Vec6 X_hat, Xd_hat;    // task-space estimate
  PoseKinematics k_hat;  // kinematics at X_hat (J_X etc.), reused by task-space controllers
  FkReport fk;           // this sample's forward-kinematics report
};

class MeasurementChain {
 public:
  MeasurementChain(const JointGeometry& geometry, const MeasurementParams& p);
  // Start: the estimator is warm-started at X0 (the known initial pose).
  void reset(const Vec6& X0);
  // Sample the true state (k_true: kinematics of the true pose); the leg sensors read the lengths
  // and rates of the closed-form kinematics of that pose.
  const Measurement& sample(double t, const PlantState& truth, const PoseKinematics& k_true);
  // Same, with the true leg lengths q_true and rates qd_true as the plant's own joints give them
  // (a multibody plant's slide joints).
  const Measurement& sample(double t, const PlantState& truth, const PoseKinematics& k_true,
                            const Vec6& q_true, const Vec6& qd_true);
  const Measurement& last() const { return m_; }

 private:
  JointGeometry geometry_;
  MeasurementParams p_;
  Rng rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  Vec6 warm_;
  bool warm_ready_ = false;  // m_.k_hat holds the kinematics at warm_
  Measurement m_;
};

}  // namespace ismc
