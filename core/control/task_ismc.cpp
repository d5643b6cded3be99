// `task-ismc`: task-space integral sliding mode control (paper eq. 17, 20, 43;
// docs/control.md#task-ismc).
//   tau = J_X^-T [ M_N (X_ddot_d + Kp e + Kd e_dot) + V_N X_dot_hat + G_N + K s/(|s| + phi) ]
// with every model term at the estimate X_hat and e = X_d - X_hat.
#include "core/control/controller_registry.hpp"
#include "core/control/gains.hpp"
#include "core/control/sliding_surface.hpp"
#include "core/control/task_space.hpp"

namespace ismc {
namespace {

class TaskIsmc : public Controller {
 public:
  TaskIsmc(const IsmcGains& g, const StewartModel& nominal, const ControlContext& ctx)
      : g_(g), model_(nominal), dt_(ctx.control_period), hold_(ctx.hold_compensation ? dt_ : 0.0) {
    surface_.configure(g.C1, g.C2, g.pd.Kp, g.pd.Kd);
    sig_.has_surface = true;
    sig_.phi = g.phi;
    sig_.C1 = g.C1;
    sig_.C2 = g.C2;
  }
  void reset(const Measurement& m, const TrajectoryPoint& ref) override {
    surface_.reset(ref.X - m.X_hat, ref.Xd - m.Xd_hat);
    first_ = true;
  }
  Vec6 control(double, const Measurement& m, const TrajectoryPoint& ref) override {
    sig_.e = ref.X - m.X_hat;
    sig_.ed = ref.Xd - m.Xd_hat;
    sig_.s = surface_.update(sig_.e, sig_.ed, first_ ? 0.0 : dt_);
    first_ = false;
    const Vec6 a = ref.Xdd + g_.pd.Kp.cwiseProduct(sig_.e) + g_.pd.Kd.cwiseProduct(sig_.ed);
    const Vec6 w1 = g_.K.cwiseProduct(switching(sig_.s, g_.phi));
    return task_space_law(model_, m, a, w1, hold_, held_, sig_);
  }

 private:
  IsmcGains g_;
  const StewartModel& model_;
  double dt_;
  double hold_;  // hold interval for the model terms (0: evaluate at the sample)
  IntegralSlidingSurface surface_;
  HeldModelTerms held_;
  bool first_ = true;
};

}  // namespace

void register_task_ismc(ControllerRegistry& r) {
  r.add(controller_entry<IsmcGains, TaskIsmc>(
      "task-ismc", "task-space integral sliding mode control (paper eq. 17, 20, 43)"));
}

}  // namespace ismc
