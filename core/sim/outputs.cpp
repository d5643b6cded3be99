#include "core/sim/outputs.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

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

void write_plant_model(const std::string& dir, const PlantEngine& engine) {
  if (!engine.model_file_name().empty())
    write_file_atomic(dir + "/" + engine.model_file_name(), engine.model_file());
}

void write_timeseries_csv(std::ostream& out, const TimeSeries& ts) {
  std::string header = "t";
  const char* groups[] = {"Xd", "X", "Xhat", "q", "tau", "s", "u1"};
  for (const char* g : groups)
    for (int i = 0; i < 6; ++i) {
      const bool task = std::string(g)[0] == 'X';
      header +=
          std::string(",") + g + "_" + (task ? std::string(kAxisNames[i]) : std::to_string(i + 1));
    }
  header += "\n";
  out.write(header.data(), static_cast<std::streamsize>(header.size()));
  // The numbers are formatted (%.10g, core/util/g10.hpp) straight into a block of about 64 KB,
  // written out when full: the whole table (5.5 MB for the paper's run) is never in memory. A row
  // is at most 43 numbers of 32 characters and their separators; write_g10 needs 32 characters of
  // room at the last one.
  constexpr std::size_t kBlock = std::size_t{1} << 16;
  constexpr std::size_t kRow = 43 * 33 + 32;
  std::vector<char> block(kBlock + kRow);
  char* const begin = block.data();
  char* p = begin;
  const TimeSeries::Signal* cols[] = {&ts.Xd, &ts.X, &ts.X_hat, &ts.q, &ts.tau, &ts.s, &ts.u1};
  for (std::size_t r = 0; r < ts.t.size(); ++r) {
    p = write_g10(p, ts.t[r]);
    for (const auto* c : cols) {
      const double* row = (*c)[r].data();
      for (int i = 0; i < 6; ++i) {
        *p++ = ',';
        p = write_g10(p, row[i]);
      }
    }
    *p++ = '\n';
    if (static_cast<std::size_t>(p - begin) >= kBlock) {
      out.write(begin, p - begin);
      p = begin;
    }
  }
  out.write(begin, p - begin);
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
