#pragma once
// `ismc bench micro`: runs the Google Benchmark binaries with repetitions and collects medians.
#include <nlohmann/json.hpp>
#include <string>

namespace ismc::bench {

nlohmann::json run_micro(int repetitions, const std::string& filter);
std::string micro_markdown(const nlohmann::json& j);

}  // namespace ismc::bench
