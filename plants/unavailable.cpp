// Built instead of plants/mujoco/ when MuJoCo was not found or ISMC_WITH_MUJOCO is OFF: asking for
// plant.engine `mujoco` then exits 2 naming the Debian package and the CMake option.
#include "core/sim/plant_engine.hpp"

namespace ismc {
namespace {

const bool registered = [] {
  PlantEngineRegistry::instance().add_unavailable("mujoco", {"libmujoco-dev", "ISMC_WITH_MUJOCO"});
  return true;
}();

}  // namespace
}  // namespace ismc
