find_package(GTest REQUIRED)
include(GoogleTest)

# tests/precompiled.hpp is compiled once and reused by every test binary (same flags, so GCC
# accepts it; -Winvalid-pch, which CMake adds, says when it does not).
if(ISMC_PRECOMPILED_HEADERS)
  # an executable like the tests, so that it is compiled as position-independent as they are
  add_executable(ismc_test_pch precompiled.cpp)
  ismc_target_defaults(ismc_test_pch)
  target_link_libraries(ismc_test_pch PRIVATE ismc_all GTest::gtest_main)
  target_precompile_headers(ismc_test_pch PRIVATE precompiled.hpp)
endif()

# one folder per layer the tests check (model, control, sim, design, io, benchmarks, experiments)
file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/test_*.cpp)
list(FILTER test_sources EXCLUDE REGEX "/(mpi|python|plugins|compile_fail)/")
# binaries that run the ismc program, designs, suites or the reproduction
set(cli_tests test_bad_input test_design test_designer_options test_export test_reproduce test_scenario test_suite
    test_seed_independence test_run_folders test_design_resume test_cli_conventions
    test_verdict_rules test_actuator test_fronts_cli test_plugin_abi test_first_hour test_plots
    test_suite_fronts)
# test_mujoco_*.cpp reach into the MuJoCo plant itself (through ismc_all): built only with it.
foreach(src ${test_sources})
  get_filename_component(name ${src} NAME_WE)
  if(name MATCHES "^test_mujoco" AND NOT TARGET ismc_plant_mujoco)
    continue()
  endif()
  if(name STREQUAL "test_mujoco_plant")
    ismc_add_test(${name} SOURCES ${src} LABEL cli)  # its design test runs the ismc program
  elseif(name IN_LIST cli_tests)
    ismc_add_test(${name} SOURCES ${src} LABEL cli)
  else()
    ismc_add_test(${name} SOURCES ${src} LABEL unit)
  endif()
endforeach()

# The layering of core/ and the folders above it (no upward include), and the checker's own
# self-test (an upward include in a synthetic tree must be reported).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME layers.no_upward_include
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py ${PROJECT_SOURCE_DIR})
add_test(NAME layers.checker_reports_upward_include
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py --self-test)
set_tests_properties(layers.no_upward_include layers.checker_reports_upward_include
                     PROPERTIES LABELS unit)

# A designer whose run returns no report does not compile (issue 22): each case of
# compile_fail/designer_without_report.cpp is compiled with the flags and include paths of
# ismc_design, as a designer family is, and must fail with its own message and no other error;
# case 0, the same designer written right, must compile.
function(ismc_compile_fail_test name case)
  set(expect "")
  if(ARGN)
    set(expect "-DEXPECT=${ARGN}")
  endif()
  add_test(NAME compile_fail.${name}
           COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER}
                   "-DFLAGS=$<TARGET_PROPERTY:ismc_design,COMPILE_OPTIONS>"
                   "-DINCLUDES=$<TARGET_PROPERTY:ismc_design,INCLUDE_DIRECTORIES>"
                   -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/designer_without_report.cpp
                   -DCASE=${case} -DOBJECT=${CMAKE_CURRENT_BINARY_DIR}/compile_fail_${case}.o
                   ${expect} -P ${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/expect_compile_error.cmake)
  set_tests_properties(compile_fail.${name} PROPERTIES LABELS unit TIMEOUT 60)
endfunction()
# GCC's words, then Clang's
ismc_compile_fail_test(designer_with_report_compiles 0)
ismc_compile_fail_test(void_run 1
  "conflicting return type specified for .*run|run' has a different return type")
ismc_compile_fail_test(run_falling_off_its_end 2
  "control reaches end of non-void function.*return-type|does not return a value in all control paths.*return-type")
ismc_compile_fail_test(run_without_return 3
  "no return statement in function returning non-void.*return-type|non-void function does not return a value .*return-type")

# Numbers from one source (docs/testing.md): every figure quoted in the README's headline and in
# results/**/README.md is found in the committed results; the checker's self-test; and a README
# with one figure changed must fail it.
add_test(NAME numbers.quoted_figures_are_in_the_results
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_numbers.py ${PROJECT_SOURCE_DIR})
add_test(NAME numbers.checker_self_test
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_numbers.py --self-test)
add_test(NAME numbers.a_changed_figure_is_caught
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_numbers.py
                 --changed-figures-caught ${PROJECT_SOURCE_DIR})
set_tests_properties(numbers.quoted_figures_are_in_the_results numbers.checker_self_test
                     numbers.a_changed_figure_is_caught PROPERTIES LABELS unit)

# A test designer plugin as this ismc builds it, as one built for the next plugin ABI and as one
# without an ABI (test_plugin_abi loads the first and must refuse the others).
foreach(kind same other no)
  add_library(ismc_test_plugin_${kind}_abi MODULE plugins/abi_probe.cpp)
  target_link_libraries(ismc_test_plugin_${kind}_abi PRIVATE ismc_plugin_api)
  set_target_properties(ismc_test_plugin_${kind}_abi PROPERTIES CXX_VISIBILITY_PRESET hidden)
endforeach()
target_compile_definitions(ismc_test_plugin_other_abi PRIVATE ISMC_TEST_OTHER_ABI)
target_compile_definitions(ismc_test_plugin_no_abi PRIVATE ISMC_TEST_NO_ABI)
target_compile_definitions(test_plugin_abi PRIVATE
  ISMC_TEST_PLUGIN_SAME_ABI="$<TARGET_FILE:ismc_test_plugin_same_abi>"
  ISMC_TEST_PLUGIN_OTHER_ABI="$<TARGET_FILE:ismc_test_plugin_other_abi>"
  ISMC_TEST_PLUGIN_NO_ABI="$<TARGET_FILE:ismc_test_plugin_no_abi>")
target_compile_definitions(test_bad_input PRIVATE
  ISMC_TEST_PLUGIN_OTHER_ABI="$<TARGET_FILE:ismc_test_plugin_other_abi>")
add_dependencies(test_bad_input ismc_test_plugin_other_abi)
add_dependencies(test_plugin_abi ismc_test_plugin_same_abi ismc_test_plugin_other_abi
                 ismc_test_plugin_no_abi)

# The installed package and an out-of-tree designer plugin built against it (slow: it installs
# and configures a second CMake project).
add_test(NAME plugin.out_of_tree_design_and_suite
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree_plugin.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(plugin.out_of_tree_design_and_suite PROPERTIES LABELS cli TIMEOUT 600)

# Designs and suites over MPI ranks (label `mpi`; only in a build with MPI).
if(ISMC_WITH_MPI)
  ismc_add_test(test_mpi_ranks SOURCES mpi/test_mpi_ranks.cpp LABEL mpi LIBS ismc_parallel)
  target_compile_definitions(test_mpi_ranks PRIVATE ISMC_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
# pagmo's hypervolume as the second computation of test_pareto's (when pagmo is built)
if(ISMC_WITH_PAGMO)
  find_package(pagmo CONFIG QUIET)
endif()
if(TARGET Pagmo::pagmo)
  target_link_libraries(test_pareto PRIVATE Pagmo::pagmo)
  target_compile_definitions(test_pareto PRIVATE ISMC_TEST_WITH_PAGMO)
endif()
# the suite statistics live in the benchmark harness
target_link_libraries(test_stats PRIVATE ismc_bench_harness)
target_link_libraries(test_suite_fronts PRIVATE ismc_bench_harness)
target_link_libraries(test_interior_problems PRIVATE ismc_bench_harness)
target_link_libraries(test_run_folders PRIVATE ismc_bench_harness)
target_link_libraries(test_typed_configuration PRIVATE ismc_bench_harness)
target_link_libraries(test_suite_weights PRIVATE ismc_bench_harness)
target_link_libraries(test_held_out PRIVATE ismc_bench_harness)
target_link_libraries(test_micro_markdown PRIVATE ismc_bench_harness)
# the claims and their verdict rules are part of the ismc program, not of a library
target_sources(test_verdict_rules PRIVATE
  ${PROJECT_SOURCE_DIR}/experiments/reproduction/verdict_rules.cpp
  ${PROJECT_SOURCE_DIR}/experiments/reproduction/claims.cpp
  ${PROJECT_SOURCE_DIR}/experiments/reproduction/reproduction.cpp
  ${PROJECT_SOURCE_DIR}/experiments/reproduction/beyond.cpp
  ${PROJECT_SOURCE_DIR}/experiments/reproduction/analysis.cpp)
# the reproduction's analyses, pinned on their own (issue 25)
target_sources(test_pinned_analysis PRIVATE
  ${PROJECT_SOURCE_DIR}/experiments/reproduction/analysis.cpp)
# (the analyses take their quantiles from the suite statistics)
target_link_libraries(test_verdict_rules PRIVATE ismc_bench_harness)
target_link_libraries(test_pinned_analysis PRIVATE ismc_bench_harness)

# Every C++ file is formatted as .clang-format says (clang-format, installed by setup.sh).
find_program(ISMC_CLANG_FORMAT clang-format)
if(ISMC_CLANG_FORMAT)
  add_test(NAME format.clang_format
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_format.sh ${PROJECT_SOURCE_DIR} ${ISMC_CLANG_FORMAT})
  set_tests_properties(format.clang_format PROPERTIES LABELS unit)
endif()

# The Python module against the committed results and the ismc program (docs/python.md).
if(ISMC_HAVE_PYTHON)
  add_test(NAME python.module COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/python/test_module.py
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python.module PROPERTIES LABELS cli
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;ISMC_BIN=$<TARGET_FILE:ismc>")
endif()

# The check that a reproduction is the committed one apart from timings (results/paper/README.md).
add_test(NAME reproduction.same_apart_from_timings
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/test_same_reproduction.py
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(reproduction.same_apart_from_timings PROPERTIES LABELS unit)

# A benchmark binary run where it finds no scenario exits 2 with a message (benchmarks/bench_main.cpp).
if(TARGET bench_fitness)
  add_test(NAME benchmarks.bad_input_exits_2
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/test_bench_bad_input.py
                   $<TARGET_FILE:bench_fitness>)
  set_tests_properties(benchmarks.bad_input_exits_2 PROPERTIES LABELS unit)
endif()

# pagmo, Ipopt and Ceres are loaded only when one of their designers runs (designers/common/module_loader.hpp).
# Each entry: family|a library only the family loads|what `ismc designers` lists|a designer that
# loads it (Ceres is linked statically into its module: glog is what it brings).
foreach(entry "pagmo|libpagmo|pagmo:ALG|pagmo:de" "ipopt|libipopt|ipopt|ipopt" "ceres|libglog|ceres|ceres")
  string(REPLACE "|" ";" fields "${entry}")
  list(GET fields 0 family)
  list(GET fields 1 library)
  list(GET fields 2 listed)
  list(GET fields 3 designer)
  if(TARGET ismc_${family}_module)
    add_test(NAME designers.${family}_loaded_on_first_use
             COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_lazy_module.py
                     $<TARGET_FILE:ismc> experiments/scenarios/quick.yaml ${library}
                     libismc_${family}_module ${listed} ${designer}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(designers.${family}_loaded_on_first_use PROPERTIES LABELS cli)
  endif()
endforeach()

# The kernel units are built by the compiler cmake/IsmcKernelCompiler.cmake chose (Clang where
# it is installed, for a GCC Release build), the plain one lane by the main compiler: `ismc
# --version` reports what each unit's own predefined macros say, so a unit built by the wrong
# compiler fails this. The bits of the two compilers' lanes are compared by
# LockstepLaws.TheCountedOneLaneKernelGivesEverySimdLanesBitsForEveryLaw.
if(ISMC_HAVE_LOCKSTEP)
  string(REPLACE "." "\\." kernel_name "${ISMC_KERNEL_COMPILER_NAME}")
  string(REPLACE "." "\\." main_name "${ISMC_MAIN_COMPILER_NAME}")
  add_test(NAME cli.version_names_the_kernels_compilers COMMAND ismc --version)
  set_tests_properties(cli.version_names_the_kernels_compilers PROPERTIES LABELS cli
    PASS_REGULAR_EXPRESSION
    "lock-step kernel: (sse2|avx2|avx512) by ${kernel_name}, one lane with FMA by ${kernel_name}, plain one lane by ${main_name}")
endif()

# One typed configuration (docs/architecture.md): no struct or class in core/ holds YAML after a
# scenario is loaded, and the checker's self-test (YAML members in a synthetic tree are reported).
add_test(NAME typed_config.no_yaml_member_in_core
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_typed_config.py ${PROJECT_SOURCE_DIR})
add_test(NAME typed_config.checker_self_test
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_typed_config.py --self-test)
set_tests_properties(typed_config.no_yaml_member_in_core typed_config.checker_self_test
                     PROPERTIES LABELS unit)
