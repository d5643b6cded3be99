#pragma once
// The one fitness evaluator shared by every designer (docs/fitness.md, paper eq. 11-12):
//   f = prod_j exp(-(term_j / w_j)^2), maximised; default factors c_s and unmatched.
// One evaluation = one closed-loop run per listed perturbation, terms aggregated by mean or worst
// case. Weights default to the term values at the scenario's own controller gains (the paper's),
// so the paper's design scores exp(-#factors). Failures score 0 with a reason; never throw.
// Immutable after construction and safe to call from many threads.
#include <memory>
#include <string>
#include <vector>

#include "core/control/parameter_binding.hpp"
#include "core/design/design_space.hpp"
#include "core/design/evaluation.hpp"
#include "core/design/fitness_config.hpp"
#include "core/design/scenario.hpp"
#include "core/sim/lockstep.hpp"
#include "core/sim/simulation.hpp"

namespace ismc {

// The numerical version of the closed loop that scores designs. A change that alters any
// evaluation's bits (a new kernel, another transcendental, another order of operations) bumps it
// and re-baselines the committed results. Run fingerprints carry it, so a resume over runs of
// another version is refused, naming both (docs/outputs.md#fingerprints).
//   1: ClosedLoop::run and the lock-step kernel, bit-identical, with the C library's sin, cos, tanh
//   2: the kernel everywhere it serves a loop, summing in its own order, with its own sin, cos
//      and tanh (core/sim/lane_math.hpp); ClosedLoop::run elsewhere
//   3: measurement.exact on the kernel too (it was on ClosedLoop::run); every other evaluation
//      has version 2's bits, and no committed result uses the exact measurement
//   4: the kernel with fused multiply-adds written out (mul_add, each rounded once) and repeated
//      divisions as multiplications by one reciprocal; it runs on AVX2 and AVX-512 only with FMA
constexpr int kEvaluatorVersion = 4;

class FitnessEvaluator {
 public:
  // `simd`: the widest instruction set the lock-step evaluator may use (SimdSet::none: the scalar
  // path only, e.g. to measure one against the other).
  FitnessEvaluator(const Scenario& s, DesignSpace space, SimdSet simd = simd_set());

  Evaluation evaluate(const Point& x) const;
  // Many candidates on `threads` OpenMP threads, in input order: on the lock-step evaluator
  // when it serves this problem (a group of candidates per SIMD pack), else one by one. Either
  // way each evaluation is evaluate(x)'s (tests/sim/test_lockstep.cpp), apart from wall times.
  std::vector<Evaluation> evaluate_batch(const std::vector<Point>& xs, int threads) const;
  // Which evaluator evaluate_batch uses: "lock-step (avx512, 8 lanes)" or "scalar (why)".
  std::string evaluator() const;
  // How many candidates evaluate_batch runs together: the lock-step evaluator's lanes, else 1.
  // A batch split between workers (MPI ranks) in whole packs wastes no lanes.
  int pack_width() const { return lockstep_.empty() ? 1 : lanes_of(simd_); }
  // The scenario's own gains (no design variable applied): the weights' reference point.
  Evaluation evaluate_reference() const;

  const DesignSpace& space() const { return space_; }
  const FitnessConfig& config() const { return config_; }
  const std::vector<double>& weights() const { return weights_; }
  const Scenario& scenario() const { return scenario_; }
  // Terms of the reference evaluation (what the weights were normalised at).
  const std::vector<double>& reference_terms() const { return reference_terms_; }

 private:
  // One closed-loop run per perturbation with the design variables at `x` (empty: the
  // scenario's own gains).
  Evaluation run(const Point& x) const;
  // Why `x` is not simulated at all (wrong dimension, non-finite, out of bounds); empty if it is.
  std::string refusal(const Point& x) const;
  // One evaluation from its runs on each perturbation's loop (in order; a failed run ends it).
  Evaluation combine(const std::vector<const SimulationResult*>& runs) const;
  void score(Evaluation& e) const;

  Scenario scenario_;
  DesignSpace space_;
  FitnessConfig config_;
  std::vector<std::unique_ptr<ClosedLoop>> loops_;  // one per perturbation
  // the same loops on the lock-step evaluator (empty when it does not serve this problem)
  std::vector<std::unique_ptr<LockstepLoop>> lockstep_;
  RunOptions run_options_;  // how each closed-loop run is asked for (true perturbation or not)
  SimdSet simd_ = SimdSet::none;
  std::string scalar_why_;
  // the controller's parsed parameters, with each design variable bound to one of its doubles
  std::shared_ptr<const ControllerPrototype> prototype_;
  std::vector<int> bound_;  // slot of variable i
  std::vector<int> factor_index_;
  std::vector<double> weights_;
  std::vector<double> reference_terms_;
};

}  // namespace ismc
