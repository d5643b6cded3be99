#include "benchmarks/harness/suite_export.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <vector>

#include "benchmarks/harness/history_file.hpp"
#include "benchmarks/harness/run_history.hpp"
#include "core/design/bound_diagnostics.hpp"
#include "core/util/errors.hpp"
#include "core/util/messages.hpp"
#include "core/util/text_file.hpp"

namespace ismc::bench {
namespace fs = std::filesystem;
namespace {

struct Row {
  std::string problem, designer;
  long seed = 0;
  nlohmann::json result;
  std::size_t distinct = 0;
};

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

long export_suite(const std::string& dir, std::ostream& csv) {
  const fs::path runs = fs::path(dir) / "runs";
  if (!fs::is_directory(runs))
    throw InputError(bad_value("argument SUITE_DIR", "", dir,
                               "the --out folder of `ismc bench suite`", "it has no runs/ folder"));
  std::vector<Row> rows;
  std::set<std::string> terms, variables;
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(runs))
    if (e.path().filename() == "result.json" &&
        e.path().parent_path().filename().string().rfind("seed-", 0) == 0)
      files.push_back(e.path());
  for (const fs::path& f : files) {
    Row r;
    try {
      r.result = nlohmann::json::parse(read_text_file(f.string()));
    } catch (const std::exception& ex) {
      throw InputError(f.string() + " is not a run's result.json (" + ex.what() + ")");
    }
    const fs::path seed_dir = f.parent_path();
    r.problem = seed_dir.parent_path().parent_path().filename().string();
    r.designer = r.result.value("designer", seed_dir.parent_path().filename().string());
    r.seed = std::stol(seed_dir.filename().string().substr(5));
    if (has_run_history(seed_dir.string()))
      r.distinct = read_history(read_run_history(seed_dir.string())).distinct;
    const nlohmann::json t = r.result.value("terms", nlohmann::json::object());
    const nlohmann::json best = r.result.value("best", nlohmann::json::object());
    for (auto it = t.begin(); it != t.end(); ++it) terms.insert(it.key());
    for (auto it = best.begin(); it != best.end(); ++it) variables.insert(it.key());
    rows.push_back(std::move(r));
  }
  std::sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) {
    return std::tie(a.problem, a.designer, a.seed) < std::tie(b.problem, b.designer, b.seed);
  });
  csv << "problem,designer,seed,fitness";
  for (const auto& t : terms) csv << "," << t;
  csv << ",evaluations,distinct_points,termination,on_bounds,wall_time_s";
  for (const auto& v : variables) csv << "," << v;
  csv << "\n";
  csv.precision(17);
  for (const Row& r : rows) {
    const auto& j = r.result;
    csv << r.problem << "," << csv_field(r.designer) << "," << r.seed << ","
        << j.value("fitness", 0.0);
    const auto t = j.value("terms", nlohmann::json::object());
    for (const auto& name : terms) {
      csv << ",";
      if (t.contains(name) && t[name].is_number()) csv << t[name].get<double>();
    }
    std::vector<double> x, lo, hi;
    for (const auto& v : j.value("space", nlohmann::json::array())) {
      lo.push_back(v["lower"].get<double>());
      hi.push_back(v["upper"].get<double>());
      x.push_back(j["best"].value(v["name"].get<std::string>(), 0.0));
    }
    csv << "," << j.value("evaluations", 0L) << "," << r.distinct << ","
        << j.value("termination", std::string()) << ","
        << find_active_bounds(x, lo, hi).active.size() << "," << j.value("wall_time_s", 0.0);
    const auto best = j.value("best", nlohmann::json::object());
    for (const auto& name : variables) {
      csv << ",";
      if (best.contains(name)) csv << best[name].get<double>();
    }
    csv << "\n";
  }
  return static_cast<long>(rows.size());
}

}  // namespace ismc::bench
