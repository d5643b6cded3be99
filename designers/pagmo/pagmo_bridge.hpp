#pragma once
// The only door to pagmo2. pagmo's algorithms hold Eigen objects (cmaes, xnes) that are allocated
// inside libpagmo, which Debian builds for the baseline x86-64 instruction set (16-byte Eigen
// alignment), while the project builds with -march=native (wider alignment, another allocator
// path): copying or destroying such an object in a translation unit with the other setting would
// free memory the wrong way. So pagmo is used only from pagmo_bridge.cpp, compiled with
// -march=x86-64 like libpagmo and with EIGEN_MALLOC_ALREADY_ALIGNED=1 (which Eigen would turn off
// under AddressSanitizer), and this header exposes nothing but standard types (no pagmo, no
// Eigen, no project headers).
#include <string>
#include <vector>

namespace ismc::pagmo_bridge {

// The parameters of one algorithm; defaults are pagmo's, except force_bounds (true: CMA-ES and
// xNES clip their samples to the box, so no point outside the bounds is ever asked for).
struct Settings {
  std::string algorithm;  // one of algorithm_names()
  unsigned generations = 1;
  unsigned seed = 0;                // the algorithm's seed
  double ftol = 1e-6, xtol = 1e-6;  // de, sade, de1220, cmaes, xnes stopping tolerances
  // sga
  double sga_cr = 0.9, sga_eta_c = 1.0, sga_m = 0.02, sga_param_m = 1.0;
  unsigned sga_param_s = 2;
  std::string sga_crossover = "exponential", sga_mutation = "polynomial",
              sga_selection = "tournament";
  // de
  double de_F = 0.8, de_CR = 0.9;
  unsigned de_variant = 2;
  // sade, de1220
  unsigned sade_variant = 2, sade_variant_adptv = 1;
  // cmaes, xnes: initial step as a fraction of the box width (pagmo: 0.5 for both; see pagmo.cpp)
  double cmaes_sigma0 = 0.5, xnes_sigma0 = 0.1;
  // pso, pso_gen
  double pso_omega = 0.7298, pso_eta1 = 2.05, pso_eta2 = 2.05, pso_max_vel = 0.5;
  unsigned pso_variant = 5, pso_neighb_type = 2, pso_neighb_param = 4;
  // bee_colony
  unsigned bee_limit = 20;
};

std::vector<std::string> algorithm_names();
// Whether the points of one generation depend only on the state at its start (all but pso and
// bee_colony, which update their state after every point).
bool generational(const std::string& algorithm);
// Fitness requests per generation, for planning the generations of a budget.
unsigned evaluations_per_generation(const std::string& algorithm, unsigned population);

// Receives every fitness request pagmo makes, in order (population initialisation, through the
// batch fitness evaluator, then the algorithm's own requests).
class Oracle {
 public:
  virtual ~Oracle() = default;
  // The value to minimise at x. May throw Abandon to end the current pass early.
  virtual double value(const std::vector<double>& x) = 0;
};
// Thrown by an Oracle to abandon a pass; run_pass catches it (it never leaves the bridge).
struct Abandon {};

struct PassResult {
  bool finished = false;  // the algorithm ran to its end (no Abandon)
  std::vector<double> champion_x;
  double champion_f = 0;
};

// One deterministic run of the algorithm from scratch: a population of `population` points drawn
// uniformly in [lo, hi] with `population_seed` (evaluated through a pagmo::bfe), then evolve() for
// settings.generations generations. Invalid settings are reported as std::invalid_argument with
// pagmo's message.
PassResult run_pass(const Settings& settings, unsigned population, unsigned population_seed,
                    const std::vector<double>& lo, const std::vector<double>& hi, Oracle& oracle);

}  // namespace ismc::pagmo_bridge
