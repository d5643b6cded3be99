#include "benchmarks/harness/suite_heldout.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <sstream>

#include "benchmarks/harness/stats.hpp"
#include "core/design/batch.hpp"
#include "core/design/design_run.hpp"
#include "core/io/scenario.hpp"
#include "core/sim/outputs.hpp"
#include "core/util/format.hpp"
#include "core/util/messages.hpp"

namespace ismc::bench {
namespace fs = std::filesystem;
namespace {

std::vector<std::string> joined(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

nlohmann::json instances_json(const SuiteProblem& p) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& h : p.held_out) j.push_back({{"name", h.name}, {"set", h.sets}});
  return j;
}

// Average ranks (1 = the largest value), ties sharing their mean rank.
std::vector<double> ranks_descending(const std::vector<double>& v) {
  std::vector<std::size_t> order(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return v[a] > v[b]; });
  std::vector<double> r(v.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && v[order[j + 1]] == v[order[i]]) ++j;
    for (std::size_t k = i; k <= j; ++k) r[order[k]] = 0.5 * static_cast<double>(i + j) + 1.0;
    i = j + 1;
  }
  return r;
}

// Spearman's rho: Pearson correlation of the average ranks (NaN with fewer than 2 values).
double spearman(const std::vector<double>& a, const std::vector<double>& b) {
  const std::size_t n = a.size();
  if (n < 2) return NAN;
  const auto ra = ranks_descending(a), rb = ranks_descending(b);
  double ma = 0, mb = 0;
  for (std::size_t i = 0; i < n; ++i) ma += ra[i] / n, mb += rb[i] / n;
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sab += (ra[i] - ma) * (rb[i] - mb);
    saa += (ra[i] - ma) * (ra[i] - ma);
    sbb += (rb[i] - mb) * (rb[i] - mb);
  }
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : NAN;
}

}  // namespace

std::vector<std::string> plant_draw(std::uint64_t seed) {
  // std::mt19937_64 is specified bit for bit; the uniform draws are made from its raw output (a
  // library distribution may differ between standard libraries), in this fixed order
  std::mt19937_64 rng(seed);
  auto u = [&rng](double lo, double hi) {
    return lo + (hi - lo) * (static_cast<double>(rng() >> 11) * 0x1.0p-53);
  };
  auto set = [](const std::string& key, double v) { return key + "=" + format_number(v, 17); };
  std::vector<std::string> out;
  out.push_back(set("perturbation.platform_mass_factor", u(0.8, 1.4)));
  out.push_back(set("perturbation.platform_inertia_factor", u(0.8, 1.4)));
  out.push_back(set("perturbation.leg_mass_factor", u(0.9, 1.2)));
  out.push_back(set("perturbation.friction.viscous", u(0.0, 60.0)));
  out.push_back(set("perturbation.friction.coulomb", u(0.0, 15.0)));
  out.push_back(set("measurement.length_quantization", std::pow(10.0, u(-6.0, -5.0))));
  out.push_back("measurement.fk_iterations=" + std::to_string(1 + static_cast<int>(rng() % 3)));
  return out;
}

std::vector<HeldOutInstance> held_out_instances(const YAML::Node& node, const Scenario& training,
                                                const std::string& scenario_file,
                                                const std::vector<std::string>& sets,
                                                const std::string& suite_file,
                                                const std::string& at) {
  std::vector<HeldOutInstance> out;
  if (!node.IsDefined() || node.IsNull()) return out;
  const std::string key = at + ".held_out";
  if (!node.IsSequence() || node.size() == 0)
    throw InputError(bad_value(suite_file, key, to_yaml(node), "a non-empty list of {name, set}"));
  const DesignSpace space = design_space_of(training.design, training.controller);
  const std::string trained = to_yaml(resolved_yaml(training));
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string ik = key + "[" + std::to_string(i) + "]";
    HeldOutInstance h;
    SchemaReader r(node[i], suite_file, ik + ".");
    r.field("name", h.name, {});
    YAML::Node set, draw;
    r.raw("set", set);
    r.raw("draw", draw);
    r.finish();
    if (h.name.empty()) r.fail("name", "", "a non-empty instance name");
    for (const auto& o : out)
      if (o.name == h.name) r.fail("name", h.name, "distinct instance names");
    // a plant drawn from the uncertainty set by a seed, then the instance's own overrides
    if (draw.IsDefined() && !draw.IsNull()) {
      double seed = -1;
      SchemaReader dr(draw, suite_file, ik + ".draw.");
      dr.field("seed", seed, closed(0, 9007199254740992.0));
      dr.finish();
      if (seed != std::floor(seed)) dr.fail("seed", format_number(seed), "an integer >= 0");
      h.sets = plant_draw(static_cast<std::uint64_t>(seed));
    }
    if (h.sets.empty() && (!set.IsSequence() || set.size() == 0))
      r.fail("set", set.IsDefined() ? to_yaml(set) : "(missing)",
             "a non-empty list of key.path=value overrides (or a plant draw: {seed: N})");
    if (set.IsDefined() && !set.IsNull() && !set.IsSequence())
      r.fail("set", to_yaml(set), "a list of key.path=value overrides");
    if (set.IsSequence())
      for (const auto& x : set) h.sets.push_back(x.as<std::string>());
    Scenario sc;
    try {
      sc = load_scenario(scenario_file, joined(sets, h.sets));
    } catch (const InputError& e) {
      throw InputError(suite_file + ": key '" + ik + "' (instance '" + h.name + "'): " + e.what());
    }
    const DesignSpace hs = design_space_of(sc.design, sc.controller);
    if (hs.names() != space.names() || hs.lower() != space.lower() || hs.upper() != space.upper() ||
        hs.controller != space.controller)
      r.fail("set", to_yaml(set),
             "overrides that keep the problem's controller and design space (a held-out "
             "instance evaluates the same designs)");
    if (to_yaml(resolved_yaml(sc)) == trained)
      r.fail("set", to_yaml(set),
             "overrides that change the scenario (this instance is the training scenario)");
    out.push_back(h);
  }
  return out;
}

Scenario HeldOutSet::scenario(std::size_t i) const {
  return load_scenario(p_.scenario_file, joined(p_.sets, p_.held_out.at(i).sets));
}

void HeldOutSet::build() {
  if (!evaluators_.empty()) return;
  for (std::size_t i = 0; i < p_.held_out.size(); ++i) {
    const Scenario sc = scenario(i);
    auto f = std::make_unique<FitnessEvaluator>(sc, design_space_of(sc.design, sc.controller));
    reference_.push_back(f->evaluate_reference().fitness);
    evaluators_.push_back(std::move(f));
  }
}

HeldOutEvaluation HeldOutSet::of_run(const std::string& run_dir, const nlohmann::json& result) {
  const std::string cache = run_dir + "/" + cache_;
  const nlohmann::json instances = instances_json(p_);
  HeldOutEvaluation e;
  if (fs::exists(cache)) {
    std::ifstream in(cache);
    const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
    if (!j.is_discarded() && j.value("instances", nlohmann::json()) == instances &&
        j.value("best", nlohmann::json()) == result["best"] &&
        j.value("evaluator_version", 1) == kEvaluatorVersion) {
      e.fitness = j["fitness"].get<std::vector<double>>();
      e.reference = j["reference"].get<std::vector<double>>();
    }
  }
  if (e.fitness.empty()) {
    build();
    e.fitness.assign(evaluators_.size(), 0.0);
    e.reference = reference_;
    parallel_for(static_cast<int>(evaluators_.size()), threads_, [&](int i) {
      const DesignSpace& space = evaluators_[i]->space();
      Point x;
      // (a double default: NAN alone is a float, and value() would round every coordinate to it)
      for (const auto& v : space.variables)
        x.push_back(result["best"].value(v.name, std::numeric_limits<double>::quiet_NaN()));
      e.fitness[i] = evaluators_[i]->evaluate(x).fitness;
    });
    nlohmann::json j{{"instances", instances},
                     {"best", result["best"]},
                     {"evaluator_version", kEvaluatorVersion},
                     {"fitness", e.fitness},
                     {"reference", e.reference}};
    write_file_atomic(cache, j.dump(2) + "\n");
  }
  for (std::size_t i = 0; i < e.fitness.size(); ++i) {
    e.mean += e.fitness[i] / static_cast<double>(e.fitness.size());
    e.reference_mean += e.reference[i] / static_cast<double>(e.reference.size());
  }
  return e;
}

std::string held_out_csv_header() {
  return "problem,designer,seed,in_sample,held_out,reference_held_out,loses_to_reference\n";
}

std::vector<HeldOutInstance> full_task_instances(double duration) {
  if (duration >= kFullTaskDuration) return {};
  return {{"full task", {"trajectory.duration=" + format_number(kFullTaskDuration)}}};
}

void write_held_out(std::ostream& md, std::ostream& csv, const SuiteProblem& p,
                    const std::vector<std::string>& designers, const std::vector<HeldOutRun>& runs,
                    const std::string& title, const std::string& what) {
  if (p.held_out.empty() || runs.empty()) return;
  std::map<std::string, std::vector<double>> in, out;
  std::map<std::string, int> loses;
  int total_loses = 0;
  for (const auto& r : runs) {
    const bool lose = r.held_out.mean < r.held_out.reference_mean;
    in[r.designer].push_back(r.in_sample);
    out[r.designer].push_back(r.held_out.mean);
    loses[r.designer] += lose;
    total_loses += lose;
    csv << p.name << "," << r.designer << "," << r.seed << "," << r.in_sample << ","
        << r.held_out.mean << "," << r.held_out.reference_mean << "," << (lose ? 1 : 0) << "\n";
  }
  std::vector<std::string> names;
  std::vector<double> med_in, med_out;
  for (const auto& d : designers)
    if (in.count(d)) {
      names.push_back(d);
      med_in.push_back(quantile(in[d], 0.5));
      med_out.push_back(quantile(out[d], 0.5));
    }
  const auto rank_in = ranks_descending(med_in), rank_out = ranks_descending(med_out);
  md << "### " << title << "\n\nEach run's best design on " << p.held_out.size() << " " << what
     << ":";
  for (std::size_t k = 0; k < p.held_out.size(); ++k) {
    const HeldOutInstance& h = p.held_out[k];
    md << (k ? ", `" : " `") << h.name << "` (";
    for (std::size_t i = 0; i < h.sets.size(); ++i)
      md << (i ? ", " : "") << "`" << h.sets[i] << "`";
    md << ")";
  }
  md << ". Held-out fitness is the mean over the instances, each normalised as its scenario says; "
        "the reference gains score "
     << format_number(runs.front().held_out.reference_mean, digits::summary)
     << " there. Ranks are of the designers' medians (1 = best).\n\n"
     << "| designer | runs | in-sample median | held-out median | held-out q1 | held-out q3 | "
        "rank in sample | rank held out | rank change | below the reference held out |\n"
     << "|---|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < names.size(); ++i) {
    const auto& o = out[names[i]];
    md << "| " << names[i] << " | " << o.size() << " | "
       << format_number(med_in[i], digits::summary) << " | "
       << format_number(med_out[i], digits::summary) << " | "
       << format_number(quantile(o, 0.25), digits::summary) << " | "
       << format_number(quantile(o, 0.75), digits::summary) << " | "
       << format_number(rank_in[i], digits::summary) << " | "
       << format_number(rank_out[i], digits::summary) << " | "
       << format_number(rank_in[i] - rank_out[i], digits::summary) << " | " << loses[names[i]]
       << " of " << o.size() << " |\n";
  }
  md << "\n"
     << total_loses << " of " << runs.size()
     << " designs score below the reference gains out of sample. Spearman's rho between the "
        "in-sample and held-out medians over designers: "
     << format_number(spearman(med_in, med_out), digits::summary)
     << ". (Rank change: positive = better held out.)\n\n";
}

}  // namespace ismc::bench
