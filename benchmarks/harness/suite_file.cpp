// Reading a suite file: the whole file is validated before any run, so a defect never shows up
// (or mixes runs) half-way through a suite. Problem names, designers and seeds are unique (each
// names a run folder or a table row); scenario paths are relative to the suite file; every
// scenario loads with its `set` list, and every designer is built with that scenario's options.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <set>

#include "benchmarks/harness/suite.hpp"
#include "benchmarks/harness/suite_heldout.hpp"
#include "core/design/design_run.hpp"
#include "core/design/designer_registry.hpp"
#include "core/design/fitness.hpp"
#include "core/io/plugins.hpp"
#include "core/io/scenario.hpp"
#include "core/util/format.hpp"
#include "core/util/messages.hpp"

namespace ismc::bench {
namespace fs = std::filesystem;

namespace {

// problems[i].front: {ideal: [...], nadir: [...]}, one value per objective of the problem,
// nadir above ideal in each.
FrontNormalisation front_normalisation(const YAML::Node& node, std::size_t objectives,
                                       const std::string& path, const std::string& at) {
  FrontNormalisation n;
  SchemaReader r(node, path, at);
  r.vector_field("ideal", n.ideal, -1, any_finite());
  r.vector_field("nadir", n.nadir, -1, any_finite());
  r.finish();
  if (objectives == 0)
    r.fail("ideal", to_yaml(node["ideal"]),
           "a front normalisation only for a problem with fitness.objectives");
  if (n.ideal.size() != objectives)
    r.fail("ideal", to_yaml(node["ideal"]),
           "one value per objective (" + std::to_string(objectives) + ")");
  if (n.nadir.size() != objectives)
    r.fail("nadir", to_yaml(node["nadir"]),
           "one value per objective (" + std::to_string(objectives) + ")");
  for (std::size_t i = 0; i < objectives; ++i)
    if (!(n.nadir[i] > n.ideal[i]))
      r.fail("nadir", to_yaml(node["nadir"]), "each value above the ideal's");
  return n;
}

}  // namespace

SuiteSpec load_suite(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw InputError(path + ": cannot read suite file: " + e.what());
  }
  if (!root.IsMap()) throw InputError(path + ": a suite file must be a mapping of keys");
  SuiteSpec s;
  s.file = path;
  SchemaReader r(root, path, "");
  r.field("name", s.name, {});
  double budget = static_cast<double>(s.budget);
  r.field("budget", budget, at_least(1));
  s.budget = static_cast<long>(budget);
  r.field("threads", s.threads, closed(1, 1024));
  std::vector<double> seeds;
  r.vector_field("seeds", seeds, -1, nonnegative());
  YAML::Node designers, problems, plugins;
  r.raw("designers", designers);
  r.raw("problems", problems);
  r.raw("plugins", plugins);
  std::string histories = "plain";
  r.field("histories", histories, {"plain", "gzip"});
  s.gzip_histories = histories == "gzip";
  r.finish();
  // designer plugins (paths relative to the suite file), loaded before the designers are checked
  if (plugins.IsDefined() && !plugins.IsNull()) {
    if (!plugins.IsSequence())
      r.fail("plugins", to_yaml(plugins), "a list of shared-library paths");
    const fs::path dir = fs::path(path).parent_path();
    for (std::size_t i = 0; i < plugins.size(); ++i) {
      const fs::path p(plugins[i].as<std::string>());
      s.plugins.push_back((p.is_absolute() ? p : dir / p).lexically_normal().string());
    }
    load_plugins(s.plugins);
  }
  if (budget != std::floor(budget)) r.fail("budget", format_number(budget), "an integer >= 1");
  if (seeds.empty()) r.fail("seeds", to_yaml(root["seeds"]), "a non-empty list of seeds");
  std::set<std::uint64_t> seen_seeds;
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    const double x = seeds[i];
    const std::string key = "seeds[" + std::to_string(i) + "]";
    if (x != std::floor(x) || x > 9007199254740992.0)
      throw InputError(bad_value(path, key, format_number(x), "an integer >= 0"));
    const auto seed = static_cast<std::uint64_t>(x);
    if (!seen_seeds.insert(seed).second)
      throw InputError(bad_value(path, key, format_number(x), "distinct seeds (each is one run)",
                                 "a seed listed twice"));
    s.seeds.push_back(seed);
  }

  if (!designers.IsSequence() || designers.size() == 0)
    r.fail("designers", designers.IsDefined() ? to_yaml(designers) : "(missing)",
           "a non-empty list of designer names");
  for (std::size_t i = 0; i < designers.size(); ++i) {
    const std::string key = "designers[" + std::to_string(i) + "]";
    if (!designers[i].IsScalar())
      throw InputError(bad_value(path, key, to_yaml(designers[i]), "a designer name"));
    const std::string d = designers[i].as<std::string>();
    if (std::find(s.designers.begin(), s.designers.end(), d) != s.designers.end())
      throw InputError(bad_value(path, key, d, "distinct designers", "a designer listed twice"));
    try {
      DesignerRegistry::instance().make(d, YAML::Node(), path);
    } catch (const InputError& e) {
      throw InputError(bad_value(path, key, d, "a designer of `ismc designers`", e.what()));
    }
    s.designers.push_back(d);
  }

  if (!problems.IsSequence() || problems.size() == 0)
    r.fail("problems", problems.IsDefined() ? to_yaml(problems) : "(missing)",
           "a non-empty list of {name, scenario, set}");
  const fs::path base = fs::path(path).parent_path();
  for (std::size_t i = 0; i < problems.size(); ++i) {
    const std::string at = "problems[" + std::to_string(i) + "]";
    SuiteProblem p;
    SchemaReader pr(problems[i], path, at + ".");
    pr.field("name", p.name, {});
    pr.field("scenario", p.scenario, {});
    YAML::Node set_node, held_out, front;
    pr.raw("set", set_node);
    pr.raw("held_out", held_out);
    pr.raw("front", front);
    pr.finish();
    if (p.name.empty()) pr.fail("name", p.name, "a non-empty problem name");
    if (p.scenario.empty()) pr.fail("scenario", p.scenario, "a scenario file");
    if (p.name.find_first_of("/\\") != std::string::npos || p.name == "." || p.name == "..")
      pr.fail("name", p.name, "a name without '/' (it names the folder runs/<name>/)");
    for (const auto& q : s.problems)
      if (q.name == p.name)
        pr.fail("name", p.name, "distinct problem names (each names its folder runs/<name>/)");
    if (set_node.IsDefined() && !set_node.IsNull() && !set_node.IsSequence())
      pr.fail("set", to_yaml(set_node), "a list of key.path=value overrides");
    if (set_node.IsSequence())
      for (const auto& x : set_node) p.sets.push_back(x.as<std::string>());
    // relative to the suite file, so a suite runs the same from any working directory
    p.scenario_file = fs::path(p.scenario).is_absolute()
                          ? p.scenario
                          : (base / p.scenario).lexically_normal().string();
    // the scenario with its overrides, the design section and every designer's options, now
    try {
      if (!fs::exists(p.scenario_file))
        throw InputError(p.scenario_file +
                         ": no such scenario file (scenario paths are relative "
                         "to the suite file)");
      const Scenario sc = load_scenario(p.scenario_file, p.sets);  // every section validated
      // with the problem's options, which decide whether it uses the seed (random_start)
      p.uses_seed.clear();
      for (const auto& d : s.designers) {
        try {
          p.uses_seed.push_back(make_designer(sc.design, d, sc.source)->uses_seed());
        } catch (const InputError& e) {
          throw InputError("designer '" + d + "': " + e.what());
        }
      }
      p.held_out = held_out_instances(held_out, sc, p.scenario_file, p.sets, path, at);
      if (!front.IsDefined() || front.IsNull())
        p.full_task = full_task_instances(sc.trajectory.duration);
      if (front.IsDefined() && !front.IsNull())
        p.front = front_normalisation(front, sc.fitness.objectives.size(), path, at + ".front.");
    } catch (const InputError& e) {
      throw InputError(path + ": " + at + " (problem '" + p.name + "', scenario '" + p.scenario +
                       "'): " + e.what());
    }
    s.problems.push_back(p);
  }
  return s;
}

}  // namespace ismc::bench
