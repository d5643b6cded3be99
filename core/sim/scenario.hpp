#pragma once
// A closed-loop scenario: everything one closed-loop experiment needs (docs/conventions.md), each
// section typed as its component's own parameter struct. The design layer's Scenario
// (core/design/scenario.hpp) adds what a design needs; reading and writing scenario files is
// core/io's job.
#include <memory>
#include <string>

#include "core/control/controller.hpp"
#include "core/control/controller_set.hpp"
#include "core/control/measurement_params.hpp"
#include "core/model/model_schema.hpp"
#include "core/model/stewart_model.hpp"
#include "core/sim/simulation_params.hpp"

namespace ismc {

struct LoopScenario {
  std::string name = "paper";
  std::string source = "<defaults>";  // file it was read from
  ModelParams model;                  // nominal model (what the controller knows)
  Perturbation perturbation;          // plant = perturbed(model, perturbation)
  TrajectoryParams trajectory;
  SimulationParams simulation;
  MeasurementParams measurement;
  FkSolverParams fk;
  std::string controller = "task-ismc";
  ControllerSet controllers;  // every controller's parsed parameters

  bool perturbed_plant = true;  // false: the plant is the nominal model
  PlantParams plant;            // the plant's engine
  ModelParams plant_params() const {
    return perturbed_plant ? perturbed(model, perturbation) : model;
  }
};

// What a controller needs to know of the loop it runs in.
ControlContext control_context(const LoopScenario& s);
// The controller named by the scenario (or `name`), with its parameters from the scenario.
std::unique_ptr<Controller> make_controller(const LoopScenario& s, const StewartModel& nominal,
                                            const std::string& name = "");

}  // namespace ismc
