// main() of the benchmark binaries: Google Benchmark's own, except that an input error (the
// benchmarks read experiments/scenarios/ relative to the working directory, so run from anywhere
// but the repository root they find no scenario) ends the run with the message and exit code 2,
// not std::terminate's abort, and leaves no half-written --benchmark_out file behind.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

int main(int argc, char** argv) {
  std::string out;  // --benchmark_out=FILE, before Initialize consumes the flag
  for (int i = 1; i < argc; ++i)
    if (std::strncmp(argv[i], "--benchmark_out=", 16) == 0) out = argv[i] + 16;
  const std::string program = argv[0];
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  try {
    benchmark::RunSpecifiedBenchmarks();
  } catch (const std::exception& e) {
    std::fprintf(stderr,
                 "%s: %s (the benchmarks read experiments/scenarios/: run them from the "
                 "repository root)\n",
                 program.c_str(), e.what());
    if (!out.empty()) std::remove(out.c_str());
    return 2;
  }
  benchmark::Shutdown();
  return 0;
}
