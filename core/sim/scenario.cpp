#include "core/sim/scenario.hpp"

namespace ismc {

Scenario::Scenario(const Scenario& o)
    : name(o.name),
      source(o.source),
      model(o.model),
      perturbation(o.perturbation),
      trajectory(o.trajectory),
      simulation(o.simulation),
      measurement(o.measurement),
      fk(o.fk),
      controller(o.controller),
      controllers(o.controllers),
      fitness(YAML::Clone(o.fitness)),
      design(YAML::Clone(o.design)),
      perturbed_plant(o.perturbed_plant),
      plant(o.plant) {}

Scenario& Scenario::operator=(const Scenario& o) {
  if (this == &o) return *this;
  name = o.name;
  source = o.source;
  model = o.model;
  perturbation = o.perturbation;
  trajectory = o.trajectory;
  simulation = o.simulation;
  measurement = o.measurement;
  fk = o.fk;
  controller = o.controller;
  perturbed_plant = o.perturbed_plant;
  plant = o.plant;
  controllers = o.controllers;
  // reset() rebinds the handle; operator= would overwrite the node other copies still share
  fitness.reset(YAML::Clone(o.fitness));
  design.reset(YAML::Clone(o.design));
  return *this;
}

ControlContext control_context(const Scenario& s) {
  ControlContext c;
  c.control_period = s.simulation.control_period();
  c.hold_compensation = s.simulation.hold_compensation;
  c.home_heave = s.trajectory.h0;
  return c;
}

std::unique_ptr<Controller> make_controller(const Scenario& s, const StewartModel& nominal,
                                            const std::string& name) {
  const std::string n = name.empty() ? s.controller : name;
  return s.controllers.at(n).make(nominal, control_context(s));
}

}  // namespace ismc
