# The harnesses behind `ismc bench` (always built: the CLI links them).
add_library(ismc_bench_harness STATIC harness/scaling.cpp harness/micro.cpp harness/suite.cpp harness/stats.cpp
  harness/suite_file.cpp
  harness/suite_tables.cpp harness/run_history.cpp harness/suite_export.cpp
  harness/suite_weights.cpp harness/suite_heldout.cpp harness/suite_fronts.cpp harness/suite_reevaluate.cpp
  harness/history_file.cpp)
ismc_target_defaults(ismc_bench_harness)
find_package(ZLIB REQUIRED)  # compressed run histories (harness/history_file.hpp)
target_link_libraries(ismc_bench_harness PUBLIC ismc_core PRIVATE ZLIB::ZLIB)
target_compile_definitions(ismc_bench_harness PRIVATE
  ISMC_MICRO_BENCH_DIR="${CMAKE_CURRENT_BINARY_DIR}")
if(ISMC_WITH_MPI)  # a suite over MPI ranks (docs/parallel.md)
  target_sources(ismc_bench_harness PRIVATE harness/suite_mpi.cpp)
  target_link_libraries(ismc_bench_harness PUBLIC ismc_parallel)
endif()

if(NOT ISMC_BUILD_BENCHMARKS)
  return()
endif()
find_package(benchmark REQUIRED)

# ismc_add_benchmark(NAME SOURCE): one Google Benchmark binary, with bench_main.cpp's main (an
# input error exits 2 with its message instead of aborting).
function(ismc_add_benchmark name src)
  add_executable(${name} ${src} bench_main.cpp)
  ismc_target_defaults(${name})
  target_link_libraries(${name} PRIVATE ismc_all benchmark::benchmark)
endfunction()

ismc_add_benchmark(bench_model bench_model.cpp)
ismc_add_benchmark(bench_control bench_control.cpp)
ismc_add_benchmark(bench_fitness bench_fitness.cpp)
ismc_add_benchmark(bench_outputs bench_outputs.cpp)  # the time series CSV (core/util/g10.hpp)
# the core's peak throughput for the kernel's operations (AVX2 chosen at run time)
add_executable(bench_peak bench_peak.cpp)
ismc_target_defaults(bench_peak)
target_link_libraries(bench_peak PRIVATE benchmark::benchmark_main)
set_source_files_properties(bench_peak.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
