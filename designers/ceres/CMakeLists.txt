# ceres: bounded trust-region least squares on the residuals term/w. Built when ISMC_WITH_CERES is
# ON and Ceres is found (Debian: libceres-dev); otherwise asking for it says how to enable it.
if(ISMC_WITH_CERES)
  find_package(Ceres QUIET)
endif()
if(ISMC_WITH_CERES AND Ceres_FOUND AND TARGET Ceres::ceres)
  ismc_add_designer_family(ceres SOURCES ceres_designer.cpp LIBS Ceres::ceres ismc_designer_common)
else()
  ismc_unavailable_designer_family(ceres libceres-dev ISMC_WITH_CERES)
endif()
