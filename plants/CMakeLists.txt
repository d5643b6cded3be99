# Plant engines beyond the closed-form model (core/sim/plant_engine.hpp). The MuJoCo plant is
# built when ISMC_WITH_MUJOCO is ON and MuJoCo is found (Debian: libmujoco-dev); otherwise asking
# for plant.engine `mujoco` says how to enable it. Linked whole-archive into `ismc_plants` so the
# engines' self-registration survives the linker.
# The header and library are looked up directly: Debian's mujoco::mujoco target (2.2.2) names an
# include directory (libqhull_r) that the package does not install, which CMake rejects.
if(ISMC_WITH_MUJOCO)
  find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
  find_library(MUJOCO_LIBRARY mujoco)
endif()
if(ISMC_WITH_MUJOCO AND MUJOCO_INCLUDE_DIR AND MUJOCO_LIBRARY)
  add_library(ismc_plant_mujoco STATIC mujoco/mjcf.cpp mujoco/mujoco_plant.cpp mujoco/registration.cpp)
  target_include_directories(ismc_plant_mujoco SYSTEM PUBLIC ${MUJOCO_INCLUDE_DIR})
  target_link_libraries(ismc_plant_mujoco PUBLIC ismc_core ${MUJOCO_LIBRARY})
  set(plant_libs ismc_plant_mujoco)
  message(STATUS "plant engine mujoco: built (${MUJOCO_LIBRARY})")
else()
  add_library(ismc_plant_unavailable STATIC unavailable.cpp)
  target_link_libraries(ismc_plant_unavailable PUBLIC ismc_core)
  set(plant_libs ismc_plant_unavailable)
  message(STATUS "plant engine mujoco: not built (install libmujoco-dev, -DISMC_WITH_MUJOCO=ON)")
endif()
ismc_target_defaults(${plant_libs})
add_library(ismc_plants INTERFACE)
target_link_libraries(ismc_plants INTERFACE "$<LINK_LIBRARY:WHOLE_ARCHIVE,${plant_libs}>")
