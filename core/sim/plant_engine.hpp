#pragma once
// The plant behind the closed loop (docs/plant_mujoco.md), by engine (scenario key `plant.engine`):
//   closed-form  the perturbed task-space model integrated by RK4 (core/model/plant.hpp);
//   mujoco       the same platform as a MuJoCo multibody (plants/mujoco/, optional at build time).
// An engine is immutable and shared by every thread; each run asks it for a PlantRun, the mutable
// per-run (so per-thread) state, which steps the plant with the leg forces held over the step.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/model/plant.hpp"

namespace ismc {

struct LoopScenario;

class PlantRun {
 public:
  virtual ~PlantRun() = default;
  // Advance by h from t with leg forces tau held; `k` must hold the kinematics of the current
  // pose on entry and holds those of the returned pose on return.
  virtual const PlantState& step(const Vec6& tau, double t, double h, PoseKinematics& k,
                                 const Disturbance* disturbance) = 0;
  virtual const PlantState& state() const = 0;
  // What the leg sensors read before quantisation and noise: lengths (m) and rates (m/s).
  // `k`: kinematics of the current pose.
  virtual void legs(const PoseKinematics& k, Vec6& q, Vec6& qd) const = 0;
};

class PlantEngine {
 public:
  virtual ~PlantEngine() = default;
  virtual std::string name() const = 0;
  // A run starting at state x0 (legs consistent with the pose, at rest relative to it).
  virtual std::unique_ptr<PlantRun> start(const PlantState& x0) const = 0;
  // The engine's own model file (written beside results), with its file name; empty if none.
  virtual std::string model_file_name() const { return {}; }
  virtual std::string model_file() const { return {}; }
};

// The closed-form plant: bit-identical to calling rk4_step on the plant model.
class ClosedFormPlant : public PlantEngine {
 public:
  explicit ClosedFormPlant(const ModelParams& plant) : model_(plant) {}
  std::string name() const override { return "closed-form"; }
  std::unique_ptr<PlantRun> start(const PlantState& x0) const override;
  const StewartModel& model() const { return model_; }

 private:
  StewartModel model_;
};

// Engines by name. Optional engines register themselves from their own library; one that was not
// built is registered as unavailable with the Debian package and CMake option that enable it.
class PlantEngineRegistry {
 public:
  using Factory = std::function<std::unique_ptr<PlantEngine>(const LoopScenario&)>;
  struct Unavailable {
    std::string package, option;
  };
  static PlantEngineRegistry& instance();
  void add(const std::string& name, Factory f) { factories_[name] = std::move(f); }
  void add_unavailable(const std::string& name, const Unavailable& u) { unavailable_[name] = u; }
  // Every engine name the scenario may give (built or not).
  static const std::vector<std::string>& names();
  bool built(const std::string& name) const;
  // Throws InputError naming `where` (file and key) if the engine is not built.
  void require(const std::string& name, const std::string& where) const;
  std::unique_ptr<PlantEngine> make(const LoopScenario& s) const;

 private:
  std::map<std::string, Factory> factories_;
  std::map<std::string, Unavailable> unavailable_;
};

std::unique_ptr<PlantEngine> make_plant_engine(const LoopScenario& s);

}  // namespace ismc
