#include "benchmarks/harness/suite_fronts.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <sstream>

#include "benchmarks/harness/history_file.hpp"
#include "benchmarks/harness/suite.hpp"
#include "benchmarks/harness/suite_tables.hpp"
#include "core/design/design_history.hpp"
#include "core/design/design_space.hpp"
#include "core/design/fitness.hpp"
#include "core/design/objectives.hpp"
#include "core/io/scenario.hpp"
#include "core/util/format.hpp"

namespace ismc::bench {
namespace fs = std::filesystem;
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string list(const std::vector<double>& v) {
  std::string s;
  for (double x : v) s += (s.empty() ? "" : ", ") + format_number(x, digits::summary);
  return "[" + s + "]";
}

// Every line of `text` with `prefix` before it.
std::string prefixed(const std::string& text, const std::string& prefix) {
  std::istringstream in(text);
  std::string out;
  for (std::string line; std::getline(in, line);) out += prefix + line + "\n";
  return out;
}

// The budgets of the fixed-budget tables: a quarter, a half and all of the suite budget.
std::vector<long> fixed_budgets(long budget) {
  std::vector<long> b;
  for (long v : {budget / 4, budget / 2, budget})
    if (v >= 1 && (b.empty() || b.back() != v)) b.push_back(v);
  return b;
}

// The evaluation grid of the anytime curves (as the scalar ECDFs': factors of 1.25).
std::vector<long> grid_of(long budget) {
  std::vector<long> g;
  for (double e = 1; e < budget; e *= 1.25) g.push_back(static_cast<long>(std::ceil(e)));
  g.push_back(budget);
  g.erase(std::unique(g.begin(), g.end()), g.end());
  return g;
}

}  // namespace

double normalised_hypervolume(const FrontRun& run, long evaluations, const FrontNormalisation& n) {
  std::vector<ObjectiveVector> points;
  const std::size_t end = std::min<std::size_t>(run.objectives.size(), evaluations);
  for (std::size_t i = 0; i < end; ++i) {
    ObjectiveVector v(run.objectives[i].size());
    bool finite = true;
    for (std::size_t k = 0; k < v.size(); ++k) {
      v[k] = (run.objectives[i][k] - n.ideal[k]) / (n.nadir[k] - n.ideal[k]);
      finite = finite && std::isfinite(v[k]);
    }
    if (finite) points.push_back(std::move(v));
  }
  if (points.empty()) return 0;
  return hypervolume(points, ObjectiveVector(n.ideal.size(), 1.0));
}

std::vector<ObjectiveVector> attainment_surface(const std::vector<FrontRun>& runs, std::size_t k) {
  // each run's front, sorted by f1 (f2 then falls)
  std::vector<std::vector<ObjectiveVector>> fronts;
  std::vector<double> xs;
  for (const auto& r : runs) {
    std::vector<ObjectiveVector> finite;
    for (const auto& p : r.objectives)
      if (p.size() == 2 && std::isfinite(p[0]) && std::isfinite(p[1])) finite.push_back(p);
    std::vector<ObjectiveVector> front;
    for (std::size_t i : non_dominated(finite)) front.push_back(finite[i]);
    std::sort(front.begin(), front.end());
    for (const auto& p : front) xs.push_back(p[0]);
    fronts.push_back(std::move(front));
  }
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  std::vector<ObjectiveVector> surface;
  if (k < 1 || k > fronts.size()) return surface;
  for (double x : xs) {
    // each run's best f2 among its points with f1 <= x; the k-th smallest is attained by k runs
    std::vector<double> g;
    for (const auto& f : fronts) {
      double best = kInf;
      for (const auto& p : f)
        if (p[0] <= x) best = std::min(best, p[1]);
      g.push_back(best);
    }
    std::nth_element(g.begin(), g.begin() + static_cast<long>(k - 1), g.end());
    const double y = g[k - 1];
    if (std::isfinite(y) && (surface.empty() || y < surface.back()[1])) surface.push_back({x, y});
  }
  return surface;
}

const char* hypervolume_runs_header() { return "problem,designer,seed,evaluations,hypervolume\n"; }
const char* hypervolume_ecdf_header() { return "problem,designer,evaluations,fraction\n"; }
const char* attainment_header() {
  return "problem,designer,attained_by,of_runs,objective_1,objective_2\n";
}

void write_fronts(const SuiteSpec& spec, const SuiteProblem& p, const std::string& out,
                  FrontTables t) {
  if (!p.front.given()) return;
  t.runs << std::setprecision(17);  // every digit: the hypervolumes are checked and re-read
  t.attainment << std::setprecision(17);
  const Scenario sc = load_scenario(p.scenario_file, p.sets);
  const ObjectiveSet objectives(sc.fitness.objectives, sc);
  const auto vars = design_space_of(sc.design, sc.controller).names();
  const auto& terms = fitness_term_names();

  // every finished run's objectives, per designer
  std::vector<std::vector<FrontRun>> runs(spec.designers.size());
  for (std::size_t di = 0; di < spec.designers.size(); ++di)
    for (std::uint64_t seed : spec.seeds) {
      if (!p.uses_seed[di] && seed != spec.seeds.front()) continue;
      const std::string dir = run_folder(out, p, spec.designers[di], seed);
      if (!fs::exists(dir + "/result.json")) continue;
      FrontRun r;
      r.seed = seed;
      for (const auto& rec :
           parse_history_csv(read_run_history(dir), dir + "/history.csv", vars, terms))
        r.objectives.push_back(objectives.of(rec.eval));
      runs[di].push_back(std::move(r));
    }

  t.md << "### Fronts\n\nObjectives";
  for (std::size_t i = 0; i < objectives.size(); ++i)
    t.md << (i ? ", " : " ") << objectives.names()[i] << " ("
         << objective_unit(objectives.names()[i]) << ")";
  t.md << ", each normalised by the suite file's fixed ideal " << list(p.front.ideal)
       << " and nadir " << list(p.front.nadir)
       << " (not by the runs); the hypervolume is taken against the nadir, so 1 is the whole box "
          "between the two and a point beyond the nadir in any objective adds nothing. "
          "Hypervolume is maximised: the tables below read it as the scalar tables read "
          "fitness.\n\n";

  // hypervolume at fixed budgets: the scalar tables on hypervolume
  for (long budget : fixed_budgets(spec.budget)) {
    std::vector<DesignerRuns> at(spec.designers.size());
    for (std::size_t di = 0; di < spec.designers.size(); ++di) {
      at[di].name = spec.designers[di];
      at[di].uses_seed = p.uses_seed[di];
      for (const auto& r : runs[di]) {
        const double hv = normalised_hypervolume(r, budget, p.front);
        at[di].finals.push_back(hv);
        t.runs << p.name << "," << spec.designers[di] << "," << r.seed << "," << budget << "," << hv
               << "\n";
      }
    }
    t.md << "#### Hypervolume at " << budget << " evaluations\n\n";
    std::ostringstream fixed, ranks, md;
    write_fixed_budget(md, fixed, p.name, at);
    md << "\n";
    write_rank_sum_tests(md, ranks, p.name, at);
    // the scalar tables' words, said of hypervolume
    std::string text = md.str();
    const std::string scalar = "on the final best fitness";
    if (const auto at_words = text.find(scalar); at_words != std::string::npos)
      text.replace(at_words, scalar.size(),
                   "on the hypervolume at " + std::to_string(budget) + " evaluations");
    t.md << text;
    t.fixed << prefixed(fixed.str(), std::to_string(budget) + ",");
    t.ranks << prefixed(ranks.str(), std::to_string(budget) + ",");
  }

  // anytime: targets below the best hypervolume any run reached
  const std::vector<long> grid = grid_of(spec.budget);
  double best = 0;
  for (const auto& d : runs)
    for (const auto& r : d) best = std::max(best, normalised_hypervolume(r, spec.budget, p.front));
  const std::vector<double> deltas{0.1, 0.05, 0.02, 0.01, 0.005, 0.002, 0.001};
  for (std::size_t di = 0; di < spec.designers.size(); ++di) {
    if (runs[di].empty()) continue;
    for (long e : grid) {
      long reached = 0, pairs = 0;
      for (const auto& r : runs[di]) {
        const double hv = normalised_hypervolume(r, e, p.front);
        for (double d : deltas) {
          reached += hv >= best - d;
          ++pairs;
        }
      }
      t.ecdf << p.name << "," << spec.designers[di] << "," << e << ","
             << static_cast<double>(reached) / static_cast<double>(pairs) << "\n";
    }
  }
  t.md << "Anytime hypervolume (`hypervolume_ecdf.csv`): the fraction of (run, target) pairs "
          "reached after each number of evaluations, the targets the best hypervolume of any "
          "run ("
       << format_number(best, digits::summary)
       << ") minus {0.1, 0.05, 0.02, 0.01, 0.005, 0.002, 0.001}.\n\n";

  // the median attainment front of each designer's runs
  if (objectives.size() != 2) {
    t.md << "Attainment surfaces are written for 2 objectives only (this problem has "
         << objectives.size() << ").\n\n";
    return;
  }
  t.md << "Median attainment front (`attainment.csv`): the points attained by at least half of "
          "a designer's runs, raw units.\n\n| designer | runs | corners | "
       << objectives.names()[0] << " from | " << objectives.names()[1] << " down to |\n"
       << "|---|---|---|---|---|\n";
  for (std::size_t di = 0; di < spec.designers.size(); ++di) {
    if (runs[di].empty()) continue;
    const std::size_t k = (runs[di].size() + 1) / 2;
    const auto surface = attainment_surface(runs[di], k);
    for (const auto& c : surface)
      t.attainment << p.name << "," << spec.designers[di] << "," << k << "," << runs[di].size()
                   << "," << c[0] << "," << c[1] << "\n";
    t.md << "| " << spec.designers[di] << " | " << runs[di].size() << " | " << surface.size()
         << " | " << (surface.empty() ? "" : format_number(surface.front()[0], digits::summary))
         << " | " << (surface.empty() ? "" : format_number(surface.back()[1], digits::summary))
         << " |\n";
  }
  t.md << "\n";
}

}  // namespace ismc::bench
