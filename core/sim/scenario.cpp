#include "core/sim/scenario.hpp"

namespace ismc {

ControlContext control_context(const LoopScenario& s) {
  ControlContext c;
  c.control_period = s.simulation.control_period();
  c.hold_compensation = s.simulation.hold_compensation;
  c.home_heave = s.trajectory.h0;
  return c;
}

std::unique_ptr<Controller> make_controller(const LoopScenario& s, const StewartModel& nominal,
                                            const std::string& name) {
  const std::string n = name.empty() ? s.controller : name;
  return s.controllers.at(n).make(nominal, control_context(s));
}

}  // namespace ismc
