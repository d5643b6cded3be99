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
// The plant engine's own model file (the MuJoCo plant's MJCF) into dir; nothing for closed-form.
void write_plant_model(const std::string& dir, const PlantEngine& engine);

}  // namespace ismc
