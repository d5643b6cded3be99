#pragma once
// The fields of one run's metrics (docs/simulation.md#metrics), written once for an axis type:
// Metrics (core/sim/metrics.hpp) has them with Eigen's Vec6, and the lock-step kernel's
// lockstep::LaneResult (core/sim/lockstep_abi.hpp) with plain double[6], because no library type
// may cross into the kernel's per-instruction-set translation units. A field added here is in
// both; visit_metrics (core/sim/metrics.hpp) names each one for the JSON and for the copy of a
// lane's result, and does not compile without it.
// No include: a pure aggregate, nothing for another instruction set's copy to share.

namespace ismc {

template <class Axes>
struct MetricsFields {
  // tracking of the true pose, per axis (m or rad)
  Axes mse, rmse, max_abs_error;
  Axes iae, itae;
  // leg forces
  double force_rms = 0, force_peak = 0;
  double control_energy = 0;     // int |tau|^2 dt, N^2 s
  double mechanical_work = 0;    // int sum |tau_i q_dot_i| dt, J
  double tv_tau = 0, tv_u1 = 0;  // total variation (chattering), N
  // fitness terms
  double c_s = 0;        // sum |s_k| dt
  double unmatched = 0;  // sum |P_C d_hat_k| dt
  double effort = 0;     // sum |u1_k|^2 dt
  double deviation = 0;  // sum |X_k - X_d,k| dt
  double s0_norm = 0;    // |s(0)|
  // from the simulator's true plant (core/sim/unmatched.hpp), only when the run is asked for them
  // (RunOptions::true_perturbation; 0 otherwise, and always on the lock-step kernel, which does
  // not serve such runs): sum |d_k| dt and sum |P_C d_k| dt
  double perturbation_true = 0;
  double unmatched_true = 0;
  // boundary-layer occupancy (controllers with a surface): how far s gets against phi, and the
  // fraction of control samples with some |s_i| > phi (outside the layer, where the switching
  // saturates). With the sign law (phi = 0) the ratio is infinite for s != 0 (null in JSON).
  Axes max_abs_s_over_phi;
  double time_outside_layer = 0;
  long samples = 0;
};

}  // namespace ismc
