// `ismc landscape --design DIR`: the landscape around a design's best point (core/design/
// landscape.hpp): 1-D slices of the fitness and every term, the map over the common scales of two
// parameter blocks, and fits of each factor against the variables over the design's history.
// Writes landscape.json, landscape.md, slices.csv, map.csv and the resolved scenario.yaml.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "core/design/design_run.hpp"
#include "core/design/landscape.hpp"
#include "core/io/plugins.hpp"
#include "core/io/scenario.hpp"
#include "core/sim/outputs.hpp"
#include "core/util/format.hpp"
#include "core/util/messages.hpp"
#include "core/util/schema.hpp"
#include "core/util/version.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/cli/design_point.hpp"
#include "experiments/cli/plots.hpp"

namespace ismc::cli {
namespace {

struct LandscapeArgs {
  std::string design, scenario, out, rows = "C1", columns = "K";
  std::vector<std::string> sets;
  int points = 9, map = 7, threads = 1;
  bool quiet = false, plot = false;
  bool rows_given = false, columns_given = false;  // set on the command line, not the defaults
};

// A block named on the command line must be a parameter of the design space, checked before any
// evaluation (a default that the space lacks only leaves the map out, with a note).
void check_block(const std::string& flag, const std::string& block, const DesignPoint& d) {
  std::vector<std::string> params;
  for (const auto& v : d.space.variables)
    if (std::find(params.begin(), params.end(), v.parameter) == params.end())
      params.push_back(v.parameter);
  if (std::find(params.begin(), params.end(), block) == params.end())
    throw InputError(
        bad_value(flag, "", block,
                  "a parameter of the design space of " + d.file + ": one of " + join(params)));
}

// the precision of landscape.md's tables

int run(const LandscapeArgs& a) {
  const DesignPoint d = read_design_point(a.design + "/result.json", "--design");
  if (a.rows_given) check_block("--rows", a.rows, d);
  if (a.columns_given) check_block("--columns", a.columns, d);
  load_recorded_plugins(a.design);
  const Scenario s = a.scenario.empty()
                         ? load_scenario(a.design + "/scenario.yaml", a.sets, "--design")
                         : load_scenario(a.scenario, a.sets, "--scenario");
  const FitnessEvaluator f(s, d.space);
  const auto& names = fitness_term_names();
  if (!a.quiet) std::cerr << "landscape: slices through " << d.file << "\n";
  const auto slices = slices_through(f, d.x, a.points, a.threads);
  if (!a.quiet) std::cerr << "landscape: map over " << a.rows << " x " << a.columns << "\n";
  const ScaleMap map = scale_map(f, d.x, a.rows, a.columns, a.map, a.threads);
  std::vector<EvaluationRecord> history;
  const std::string history_file = a.design + "/history.csv";
  if (std::filesystem::exists(history_file))
    history = parse_history_csv(read_input_file(history_file, "--design", "a design's history.csv"),
                                history_file, d.space.names(), names);
  const auto fits = term_fits(history, d.space, f.config().factors);

  nlohmann::json j;
  j["version"] = kVersion;
  j["design"] = d.file;
  j["scenario"] = s.name;
  j["fitness_factors"] = f.config().factors;
  j["point"] = nlohmann::json::object();
  for (int i = 0; i < d.space.dimension(); ++i) j["point"][d.space.variables[i].name] = d.x[i];
  std::ostringstream csv, md;
  csv.precision(17);
  csv << "variable,value,fitness";
  for (const auto& n : names) csv << "," << n;
  csv << ",reason\n";
  int interior = 0;
  md << "# Landscape around " << d.file << "\n\nScenario '" << s.name << "', factors";
  for (const auto& n : f.config().factors) md << " " << n;
  md << "; ismc " << kVersion << ".\n\n## Slices\n\nEach variable over its box (" << a.points
     << " values and the design's own), the others at the design.\n\n"
     << "| variable | design value | box | best value on the slice | fitness there | "
        "fitness at the design | maximum inside the box |\n|---|---|---|---|---|---|---|\n";
  for (std::size_t v = 0; v < slices.size(); ++v) {
    const LandscapeSlice& sl = slices[v];
    const DesignVariable& var = d.space.variables[v];
    nlohmann::json js;
    js["variable"] = sl.variable;
    js["values"] = sl.values;
    js["at"] = sl.at;
    js["argmax"] = sl.argmax;
    js["interior_max"] = sl.interior_max;
    for (std::size_t k = 0; k < sl.values.size(); ++k) {
      const Evaluation& e = sl.evaluations[k];
      js["fitness"].push_back(e.fitness);
      js["factors"].push_back(factor_terms(f, e));
      csv << sl.variable << "," << sl.values[k] << "," << e.fitness;
      for (double t : e.terms) csv << "," << t;
      csv << ",\"" << e.reason << "\"\n";
    }
    j["slices"].push_back(js);
    interior += sl.interior_max ? 1 : 0;
    md << "| " << sl.variable << " | " << format_number(d.x[v], digits::summary) << " | ["
       << format_number(var.lower, digits::summary) << ", "
       << format_number(var.upper, digits::summary) << "] | "
       << format_number(sl.values[sl.argmax], digits::summary) << " | "
       << format_number(sl.evaluations[sl.argmax].fitness, digits::summary) << " | "
       << format_number(sl.evaluations[sl.at].fitness, digits::summary) << " | "
       << (sl.interior_max ? "yes" : "no") << " |\n";
  }
  j["interior_maxima"] = interior;
  md << "\n"
     << interior << " of " << slices.size()
     << " variables have their slice maximum inside the box.\n\n## Map\n\n";
  std::ostringstream mcsv;
  mcsv.precision(17);
  mcsv << a.rows << "_scale," << a.columns << "_scale,fitness";
  for (const auto& n : f.config().factors) mcsv << "," << n;
  mcsv << ",reason\n";
  nlohmann::json jm;
  jm["rows"] = a.rows;
  jm["columns"] = a.columns;
  jm["row_scales"] = map.row_scales;
  jm["column_scales"] = map.column_scales;
  jm["note"] = map.note;
  if (map.evaluations.empty()) {
    md << "No map: " << map.note << ".\n";
  } else {
    md << "Fitness with every " << a.rows << " of the design times the row scale and every "
       << a.columns << " times the column scale (the design at 1, 1).\n\n| " << a.rows << " \\ "
       << a.columns << " |";
    for (double c : map.column_scales) md << " " << format_number(c, digits::summary) << " |";
    md << "\n|---|";
    for (std::size_t c = 0; c < map.column_scales.size(); ++c) md << "---|";
    md << "\n";
    for (std::size_t r = 0; r < map.row_scales.size(); ++r) {
      md << "| " << format_number(map.row_scales[r], digits::summary) << " |";
      nlohmann::json row;
      for (std::size_t c = 0; c < map.column_scales.size(); ++c) {
        const Evaluation& e = map.evaluations[r][c];
        md << " " << format_number(e.fitness, digits::summary) << " |";
        row.push_back(e.fitness);
        mcsv << map.row_scales[r] << "," << map.column_scales[c] << "," << e.fitness;
        for (double t : factor_terms(f, e)) mcsv << "," << t;
        mcsv << ",\"" << e.reason << "\"\n";
      }
      jm["fitness"].push_back(row);
      md << "\n";
    }
  }
  j["map"] = jm;
  md << "\n## Fits of each factor over the design's evaluations\n\n";
  if (fits.empty())
    md << "No fit (no history, or too few successful evaluations).\n";
  else
    md << "| factor | model | R² | rows |\n|---|---|---|---|\n";
  for (const auto& fit : fits) {
    nlohmann::json jf;
    jf["term"] = fit.term;
    jf["model"] = fit.model;
    jf["features"] = fit.features;
    jf["coefficients"] = fit.coefficients;
    jf["r2"] = fit.r2;
    jf["rows"] = fit.rows;
    j["fits"].push_back(jf);
    md << "| " << fit.term << " | " << fit.model << " | " << format_number(fit.r2, digits::table)
       << " | " << fit.rows << " |\n";
  }
  std::filesystem::create_directories(a.out);
  write_file_atomic(a.out + "/slices.csv", csv.str());
  write_file_atomic(a.out + "/map.csv", mcsv.str());
  write_file_atomic(a.out + "/scenario.yaml", to_yaml(resolved_yaml(s)) + "\n");
  write_file_atomic(a.out + "/landscape.md", md.str());
  write_file_atomic(a.out + "/landscape.json", j.dump(2) + "\n");
  if (!a.quiet)
    std::cerr << "landscape: " << interior << " of " << slices.size()
              << " slice maxima inside the box; " << a.out << "/landscape.md\n";
  return 0;
}

}  // namespace

Runner add_landscape(CLI::App& app) {
  auto a = std::make_shared<LandscapeArgs>();
  CLI::App* sub = app.add_subcommand(
      "landscape", "Slices, a two-block scale map and term fits around a design's best point");
  sub->add_option("--design", a->design, "a design folder (result.json, history.csv)")->required();
  sub->add_option("--scenario", a->scenario, "scenario YAML file (default: DIR/scenario.yaml)");
  sub->add_option("--set", a->sets, "override a scenario key: key.path=value");
  sub->add_option("--points", a->points, "values per slice over the box")
      ->check(CLI::Range(2, 1000));
  sub->add_option("--map", a->map, "scales per axis of the map")->check(CLI::Range(2, 100));
  auto* rows = sub->add_option("--rows", a->rows, "parameter block scaled along the map's rows");
  auto* columns =
      sub->add_option("--columns", a->columns, "parameter block scaled along the map's columns");
  sub->add_option("--threads", a->threads, "OpenMP threads (results do not depend on it)")
      ->check(CLI::Range(1, 1024));
  sub->add_option("--out", a->out, "output directory")->required();
  sub->add_flag("--quiet", a->quiet, "no progress on stderr");
  sub->add_flag("--plot", a->plot, "draw the slices and the map (PNG, as `ismc plot OUT`)");
  return [a, rows, columns] {
    a->rows_given = rows->count() > 0;
    a->columns_given = columns->count() > 0;
    const int code = run(*a);
    if (code == 0 && a->plot) run_plot_script("plot_folder.py", a->out);
    return code;
  };
}

}  // namespace ismc::cli
