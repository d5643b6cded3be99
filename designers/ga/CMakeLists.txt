ismc_add_designer_family(ga SOURCES ga.cpp ga_operators.cpp)
