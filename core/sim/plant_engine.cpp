#include "core/sim/plant_engine.hpp"

#include "core/sim/scenario.hpp"
#include "core/util/errors.hpp"
#include "core/util/messages.hpp"

namespace ismc {
namespace {

class ClosedFormRun : public PlantRun {
 public:
  ClosedFormRun(const StewartModel& model, const PlantState& x0) : model_(model), x_(x0) {}
  const PlantState& step(const Vec6& tau, double t, double h, PoseKinematics& k,
                         const Disturbance* disturbance) override {
    x_ = rk4_step(model_, x_, tau, t, h, k, disturbance);
    return x_;
  }
  const PlantState& state() const override { return x_; }
  void legs(const PoseKinematics& k, Vec6& q, Vec6& qd) const override {
    q = k.q;
    qd = k.JX * x_.Xd;
  }

 private:
  const StewartModel& model_;
  PlantState x_;
};

}  // namespace

std::unique_ptr<PlantRun> ClosedFormPlant::start(const PlantState& x0) const {
  return std::make_unique<ClosedFormRun>(model_, x0);
}

PlantEngineRegistry& PlantEngineRegistry::instance() {
  static PlantEngineRegistry r;
  static const bool closed_form = [] {
    r.add("closed-form", [](const LoopScenario& s) {
      return std::make_unique<ClosedFormPlant>(s.plant_params());
    });
    return true;
  }();
  (void)closed_form;
  return r;
}

const std::vector<std::string>& PlantEngineRegistry::names() {
  static const std::vector<std::string> n{"closed-form", "mujoco"};
  return n;
}

bool PlantEngineRegistry::built(const std::string& name) const {
  return factories_.count(name) > 0;
}

void PlantEngineRegistry::require(const std::string& name, const std::string& where) const {
  if (built(name)) return;
  const auto u = unavailable_.find(name);
  if (u != unavailable_.end())
    throw InputError(bad_value(where, "", name,
                               join(names()) + ", or install the Debian package " +
                                   u->second.package + " and configure with -D" + u->second.option +
                                   "=ON",
                               "the " + name + " plant was not built"));
  throw InputError(bad_value(where, "", name, join(names())));
}

std::unique_ptr<PlantEngine> PlantEngineRegistry::make(const LoopScenario& s) const {
  require(s.plant.engine, s.source + ": key 'plant.engine'");
  return factories_.at(s.plant.engine)(s);
}

std::unique_ptr<PlantEngine> make_plant_engine(const LoopScenario& s) {
  return PlantEngineRegistry::instance().make(s);
}

}  // namespace ismc
