# Code shared by the optional designer families (not a family itself): finite differences that run
# as one parallel batch through the design context, the capped -ln f and bounded residuals, and
# the start point of local methods (start_options.hpp, the `start` and `random_start` block), and
# the loader of a family's module (module_loader.hpp). Used by ipopt and ceres (and the objective
# helpers and the loader by nlopt and pagmo).
add_library(ismc_designer_common STATIC finite_differences.cpp objective_values.cpp
  module_loader.cpp)
ismc_target_defaults(ismc_designer_common)
target_link_libraries(ismc_designer_common PUBLIC ismc_core ${CMAKE_DL_LIBS})
