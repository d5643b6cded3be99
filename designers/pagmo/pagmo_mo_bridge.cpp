// See pagmo_mo_bridge.hpp: compiled with libpagmo's instruction set; only pagmo and the
// standard library here.
#include "designers/pagmo/pagmo_module.hpp"

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/maco.hpp>
#include <pagmo/algorithms/moead.hpp>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/algorithms/nspso.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <stdexcept>
#include <utility>

namespace ismc::pagmo_bridge {
namespace {

struct VectorProblem {
  VectorOracle* oracle = nullptr;
  std::vector<double> lo, hi;
  unsigned nobj = 2;
  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    return oracle->values({x}).at(0);
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const { return {lo, hi}; }
  pagmo::vector_double::size_type get_nobj() const { return nobj; }
  std::string get_name() const { return "ismc multi-objective design problem"; }
};

// The whole batch to the oracle at once: one ctx.evaluate batch (pagmo_mo_designer.cpp).
struct VectorBfe {
  pagmo::vector_double operator()(const pagmo::problem& p, const pagmo::vector_double& dvs) const {
    const auto* udp = p.extract<VectorProblem>();
    const std::size_t n = p.get_nx();
    std::vector<std::vector<double>> xs;
    for (std::size_t k = 0; k < dvs.size(); k += n)
      xs.emplace_back(dvs.begin() + static_cast<long>(k), dvs.begin() + static_cast<long>(k + n));
    pagmo::vector_double out;
    for (const auto& f : udp->oracle->values(xs)) out.insert(out.end(), f.begin(), f.end());
    return out;
  }
  std::string get_name() const { return "ismc batch evaluator"; }
};

pagmo::algorithm make_algorithm(const MoSettings& s) {
  const unsigned g = s.generations;
  if (s.algorithm == "nsga2") {
    pagmo::nsga2 a(g, s.nsga2_cr, s.nsga2_eta_c, s.nsga2_m, s.nsga2_eta_m, s.seed);
    a.set_bfe(pagmo::bfe{VectorBfe{}});
    return pagmo::algorithm{std::move(a)};
  }
  if (s.algorithm == "moead")
    return pagmo::algorithm{pagmo::moead(g, s.moead_weight_generation, s.moead_decomposition,
                                         s.moead_neighbours, s.moead_CR, s.moead_F, s.moead_eta_m,
                                         s.moead_realb, s.moead_limit, s.moead_preserve_diversity,
                                         s.seed)};
  if (s.algorithm == "nspso") {
    pagmo::nspso a(g, s.nspso_omega, s.nspso_c1, s.nspso_c2, s.nspso_chi, s.nspso_v_coeff,
                   s.nspso_leader_selection_range, s.nspso_diversity_mechanism, false, s.seed);
    a.set_bfe(pagmo::bfe{VectorBfe{}});
    return pagmo::algorithm{std::move(a)};
  }
  if (s.algorithm == "maco") {
    pagmo::maco a(g, s.maco_ker, s.maco_q, s.maco_threshold, s.maco_n_gen_mark, s.maco_evalstop,
                  s.maco_focus, false, s.seed);
    a.set_bfe(pagmo::bfe{VectorBfe{}});
    return pagmo::algorithm{std::move(a)};
  }
  throw std::invalid_argument("unknown pagmo multi-objective algorithm '" + s.algorithm + "'");
}

}  // namespace

bool module_run_mo_pass(const MoSettings& settings, unsigned population, unsigned population_seed,
                        const std::vector<double>& lo, const std::vector<double>& hi,
                        unsigned objectives, VectorOracle& oracle) {
  pagmo::algorithm algo = make_algorithm(settings);
  try {
    pagmo::problem prob{VectorProblem{&oracle, lo, hi, objectives}};
    pagmo::population pop{prob, pagmo::bfe{VectorBfe{}}, population, population_seed};
    pop = algo.evolve(pop);
    return true;
  } catch (const Abandon&) {
    return false;
  }
}

}  // namespace ismc::pagmo_bridge
