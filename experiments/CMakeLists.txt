# Everything linked into the ismc program and the tests.
add_library(ismc_all INTERFACE)
target_link_libraries(ismc_all INTERFACE ismc_core ismc_designers)

add_executable(ismc
  cli/main.cpp
  cli/cmd_dynamics.cpp
  cli/cmd_simulate.cpp
  cli/cmd_design.cpp
)
ismc_target_defaults(ismc)
target_link_libraries(ismc PRIVATE ismc_all CLI11::CLI11)
