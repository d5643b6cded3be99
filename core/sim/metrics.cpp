#include "core/sim/metrics.hpp"

#include <cmath>

namespace ismc {

Metrics::Metrics() {
  // every per-axis field visit_metrics names (the scalar fields start at 0 in MetricsFields)
  struct Zero {
    void operator()(const char*, bool, Vec6& v) const { v.setZero(); }
    void operator()(const char*, bool, double&) const {}
    void operator()(const char*, bool, long&) const {}
  };
  visit_metrics(Zero{}, *this);
}

void MetricsAccumulator::add(const Sample& x) {
  Metrics& m = m_;
  const Vec6 ae = x.error.cwiseAbs();
  sq_sum_ += x.error.cwiseProduct(x.error);
  m.max_abs_error = m.max_abs_error.cwiseMax(ae);
  m.iae += dt_ * ae;
  m.itae += dt_ * x.t * ae;
  force_sq_sum_ += x.tau.squaredNorm() / kLegs;
  m.force_peak = std::max(m.force_peak, x.tau.cwiseAbs().maxCoeff());
  m.control_energy += dt_ * x.tau.squaredNorm();
  m.mechanical_work += dt_ * x.tau.cwiseProduct(x.qd_true).cwiseAbs().sum();
  m.effort += dt_ * x.u1.squaredNorm();
  m.deviation += dt_ * x.error.norm();
  m.c_s += dt_ * x.s.norm();
  if (m.samples == 0) m.s0_norm = x.s.norm();
  if (x.has_surface) {
    const Vec6 as = x.s.cwiseAbs();
    for (int i = 0; i < 6; ++i)
      if (as[i] > 0)
        m.max_abs_s_over_phi[i] =
            std::max(m.max_abs_s_over_phi[i], x.phi > 0 ? as[i] / x.phi : INFINITY);
    outside_ += as.maxCoeff() > x.phi;
  }
  if (have_prev_) {
    m.tv_tau += (x.tau - prev_tau_).cwiseAbs().sum();
    m.tv_u1 += (x.u1 - prev_u1_).cwiseAbs().sum();
    // Unmatched part of the lumped perturbation seen by the controller (docs/fitness.md#unmatched):
    //   d_hat = (x_{k+1} - x_k)/dt - (f_N + g_N u) with x = [e; e_dot], g_N = [0; -B], B
    //   invertible.
    // With C = [C1 C2], P_C = I - g (C g)^-1 C = [[I, 0], [-C2^-1 C1, 0]] for any B, so
    //   P_C d_hat = [d1; -C2^-1 C1 d1],  d1 = (e_{k+1} - e_k)/dt - e_dot_k
    // and the model terms cancel exactly: only the first block of d_hat matters.
    const Vec6 d1 = (x.e - prev_e_) / dt_ - prev_ed_;
    const Vec6 d2 = -x.C1.cwiseQuotient(x.C2).cwiseProduct(d1);
    m.unmatched += dt_ * std::sqrt(d1.squaredNorm() + d2.squaredNorm());
  }
  have_prev_ = true;
  prev_tau_ = x.tau;
  prev_u1_ = x.u1;
  prev_e_ = x.e;
  prev_ed_ = x.ed;
  ++m.samples;
}

Metrics MetricsAccumulator::finish() const {
  Metrics m = m_;
  if (m.samples > 0) {
    m.mse = sq_sum_ / static_cast<double>(m.samples);
    m.rmse = m.mse.cwiseSqrt();
    m.force_rms = std::sqrt(force_sq_sum_ / static_cast<double>(m.samples));
    m.time_outside_layer = static_cast<double>(outside_) / static_cast<double>(m.samples);
  }
  return m;
}

namespace {
nlohmann::json axes(const Vec6& v) {
  nlohmann::json j;
  for (int i = 0; i < 6; ++i) j[kAxisNames[i]] = v[i];
  return j;
}
}  // namespace

nlohmann::json to_json(const Metrics& m) {
  nlohmann::json j;
  struct Put {
    nlohmann::json& j;
    void operator()(const char* name, bool term, const Vec6& v) const { j[name] = axes(v); }
    void operator()(const char* name, bool term, double v) const {
      (term ? j["terms"][name] : j[name]) = v;
    }
    void operator()(const char* name, bool, long v) const { j[name] = v; }
  };
  // inf in max_abs_s_over_phi (the sign law) is written as null
  visit_metrics(Put{j}, m);
  j["terms"]["chattering"] = m.tv_u1;  // the fitness term is the total variation of u1
  return j;
}

}  // namespace ismc
