// `smc`: simple task-space sliding mode control (docs/control.md#smc), the paper's baseline.
//   s = e_dot + Lambda e,
//   tau = J_X^-T [ M_N (X_ddot_d + Lambda e_dot) + V_N X_dot_hat + G_N + K s/(|s| + phi) ]
#include "core/control/controller_registry.hpp"
#include "core/control/gains.hpp"
#include "core/control/sliding_surface.hpp"
#include "core/control/task_space.hpp"

namespace ismc {
namespace {

class SimpleSmc : public Controller {
 public:
  SimpleSmc(const SmcGains& g, const StewartModel& nominal, const ControlContext& ctx)
      : g_(g), model_(nominal), hold_(ctx.hold_compensation ? ctx.control_period : 0.0) {
    sig_.has_surface = true;
    sig_.phi = g.phi;
    sig_.C1 = g.Lambda;
  }
  void reset(const Measurement&, const TrajectoryPoint&) override {}
  Vec6 control(double, const Measurement& m, const TrajectoryPoint& ref) override {
    sig_.e = ref.X - m.X_hat;
    sig_.ed = ref.Xd - m.Xd_hat;
    sig_.s = sig_.ed + g_.Lambda.cwiseProduct(sig_.e);
    const Vec6 a = ref.Xdd + g_.Lambda.cwiseProduct(sig_.ed);
    const Vec6 w1 = g_.K.cwiseProduct(switching(sig_.s, g_.phi));
    return task_space_law(model_, m, a, w1, hold_, held_, sig_);
  }

 private:
  SmcGains g_;
  const StewartModel& model_;
  double hold_;
  HeldModelTerms held_;
};

}  // namespace

void register_smc(ControllerRegistry& r) {
  r.add(controller_entry<SmcGains, SimpleSmc>(
      "smc", "simple task-space sliding mode control, s = e_dot + Lambda e"));
}

}  // namespace ismc
