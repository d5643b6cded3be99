#include "core/sim/outputs.hpp"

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

std::string timeseries_csv(const TimeSeries& ts) {
  std::ostringstream os;
  os.precision(10);
  os << "t";
  const char* groups[] = {"Xd", "X", "Xhat", "q", "tau", "s", "u1"};
  for (const char* g : groups)
    for (int i = 0; i < 6; ++i) {
      const bool task = std::string(g)[0] == 'X';
      os << "," << g << "_" << (task ? kAxisNames[i] : std::to_string(i + 1).c_str());
    }
  os << "\n";
  const std::vector<Vec6>* cols[] = {&ts.Xd, &ts.X, &ts.X_hat, &ts.q, &ts.tau, &ts.s, &ts.u1};
  for (std::size_t r = 0; r < ts.t.size(); ++r) {
    os << ts.t[r];
    for (const auto* c : cols)
      for (int i = 0; i < 6; ++i) os << "," << (*c)[r][i];
    os << "\n";
  }
  return os.str();
}

}  // namespace ismc
