#include "benchmarks/harness/suite_reevaluate.hpp"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/design/fitness.hpp"
#include "core/sim/outputs.hpp"
#include "core/util/errors.hpp"
#include "core/util/format.hpp"
#include "core/util/text_file.hpp"

namespace ismc::bench {
namespace {

double relative(double now, double then) {
  if (now == then) return 0.0;
  const double scale = std::abs(then);
  return scale > 0 ? std::abs(now - then) / scale : std::abs(now - then);
}
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

Reevaluation reevaluate_suite(const SuiteSpec& spec, const std::string& out, int threads) {
  Reevaluation r;
  std::ostringstream csv;
  csv << "problem,designer,seed,recorded,reevaluated,relative_change,max_term_change,same_bits\n";
  for (const SuiteProblem& p : spec.problems) {
    const Scenario sc = load_scenario(p.scenario_file, p.sets);  // as execute_run loads it
    const FitnessEvaluator f(sc, design_space_of(sc.design, sc.controller));
    const std::vector<std::string> names = f.space().names();
    struct Run {
      std::string designer;
      std::uint64_t seed;
      nlohmann::json result;
    };
    std::vector<Run> runs;
    std::vector<Point> points;
    for (const std::string& d : spec.designers)
      for (std::uint64_t seed : spec.seeds) {
        const std::string file = run_folder(out, p, d, seed) + "/result.json";
        if (!std::filesystem::exists(file)) continue;
        const nlohmann::json j = nlohmann::json::parse(read_text_file(file));
        Point x;
        for (const std::string& n : names) {
          if (!j.contains("best") || !j["best"].contains(n))
            throw InputError(file + ": key 'best' has no variable '" + n +
                             "'; allowed: a result.json of this suite's problem " + p.name);
          x.push_back(j["best"][n].get<double>());
        }
        runs.push_back({d, seed, j});
        points.push_back(x);
      }
    const std::vector<Evaluation> now = f.evaluate_batch(points, threads);
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const nlohmann::json& j = runs[i].result;
      const double then = j["fitness"].get<double>();
      bool same = same_bits(now[i].fitness, then);
      double term_change = 0;
      for (std::size_t t = 0; t < fitness_term_names().size(); ++t) {
        const std::string& name = fitness_term_names()[t];
        if (!j["terms"].contains(name)) continue;
        const double recorded = j["terms"][name].get<double>();
        same = same && same_bits(now[i].terms[t], recorded);
        term_change = std::max(term_change, relative(now[i].terms[t], recorded));
      }
      const double change = relative(now[i].fitness, then);
      ++r.runs;
      r.identical += same;
      if (change > r.max_relative) {
        r.max_relative = change;
        r.worst = p.name + " " + runs[i].designer + " seed " + std::to_string(runs[i].seed);
      }
      csv << p.name << "," << runs[i].designer << "," << runs[i].seed << ","
          << format_number(then, digits::round_trip) << ","
          << format_number(now[i].fitness, digits::round_trip) << ","
          << format_number(change, digits::value) << ","
          << format_number(term_change, digits::value) << "," << (same ? "yes" : "no") << "\n";
    }
  }
  write_file_atomic(out + "/reevaluation.csv", csv.str());
  return r;
}

}  // namespace ismc::bench
