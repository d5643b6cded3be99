# The compiler of the lock-step kernel's translation units (core/sim/lockstep_*.cpp).
#
# The kernel is one header compiled once per lane type; its operations are fixed by the source
# (fused multiply-adds written out, no contraction, no fast-math), so a compiler that keeps IEEE
# semantics gives the same bits, and only the speed differs. On the AVX-512 machine of
# results/scaling/, Clang 14 builds the kernel 4 % to 8 % faster than GCC 12
# (docs/performance.md, "The kernel's compiler"). So a GCC Release build compiles the SIMD kernels
# with Clang where it is installed; the plain one lane (lockstep_one_lane.cpp) stays with the main
# compiler, and tests/sim/test_lockstep_laws.cpp compares it with every SIMD lane bit for bit, so
# the two compilers are checked against each other on every test run.
#
#   -DISMC_KERNEL_CXX=       (default) Clang for a GCC Release build if found, else the main one
#   -DISMC_KERNEL_CXX=OFF    the main compiler for every unit
#   -DISMC_KERNEL_CXX=PATH   that Clang
set(ISMC_KERNEL_CXX "" CACHE STRING
    "compiler of the lock-step kernel's SIMD units: empty (auto), OFF, or a clang++ path")

set(ISMC_KERNEL_COMPILER "")
if(ISMC_KERNEL_CXX STREQUAL "")
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_BUILD_TYPE STREQUAL "Release")
    find_program(ISMC_KERNEL_CLANG NAMES clang++-14 clang++)
    if(ISMC_KERNEL_CLANG)
      set(ISMC_KERNEL_COMPILER ${ISMC_KERNEL_CLANG})
    endif()
  endif()
elseif(NOT ISMC_KERNEL_CXX STREQUAL "OFF")
  if(NOT EXISTS "${ISMC_KERNEL_CXX}")
    message(FATAL_ERROR "ISMC_KERNEL_CXX has value '${ISMC_KERNEL_CXX}'; allowed: empty, OFF or "
                        "the path of a clang++")
  endif()
  set(ISMC_KERNEL_COMPILER ${ISMC_KERNEL_CXX})
endif()
if(ISMC_KERNEL_COMPILER)
  execute_process(COMMAND ${ISMC_KERNEL_COMPILER} --version OUTPUT_VARIABLE _kernel_version
                  ERROR_QUIET)
  string(REGEX MATCH "clang version [0-9.]+" _kernel_version "${_kernel_version}")
  if(NOT _kernel_version)
    message(FATAL_ERROR "ISMC_KERNEL_CXX: '${ISMC_KERNEL_COMPILER}' is not a clang++")
  endif()
  string(REPLACE "clang version " "Clang " ISMC_KERNEL_COMPILER_NAME "${_kernel_version}")
endif()
# the names the units' own predefined macros give (core/sim/lockstep_kernel.hpp)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set(ISMC_MAIN_COMPILER_NAME "GCC ${CMAKE_CXX_COMPILER_VERSION}")
elseif(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  set(ISMC_MAIN_COMPILER_NAME "Clang ${CMAKE_CXX_COMPILER_VERSION}")
else()
  set(ISMC_MAIN_COMPILER_NAME "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}")
endif()
if(NOT ISMC_KERNEL_COMPILER)
  set(ISMC_KERNEL_COMPILER_NAME "${ISMC_MAIN_COMPILER_NAME}")
endif()
message(STATUS "lock-step kernel compiler: ${ISMC_KERNEL_COMPILER_NAME}")

# ismc_kernel_unit(TARGET SOURCE ISA_FLAGS PACK): adds SOURCE (relative to the current source
# directory) to TARGET, compiled with ISA_FLAGS (a list, e.g. "-mavx512f;-mfma") and without
# floating-point contraction; PACK units are also compiled without the loop vectoriser, which only
# reshuffles loops over whole batches.
function(ismc_kernel_unit target source isa_flags pack)
  set(options ${isa_flags} -ffp-contract=off)
  if(NOT ISMC_KERNEL_COMPILER)
    if(pack)
      list(APPEND options -fno-tree-loop-vectorize -Wno-uninitialized)
    endif()
    target_sources(${target} PRIVATE ${source})
    set_source_files_properties(${source} PROPERTIES COMPILE_OPTIONS "${options}")
    return()
  endif()
  if(pack)
    list(APPEND options -fno-vectorize -fno-slp-vectorize)  # Clang's names for the vectorisers
  endif()
  get_filename_component(name ${source} NAME)
  set(input ${CMAKE_CURRENT_SOURCE_DIR}/${source})
  set(object ${CMAKE_CURRENT_BINARY_DIR}/kernel/${name}.o)
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/kernel)
  separate_arguments(release_flags UNIX_COMMAND "${CMAKE_CXX_FLAGS_RELEASE}")
  set(xsimd "")
  # a system directory given again with -isystem would break the C++ headers' #include_next
  if(NOT ISMC_XSIMD_INCLUDE IN_LIST CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES)
    set(xsimd -isystem ${ISMC_XSIMD_INCLUDE})
  endif()
  add_custom_command(
    OUTPUT ${object}
    COMMAND ${CMAKE_CXX_COMPILER_LAUNCHER} ${ISMC_KERNEL_COMPILER} ${release_flags} -std=c++17
            -fPIC -DISMC_HAVE_LOCKSTEP -I${PROJECT_SOURCE_DIR} ${xsimd}
            ${options} -MD -MF ${object}.d -c ${input} -o ${object}
    DEPENDS ${input}
    DEPFILE ${object}.d
    COMMENT "Building the lock-step kernel ${name} with ${ISMC_KERNEL_COMPILER_NAME}"
    VERBATIM COMMAND_EXPAND_LISTS)
  target_sources(${target} PRIVATE ${object})
  set_source_files_properties(${object} PROPERTIES EXTERNAL_OBJECT TRUE GENERATED TRUE)
endfunction()
