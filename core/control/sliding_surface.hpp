#pragma once
// The integral sliding surface of the ISM controllers (paper eq. 41-43,
// docs/control.md#integral-sliding-surface):
//   s = C1 (e - e(0) - I1) + C2 (e_dot - e_dot(0) + I2),  I1 = int e_dot, I2 = int (Kp e + Kd
//   e_dot)
// Integrals by left-endpoint sums over control samples (the same rule in both ISM controllers):
// the terms of sample k enter at sample k+1, matching the zero-order hold (the command computed
// from sample k acts over [t_k, t_k+1]). The trapezoidal rule was tried: on the nominal plant it
// leaves the same |s| (2.10e-7 against 2.11e-7) and moves the paper-scenario RMSEs by < 0.3 %,
// so the rule is a convention, kept so that committed results stay valid.
#include "core/util/types.hpp"

namespace ismc {

class IntegralSlidingSurface {
 public:
  void configure(const Vec6& C1, const Vec6& C2, const Vec6& Kp, const Vec6& Kd) {
    C1_ = C1;
    C2_ = C2;
    Kp_ = Kp;
    Kd_ = Kd;
  }
  void reset(const Vec6& e0, const Vec6& ed0) {
    e0_ = e0;
    ed0_ = ed0;
    I1_.setZero();
    I2_.setZero();
    prev_f1_ = ed0;
    prev_f2_ = Kp_.cwiseProduct(e0) + Kd_.cwiseProduct(ed0);
  }
  // Advance the integrals to this sample (dt since the previous one) and return s.
  Vec6 update(const Vec6& e, const Vec6& ed, double dt) {
    const Vec6 f1 = ed;
    const Vec6 f2 = Kp_.cwiseProduct(e) + Kd_.cwiseProduct(ed);
    I1_ += dt * prev_f1_;
    I2_ += dt * prev_f2_;
    prev_f1_ = f1;
    prev_f2_ = f2;
    return C1_.cwiseProduct(e - e0_ - I1_) + C2_.cwiseProduct(ed - ed0_ + I2_);
  }

 private:
  Vec6 C1_, C2_, Kp_, Kd_;
  Vec6 e0_, ed0_, I1_, I2_, prev_f1_, prev_f2_;
};

// Boundary-layer switching function s / (|s| + phi), |.| the vector norm; phi = 0 is the
// discontinuous (unit-vector) sign law, zero at s = 0.
inline Vec6 switching(const Vec6& s, double phi) {
  const double d = s.norm() + phi;
  return d > 0 ? Vec6(s / d) : Vec6::Zero();
}

}  // namespace ismc
