find_package(benchmark REQUIRED)

# ismc_add_benchmark(NAME SOURCE): one Google Benchmark binary.
function(ismc_add_benchmark name src)
  add_executable(${name} ${src})
  ismc_target_defaults(${name})
  target_link_libraries(${name} PRIVATE ismc_all benchmark::benchmark_main)
endfunction()

ismc_add_benchmark(bench_model bench_model.cpp)
ismc_add_benchmark(bench_control bench_control.cpp)
