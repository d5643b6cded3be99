# ceres: bounded trust-region least squares on the residuals term/w. Built when ISMC_WITH_CERES is
# ON and Ceres is found (Debian: libceres-dev); otherwise asking for it says how to enable it.
if(ISMC_WITH_CERES)
  find_package(Ceres QUIET)
endif()
if(ISMC_WITH_CERES AND Ceres_FOUND AND TARGET Ceres::ceres)
  # Ceres itself is in a module loaded on the first solve (ceres_bridge.hpp): Ceres, glog and the
  # sparse and dense algebra they bring (17 libraries) would otherwise be loaded by every ismc run.
  ismc_add_designer_family(ceres SOURCES ceres_designer.cpp ceres_loader.cpp
                           LIBS ismc_designer_common)
  ismc_add_designer_module(ceres SOURCES ceres_module.cpp LIBS Ceres::ceres)
else()
  ismc_unavailable_designer_family(ceres libceres-dev ISMC_WITH_CERES)
endif()
