ismc_add_designer_family(compass SOURCES compass.cpp)
