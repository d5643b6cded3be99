#include "core/sim/simulation.hpp"

#include <cmath>
#include <sstream>

#include "core/model/actuator.hpp"
#include "core/sim/unmatched.hpp"

namespace ismc {
namespace {

// Safety checks on the true plant state; kind none if fine. The condition number (an LU and
// an estimate) is checked every `kConditionEvery` steps: it changes slowly, the rest every step.
constexpr long kConditionEvery = 10;
SimulationFailure check_state(const PlantState& x, const PoseKinematics& k,
                              const SimulationParams& p, bool check_condition, double t_end) {
  if (!x.X.allFinite() || !x.Xd.allFinite()) return SimulationFailure::nonfinite_state(t_end);
  for (int i = 0; i < kLegs; ++i) {
    if (!(k.q[i] >= p.leg_length_min && k.q[i] <= p.leg_length_max))
      return SimulationFailure::leg_length(i, k.q[i], p.leg_length_min, p.leg_length_max, t_end);
  }
  if (!check_condition) return {};
  // 1-norm condition estimate of J_X (cheap, from its LU factorisation)
  const double rc = Eigen::PartialPivLU<Mat6>(k.JX).rcond();
  if (!(rc > 1.0 / p.max_jacobian_condition))
    return SimulationFailure::condition(1.0 / rc, p.max_jacobian_condition, t_end);
  return {};
}

}  // namespace

void TimeSeries::reserve(std::size_t n) {
  Signal* signals[] = {&Xd, &X, &X_hat, &q, &tau, &s, &u1};
  bool empty = t.empty();
  for (const Signal* v : signals) empty = empty && v->empty();
  if (empty) {                     // the allocators move with the (empty) vectors assigned
    const std::size_t align = 64;  // room for each signal's alignment
    auto arena = std::make_shared<Arena>(n * (sizeof(double) + 7 * sizeof(Vec6)) + 8 * align);
    t = decltype(t)(ArenaAllocator<double>(arena));
    for (Signal* v : signals) *v = Signal(ArenaAllocator<Vec6>(arena));
  }
  t.reserve(n);
  for (Signal* v : signals) v->reserve(n);
}

ClosedLoop::ClosedLoop(const LoopScenario& s)
    : s_(s),
      nominal_(s.model),
      plant_(s.plant_params()),
      trajectory_(s.trajectory),
      engine_(make_plant_engine(s)) {}

SimulationResult ClosedLoop::run(Controller& controller, const RunOptions& opt) const {
  const SimulationParams& sp = s_.simulation;
  const double h = sp.step;
  const double duration = opt.duration > 0 ? opt.duration : s_.trajectory.duration;
  const long steps = std::lround(duration / h);
  const double dt_control = h * sp.control_every;

  SimulationResult out;
  MetricsAccumulator acc(dt_control);
  if (opt.log)
    out.series.reserve(static_cast<std::size_t>(steps / sp.control_every / sp.log_every + 2));

  // the plant starts on the trajectory (plus an optional offset)
  TrajectoryPoint ref = trajectory_.at(0.0);
  TrajectoryPoint next = ref;  // the reference at the next control sample (computed once)
  const std::unique_ptr<PlantRun> plant = engine_->start({ref.X + sp.initial_offset, ref.Xd});
  const PlantState* x = &plant->state();
  PoseKinematics k;
  plant_.kinematics(x->X, k);
  Vec6 q_true, qd_true;  // what the leg sensors read
  MeasurementChain sensors(plant_.geometry(), s_.measurement);
  sensors.reset(ref.X);  // the estimator is warm-started at the known initial pose
  bool reset_done = false;
  Vec6 tau = Vec6::Zero();
  // the legs' actuators (plant.actuator): the plant gets their force, not the command
  const bool lag = s_.plant.actuator.enabled();
  LegActuators actuators(s_.plant.actuator);
  TruePerturbationSum truth(dt_control);
  long sample = 0;

  for (long n = 0; n < steps; ++n) {
    const double t = n * h;
    if (n % sp.control_every == 0) {
      ref = n == 0 ? trajectory_.at(t) : next;
      next = trajectory_.at((n + sp.control_every) * h);  // exactly the next sample's time
      // the command is held over [t, t + dt]: feed forward the mean desired acceleration
      if (sp.hold_compensation) ref.Xdd = (next.Xd - ref.Xd) / dt_control;
      plant->legs(k, q_true, qd_true);
      const Measurement& m = sensors.sample(t, *x, k, q_true, qd_true);
      if (m.fk.residual > s_.measurement.fk_failure_residual || !m.X_hat.allFinite()) {
        out.stop(
            SimulationFailure::fk_failed(t, m.fk.residual, s_.measurement.fk_failure_residual));
        break;
      }
      if (!reset_done) {
        controller.reset(m, ref);
        reset_done = true;
      }
      tau = controller.control(t, m, ref);
      if (!tau.allFinite()) {
        out.stop(SimulationFailure::nonfinite_force(t));
        break;
      }
      if (lag && n == 0) actuators.reset(tau);
      const ControlSignals& sig = controller.signals();
      if (opt.true_perturbation) {
        // the force the legs exert now against the one commanded
        const Vec6 applied = lag ? actuators.force() : tau;
        const Vec6 w = opt.disturbance ? (*opt.disturbance)(t, *x) : Vec6::Zero();
        truth.add(true_perturbation(plant_, nominal_, k, x->Xd, applied, tau, w, sig.joint_space),
                  sig.C1, sig.C2);
      }
      const Vec6 err = ref.X - x->X;
      acc.add({t, err, tau, sig.u1, qd_true, sig.has_surface ? sig.s : Vec6::Zero(),
               sig.has_surface, sig.e, sig.ed, sig.C1, sig.C2, sig.phi});
      if (opt.log && sample % sp.log_every == 0) {
        out.series.t.push_back(t);
        out.series.Xd.push_back(ref.X);
        out.series.X.push_back(x->X);
        out.series.X_hat.push_back(m.X_hat);
        out.series.q.push_back(k.q);
        out.series.tau.push_back(tau);
        out.series.s.push_back(sig.s);
        out.series.u1.push_back(sig.u1);
      }
      ++sample;
    }
    x = &plant->step(lag ? actuators.step(tau, h) : tau, t, h, k, opt.disturbance);
    out.t_end = t + h;
    const SimulationFailure why = check_state(*x, k, sp, n % kConditionEvery == 0, out.t_end);
    if (why.failed()) {
      out.stop(why);
      break;
    }
  }
  out.metrics = acc.finish();
  out.metrics.perturbation_true = truth.total();
  out.metrics.unmatched_true = truth.unmatched();
  return out;
}

}  // namespace ismc
