# ipopt: a bounded NLP on -ln f solved by Ipopt. Built when ISMC_WITH_IPOPT is ON and Ipopt is found
# through pkg-config (Debian: coinor-libipopt-dev); otherwise asking for it says how to enable it.
if(ISMC_WITH_IPOPT)
  find_package(PkgConfig QUIET)
  if(PkgConfig_FOUND)
    pkg_check_modules(IPOPT QUIET IMPORTED_TARGET ipopt)
  endif()
endif()
if(ISMC_WITH_IPOPT AND IPOPT_FOUND)
  ismc_add_designer_family(ipopt SOURCES ipopt_designer.cpp
                           LIBS PkgConfig::IPOPT ismc_designer_common)
else()
  ismc_unavailable_designer_family(ipopt coinor-libipopt-dev ISMC_WITH_IPOPT)
endif()
