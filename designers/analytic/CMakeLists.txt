ismc_add_designer_family(analytic SOURCES analytic.cpp)
