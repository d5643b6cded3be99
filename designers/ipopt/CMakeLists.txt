# ipopt: a bounded NLP on -ln f solved by Ipopt. Built when ISMC_WITH_IPOPT is ON and Ipopt is found
# through pkg-config (Debian: coinor-libipopt-dev); otherwise asking for it says how to enable it.
if(ISMC_WITH_IPOPT)
  find_package(PkgConfig QUIET)
  if(PkgConfig_FOUND)
    pkg_check_modules(IPOPT QUIET IMPORTED_TARGET ipopt)
  endif()
endif()
if(ISMC_WITH_IPOPT AND IPOPT_FOUND)
  # Ipopt itself is in a module loaded on the first solve (ipopt_bridge.hpp): Ipopt and the
  # libraries only it brings (MUMPS, METIS, Scotch...) would otherwise be loaded by every ismc run.
  ismc_add_designer_family(ipopt SOURCES ipopt_designer.cpp ipopt_loader.cpp
                           LIBS ismc_designer_common)
  ismc_add_designer_module(ipopt SOURCES ipopt_module.cpp LIBS PkgConfig::IPOPT)
else()
  ismc_unavailable_designer_family(ipopt coinor-libipopt-dev ISMC_WITH_IPOPT)
endif()
