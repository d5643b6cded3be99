#include "core/io/run_folder.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "core/sim/outputs.hpp"
#include "core/util/format.hpp"
#include "core/util/messages.hpp"
#include "core/util/text_file.hpp"
#include "core/util/version.hpp"

namespace ismc {
namespace fs = std::filesystem;
namespace {

void flatten(const YAML::Node& n, const std::string& path, std::map<std::string, std::string>& out);

}  // namespace

std::map<std::string, std::string> flatten_yaml(const YAML::Node& n, const std::string& path) {
  std::map<std::string, std::string> out;
  flatten(n, path, out);
  return out;
}

namespace {

void flatten(const YAML::Node& n, const std::string& path,
             std::map<std::string, std::string>& out) {
  if (n.IsMap()) {
    if (n.size() == 0) out[path] = "{}";
    for (const auto& kv : n)
      flatten(kv.second,
              path.empty() ? kv.first.as<std::string>() : path + "." + kv.first.as<std::string>(),
              out);
  } else if (n.IsSequence()) {
    if (n.size() == 0) out[path] = "[]";
    for (std::size_t i = 0; i < n.size(); ++i)
      flatten(n[i], path + "[" + std::to_string(i) + "]", out);
  } else {
    out[path] = n.IsScalar() ? n.Scalar() : "~";
  }
}

Fingerprint from_yaml(const std::string& kind, const YAML::Node& scenario) {
  Fingerprint f;
  f.kind = kind;
  flatten(scenario, "", f.values);
  return f;
}

// Files only a run writes: a folder holding one of them without a fingerprint holds a run of
// unknown origin.
const char* const kRunFiles[] = {"result.json", "history.csv", "history.csv.gz", "metrics.json",
                                 "timeseries.csv"};

// A value for a message: numbers at 15 significant digits (the YAML text has 17: 0.2 is
// written 0.20000000000000001), anything else as it is.
std::string shown(const std::string& v) {
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  return !v.empty() && *end == '\0' ? format_number(x, 15) : v;
}

}  // namespace

YAML::Node design_scenario_yaml(const Scenario& s, const DesignRequest& req) {
  YAML::Node out = resolved_yaml(s);
  out["design"] = resolved_design_yaml(s.design, s.controller, req);
  return out;
}

namespace {
// `values` with the `section` entries replaced by `given` (a section as the file gave it).
void replace_section(std::map<std::string, std::string>& values, const std::string& section,
                     const std::map<std::string, std::string>& given) {
  for (auto it = values.begin(); it != values.end();)
    if (it->first == section || it->first.rfind(section + ".", 0) == 0 ||
        it->first.rfind(section + "[", 0) == 0)
      it = values.erase(it);
    else
      ++it;
  values.insert(given.begin(), given.end());
}
}  // namespace

// What design_scenario_yaml wrote before the fitness and design sections were resolved: both as
// given, the design section with the request's designer, budget, seed and wall_time.
Fingerprint design_fingerprint(const Scenario& s, const DesignRequest& req) {
  Fingerprint f = from_yaml("design", design_scenario_yaml(s, req));
  f.values[kEvaluatorVersionKey] = std::to_string(kEvaluatorVersion);
  f.legacy = from_yaml("design", resolved_yaml(s)).values;
  replace_section(f.legacy, "fitness", s.given_fitness);
  std::map<std::string, std::string> design = s.given_design;
  design.erase("design");  // "{}" of an empty section, which the request's keys now fill
  const YAML::Node budget(req.budget.evaluations), seed(req.seed), wall(req.budget.wall_seconds);
  design["design.designer"] = req.designer;
  design["design.budget"] = budget.Scalar();
  design["design.seed"] = seed.Scalar();
  design["design.wall_time"] = wall.Scalar();
  replace_section(f.legacy, "design", design);
  f.legacy[kEvaluatorVersionKey] = std::to_string(kEvaluatorVersion);
  return f;
}

Fingerprint simulate_fingerprint(const Scenario& s, const YAML::Node& resolved) {
  Fingerprint f = from_yaml("simulate", resolved);
  f.values[kEvaluatorVersionKey] = std::to_string(kEvaluatorVersion);
  f.legacy = f.values;
  replace_section(f.legacy, "fitness", s.given_fitness);
  return f;
}

std::string fingerprint_differences(const Fingerprint& run, const Fingerprint& now,
                                    std::size_t max_items, const std::string& run_label,
                                    const std::string& now_label) {
  std::vector<std::string> items;
  if (run.kind != now.kind) items.push_back("a " + run.kind + " run, not a " + now.kind + " run");
  auto a = run.values.begin(), b = now.values.begin();
  std::size_t total = items.size();
  auto add = [&](const std::string& text) {
    if (++total <= max_items) items.push_back(text);
  };
  // an empty section on one side whose keys the other side lists is not a difference of its own
  const auto emptied = [](const std::pair<const std::string, std::string>& kv,
                          const std::map<std::string, std::string>& other) {
    if (kv.second != "{}" && kv.second != "[]") return false;
    const auto it = other.upper_bound(kv.first);
    return it != other.end() && it->first.compare(0, kv.first.size(), kv.first) == 0;
  };
  while (a != run.values.end() || b != now.values.end()) {
    if (b == now.values.end() || (a != run.values.end() && a->first < b->first)) {
      if (!emptied(*a, now.values))
        add(a->first + ": " + shown(a->second) + " " + run_label + ", not set " + now_label);
      ++a;
    } else if (a == run.values.end() || b->first < a->first) {
      if (!emptied(*b, run.values))
        add(b->first + ": not set " + run_label + ", " + shown(b->second) + " " + now_label);
      ++b;
    } else {
      if (a->second != b->second)
        add(a->first + ": " + shown(a->second) + " " + run_label + ", " + shown(b->second) + " " +
            now_label);
      ++a;
      ++b;
    }
  }
  std::string out = join(items, "; ");
  if (total > items.size()) out += "; and " + std::to_string(total - items.size()) + " more";
  return out;
}

std::string run_folder_conflict(const std::string& dir, const Fingerprint& fp) {
  if (!fs::exists(dir)) return "";
  const std::string file = dir + "/fingerprint.json";
  if (fs::exists(file)) {
    Fingerprint run;
    try {
      const auto j = nlohmann::json::parse(read_text_file(file));
      if (j.at("format").get<int>() != kFingerprintFormat)
        return "its fingerprint.json has format " + j.at("format").dump() + ", this ismc writes " +
               std::to_string(kFingerprintFormat);
      run.kind = j.at("kind").get<std::string>();
      run.values = j.at("values").get<std::map<std::string, std::string>>();
    } catch (const nlohmann::json::exception& e) {
      return "its fingerprint.json cannot be read (" + std::string(e.what()) + ")";
    }
    // written before fingerprints carried it: made by the first evaluator
    run.values.emplace(kEvaluatorVersionKey, "1");
    const auto was = run.values.find(kEvaluatorVersionKey);
    const auto is = fp.values.find(kEvaluatorVersionKey);
    if (is != fp.values.end() && was->second != is->second)
      return "its runs were scored by evaluator version " + was->second + ", this ismc's is " +
             is->second + " (the closed loop changed the bits of every evaluation; re-run them)";
    const std::string why = fingerprint_differences(run, fp);
    if (!why.empty() && !fp.legacy.empty() &&
        fingerprint_differences(run, Fingerprint{fp.kind, fp.legacy, {}}).empty())
      return "";  // the same run, written by an older ismc
    return why;
  }
  for (const char* f : kRunFiles)
    if (fs::exists(dir + "/" + f))
      return std::string("it holds a run (") + f +
             ") without fingerprint.json, made by an older "
             "ismc or another tool";
  return "";
}

void write_fingerprint(const std::string& dir, const Fingerprint& fp) {
  nlohmann::json j;
  j["format"] = kFingerprintFormat;
  j["kind"] = fp.kind;
  j["version"] = kVersion;  // for the record; not compared
  j["values"] = fp.values;
  write_file_atomic(dir + "/fingerprint.json", j.dump(2) + "\n");
}

std::string free_stale_name(const std::string& base) {
  for (int n = 1;; ++n) {
    const std::string name = base + "-" + std::to_string(n);
    if (!fs::exists(name)) return name;
  }
}

void move_aside(const std::string& from, const std::string& to) {
  std::error_code ec;
  fs::create_directories(fs::path(to).parent_path(), ec);
  fs::rename(from, to, ec);
  if (ec) throw RuntimeFailure("cannot move " + from + " aside to " + to + ": " + ec.message());
}

void claim_run_folder(const std::string& dir, const Fingerprint& fp, bool force,
                      const std::string& option) {
  const std::string why = run_folder_conflict(dir, fp);
  if (!why.empty()) {
    if (!force)
      throw InputError(bad_value(option, "", dir,
                                 "a new folder, the same run's folder, or --force to move this "
                                 "one aside",
                                 "a folder that holds a different run: " + why));
    fs::path p = fs::path(dir).lexically_normal();
    if (p.filename().empty()) p = p.parent_path();  // a trailing slash
    const std::string aside = free_stale_name(p.string() + ".stale");
    move_aside(dir, aside);
    std::cerr << "moved the different run in " << dir << " aside to " << aside << "\n";
  }
  ensure_directory(dir);
  write_fingerprint(dir, fp);
}

}  // namespace ismc
