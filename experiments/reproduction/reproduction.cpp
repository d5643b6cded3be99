#include "experiments/reproduction/reproduction.hpp"
#include "core/io/scenario.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "core/control/controller_registry.hpp"
#include "core/control/gains.hpp"
#include "core/design/batch.hpp"
#include "core/sim/run_controller.hpp"
#include "core/util/messages.hpp"

namespace ismc::repro {
namespace {

YAML::Node gains_node(const Point& x, const DesignSpace& space, const std::string& controller,
                      const Scenario& s) {
  YAML::Node params = s.controllers.at(controller).yaml();
  space.apply(x, params);
  return params;
}

YAML::Node paper_ismc_gains() {
  YAML::Node n(YAML::NodeType::Map);
  const Vec6 c = paper_C1(), k = paper_K();
  for (int i = 0; i < 6; ++i) {
    n["C1"].push_back(c[i]);
    n["K"].push_back(k[i]);
  }
  return n;
}

void say(const Options& o, const std::string& what) {
  if (o.progress) std::cerr << "reproduce: " << what << "\n";
}

// The GA designs of the other seeds: every dir/seed-K/result.json, in seed order.
std::vector<SeedDesign> read_seed_designs(const std::string& dir, const DesignSpace& space) {
  namespace fs = std::filesystem;
  std::vector<SeedDesign> out;
  if (dir.empty() || !fs::is_directory(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    const fs::path file = e.path() / "result.json";
    if (name.rfind("seed-", 0) != 0 || !fs::exists(file)) continue;
    std::ifstream in(file);
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(in);
    } catch (const std::exception& ex) {
      throw InputError(bad_value("option '--seed-designs'", "", dir,
                                 "a folder of design runs whose result.json files are JSON",
                                 file.string() + " is not JSON (" + ex.what() + ")"));
    }
    SeedDesign sd;
    sd.seed = std::stoull(name.substr(5));
    sd.fitness = j.value("fitness", 0.0);
    for (const auto& v : space.variables) {
      if (!j["best"].contains(v.name))
        throw InputError(bad_value("option '--seed-designs'", "", dir, "designs of the paper box",
                                   file.string() + " has no variable '" + v.name + "'"));
      sd.x.push_back(j["best"][v.name].get<double>());
    }
    out.push_back(sd);
  }
  std::sort(out.begin(), out.end(),
            [](const SeedDesign& a, const SeedDesign& b) { return a.seed < b.seed; });
  return out;
}

}  // namespace

const ControllerRun& find_run(const Reproduction& r, const std::string& label) {
  for (const auto& c : r.runs)
    if (c.label == label) return c;
  throw RuntimeFailure("no run labelled " + label);
}

Reproduction run(const Options& o) {
  const auto t0 = std::chrono::steady_clock::now();
  Reproduction r;
  r.options = o;
  const std::string file = !o.scenario.empty() ? o.scenario
                           : o.quick           ? "experiments/scenarios/quick.yaml"
                                               : "experiments/scenarios/paper.yaml";
  std::vector<std::string> sets;
  if (o.quick) {
    // the same pipeline with tiny budgets
    sets = {"design.ga.population=6", "design.ga.generations=2"};
  }
  r.scenario = load_scenario(file, sets);
  const Scenario& s = r.scenario;

  // 1. the paper's GA design of the task-space surface (paper box, 20 x 20 = 420 evaluations)
  say(o, "GA design of the task-space ISMC surface");
  DesignRequest req;
  req.designer = "ga";
  req.budget = {o.quick ? 18 : 420, 0};
  req.seed = o.seed;
  req.threads = o.threads;
  req.progress = o.progress;
  req.progress_label = "reproduce: GA design";
  req.diagnose_bounds = true;  // does each bound the GA's design sits on bind?
  Scenario ds = s;
  ds.plant.engine = o.plant;
  PlantEngineRegistry::instance().require(o.plant, "option '--plant'");
  ds.design.controller = "task-ismc";
  ds.design.space_name = "paper";
  ds.design.variables.clear();
  r.design = run_design(ds, req);
  // the other reading of "mutation rate 0.01": MATLAB's default for bounded problems
  say(o, "GA design with adaptive-feasible mutation");
  {
    Scenario da = ds;
    std::vector<std::string> adaptive = sets;  // the scenario's design section, and the mutation
    adaptive.push_back("design.ga.mutation=adaptive_feasible");
    da.design = load_scenario(file, adaptive).design;
    da.design.controller = ds.design.controller;
    da.design.space_name = ds.design.space_name;
    da.design.variables = ds.design.variables;
    DesignRequest ra = req;
    ra.progress = false;
    r.design_adaptive = run_design(da, ra);
  }
  const DesignSpace space = paper_box("task-ismc");

  // 2. the comparison runs, in parallel
  say(o, "closed-loop comparison runs");
  // each run's controller parameters, parsed by its schema (a mapping {} is its defaults)
  const auto parsed = [&](const std::string& controller, const YAML::Node& params) {
    ControllerSet set;
    set.parse(controller, params, s.source);
    return set.share(controller);
  };
  const YAML::Node defaults(YAML::NodeType::Map);
  r.runs = {
      {"pid", "pid", parsed("pid", defaults), {}},
      {"ctc", "ctc", parsed("ctc", defaults), {}},
      {"smc", "smc", parsed("smc", defaults), {}},
      {"task-ismc (paper gains)", "task-ismc", parsed("task-ismc", paper_ismc_gains()), {}},
      {"task-ismc (GA gains)",
       "task-ismc",
       parsed("task-ismc", gains_node(r.design.result.best_x, space, "task-ismc", s)),
       {}},
      // what the best designers reach under the paper's fitness (section 5 below)
      {"task-ismc (box vertex)",
       "task-ismc",
       parsed("task-ismc", gains_node(paper_box_vertex(), space, "task-ismc", s)),
       {}},
      {"hybrid-ismc (paper gains)", "hybrid-ismc", parsed("hybrid-ismc", paper_ismc_gains()), {}}};
  Scenario logged = s;
  const long samples = std::lround(s.trajectory.duration / s.simulation.control_period());
  logged.simulation.log_every = static_cast<int>(std::max<long>(1, samples / 2000));
  std::vector<Scenario> per_run(r.runs.size(), logged);
  for (std::size_t i = 0; i < r.runs.size(); ++i)
    per_run[i].controllers.set(r.runs[i].controller, r.runs[i].params);
  parallel_for(static_cast<int>(r.runs.size()), o.threads, [&](int i) {
    ControllerRun& c = r.runs[i];
    const Scenario& sc = per_run[i];
    const ClosedLoop loop(sc);
    RunOptions opt;
    opt.log = true;
    c.result = run_controller(loop, c.controller, opt);
  });

  // 2a. the same GA at other seeds (a suite's runs): their designs, simulated as the GA's own
  if (!o.quick) {
    r.ga_seeds = read_seed_designs(o.seed_designs, space);
    if (!r.ga_seeds.empty())
      say(o, std::to_string(r.ga_seeds.size()) + " GA designs of other seeds");
    std::vector<Scenario> per_seed(r.ga_seeds.size(), s);
    for (std::size_t i = 0; i < r.ga_seeds.size(); ++i)
      per_seed[i].controllers.parse("task-ismc", gains_node(r.ga_seeds[i].x, space, "task-ismc", s),
                                    s.source);
    parallel_for(static_cast<int>(r.ga_seeds.size()), o.threads, [&](int i) {
      const ClosedLoop loop(per_seed[i]);
      r.ga_seeds[i].metrics = run_controller(loop, "task-ismc", {}).metrics;
    });
  }

  // 2b. the same runs on the MuJoCo plant, a multibody model built independently of the
  // closed-form one (the paper's results come from a multibody simulator)
  if (PlantEngineRegistry::instance().built("mujoco") && s.plant.engine != "mujoco") {
    say(o, "the comparison on the MuJoCo plant");
    r.mujoco_runs = r.runs;
    for (auto& sc : per_run) sc.plant.engine = "mujoco";
    parallel_for(static_cast<int>(r.mujoco_runs.size()), o.threads, [&](int i) {
      ControllerRun& c = r.mujoco_runs[i];
      const ClosedLoop loop(per_run[i]);
      c.result = run_controller(loop, c.controller, {});  // ClosedLoop::run: MuJoCo
    });
  }

  // 3. what the paper leaves open: u_m. A GA design per choice (full run: on a 2 s horizon)
  say(o, "fitness-definition study (u_m)");
  Scenario st = ds;
  if (!o.quick) st.trajectory.duration = std::min(2.0, s.trajectory.duration);
  r.study_note = o.quick ? "quick run: GA with population 6, 2 generations"
                         : "GA with the paper's settings (420 evaluations) on the first " +
                               std::to_string(st.trajectory.duration).substr(0, 3) +
                               " s of the trajectory";
  for (const char* um : {"unmatched", "chattering", "effort", "deviation"}) {
    Scenario su = st;
    su.fitness.factors = {"c_s", um};
    DesignRequest rq = req;
    rq.progress_label = std::string("reproduce: u_m study, factors c_s and ") + um;
    const DesignOutcome d = run_design(su, rq);
    r.study.push_back({um, d.result.best_x, d.result.best.fitness, d.result.best.terms});
  }

  // 4. 1-D fitness slices through the GA design for every variable
  say(o, "landscape slices through the design");
  const FitnessEvaluator f(ds, space);
  const BatchEvaluator batch(f, o.threads);
  const int n = o.quick ? 3 : 9;
  for (int v = 0; v < space.dimension(); ++v) {
    Slice sl;
    sl.variable = space.variables[v].name;
    std::vector<Point> pts;
    for (int k = 0; k < n; ++k) {
      Point x = r.design.result.best_x;
      x[v] = space.variables[v].lower +
             (space.variables[v].upper - space.variables[v].lower) * k / (n - 1);
      sl.values.push_back(x[v]);
      pts.push_back(x);
    }
    for (const auto& e : batch.evaluate_batch(pts)) {
      sl.fitness.push_back(e.fitness);
      sl.factors.push_back(factor_terms(f, e));
    }
    r.slices.push_back(sl);
    say(o, "slice " + std::to_string(v + 1) + "/" + std::to_string(space.dimension()) + " (" +
               sl.variable + ") done");
  }
  r.slice_factors = f.config().factors;
  say(o, "the map over the common C1 and K scales");
  r.design_space = space;
  r.map = scale_map(f, r.design.result.best_x, "C1", "K", o.quick ? 3 : 7, o.threads);
  r.fits = term_fits(r.design.history, space, f.config().factors);

  // 5. where the optimum lies: the box's vertex, probed inward along every variable
  say(o, "the paper box's vertex");
  r.vertex = vertex_check(ds, o.threads);

  // 6. the boundary layer at the paper's gains: phi = 1 (the paper's), 0.1, 0.01, 0.001, sign law
  say(o, "boundary-layer (phi) study");
  r.phi = phi_study(s, {1.0, 0.1, 0.01, 0.001, 0.0}, o.threads);

  // 7. control-step timings and the eq. 21 bound
  say(o, "control-step timings, eq. 21 bound");
  r.timing = time_control_steps(s, o.quick ? 200 : 5000);
  r.eq21 = eq21_bound(s, o.quick ? 200 : 10000);

  // 8. beyond the paper: the true unmatched perturbation, the gains on lagging actuators
  say(o, "unmatched_true and lagging actuators");
  r.beyond = beyond_the_paper(s, o.threads);
  r.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace ismc::repro
