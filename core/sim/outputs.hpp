#pragma once
// Writing results: every file goes to a temporary name first and is renamed into place, so an
// interrupted run never leaves a half-written file.
#include <functional>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "core/sim/simulation.hpp"

namespace ismc {

void write_file_atomic(const std::string& path, const std::string& content);
// What fill writes, to path in the same way.
void write_file_atomic(const std::string& path, const std::function<void(std::ostream&)>& fill);
// The time series as CSV (a header, then one row per logged sample: t, Xd, X, Xhat, q, tau, s,
// u1), streamed in blocks.
void write_timeseries_csv(std::ostream& out, const TimeSeries& ts);
void write_timeseries_csv(const std::string& path, const TimeSeries& ts);
// The same CSV as one string.
std::string timeseries_csv(const TimeSeries& ts);
void ensure_directory(const std::string& dir);
// The plant engine's own model file (the MuJoCo plant's MJCF) into dir; nothing for closed-form.
void write_plant_model(const std::string& dir, const PlantEngine& engine);

}  // namespace ismc
