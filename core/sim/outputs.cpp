#include "core/sim/outputs.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/util/errors.hpp"
#include "core/util/g10.hpp"

namespace ismc {

void write_file_atomic(const std::string& path, const std::function<void(std::ostream&)>& fill) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw RuntimeFailure("cannot write " + tmp);
    fill(out);
    out.flush();
    if (!out) throw RuntimeFailure("write to " + tmp + " failed");
  }
  std::filesystem::rename(tmp, path);
}

void write_file_atomic(const std::string& path, const std::string& content) {
  write_file_atomic(path, [&](std::ostream& out) { out << content; });
}

void ensure_directory(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError("--out '" + dir + "': cannot create directory (" + ec.message() + ")");
}

namespace {
// %.10g, as an ostream with precision 10 writes it (core/util/g10.hpp; the time series is the
// largest output of `ismc simulate`)
void append_number(std::string& out, double v) {
  char buf[32];
  out.append(buf, write_g10(buf, v));
}
}  // namespace

void write_plant_model(const std::string& dir, const PlantEngine& engine) {
  if (!engine.model_file_name().empty())
    write_file_atomic(dir + "/" + engine.model_file_name(), engine.model_file());
}

void write_timeseries_csv(std::ostream& out, const TimeSeries& ts) {
  // in blocks of about 64 KB: the whole table (5.5 MB for the paper's run) is never in memory
  constexpr std::size_t kBlock = std::size_t{1} << 16;
  std::string block;
  block.reserve(kBlock + 43 * 32);
  block += "t";
  const char* groups[] = {"Xd", "X", "Xhat", "q", "tau", "s", "u1"};
  for (const char* g : groups)
    for (int i = 0; i < 6; ++i) {
      const bool task = std::string(g)[0] == 'X';
      block += ",";
      block += g;
      block += "_";
      block += task ? std::string(kAxisNames[i]) : std::to_string(i + 1);
    }
  block += "\n";
  const TimeSeries::Signal* cols[] = {&ts.Xd, &ts.X, &ts.X_hat, &ts.q, &ts.tau, &ts.s, &ts.u1};
  for (std::size_t r = 0; r < ts.t.size(); ++r) {
    append_number(block, ts.t[r]);
    for (const auto* c : cols)
      for (int i = 0; i < 6; ++i) {
        block += ',';
        append_number(block, (*c)[r][i]);
      }
    block += '\n';
    if (block.size() >= kBlock) {
      out.write(block.data(), static_cast<std::streamsize>(block.size()));
      block.clear();
    }
  }
  out.write(block.data(), static_cast<std::streamsize>(block.size()));
}

std::string timeseries_csv(const TimeSeries& ts) {
  std::ostringstream out;
  write_timeseries_csv(out, ts);
  return out.str();
}

void write_timeseries_csv(const std::string& path, const TimeSeries& ts) {
  write_file_atomic(path, [&](std::ostream& out) { write_timeseries_csv(out, ts); });
}

}  // namespace ismc
