// Registers the MuJoCo plant as plant.engine `mujoco` (linked whole-archive, see
// plants/CMakeLists.txt, so this survives the linker).
#include "core/sim/scenario.hpp"
#include "plants/mujoco/mujoco_plant.hpp"

namespace ismc::mujoco {
namespace {

const bool registered = [] {
  PlantEngineRegistry::instance().add(
      "mujoco", [](const LoopScenario& s) { return std::make_unique<MujocoPlant>(s); });
  return true;
}();

}  // namespace
}  // namespace ismc::mujoco
