#pragma once
// Writing results: every file goes to a temporary name first and is renamed into place, so an
// interrupted run never leaves a half-written file.
#include <nlohmann/json.hpp>
#include <string>

#include "core/sim/simulation.hpp"

namespace ismc {

void write_file_atomic(const std::string& path, const std::string& content);
std::string timeseries_csv(const TimeSeries& ts);
void ensure_directory(const std::string& dir);

}  // namespace ismc
