#pragma once
// The MuJoCo plant (plant.engine: mujoco): the generated MJCF (mjcf.hpp) compiled once into an
// immutable mjModel shared by every thread; each run owns its mjData (MuJoCo's per-thread
// workspace). One step (one or more MuJoCo steps, mjcf.hpp): leg forces to the motors, the
// Coulomb friction term to the slide joints (evaluated at the start of each MuJoCo step, held
// over it), an optional disturbance to the platform, mj_step; the task-space state is read back
// from the platform's free joint and the leg lengths and rates from the slide joints.
#include <mujoco/mujoco.h>

#include <memory>

#include "core/sim/plant_engine.hpp"
#include "plants/mujoco/mjcf.hpp"

namespace ismc::mujoco {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

class MujocoPlant;

class MujocoRun : public PlantRun {
 public:
  MujocoRun(const MujocoPlant& plant, const PlantState& x0);
  const PlantState& step(const Vec6& tau, double t, double h, PoseKinematics& k,
                         const Disturbance* disturbance) override;
  const PlantState& state() const override { return x_; }
  void legs(const PoseKinematics& k, Vec6& q, Vec6& qd) const override;
  mjData* data() const { return d_.get(); }
  // Largest violation of the platform-joint constraints at the current state, m.
  double constraint_violation() const;

 private:
  void read_state();
  const MujocoPlant& plant_;
  std::unique_ptr<mjData, DataDeleter> d_;
  PlantState x_;
};

class MujocoPlant : public PlantEngine {
 public:
  explicit MujocoPlant(const LoopScenario& s, const MjcfOptions& o = {});
  std::string name() const override { return "mujoco"; }
  std::unique_ptr<PlantRun> start(const PlantState& x0) const override;
  std::unique_ptr<MujocoRun> start_mujoco(const PlantState& x0) const;
  std::string model_file_name() const override { return "plant.mjcf.xml"; }
  std::string model_file() const override { return xml_; }

  const mjModel* model() const { return m_.get(); }
  const StewartModel& closed_form() const { return closed_form_; }
  const LegFrames& frames() const { return frames_; }
  // Put a run's mjData in the state x: the platform at the pose and rate, every leg's joints
  // on it (inverse kinematics of the universal joint and the slide).
  void set_state(mjData* d, const PlantState& x) const;
  // Indices into qpos/qvel.
  struct Addresses {
    int platform_qpos = 0, platform_qvel = 0, platform_body = 0;
    std::array<int, kLegs> hinge1_qpos, hinge2_qpos, slide_qpos, hinge1_qvel, hinge2_qvel,
        slide_qvel;
  };
  const Addresses& addresses() const { return a_; }
  double coulomb(double slide_rate) const;
  int substeps() const { return substeps_; }  // MuJoCo steps per plant step

 private:
  StewartModel closed_form_;  // the same plant's geometry, for the pose kinematics
  LegFrames frames_;
  std::string xml_;
  std::unique_ptr<mjModel, ModelDeleter> m_;
  Addresses a_;
  int substeps_ = 1;
};

}  // namespace ismc::mujoco
