// `analytic`: the Castanos-Fridman design (IEEE TAC 2006) instead of a search. With C2 = I the
// projection P_C that keeps the unmatched part is smallest at C1 = 0, and the switching gain only
// has to dominate the matched perturbation (paper eq. 21): K_i = margin x max_t |d_i(t)| along
// the desired trajectory, with d the perturbation of the plant against the nominal model
//   task space:  d = Q_plant - Q_nominal + J_X^T f_f(q_dot_d)          (wrench, N / N m)
//   joint space: d = J_X^-T (Q_plant - Q_nominal) + f_f(q_dot_d)       (leg force, N)
// worst over the fitness's perturbations. If the box excludes this point, its projection onto
// the box is evaluated and the message says so. One evaluation.
#include <cmath>
#include <sstream>
#include <utility>

#include "core/design/designer_registry.hpp"
#include "core/design/fitness.hpp"

namespace ismc {
namespace {

struct AnalyticOptions {
  double margin = 1.5;
  double sample_step = 1e-3;  // s, along the desired trajectory
};
template <class V>
void visit(V& v, AnalyticOptions& o) {
  v.field("margin", o.margin, at_least(1.0));
  v.field("sample_step", o.sample_step, positive());
}

Vec6 switching_gain_bound(const FitnessEvaluator& f, double dt) {
  const Scenario& s = f.scenario();
  const bool joint = f.space().controller == "hybrid-ismc";
  const StewartModel nominal(s.model);
  const PaperTrajectory traj(s.trajectory);
  std::vector<Perturbation> perts = f.config().perturbations;
  if (perts.empty()) perts.push_back(s.perturbation);
  Vec6 bound = Vec6::Zero();
  PoseKinematics k;
  for (const auto& p : perts) {
    const StewartModel plant(s.perturbed_plant ? perturbed(s.model, p) : s.model);
    for (double t = 0; t <= s.trajectory.duration; t += dt) {
      const TrajectoryPoint r = traj.at(t);
      nominal.kinematics(r.X, k);
      const Vec6 dQ =
          plant.generalized_force(k, r.Xd, r.Xdd) - nominal.generalized_force(k, r.Xd, r.Xdd);
      const Vec6 ff = plant.friction(k.JX * r.Xd);
      const Vec6 d = joint ? Vec6(k.JX.transpose().partialPivLu().solve(dQ) + ff)
                           : Vec6(dQ + k.JX.transpose() * ff);
      bound = bound.cwiseMax(d.cwiseAbs());
    }
  }
  return bound;
}

class AnalyticDesign : public Designer {
 public:
  explicit AnalyticDesign(const AnalyticOptions& o) : o_(o) {}
  bool uses_seed() const override { return false; }  // deterministic from its start point

 private:
  std::string explain_unsupported(const Objective& objective) const override {
    if (objective.fitness_evaluator()) return "";
    return "designer 'analytic' needs the closed-loop fitness (its model and perturbation "
           "bounds); this problem has none (a test function, or the scalarised objective of "
           "scalarised:DESIGNER); allowed: a scenario's design problem";
  }

  DesignReport run(DesignContext& ctx) override {
    const FitnessEvaluator* f = ctx.objective().fitness_evaluator();  // explain_unsupported: set
    const Vec6 K = o_.margin * switching_gain_bound(*f, o_.sample_step);
    Point x(ctx.dimension());
    std::ostringstream note;
    note.precision(6);
    for (int i = 0; i < ctx.dimension(); ++i) {
      const DesignVariable& v = f->space().variables[i];
      if (v.parameter == "C1")
        x[i] = 0.0;
      else if (v.parameter == "K" && v.index >= 0 && v.index < 6)
        x[i] = K[v.index];
      else
        x[i] = 0.5 * (ctx.lower()[i] + ctx.upper()[i]);
      note << (i ? ", " : "") << v.name << " = " << x[i];
    }
    const Point proj = f->space().clip(x);
    DesignReport r;
    r.details["castanos_fridman_point"] = x;
    r.details["margin"] = o_.margin;
    try {
      ctx.evaluate_one(proj, 0);
    } catch (const BudgetExhausted& b) {  // wall time or a stop before the one evaluation
      DesignReport stopped = b.report();
      stopped.details = std::move(r.details);
      return stopped;
    }
    ctx.end_iteration(0);
    r.message = "Castanos-Fridman point " + note.str() +
                (proj == x ? "" : "; it lies outside the box, so its projection was evaluated");
    return r;
  }
  AnalyticOptions o_;
};

const DesignerRegistration registration{designer_entry<AnalyticDesign, AnalyticOptions>(
    "analytic", "Castanos-Fridman: C1 = 0, K from the eq. 21 bound along the trajectory")};

}  // namespace
}  // namespace ismc
