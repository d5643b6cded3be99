#pragma once
// Run folders and their fingerprints, in the layer that owns scenarios and design runs: what made
// a run folder (the resolved scenario with its `set` overrides, the designer and its options, the
// budget, the seed, the format), kept in its fingerprint.json. A
// folder is reused only for the same fingerprint; a folder holding another run is refused (exit
// 2, naming what differs) or, when asked, moved aside, never deleted or mixed.
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "core/design/design_run.hpp"
#include "core/io/scenario.hpp"

namespace ismc {

constexpr int kFingerprintFormat = 1;
// The fingerprint entry that holds the evaluator's numerical version (kEvaluatorVersion).
inline constexpr const char* kEvaluatorVersionKey = "evaluator.version";

struct Fingerprint {
  std::string kind;                           // "design" | "simulate"
  std::map<std::string, std::string> values;  // key path (e.g. design.budget) -> YAML text
  // The same run as ismc wrote it before the fitness and design sections were resolved (those
  // sections as given): a folder holding this older fingerprint holds the same run.
  std::map<std::string, std::string> legacy;
  bool operator==(const Fingerprint& o) const { return kind == o.kind && values == o.values; }
};

// The resolved scenario with the resolved `design` section of the request (controller, space,
// designer, budget, seed, wall_time, the family options): the scenario.yaml beside a design, on
// which `ismc design` reruns it.
YAML::Node design_scenario_yaml(const Scenario& s, const DesignRequest& req);
// A design: the scenario as design_scenario_yaml writes it.
Fingerprint design_fingerprint(const Scenario& s, const DesignRequest& req);
// A simulation: its resolved scenario (controller, gains and duration included).
Fingerprint simulate_fingerprint(const Scenario& s, const YAML::Node& resolved);

// A YAML tree as fingerprint values: key path (`design.space[0].name`) -> scalar text; an empty
// mapping or list is one entry, "{}" or "[]".
std::map<std::string, std::string> flatten_yaml(const YAML::Node& n, const std::string& path);

// The differences of `now` against the fingerprint of a run folder, as
// "key: A in the run, B now; ..." (at most `max_items`; the labels can be named); empty if
// they are equal.
std::string fingerprint_differences(const Fingerprint& run, const Fingerprint& now,
                                    std::size_t max_items = 4,
                                    const std::string& run_label = "in the run",
                                    const std::string& now_label = "now");

// Whether `dir` is free for a run with fingerprint `fp`: "" if it is (missing, empty, holding no
// run, or the same run), else why not.
std::string run_folder_conflict(const std::string& dir, const Fingerprint& fp);
// Make `dir` the folder of a run with fingerprint `fp` and write its fingerprint.json. A folder
// holding another run is refused (InputError naming `option`, the folder and what differs), or with
// `force` moved aside to `dir`.stale-N first (the path is reported on stderr).
void claim_run_folder(const std::string& dir, const Fingerprint& fp, bool force,
                      const std::string& option);
void write_fingerprint(const std::string& dir, const Fingerprint& fp);
// Move `from` to `to` (parents created); RuntimeFailure if it cannot.
void move_aside(const std::string& from, const std::string& to);
// The first `base`-N (N = 1, 2, ...) that does not exist.
std::string free_stale_name(const std::string& base);

}  // namespace ismc
