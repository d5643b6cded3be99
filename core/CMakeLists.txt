configure_file(version.hpp.in ${PROJECT_BINARY_DIR}/generated/core/version.hpp @ONLY)

add_library(ismc_core STATIC
  io/schema.cpp
  io/scenario.cpp
  io/scenario_checks.cpp
  model/kinematics.cpp
  model/stewart_model.cpp
  model/trajectory.cpp
  model/plant.cpp
  control/measurement.cpp
  control/controller_registry.cpp
  control/pid.cpp
  control/ctc.cpp
  control/smc.cpp
  control/task_ismc.cpp
  control/hybrid_ismc.cpp
  sim/metrics.cpp
  sim/simulation.cpp
  sim/outputs.cpp
  design/design_space.cpp
  design/fitness.cpp
  design/batch.cpp
  design/designer.cpp
  design/designer_registry.cpp
  design/design_run.cpp
)
ismc_target_defaults(ismc_core)
target_include_directories(ismc_core PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(ismc_core PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX yaml-cpp nlohmann_json::nlohmann_json)
