# Project-wide target defaults without global flags.
# Every project target gets the same flags (Eigen's alignment depends on the instruction set, so
# all translation units must agree).
function(ismc_target_defaults target)
  target_compile_features(${target} PUBLIC cxx_std_17)
  # -Werror=return-type: a function that can end without its value (a designer's run without its
  # DesignReport) does not compile (tests/compile_fail)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wno-unused-parameter -Werror=return-type)
  if(ISMC_NATIVE_ARCH)
    target_compile_options(${target} PRIVATE -march=native)
  endif()
endfunction()

# ismc_add_designer_family(NAME SOURCES ... [LIBS ...])
# Builds one designer family as a static library that registers itself by name. All families are
# linked whole-archive into `ismc_designers`, so their self-registration survives the linker.
function(ismc_add_designer_family name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  set(target ismc_designer_${name})
  add_library(${target} STATIC ${ARG_SOURCES})
  ismc_target_defaults(${target})
  target_link_libraries(${target} PUBLIC ismc_core ${ARG_LIBS})
  set_property(GLOBAL APPEND PROPERTY ISMC_DESIGNER_FAMILIES ${target})
endfunction()

# ismc_add_designer_module(NAME SOURCES ... LIBS ...): the family NAME's module, ismc_NAME_module,
# a MODULE library holding the family's solver library, which the family loads on first use
# (designers/common/module_loader.hpp). Installed in lib/ismc/; the family's library gets the
# places to look for it as ISMC_<NAME>_MODULE_BUILD, _FROM_BIN and _INSTALL. Call it after
# ismc_add_designer_family(NAME ...).
function(ismc_add_designer_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  set(module ismc_${name}_module)
  add_library(${module} MODULE ${ARG_SOURCES})
  ismc_target_defaults(${module})
  target_include_directories(${module} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${module} PRIVATE ${ARG_LIBS})
  install(TARGETS ${module} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/ismc)
  add_dependencies(ismc_designer_${name} ${module})
  string(TOUPPER ${name} upper)
  set(file "ismc/$<TARGET_FILE_NAME:${module}>")
  target_compile_definitions(ismc_designer_${name} PRIVATE
    ISMC_${upper}_MODULE_BUILD="$<TARGET_FILE:${module}>"
    ISMC_${upper}_MODULE_FROM_BIN="../${CMAKE_INSTALL_LIBDIR}/${file}"
    ISMC_${upper}_MODULE_INSTALL="${CMAKE_INSTALL_FULL_LIBDIR}/${file}")
endfunction()

# ismc_unavailable_designer_family(NAME PACKAGE OPTION): a family whose library was not found.
function(ismc_unavailable_designer_family name package option)
  set_property(GLOBAL APPEND PROPERTY ISMC_UNAVAILABLE_FAMILIES "${name}|${package}|${option}")
endfunction()

# ismc_add_test(NAME SOURCES ... [LABEL unit|cli]): one GoogleTest binary per component,
# registered with CTest. Labels: `unit` for fast in-process tests, `cli` for tests that run the
# ismc program, designs or suites (`ctest -L unit` runs the fast ones only).
function(ismc_add_test name)
  cmake_parse_arguments(ARG "" "LABEL" "SOURCES;LIBS" ${ARGN})
  if(NOT ARG_LABEL)
    set(ARG_LABEL unit)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  ismc_target_defaults(${name})
  target_link_libraries(${name} PRIVATE ismc_all GTest::gtest_main ${ARG_LIBS})
  if(TARGET ismc_test_pch)
    target_precompile_headers(${name} REUSE_FROM ismc_test_pch)
  endif()
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "ISMC_BIN=$<TARGET_FILE:ismc>" LABELS ${ARG_LABEL})
endfunction()
