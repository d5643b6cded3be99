#include "core/control/measurement.hpp"

#include <cmath>

namespace ismc {

MeasurementChain::MeasurementChain(const JointGeometry& geometry, const MeasurementParams& p)
    : geometry_(geometry), p_(p), rng_(p.seed) {}

void MeasurementChain::reset(const Vec6& X0) {
  rng_.seed(p_.seed);
  normal_.reset();
  warm_ = X0;
  warm_ready_ = false;
}

const Measurement& MeasurementChain::sample(double t, const PlantState& truth,
                                            const PoseKinematics& k_true) {
  return sample(t, truth, k_true, k_true.q, k_true.JX * truth.Xd);
}

const Measurement& MeasurementChain::sample(double t, const PlantState& truth,
                                            const PoseKinematics& k_true, const Vec6& q_true,
                                            const Vec6& qd_true) {
  m_.t = t;
  m_.q = q_true;
  m_.qd = qd_true;
  if (p_.exact) {
    m_.X_hat = truth.X;
    m_.Xd_hat = truth.Xd;
    m_.k_hat = k_true;
    m_.fk = {true, 0, 0.0};
    return m_;
  }
  // sensors: noise, then quantisation of the length reading
  for (int i = 0; i < kLegs; ++i) {
    if (p_.length_noise > 0) m_.q[i] += p_.length_noise * normal_(rng_);
    if (p_.rate_noise > 0) m_.qd[i] += p_.rate_noise * normal_(rng_);
    if (p_.length_quantization > 0)
      m_.q[i] = p_.length_quantization * std::round(m_.q[i] / p_.length_quantization);
  }
  // estimator: a few warm-started Newton steps per sample
  // k_hat still holds the kinematics at the warm start (the last estimate) after the first sample
  m_.X_hat = warm_;
  m_.fk = forward_kinematics(geometry_, m_.q, m_.X_hat, p_.fk_iterations, p_.fk_tolerance, m_.k_hat,
                             warm_ready_);
  warm_ = m_.X_hat;
  warm_ready_ = true;
  m_.Xd_hat = m_.k_hat.JX.partialPivLu().solve(m_.qd);
  return m_;
}

}  // namespace ismc
