// See pagmo_bridge.hpp: compiled with libpagmo's instruction set; only pagmo and the standard
// library here.
#include "designers/pagmo/pagmo_module.hpp"

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/bee_colony.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/de.hpp>
#include <pagmo/algorithms/de1220.hpp>
#include <pagmo/algorithms/pso.hpp>
#include <pagmo/algorithms/pso_gen.hpp>
#include <pagmo/algorithms/sade.hpp>
#include <pagmo/algorithms/sga.hpp>
#include <pagmo/algorithms/xnes.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <stdexcept>
#include <utility>

namespace ismc::pagmo_bridge {
namespace {

// The user-defined problem: the box, and every fitness request sent to the oracle.
struct OracleProblem {
  Oracle* oracle = nullptr;
  std::vector<double> lo, hi;
  pagmo::vector_double fitness(const pagmo::vector_double& x) const { return {oracle->value(x)}; }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const { return {lo, hi}; }
  std::string get_name() const { return "ismc design objective (-ln f)"; }
};

// The user-defined batch fitness evaluator: the whole batch goes to the oracle in order, which
// collects it into one ctx.evaluate batch (pagmo.cpp).
struct OracleBfe {
  pagmo::vector_double operator()(const pagmo::problem& p, const pagmo::vector_double& dvs) const {
    const auto* udp = p.extract<OracleProblem>();
    const std::size_t n = p.get_nx();
    pagmo::vector_double out;
    out.reserve(dvs.size() / n);
    for (std::size_t k = 0; k < dvs.size(); k += n)
      out.push_back(udp->oracle->value(pagmo::vector_double(
          dvs.begin() + static_cast<long>(k), dvs.begin() + static_cast<long>(k + n))));
    return out;
  }
  std::string get_name() const { return "ismc batch evaluator"; }
};

pagmo::algorithm make_algorithm(const Settings& s) {
  const unsigned g = s.generations;
  if (s.algorithm == "sga")
    return pagmo::algorithm{pagmo::sga(g, s.sga_cr, s.sga_eta_c, s.sga_m, s.sga_param_m,
                                       s.sga_param_s, s.sga_crossover, s.sga_mutation,
                                       s.sga_selection, s.seed)};
  if (s.algorithm == "de")
    return pagmo::algorithm{pagmo::de(g, s.de_F, s.de_CR, s.de_variant, s.ftol, s.xtol, s.seed)};
  if (s.algorithm == "sade")
    return pagmo::algorithm{
        pagmo::sade(g, s.sade_variant, s.sade_variant_adptv, s.ftol, s.xtol, false, s.seed)};
  if (s.algorithm == "de1220")
    return pagmo::algorithm{pagmo::de1220(g, pagmo::de1220_statics<void>::allowed_variants,
                                          s.sade_variant_adptv, s.ftol, s.xtol, false, s.seed)};
  if (s.algorithm == "cmaes")
    return pagmo::algorithm{
        pagmo::cmaes(g, -1, -1, -1, -1, s.cmaes_sigma0, s.ftol, s.xtol, false, true, s.seed)};
  if (s.algorithm == "xnes")
    return pagmo::algorithm{
        pagmo::xnes(g, -1, -1, -1, s.xnes_sigma0, s.ftol, s.xtol, false, true, s.seed)};
  if (s.algorithm == "pso")
    return pagmo::algorithm{pagmo::pso(g, s.pso_omega, s.pso_eta1, s.pso_eta2, s.pso_max_vel,
                                       s.pso_variant, s.pso_neighb_type, s.pso_neighb_param, false,
                                       s.seed)};
  if (s.algorithm == "pso_gen") {
    pagmo::pso_gen a(g, s.pso_omega, s.pso_eta1, s.pso_eta2, s.pso_max_vel, s.pso_variant,
                     s.pso_neighb_type, s.pso_neighb_param, false, s.seed);
    a.set_bfe(pagmo::bfe{OracleBfe{}});  // the swarm of each generation as one batch
    return pagmo::algorithm{std::move(a)};
  }
  if (s.algorithm == "bee_colony")
    return pagmo::algorithm{pagmo::bee_colony(g, s.bee_limit, s.seed)};
  throw std::invalid_argument("unknown pagmo algorithm '" + s.algorithm + "'");
}

}  // namespace

PassResult module_run_pass(const Settings& settings, unsigned population, unsigned population_seed,
                           const std::vector<double>& lo, const std::vector<double>& hi,
                           Oracle& oracle) {
  PassResult r;
  pagmo::algorithm algo = make_algorithm(settings);  // same seed every pass: same run
  try {
    pagmo::problem prob{OracleProblem{&oracle, lo, hi}};
    pagmo::population pop{prob, pagmo::bfe{OracleBfe{}}, population, population_seed};
    pop = algo.evolve(pop);
    r.finished = true;
    r.champion_x = pop.champion_x();
    r.champion_f = pop.champion_f().at(0);
  } catch (const Abandon&) {
    r.finished = false;
  }
  return r;
}

}  // namespace ismc::pagmo_bridge
