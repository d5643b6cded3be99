#include "experiments/reproduction/beyond.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "benchmarks/harness/stats.hpp"
#include "core/control/controller_registry.hpp"
#include "core/design/batch.hpp"
#include "core/design/design_space.hpp"
#include "core/design/fitness.hpp"
#include "core/sim/run_controller.hpp"
#include "core/sim/simulation.hpp"
#include "core/util/format.hpp"
#include "core/util/text_file.hpp"

namespace ismc::repro {
namespace fs = std::filesystem;
namespace {

// The paper box's point with every C1 at `c1` and the paper's K.
Point paper_point(const DesignSpace& space, const YAML::Node& gains, double c1) {
  Point x(space.dimension());
  for (int i = 0; i < space.dimension(); ++i) {
    const std::string& name = space.variables[i].name;
    const bool is_c1 = name.rfind("C1_", 0) == 0;
    const int k = std::stoi(name.substr(name.find('_') + 1)) - 1;
    x[i] = is_c1 ? c1 : gains["K"][k].as<double>();
  }
  return x;
}

double term(const Evaluation& e, const std::string& name) {
  const auto& names = fitness_term_names();
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? NAN : e.terms[static_cast<std::size_t>(it - names.begin())];
}

}  // namespace

Beyond beyond_the_paper(const Scenario& s, int threads) {
  Beyond b;
  // the paper's fitness, and the same with the true unmatched perturbation in place of u_m
  const DesignSpace space = paper_box("task-ismc");
  Scenario est = s, tru = s;
  est.fitness.factors = {"c_s", "unmatched"};
  tru.fitness.factors = {"c_s", "unmatched_true"};
  const FitnessEvaluator fe(est, space), ft(tru, space);
  const YAML::Node gains = s.controllers.at("task-ismc").yaml();
  const double paper_c1 = gains["C1"][0].as<double>();
  for (const auto& [label, c1] : std::vector<std::pair<std::string, double>>{
           {"paper gains", paper_c1}, {"C1 at the lower bound", 100.0}}) {
    const Point x = paper_point(space, gains, c1);
    const Evaluation a = fe.evaluate(x), t = ft.evaluate(x);
    b.unmatched.push_back(
        {label, c1, term(a, "unmatched"), term(a, "unmatched_true"), a.fitness, t.fitness});
  }
  // the paper's gains on lagging legs
  const std::vector<double> bandwidths{0, 100, 70, 50, 20};
  b.actuators.resize(bandwidths.size());
  std::vector<Scenario> per(bandwidths.size(), s);
  for (std::size_t i = 0; i < bandwidths.size(); ++i) {
    b.actuators[i].bandwidth = bandwidths[i];
    if (bandwidths[i] == 0) continue;
    per[i].plant.actuator.model = ActuatorModel::first_order;
    per[i].plant.actuator.bandwidth = bandwidths[i];
    per[i].plant.actuator.force_limit = 10000;
  }
  parallel_for(static_cast<int>(per.size()), threads, [&](int i) {
    const ClosedLoop loop(per[i]);
    const SimulationResult r = run_controller(loop, "task-ismc", {});
    ActuatorRow& row = b.actuators[i];
    row.ok = r.ok();
    row.reason = r.reason();
    row.rmse_x = r.metrics.rmse[0];
    row.rmse_gamma = r.metrics.rmse[5];
    row.tv_u1 = r.metrics.tv_u1;
  });
  return b;
}

void unmatched_true_section(std::ostream& md, const Beyond& b) {
  md << "## The true unmatched perturbation\n\n"
        "The paper's u_m is an estimate: the measured error's rate against the nominal model's, "
        "projected by P_C. `unmatched_true` projects the simulator's true lumped perturbation "
        "(the true plant against the nominal model along the run) the same way "
        "(docs/fitness.md#terms). On this fully actuated platform every model error enters "
        "through the input channel g = [0; -B], so P_C applied to it is zero to rounding: the "
        "true unmatched part vanishes, and the estimate measures the measurement chain "
        "(C1 times differentiated quantisation noise), not the plant.\n\n"
        "| point | C1 | u_m (estimate) | unmatched_true | f with u_m | f with unmatched_true |\n"
        "|---|---|---|---|---|---|\n";
  for (const auto& r : b.unmatched)
    md << "| " << r.point << " | " << format_number(r.c1, digits::table) << " | "
       << format_number(r.um, digits::table) << " | " << format_number(r.um_true, digits::table)
       << " | " << format_number(r.f_est, digits::table) << " | "
       << format_number(r.f_true, digits::table) << " |\n";
  if (b.unmatched.size() == 2) {
    const auto &p = b.unmatched[0], &l = b.unmatched[1];
    md << "\nWith the estimate, lowering C1 from " << format_number(p.c1, digits::table) << " to "
       << format_number(l.c1, digits::table) << " changes the fitness by a factor "
       << format_number(l.f_est / p.f_est, digits::table) << "; with the true term by a factor "
       << format_number(l.f_true / p.f_true, digits::table)
       << (p.um_true == 0 && l.um_true == 0 ? ", through c_s alone (the true term is 0 at both)"
                                            : "")
       << ". The pull of the paper's fitness towards the lowest C1 comes from the noise "
          "estimate, not from the plant.\n\n";
  }
}

void actuator_section(std::ostream& md, const Beyond& b) {
  md << "## The paper's gains on lagging actuators\n\n"
        "Real Stewart-platform legs have a force bandwidth and a force limit; the surface on "
        "mechanical states does not see them. `plant.actuator` (docs/model.md#actuators) adds a "
        "first-order force lag with a 10 kN limit, unknown to the controller. The task-space "
        "ISMC at the paper's gains:\n\n"
        "| legs | run | RMSE x (m) | RMSE gamma (rad) | TV of u1 (N) |\n|---|---|---|---|---|\n";
  for (const auto& r : b.actuators)
    md << "| "
       << (r.bandwidth == 0 ? std::string("ideal")
                            : format_number(r.bandwidth, digits::table) + " Hz")
       << " | " << (r.ok ? std::string("finished") : "stopped: " + r.reason) << " | "
       << format_number(r.rmse_x, digits::table) << " | "
       << format_number(r.rmse_gamma, digits::table) << " | "
       << format_number(r.tv_u1, digits::table) << " |\n";
  md << "\nWhether the design optimum moves inside the box with lagging legs is studied in "
        "`results/suites/actuators/README.md` (GA designs, their active bounds and slices).\n\n";
}

void designed_hybrid_section(std::ostream& md, const std::string& dir) {
  md << "## Both controllers designed, on one scale\n\n";
  if (!fs::is_directory(dir + "/runs")) {
    md << "(No committed suite in `" << dir << "`: `ismc bench suite --suite "
       << "benchmarks/suites/controllers.yaml --out " << dir << "` makes it.)\n\n";
    return;
  }
  md << "The paper compares a designed task-space ISMC with a hybrid ISMC that reuses the "
        "task-space K as its N. Here both are designed by the same designers and budget on the "
        "full 10 s tracking-chattering problem, with the weights fixed at the task-space ISMC's "
        "reference terms so that one fitness scale holds for both (`"
     << dir << "`, `benchmarks/suites/controllers.yaml`). Medians over the runs:\n\n"
     << "| problem | designer | runs | fitness | deviation (m s) | TV of u1 (N) |\n"
        "|---|---|---|---|---|---|\n";
  for (const auto& problem : {"task-ismc", "hybrid-ismc", "hybrid-ismc-wide"}) {
    const fs::path pdir = fs::path(dir) / "runs" / problem;
    if (!fs::is_directory(pdir)) continue;
    std::vector<fs::path> designers;
    for (const auto& d : fs::directory_iterator(pdir)) designers.push_back(d.path());
    std::sort(designers.begin(), designers.end());
    for (const auto& d : designers) {
      std::vector<double> f, dev, tv;
      for (const auto& run : fs::directory_iterator(d)) {
        const std::string file = (run.path() / "result.json").string();
        if (!fs::exists(file)) continue;
        const auto j = nlohmann::json::parse(read_text_file(file));
        f.push_back(j["fitness"].get<double>());
        dev.push_back(j["terms"]["deviation"].get<double>());
        tv.push_back(j["terms"]["chattering"].get<double>());
      }
      if (f.empty()) continue;
      md << "| " << problem << " | " << d.filename().string() << " | " << f.size() << " | "
         << format_number(bench::quantile(f, 0.5), digits::table) << " | "
         << format_number(bench::quantile(dev, 0.5), digits::table) << " | "
         << format_number(bench::quantile(tv, 0.5), digits::table) << " |\n";
    }
  }
  md << "\nThe suite's summary.md has the tests (exact rank-sum, Holm-corrected, A12) and "
        "`physical/physical.md` the RMSE per axis of each best design.\n\n";
}

void fronts_section(std::ostream& md, const std::string& dir) {
  md << "## The trade-off: fronts of both controllers\n\n";
  const std::string file = dir + "/hypervolume.csv";
  if (!fs::exists(file)) {
    md << "(No committed fronts suite in `" << dir << "`: `ismc bench suite --suite "
       << "benchmarks/suites/fronts.yaml --out " << dir << "` makes it.)\n\n";
    return;
  }
  // problem -> budget -> per-seed hypervolume
  std::map<std::string, std::map<long, std::map<std::string, double>>> hv;
  std::istringstream in(read_text_file(file));
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string problem, designer, seed, evals, value;
    std::getline(row, problem, ',');
    std::getline(row, designer, ',');
    std::getline(row, seed, ',');
    std::getline(row, evals, ',');
    std::getline(row, value, ',');
    hv[problem][std::stol(evals)][designer + " seed " + seed] = std::stod(value);
  }
  md << "A weighted product of tracking and chattering picks one point of their trade-off; the "
        "fronts show all of it. Both ISM controllers designed by NSGA-II on the true tracking "
        "error (deviation) against the chattering of the switching forces, full 10 s task, "
        "objectives normalised by one fixed ideal and nadir so that hypervolumes compare (`"
     << dir << "`, `benchmarks/suites/fronts.yaml`). Median normalised hypervolume:\n\n"
     << "| problem | evaluations | runs | median hypervolume |\n|---|---|---|---|\n";
  for (const auto& [problem, budgets] : hv)
    for (const auto& [budget, runs] : budgets) {
      std::vector<double> v;
      for (const auto& [k, x] : runs) v.push_back(x);
      md << "| " << problem << " | " << budget << " | " << v.size() << " | "
         << format_number(bench::quantile(v, 0.5), digits::table) << " |\n";
    }
  md << "\nThe suite's summary.md has the hypervolume tests, anytime curves and median "
        "attainment fronts; results/fronts/controllers/README.md says where the fronts cross.\n\n";
}

}  // namespace ismc::repro

namespace ismc::repro {

void all_fronts_section(std::ostream& md, const std::string& dir) {
  md << "## Four controllers, front against front\n\n";
  const std::string file = dir + "/summary.json";
  if (!fs::exists(file)) {
    md << "(No committed fronts of the four controllers in `" << dir << "`: `python3 "
       << "benchmarks/fronts/all_controllers.py --ismc ismc --out " << dir << "` makes them.)\n\n";
    return;
  }
  const auto j = nlohmann::json::parse(read_text_file(file));
  const auto& c = j["controllers"];
  md << "The task-space ISMC, the hybrid ISMC, simple SMC and PID, each designed by NSGA-II ("
     << j["budget"].get<int>() << " evaluations, " << j["seeds"].size()
     << " seeds) on the same two objectives, defined for every controller: the true tracking "
        "error (deviation, m s) and the total variation of the commanded leg forces (tv_tau, "
        "N), full 10 s task, each controller's six feedback gains free (`"
     << dir
     << "`, `benchmarks/fronts/all_controllers.py`). Hypervolume normalised by the box "
        "from (0, 0) to the fixed reference point ("
     << format_number(j["reference"][0].get<double>(), digits::table) << " m s, "
     << format_number(j["reference"][1].get<double>(), digits::table)
     << " N):\n\n| controller | median hypervolume | min | max | pooled front | points on the "
        "joint front | paper's gains dominated by its front |\n|---|---|---|---|---|---|---|\n";
  for (const auto& [name, v] : c.items())
    md << "| " << name << " | "
       << format_number(v["hypervolume_median"].get<double>(), digits::table) << " | "
       << format_number(v["hypervolume_min"].get<double>(), digits::table) << " | "
       << format_number(v["hypervolume_max"].get<double>(), digits::table) << " | "
       << format_number(v["pooled_hypervolume"].get<double>(), digits::table) << " | "
       << v["on_joint_front"].get<int>() << " of " << v["joint_front"].get<int>() << " | "
       << (v["paper_gains_dominated"].get<bool>() ? "yes" : "no") << " |\n";
  md << "\nPairwise (exact Mann-Whitney over the seeds' hypervolumes, Holm over the pairs):\n\n"
        "| first | second | Holm p | A12 |\n|---|---|---|---|\n";
  for (const auto& p : j["pairs"])
    md << "| " << p["first"].get<std::string>() << " | " << p["second"].get<std::string>() << " | "
       << format_number(p["holm_p"].get<double>(), 3) << " | "
       << format_number(p["a12"].get<double>(), 3) << " |\n";
  md << "\nWho holds the joint front of all four (the pooled points no other point dominates), "
        "by leg-force chattering:\n\n| controller | tv_tau (N) | deviation (m s) | points |\n"
        "|---|---|---|---|\n";
  for (const auto& r : j["joint"])
    md << "| " << r["controller"].get<std::string>() << " | "
       << format_number(r["tv_tau"][0].get<double>(), digits::table) << " to "
       << format_number(r["tv_tau"][1].get<double>(), digits::table) << " | "
       << format_number(r["deviation"][0].get<double>(), digits::table) << " to "
       << format_number(r["deviation"][1].get<double>(), digits::table) << " | "
       << r["points"].get<int>() << " |\n";
  if (j.contains("dominated_share")) {
    md << "\nThe share of each controller's pooled front (rows) that another's pooled front "
          "(columns) dominates:\n\n| dominated \\ by |";
    for (const auto& [name, v] : c.items()) md << " " << name << " |";
    md << "\n|---|";
    for (std::size_t i = 0; i < c.size(); ++i) md << "---|";
    md << "\n";
    for (const auto& [row, shares] : j["dominated_share"].items()) {
      md << "| " << row << " |";
      for (const auto& [col, v] : c.items())
        md << " " << (row == col ? std::string("-") : format_number(shares[col].get<double>(), 3))
           << " |";
      md << "\n";
    }
  }
  md << "\nHeld out: each pooled front re-evaluated on instances no designer saw; normalised "
        "hypervolume, and the joint front's share:\n\n| instance |";
  for (const auto& [name, v] : c.items()) md << " " << name << " |";
  md << " joint front held by |\n|---|";
  for (std::size_t i = 0; i <= c.size(); ++i) md << "---|";
  md << "\n";
  for (const auto& [inst, h] : j["held_out"].items()) {
    md << "| " << inst << " |";
    std::string holders;
    for (const auto& [name, v] : h["controllers"].items()) {
      md << " " << format_number(v["hypervolume"].get<double>(), digits::table) << " |";
      if (v["on_joint_front"].get<int>() > 0)
        holders += (holders.empty() ? "" : ", ") + name + " (" +
                   std::to_string(v["on_joint_front"].get<int>()) + " of " +
                   std::to_string(v["joint_front"].get<int>()) + ")";
    }
    md << " " << holders << " |\n";
  }
  md << "\n" << dir << "/README.md says what the fronts show; fronts.md has every table.\n\n";
}

}  // namespace ismc::repro
