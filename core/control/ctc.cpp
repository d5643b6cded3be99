// `ctc`: task-space computed torque, the nominal part of the task-space ISMC alone (paper eq. 17).
#include "core/control/controller_registry.hpp"
#include "core/control/gains.hpp"
#include "core/control/task_space.hpp"

namespace ismc {
namespace {

class ComputedTorque : public Controller {
 public:
  ComputedTorque(const PdGains& g, const StewartModel& nominal, const ControlContext& ctx)
      : g_(g), model_(nominal), dt_(ctx.control_period), hold_(ctx.hold_compensation ? dt_ : 0.0) {}
  void reset(const Measurement&, const TrajectoryPoint&) override {}
  Vec6 control(double, const Measurement& m, const TrajectoryPoint& ref) override {
    sig_.e = ref.X - m.X_hat;
    sig_.ed = ref.Xd - m.Xd_hat;
    const Vec6 a = ref.Xdd + g_.Kp.cwiseProduct(sig_.e) + g_.Kd.cwiseProduct(sig_.ed);
    return task_space_law(model_, m, a, Vec6::Zero(), hold_, held_, sig_);
  }

 private:
  PdGains g_;
  const StewartModel& model_;
  double dt_;
  double hold_;  // hold interval for the model terms (0: evaluate at the sample)
  HeldModelTerms held_;
};

}  // namespace

void register_ctc(ControllerRegistry& r) {
  r.add(controller_entry<PdGains, ComputedTorque>(
      "ctc", "task-space computed torque (the nominal part of task-ismc alone)"));
}

}  // namespace ismc
