// The summary lines of `ismc bench micro` (micro.md): the scalar / lock-step ratio of each batch
// benchmark measured on both paths, from hand-made medians whose ratios are known.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "benchmarks/harness/micro.hpp"

namespace ismc {
namespace {

nlohmann::json median(const std::string& name, double cpu) {
  return {{"binary", "bench_fitness"}, {"name", name},     {"median_cpu_time", cpu},
          {"median_real_time", cpu},   {"repetitions", 3}, {"unit", "ms"}};
}

TEST(MicroMarkdown, EachBatchBenchmarkOnBothPathsGetsItsRatioAndOneOnOnePathNone) {
  nlohmann::json j = nlohmann::json::array();
  j.push_back(median("BM_PaperBatchOf8/lockstep:0/iterations:2", 5000));
  j.push_back(median("BM_PaperBatchOf8/lockstep:1/iterations:2", 1250));
  j.push_back(median("BM_HybridBatchOf8/lockstep:0/iterations:2", 4500));
  j.push_back(median("BM_HybridBatchOf8/lockstep:1/iterations:2", 1000));
  j.push_back(median("BM_NoisyTaskBatchOf8/lockstep:0/iterations:2", 3000));  // no lock-step
  const std::string md = bench::micro_markdown(j);
  EXPECT_NE(md.find("8 paper-scenario evaluations on one core (median CPU time, ms): scalar "
                    "5000, lock-step 1250; scalar / lock-step = 4 "),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("8 hybrid ISMC evaluations (paper scenario) on one core (median CPU time, "
                    "ms): scalar 4500, lock-step 1000; scalar / lock-step = 4.5 "),
            std::string::npos)
      << md;
  EXPECT_EQ(md.find("noisy task-space ISMC evaluations on one core"), std::string::npos) << md;
}

}  // namespace
}  // namespace ismc
