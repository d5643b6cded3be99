#pragma once
// A scenario: everything one closed-loop experiment needs (docs/conventions.md). Its typed
// sections are the components' own parameter structs; `controllers`, `fitness` and `design` are
// validated by the layers that own them. Reading and writing scenario files is core/io's job.
#include <yaml-cpp/yaml.h>

#include <memory>
#include <string>

#include "core/control/controller.hpp"
#include "core/control/controller_set.hpp"
#include "core/control/measurement_params.hpp"
#include "core/model/model_schema.hpp"
#include "core/model/stewart_model.hpp"
#include "core/sim/simulation_params.hpp"

namespace ismc {

// Copies are deep: yaml-cpp nodes are references, so the copy constructor and assignment clone
// the raw sections instead of aliasing them (a change to one copy never shows in another).
struct Scenario {
  Scenario() = default;
  Scenario(const Scenario& o);
  Scenario& operator=(const Scenario& o);

  std::string name = "paper";
  std::string source = "<defaults>";  // file it was read from
  ModelParams model;                  // nominal model (what the controller knows)
  Perturbation perturbation;          // plant = perturbed(model, perturbation)
  TrajectoryParams trajectory;
  SimulationParams simulation;
  MeasurementParams measurement;
  FkSolverParams fk;
  std::string controller = "task-ismc";
  ControllerSet controllers;                // every controller's parsed parameters
  YAML::Node fitness{YAML::NodeType::Map};  // validated by the fitness evaluator
  YAML::Node design{YAML::NodeType::Map};   // validated by the design problem / designers

  bool perturbed_plant = true;  // false: the plant is the nominal model
  PlantParams plant;            // the plant's engine
  ModelParams plant_params() const {
    return perturbed_plant ? perturbed(model, perturbation) : model;
  }
};

// What a controller needs to know of the loop it runs in.
ControlContext control_context(const Scenario& s);
// The controller named by the scenario (or `name`), with its parameters from the scenario.
std::unique_ptr<Controller> make_controller(const Scenario& s, const StewartModel& nominal,
                                            const std::string& name = "");

}  // namespace ismc
