#pragma once
// The closed loop (docs/simulation.md#closed-loop): perturbed plant by RK4, control sampled and
// held every `control_every` steps, measurement chain, per-step checks that stop a failing run with
// a recorded reason, optional logging, metrics.
#include <memory>
#include <string>
#include <vector>

#include "core/control/controller.hpp"
#include "core/model/plant.hpp"
#include "core/sim/failure.hpp"
#include "core/sim/metrics.hpp"
#include "core/sim/plant_engine.hpp"
#include "core/sim/scenario.hpp"
#include "core/util/arena.hpp"

namespace ismc {

// Logged time series, one row per kept control sample.
struct TimeSeries {
  // after reserve, the eight share one arena on huge pages (core/util/arena.hpp): logging 10 s
  // fills 3.8 MB
  using Signal = std::vector<Vec6, ArenaAllocator<Vec6>>;
  std::vector<double, ArenaAllocator<double>> t;
  Signal Xd, X, X_hat, q, tau, s, u1;
  // room for n rows; on an empty series, in one arena
  void reserve(std::size_t n);
};

struct SimulationResult {
  SimulationFailure failure;  // why the run stopped early (kind none: it did not)
  double t_end = 0.0;         // simulated time reached, s
  Metrics metrics;
  TimeSeries series;
  bool ok() const { return !failure.failed(); }
  std::string reason() const { return failure.message(); }  // empty when it did not fail
  void stop(const SimulationFailure& f) { failure = f; }
};

struct RunOptions {
  double duration = -1.0;  // s; < 0: the scenario's trajectory duration
  bool log = false;
  const Disturbance* disturbance = nullptr;  // extra generalised force on the plant
  // evaluate the true lumped perturbation at every control sample (Metrics::unmatched_true)
  bool true_perturbation = false;
};

class ClosedLoop {
 public:
  explicit ClosedLoop(const LoopScenario& s);
  const LoopScenario& scenario() const { return s_; }
  const StewartModel& nominal() const { return nominal_; }
  // The plant's parameters as a closed-form model (geometry, kinematics of the true pose).
  const StewartModel& plant() const { return plant_; }
  // The engine that simulates the plant (scenario key plant.engine).
  const PlantEngine& engine() const { return *engine_; }
  const PaperTrajectory& trajectory() const { return trajectory_; }
  // Thread-safe: all per-run state lives in the controller and in locals.
  SimulationResult run(Controller& controller, const RunOptions& opt = {}) const;

 private:
  LoopScenario s_;
  StewartModel nominal_;
  StewartModel plant_;
  PaperTrajectory trajectory_;
  std::shared_ptr<const PlantEngine> engine_;
};

}  // namespace ismc
