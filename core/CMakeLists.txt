# One library per layer; each links only the layers below it (docs/architecture.md):
#   util < model < control < sim < design < io
# tests/check_layers.py fails the build's tests if a file includes from a layer above its own.
configure_file(util/version.hpp.in ${PROJECT_BINARY_DIR}/generated/core/util/version.hpp @ONLY)

function(ismc_add_layer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(ismc_${name} STATIC ${ARG_SOURCES})
  add_library(ismc::${name} ALIAS ismc_${name})
  set_target_properties(ismc_${name} PROPERTIES EXPORT_NAME ${name})
  ismc_target_defaults(ismc_${name})
  target_include_directories(ismc_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>
    $<INSTALL_INTERFACE:include/ismc>)
  target_link_libraries(ismc_${name} PUBLIC ${ARG_DEPS})
  set_property(GLOBAL APPEND PROPERTY ISMC_LAYER_TARGETS ismc_${name})
endfunction()

ismc_add_layer(util SOURCES util/schema.cpp util/messages.cpp
  DEPS Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json)
ismc_add_layer(model SOURCES model/kinematics.cpp model/stewart_model.cpp model/trajectory.cpp
  model/plant.cpp model/actuator.cpp
  DEPS ismc_util)
ismc_add_layer(control SOURCES control/measurement.cpp control/controller_registry.cpp control/controller_set.cpp
  control/pid.cpp control/ctc.cpp control/smc.cpp control/task_ismc.cpp control/hybrid_ismc.cpp
  DEPS ismc_model)
ismc_add_layer(sim SOURCES sim/scenario.cpp sim/failure.cpp sim/metrics.cpp sim/simulation.cpp sim/outputs.cpp
  sim/plant_engine.cpp sim/lockstep.cpp sim/unmatched.cpp sim/run_controller.cpp
  DEPS ismc_control)
# The lock-step kernels, one translation unit per instruction set with that set's flags; which one
# runs is chosen at run time (core/sim/lockstep.cpp). No floating-point contraction: a lane's
# result must not depend on the instruction set.
if(ISMC_HAVE_LOCKSTEP)
  # The plain one lane (no FMA instructions, the C library's fma) and the counted lane are built
  # by the main compiler; the fast units by the kernel's compiler (cmake/IsmcKernelCompiler.cmake),
  # so the bit-identity tests compare the two compilers' code on every run.
  target_sources(ismc_sim PRIVATE sim/lockstep_counted.cpp sim/lockstep_one_lane.cpp)
  set_source_files_properties(sim/lockstep_counted.cpp sim/lockstep_one_lane.cpp PROPERTIES
    COMPILE_OPTIONS "-ffp-contract=off")
  ismc_kernel_unit(ismc_sim sim/lockstep_one_lane_fma.cpp "-mfma" FALSE)
  ismc_kernel_unit(ismc_sim sim/lockstep_sse2.cpp "" TRUE)
  # The packs are compiled without the loop vectoriser, which only reshuffles loops of whole
  # batches (measured side by side, results/scaling/README.md: 3 % faster on AVX-512, 2 % on
  # AVX2). It changes no operation: without -ffast-math no floating-point arithmetic is
  # reordered, so the bits stay the one lane's (tests/sim/test_lockstep*.cpp).
  ismc_kernel_unit(ismc_sim sim/lockstep_avx2.cpp "-mavx2;-mfma" TRUE)
  ismc_kernel_unit(ismc_sim sim/lockstep_avx512.cpp "-mavx512f;-mfma" TRUE)
  target_compile_definitions(ismc_sim PRIVATE ISMC_HAVE_LOCKSTEP)
  target_include_directories(ismc_sim PRIVATE ${ISMC_XSIMD_INCLUDE})
endif()
ismc_add_layer(design SOURCES design/design_space.cpp design/fitness.cpp design/fitness_config.cpp
  design/batch.cpp
  design/designer.cpp design/designer_registry.cpp design/design_run.cpp
  design/design_log.cpp design/design_section.cpp design/design_history.cpp design/design_replay.cpp
  design/bound_diagnostics.cpp design/landscape.cpp design/termination.cpp
  design/reference_weights.cpp
  DEPS ismc_sim OpenMP::OpenMP_CXX)
# multi-objective design: Pareto utilities, objectives, fronts (docs/multi_objective.md)
target_sources(ismc_design PRIVATE design/pareto.cpp design/objectives.cpp design/front.cpp)
ismc_add_layer(io SOURCES io/scenario.cpp io/scenario_checks.cpp io/plugins.cpp io/run_folder.cpp
  DEPS ismc_design ${CMAKE_DL_LIBS})

# Everything of core, for the designer families, benchmarks, the CLI and tests.
add_library(ismc_core INTERFACE)
add_library(ismc::core ALIAS ismc_core)
set_target_properties(ismc_core PROPERTIES EXPORT_NAME core)
target_link_libraries(ismc_core INTERFACE ismc_io)

# Headers only, for designer plugins: a plugin is a MODULE library loaded by the ismc program,
# whose references to ismc code resolve against the program (docs/plugins.md).
add_library(ismc_plugin_api INTERFACE)
add_library(ismc::plugin_api ALIAS ismc_plugin_api)
set_target_properties(ismc_plugin_api PROPERTIES EXPORT_NAME plugin_api)
target_compile_features(ismc_plugin_api INTERFACE cxx_std_17)
# as for the program's own code: a plugin designer's run that can end without its DesignReport
# does not compile
target_compile_options(ismc_plugin_api INTERFACE -Werror=return-type)
target_include_directories(ismc_plugin_api INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:include/ismc>)
target_link_libraries(ismc_plugin_api INTERFACE Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json)

# Installed: the layer libraries, their headers and the generated version header.
get_property(layer_targets GLOBAL PROPERTY ISMC_LAYER_TARGETS)
install(TARGETS ${layer_targets} ismc_core ismc_plugin_api EXPORT ismcTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} INCLUDES DESTINATION include/ismc)
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION include/ismc/core
        FILES_MATCHING PATTERN "*.hpp")
install(FILES ${PROJECT_BINARY_DIR}/generated/core/util/version.hpp
        DESTINATION include/ismc/core/util)
