#include "core/sim/outputs.hpp"

#include <charconv>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/util/errors.hpp"

namespace ismc {

void write_file_atomic(const std::string& path, const std::string& content) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw RuntimeFailure("cannot write " + tmp);
    out << content;
    out.flush();
    if (!out) throw RuntimeFailure("write to " + tmp + " failed");
  }
  std::filesystem::rename(tmp, path);
}

void ensure_directory(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError("--out '" + dir + "': cannot create directory (" + ec.message() + ")");
}

namespace {
// %.10g, as an ostream with precision 10 writes it, through to_chars (several times faster; the
// time series is the largest output of `ismc simulate`)
void append_number(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 10);
  out.append(buf, r.ptr);
}
}  // namespace

void write_plant_model(const std::string& dir, const PlantEngine& engine) {
  if (!engine.model_file_name().empty())
    write_file_atomic(dir + "/" + engine.model_file_name(), engine.model_file());
}

std::string timeseries_csv(const TimeSeries& ts) {
  std::string out;
  out.reserve((ts.t.size() + 1) * 43 * 17);
  out += "t";
  const char* groups[] = {"Xd", "X", "Xhat", "q", "tau", "s", "u1"};
  for (const char* g : groups)
    for (int i = 0; i < 6; ++i) {
      const bool task = std::string(g)[0] == 'X';
      out += ",";
      out += g;
      out += "_";
      out += task ? std::string(kAxisNames[i]) : std::to_string(i + 1);
    }
  out += "\n";
  const std::vector<Vec6>* cols[] = {&ts.Xd, &ts.X, &ts.X_hat, &ts.q, &ts.tau, &ts.s, &ts.u1};
  for (std::size_t r = 0; r < ts.t.size(); ++r) {
    append_number(out, ts.t[r]);
    for (const auto* c : cols)
      for (int i = 0; i < 6; ++i) {
        out += ',';
        append_number(out, (*c)[r][i]);
      }
    out += '\n';
  }
  return out;
}

}  // namespace ismc
