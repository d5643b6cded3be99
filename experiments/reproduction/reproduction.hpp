#pragma once
// `ismc reproduce`: the paper's experiments end to end (docs/reproduction.md) — the GA design, the
// comparison of PID, simple SMC, task-space ISMC and hybrid ISMC (and CTC), the figures of
// Fig. 4-11 and 15-20, the claims with verdicts, the deviations, and what the paper leaves open
// (the choice of u_m, the landscape around the design). `quick` runs the same pipeline on the
// short scenario with tiny budgets, for tests.
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/design/design_run.hpp"
#include "core/design/landscape.hpp"
#include "core/sim/simulation.hpp"
#include "experiments/reproduction/analysis.hpp"
#include "experiments/reproduction/beyond.hpp"

namespace ismc::repro {

struct Options {
  bool quick = false;
  std::string out = "results/paper";
  std::string scenario;  // default: experiments/scenarios/{paper,quick}.yaml
  int threads = 2;
  std::uint64_t seed = 1;
  bool plots = true;
  bool progress = true;
  std::string plant = "closed-form";  // plant.engine of the GA design, the u_m study and slices
  // The same GA at other seeds (a suite's run folders seed-K/ with result.json, as the default
  // suite's): each design is simulated and every claim judged again, so the report says in how
  // many seeds each verdict holds. Empty, or a missing folder: not done (the report says so).
  std::string seed_designs = "results/suites/default/runs/paper/ga";
  // the committed suites the report's sections beyond the paper read (missing: it says so)
  std::string controllers_suite = "results/suites/controllers";
  std::string fronts_suite = "results/suites/fronts";
  std::string all_fronts = "results/fronts/all-controllers";
};

// One GA design of another seed, simulated like the comparison's "task-ismc (GA gains)" run.
struct SeedDesign {
  std::uint64_t seed = 0;
  Point x;
  double fitness = 0;
  Metrics metrics;
};

// One controller run of the comparison.
struct ControllerRun {
  std::string label;                                  // row name in the tables
  std::string controller;                             // registry name
  std::shared_ptr<const ControllerPrototype> params;  // its parsed parameters
  SimulationResult result;
};

struct StudyRow {
  std::string u_m;
  Point best;
  double fitness = 0;
  std::vector<double> terms;
};

struct Slice {
  std::string variable;
  std::vector<double> values, fitness;
  std::vector<std::vector<double>> factors;  // per value: each fitness factor's term
};

struct Reproduction {
  Options options;
  Scenario scenario;
  DesignOutcome design;           // the GA, uniform mutation at rate 0.01 (the default reading)
  DesignOutcome design_adaptive;  // the same GA with MATLAB's adaptive-feasible mutation
  std::vector<ControllerRun> runs;
  // The same comparison runs on the MuJoCo plant (empty when this build has no MuJoCo plant, or
  // when the comparison already ran on it).
  std::vector<ControllerRun> mujoco_runs;
  std::vector<StudyRow> study;
  std::string study_note;
  std::vector<Slice> slices;
  std::vector<std::string> slice_factors;  // names of the factors in Slice::factors
  DesignSpace design_space;                // of the GA design (the paper box)
  ScaleMap map;                            // the common C1 scale x the common K scale
  std::vector<TermFit> fits;               // each factor over the GA's logged evaluations
  VertexCheck vertex;                      // the paper box's vertex C1 = lower, K = upper
  std::vector<PhiRow> phi;                 // the boundary-layer study at the paper's gains
  StepTiming timing;                       // control-step timings
  Eq21Bound eq21;                          // the lumped perturbation against the K bound
  std::vector<SeedDesign> ga_seeds;        // Options::seed_designs, in seed order
  Beyond beyond;                           // unmatched_true, lagging actuators
  double wall_time = 0;
};

Reproduction run(const Options& o);
// REPORT.md and its CSV files into o.out (figures by the plotting script).
void write_outputs(const Reproduction& r);

// Claims of the paper's abstract and conclusion, each with a verdict and its numbers.
struct Claim {
  std::string text, source, verdict, evidence;
};
// With `seed`, the claims that depend on the GA design (1, 6, 8) use that seed's design instead
// of the reproduction's own.
std::vector<Claim> assess_claims(const Reproduction& r, const SeedDesign* seed);
// For each claim, in how many of r.ga_seeds its verdict is the one assess_claims(r) gives.
std::vector<int> verdict_holds_over_seeds(const Reproduction& r);
std::vector<Claim> assess_claims(const Reproduction& r);
const ControllerRun& find_run(const Reproduction& r, const std::string& label);

}  // namespace ismc::repro
