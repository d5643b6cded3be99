# Everything linked into the ismc program and the tests.
add_library(ismc_all INTERFACE)
target_link_libraries(ismc_all INTERFACE ismc_core ismc_designers ismc_plants)

add_executable(ismc
  cli/main.cpp
  cli/cmd_dynamics.cpp
  cli/cmd_simulate.cpp
  cli/cmd_design.cpp
  cli/cmd_landscape.cpp
  cli/cmd_export.cpp
  cli/cmd_plot.cpp
  cli/design_point.cpp
  cli/cmd_bench.cpp
  cli/plots.cpp
  cli/cmd_reproduce.cpp
  cli/interrupt.cpp
  reproduction/reproduction.cpp
  reproduction/claims.cpp
  reproduction/beyond.cpp
  reproduction/verdict_rules.cpp
  reproduction/analysis.cpp
  reproduction/report.cpp
)
ismc_target_defaults(ismc)
target_link_libraries(ismc PRIVATE ismc_all ismc_bench_harness CLI11::CLI11)
# ranks under mpirun (docs/parallel.md); without MPI one process that says so
if(ISMC_WITH_MPI)
  target_sources(ismc PRIVATE cli/parallel_mpi.cpp)
  target_link_libraries(ismc PRIVATE ismc_parallel)
else()
  target_sources(ismc PRIVATE cli/parallel_serial.cpp)
endif()
target_compile_definitions(ismc PRIVATE ISMC_PLOTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/plots")
# exported symbols: designer plugins resolve their references to ismc code against the program
set_target_properties(ismc PROPERTIES ENABLE_EXPORTS ON)
install(TARGETS ismc RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The Python module `ismc` (docs/python.md), importable from the build tree's python/ folder.
if(ISMC_HAVE_PYTHON)
  pybind11_add_module(ismc_python MODULE python/ismc_module.cpp)
  ismc_target_defaults(ismc_python)
  target_link_libraries(ismc_python PRIVATE ismc_all ismc_bench_harness)
  set_target_properties(ismc_python PROPERTIES OUTPUT_NAME ismc
                        LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
  install(TARGETS ismc_python LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages)
  # designers written in Python, beside the module
  configure_file(python/ismc_designers/__init__.py
                 ${PROJECT_BINARY_DIR}/python/ismc_designers/__init__.py COPYONLY)
  install(DIRECTORY python/ismc_designers
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages)
endif()
