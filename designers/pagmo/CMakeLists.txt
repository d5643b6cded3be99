# pagmo:ALG: pagmo2's single-objective population-based algorithms on the box; pagmo_mo:ALG its
# multi-objective ones (nsga2, moead, nspso, maco). Built when
# ISMC_WITH_PAGMO is ON and pagmo is found (Debian: libpagmo-dev); otherwise asking for pagmo:ALG
# says how to enable it.
if(ISMC_WITH_PAGMO)
  find_package(pagmo CONFIG QUIET)
endif()
if(ISMC_WITH_PAGMO AND pagmo_FOUND AND TARGET Pagmo::pagmo)
  # pagmo itself is in a module loaded when a pagmo designer first runs a pass (pagmo_module.hpp):
  # libpagmo's static initialisers would otherwise be most of every ismc run's start-up.
  ismc_add_designer_family(pagmo SOURCES pagmo_designer.cpp pagmo_mo_designer.cpp pagmo_names.cpp
                           pagmo_loader.cpp LIBS ismc_designer_common)
  ismc_add_designer_module(pagmo SOURCES pagmo_bridge.cpp pagmo_mo_bridge.cpp pagmo_module_entry.cpp
                           LIBS Pagmo::pagmo)
  # pagmo_bridge.cpp is the only file that sees pagmo (and its Eigen members): it is compiled for
  # the baseline instruction set libpagmo was built for, so both agree on Eigen's alignment
  # (pagmo_bridge.hpp). The last -march wins over the project's -march=native.
  # Eigen also switches to its own aligned malloc/free when it sees -fsanitize=address
  # (__SANITIZE_ADDRESS__), while libpagmo's Eigen vectors come from plain malloc: pin the choice
  # libpagmo was built with (glibc's malloc is 16-byte aligned), or the ASan build frees pagmo's
  # vectors with the wrong deallocator.
  set_source_files_properties(pagmo_bridge.cpp pagmo_mo_bridge.cpp PROPERTIES COMPILE_DEFINITIONS
                              EIGEN_MALLOC_ALREADY_ALIGNED=1)
  if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
    set_source_files_properties(pagmo_bridge.cpp pagmo_mo_bridge.cpp PROPERTIES COMPILE_OPTIONS
                                "-march=x86-64;-mtune=generic")
  endif()
else()
  ismc_unavailable_designer_family(pagmo libpagmo-dev ISMC_WITH_PAGMO)
  ismc_unavailable_designer_family(pagmo_mo libpagmo-dev ISMC_WITH_PAGMO)
endif()
