cmake_minimum_required(VERSION 3.24)
project(ismc VERSION 0.1.0 DESCRIPTION "Integral sliding surface design framework" LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ISMC_NATIVE_ARCH "Compile for this machine's instruction set (-march=native; faster, but Eigen's alignment then differs from prebuilt libraries that hold Eigen members, such as pagmo)" OFF)
option(ISMC_BUILD_TESTS "Build the GoogleTest suite" ON)
option(ISMC_BUILD_BENCHMARKS "Build the Google Benchmark binaries" ON)
option(ISMC_WITH_NLOPT "Build the nlopt designer family (libnlopt-cxx-dev)" ON)
option(ISMC_WITH_IPOPT "Build the ipopt designer family (coinor-libipopt-dev)" ON)
option(ISMC_WITH_CERES "Build the ceres designer family (libceres-dev)" ON)
option(ISMC_WITH_PAGMO "Build the pagmo designer family (libpagmo-dev)" ON)
option(ISMC_WITH_MPI "Spread designs and suites over MPI ranks (libopenmpi-dev; off if not found)" ON)
option(ISMC_WITH_MUJOCO "Build the MuJoCo plant, plant.engine: mujoco (libmujoco-dev)" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
if(ISMC_WITH_MPI)
  find_package(MPI COMPONENTS CXX)
  if(NOT MPI_CXX_FOUND)
    message(STATUS "MPI: not found (install libopenmpi-dev); building without it")
    set(ISMC_WITH_MPI OFF)
  endif()
endif()
message(STATUS "MPI: ${ISMC_WITH_MPI}")

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
include(cmake/IsmcHelpers.cmake)

add_subdirectory(core)
if(ISMC_WITH_MPI)
  add_subdirectory(core/parallel)
endif()
add_subdirectory(plants)
add_subdirectory(designers)
add_subdirectory(benchmarks)
add_subdirectory(experiments)
if(ISMC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# The installable package: `cmake --install` puts the ismc program, the layer libraries, headers
# and ismcConfig.cmake; find_package(ismc) then works (docs/plugins.md).
install(EXPORT ismcTargets NAMESPACE ismc:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ismc)
configure_package_config_file(cmake/ismcConfig.cmake.in ${PROJECT_BINARY_DIR}/ismcConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ismc PATH_VARS CMAKE_INSTALL_BINDIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/ismcConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/ismcConfig.cmake ${PROJECT_BINARY_DIR}/ismcConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ismc)
