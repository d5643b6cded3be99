// `pid`: joint-space PID per leg with gravity feed-forward at the desired pose
// (docs/control.md#pid).
// Gain rule (core/control/joint_pid.hpp): each leg loop has the bandwidth of the task-space Kp, Kd.
#include "core/control/controller_registry.hpp"
#include "core/control/gains.hpp"
#include "core/control/joint_pid.hpp"
#include "core/control/joint_reference.hpp"

namespace ismc {

JointPidGains joint_pid_gains(const PidGains& g, const StewartModel& nominal, double home_heave) {
  PoseKinematics home;
  Vec6 Xh = Vec6::Zero();
  Xh[2] = home_heave;
  nominal.kinematics(Xh, home);
  const Mat6 Jinv = home.JX.inverse();
  const Mat6 D = Jinv.transpose() * nominal.mass_matrix(home) * Jinv;
  JointPidGains out;
  out.kp = D.diagonal().cwiseProduct(g.pd.Kp);
  out.kd = D.diagonal().cwiseProduct(g.pd.Kd);
  out.ki = g.ki_ratio * out.kp;
  return out;
}

namespace {

class JointPid : public Controller {
 public:
  JointPid(const PidGains& g, const StewartModel& nominal, const ControlContext& ctx)
      : g_(g), model_(nominal), dt_(ctx.control_period) {
    sig_.joint_space = true;
    const JointPidGains leg = joint_pid_gains(g, model_, ctx.home_heave);
    kp_ = leg.kp;
    kd_ = leg.kd;
    ki_ = leg.ki;
  }
  void reset(const Measurement& m, const TrajectoryPoint& ref) override {
    integral_.setZero();
    joint_reference(model_, ref, jr_);
    prev_e_ = jr_.q - m.q;
    first_ = true;
  }
  Vec6 control(double, const Measurement& m, const TrajectoryPoint& ref) override {
    joint_reference(model_, ref, jr_);
    sig_.e = jr_.q - m.q;
    sig_.ed = jr_.qd - m.qd;
    if (!first_) integral_ += 0.5 * dt_ * (prev_e_ + sig_.e);  // trapezoidal rule
    first_ = false;
    prev_e_ = sig_.e;
    const Vec6 gravity_ff = jr_.k.JX.transpose().partialPivLu().solve(model_.gravity(jr_.k));
    sig_.u0 = gravity_ff + kp_.cwiseProduct(sig_.e) + kd_.cwiseProduct(sig_.ed) +
              ki_.cwiseProduct(integral_);
    return sig_.u0;
  }

 private:
  PidGains g_;
  const StewartModel& model_;
  double dt_;
  Vec6 kp_, kd_, ki_;
  Vec6 integral_ = Vec6::Zero(), prev_e_ = Vec6::Zero();
  JointReference jr_;
  bool first_ = true;
};

}  // namespace

void register_pid(ControllerRegistry& r) {
  r.add(controller_entry<PidGains, JointPid>(
      "pid", "joint-space PID per leg with gravity feed-forward, gains scaled by joint inertia"));
}

}  // namespace ismc
