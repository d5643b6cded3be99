#pragma once
// Per-run metrics (docs/simulation.md#metrics) and the fitness terms accumulated over control
// samples (docs/fitness.md#terms).
#include <nlohmann/json.hpp>

#include "core/sim/metrics_fields.hpp"
#include "core/util/types.hpp"

namespace ismc {

// One run's metrics, with every per-axis field zero at the start.
struct Metrics : MetricsFields<Vec6> {
  Metrics();
};

// Every field of MetricsFields, once, for the readers that walk them all (its JSON, the copy of a
// lock-step lane's result): v(name, is_term, field...) with the same field of each struct given
// (Metrics, or lockstep::LaneResult). `is_term`:
// a fitness term, written under "terms" in metrics.json.
template <class V, class... M>
void visit_metrics(V&& v, M&... m) {
  v("mse", false, m.mse...);
  v("rmse", false, m.rmse...);
  v("max_abs_error", false, m.max_abs_error...);
  v("iae", false, m.iae...);
  v("itae", false, m.itae...);
  v("force_rms", false, m.force_rms...);
  v("force_peak", false, m.force_peak...);
  v("control_energy", false, m.control_energy...);
  v("mechanical_work", false, m.mechanical_work...);
  v("tv_tau", false, m.tv_tau...);
  v("tv_u1", false, m.tv_u1...);
  v("c_s", true, m.c_s...);
  v("unmatched", true, m.unmatched...);
  v("effort", true, m.effort...);
  v("deviation", true, m.deviation...);
  v("s0_norm", true, m.s0_norm...);
  v("max_abs_s_over_phi", false, m.max_abs_s_over_phi...);
  v("time_outside_layer", false, m.time_outside_layer...);
  v("samples", false, m.samples...);
}

// Accumulates Metrics sample by sample; finish() turns sums into means.
class MetricsAccumulator {
 public:
  explicit MetricsAccumulator(double dt) : dt_(dt) {}
  struct Sample {
    double t;
    Vec6 error;  // X_d - X (true)
    Vec6 tau, u1, qd_true, s;
    bool has_surface;
    Vec6 e, ed, C1, C2;  // controller's error state and surface gains
    double phi = 0;      // its boundary layer
  };
  void add(const Sample& x);
  Metrics finish() const;

 private:
  double dt_;
  Metrics m_;
  Vec6 sq_sum_ = Vec6::Zero();
  double force_sq_sum_ = 0;
  bool have_prev_ = false;
  long outside_ = 0;  // samples with some |s_i| > phi
  Vec6 prev_tau_, prev_u1_, prev_e_, prev_ed_;
};

nlohmann::json to_json(const Metrics& m);

}  // namespace ismc
