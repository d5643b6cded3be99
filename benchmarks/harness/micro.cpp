#include "benchmarks/harness/micro.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

#include "core/util/errors.hpp"
#include "core/util/messages.hpp"

namespace ismc::bench {

nlohmann::json run_micro(int repetitions, const std::string& filter) {
  nlohmann::json out = nlohmann::json::array();
  const std::string dir = ISMC_MICRO_BENCH_DIR;
  for (const char* bin : {"bench_model", "bench_control", "bench_fitness"}) {
    const std::string exe = dir + "/" + bin;
    if (!std::filesystem::exists(exe))
      throw RuntimeFailure(exe + " not found: configure with -DISMC_BUILD_BENCHMARKS=ON and build");
    const std::string json =
        (std::filesystem::temp_directory_path() / (std::string(bin) + "-ismc.json")).string();
    // one repetition has no aggregates: its single value is reported as the median
    std::string cmd = "'" + exe + "' --benchmark_repetitions=" + std::to_string(repetitions) +
                      (repetitions > 1 ? " --benchmark_report_aggregates_only=true" : "") +
                      " --benchmark_out_format=json --benchmark_out='" + json + "' >/dev/null";
    if (!filter.empty()) cmd += " --benchmark_filter='" + filter + "'";
    if (std::system(cmd.c_str()) != 0) throw RuntimeFailure("benchmark " + exe + " failed");
    std::ifstream in(json);
    const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
    std::filesystem::remove(json);
    if (j.is_discarded()) continue;  // --filter matched none of this binary's benchmarks
    for (const auto& b : j["benchmarks"])
      if (repetitions > 1 ? b.value("aggregate_name", "") == "median"
                          : b.value("run_type", "") == "iteration")
        out.push_back({{"binary", bin},
                       {"name", b["run_name"]},
                       {"median_real_time", b["real_time"]},
                       {"median_cpu_time", b["cpu_time"]},
                       {"unit", b["time_unit"]},
                       {"repetitions", repetitions}});
  }
  if (out.empty())
    throw InputError(bad_value("--filter", "", filter,
                               "a regex matching some of the names `bench_model "
                               "--benchmark_list_tests` lists",
                               "it matches no benchmark"));
  return out;
}

std::string micro_markdown(const nlohmann::json& j) {
  std::ostringstream os;
  os.precision(4);
  os << "| benchmark | median real time | median CPU time | unit |\n|---|---|---|---|\n";
  for (const auto& b : j)
    os << "| " << b["name"].get<std::string>() << " | " << b["median_real_time"].get<double>()
       << " | " << b["median_cpu_time"].get<double>() << " | " << b["unit"].get<std::string>()
       << " |\n";
  // one plant step of each engine, side by side
  const nlohmann::json* step[2] = {nullptr, nullptr};
  for (const auto& b : j) {
    if (b["name"] == "BM_PlantStep/closed_form") step[0] = &b;
    if (b["name"] == "BM_PlantStep/mujoco") step[1] = &b;
  }
  if (step[0] && step[1] && (*step[0])["unit"] == (*step[1])["unit"]) {
    const double cf = (*step[0])["median_cpu_time"], mj = (*step[1])["median_cpu_time"];
    os << "\nOne plant step (median CPU time, " << (*step[0])["unit"].get<std::string>()
       << "): closed-form " << cf << ", MuJoCo " << mj << "; MuJoCo / closed-form = " << mj / cf
       << "\n";
  }
  // the scalar and the lock-step evaluator on the same 8 candidates, for each configuration that
  // was measured on both (the paper scenario, the hybrid, sensor noise)
  const std::pair<const char*, const char*> kBatches[] = {
      {"Paper", "paper-scenario evaluations"},
      {"Hybrid", "hybrid ISMC evaluations (paper scenario)"},
      {"NoisyTask", "noisy task-space ISMC evaluations"}};
  for (const auto& [config, what] : kBatches) {
    const std::string name = std::string("BM_") + config + "BatchOf8/lockstep:";
    const nlohmann::json* batch[2] = {nullptr, nullptr};
    for (const auto& b : j)
      for (int path = 0; path < 2; ++path)
        if (b["name"] == name + std::to_string(path) + "/iterations:2") batch[path] = &b;
    if (!batch[0] || !batch[1]) continue;
    const double sc = (*batch[0])["median_cpu_time"], ls = (*batch[1])["median_cpu_time"];
    os << "\n8 " << what << " on one core (median CPU time, "
       << (*batch[0])["unit"].get<std::string>() << "): scalar " << sc << ", lock-step " << ls
       << "; scalar / lock-step = " << sc / ls << " (evaluations per second per core)\n";
  }
  return os.str();
}

}  // namespace ismc::bench
