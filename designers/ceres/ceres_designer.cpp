// `ceres`: bounded trust-region least squares on the residuals term/w (Evaluation::residuals,
// Objective::residual_count() of them; -ln f = sum of their squares), with the box as parameter
// bounds, Levenberg-Marquardt (default) or dogleg (docs/designers.md). The Jacobian is a finite
// difference (designers/common/finite_differences.hpp: central by default, one-sided at an active
// bound, step relative to each range) evaluated as ONE batch through ctx.evaluate, so it runs in
// parallel on the batch evaluator and counts against the budget; Ceres itself runs single-threaded
// (num_threads = 1). Every point evaluated is cached, so the residuals Ceres asks for at a step and
// the Jacobian it then asks for at the same point share one evaluation, and the last Jacobian is
// kept (Ceres asks for it twice at each new point). The projected line search Ceres runs on a
// bounded problem interpolates with values only, so its trial steps cost one evaluation each. A
// penalised point gets large finite residuals (designers::bounded_residuals). When the budget or
// the wall time runs out, ctx.evaluate throws BudgetExhausted: the cost function catches it and
// returns false, and an iteration callback aborts the solve, so Ceres stops cleanly; termination is
// then "budget" (or "wall_time"). The solver's BriefReport() is kept in details.ceres_report.
// Ceres itself is in a module loaded on the first solve (ceres_bridge.hpp).
#include <algorithm>
#include <cmath>
#include <exception>
#include <map>

#include "core/design/designer_registry.hpp"
#include "designers/ceres/ceres_bridge.hpp"
#include "designers/common/budget_stop.hpp"
#include "designers/common/finite_differences.hpp"
#include "designers/common/objective_values.hpp"
#include "designers/common/start_options.hpp"

namespace ismc {
namespace {

struct CeresOptions {
  designers::StartOptions start;  // start, random_start (designers/common/start_options.hpp)
  std::string trust_region = "levenberg_marquardt";  // levenberg_marquardt | dogleg
  std::string dogleg_type = "traditional";           // traditional | subspace
  std::string fd_scheme = "central";                 // central | forward
  double fd_step = 1e-3;  // relative to each variable's range (h_i = fd_step (hi - lo))
  int max_iterations = 1000;
  double function_tolerance = 1e-6;  // Ceres' defaults
  double gradient_tolerance = 1e-10;
  double parameter_tolerance = 1e-8;
  double initial_trust_region_radius = 1e4;
  std::string file, path;
};
template <class V>
void visit(V& v, CeresOptions& o) {
  designers::visit_start(v, o.start);
  v.field("trust_region", o.trust_region, {"levenberg_marquardt", "dogleg"});
  v.field("dogleg_type", o.dogleg_type, {"traditional", "subspace"});
  v.field("fd_scheme", o.fd_scheme, {"central", "forward"});
  v.field("fd_step", o.fd_step, Range{0.0, 0.25, true, false});
  v.field("max_iterations", o.max_iterations, closed(0, 1e9));
  v.field("function_tolerance", o.function_tolerance, nonnegative());
  v.field("gradient_tolerance", o.gradient_tolerance, nonnegative());
  v.field("parameter_tolerance", o.parameter_tolerance, nonnegative());
  v.field("initial_trust_region_radius", o.initial_trust_region_radius, positive());
}

// Shared by the cost function and the iteration callback.
struct SolveState {
  DesignContext* ctx = nullptr;
  fd::Options fd;
  int m = 0;
  int iteration = 0;
  bool stopped = false;  // the budget or the wall time is spent
  Termination why = Termination::budget;
  std::exception_ptr error;
  long jacobians = 0;
  std::map<Point, Evaluation> cache;
  // the last Jacobian: Ceres asks for it again at the same point (twice per iteration)
  Point jacobian_x;
  std::vector<double> jacobian;

  const Evaluation* cached(const Point& x) const {
    const auto it = cache.find(x);
    return it == cache.end() ? nullptr : &it->second;
  }
};

// The problem the Ceres module solves: residuals and their finite-difference Jacobian through
// ctx, and the iteration count; every exception is kept in the state, none crosses the module.
class FiniteDifferenceResiduals : public ceres_bridge::Problem {
 public:
  explicit FiniteDifferenceResiduals(SolveState& s) : s_(s) {}
  bool evaluate(const double* parameters, double* residuals, double* jacobian) override {
    if (s_.stopped || s_.error) return false;
    DesignContext& ctx = *s_.ctx;
    const int n = ctx.dimension();
    const Point x =
        designers::clip_to_box(Point(parameters, parameters + n), ctx.lower(), ctx.upper());
    try {
      const Evaluation* at_x = s_.cached(x);
      if (jacobian != nullptr) {
        if (at_x == nullptr || x != s_.jacobian_x) {
          const fd::Derivatives d = fd::jacobian(
              ctx, x, at_x, s_.fd, s_.m,
              [m = s_.m](const Evaluation& e) { return designers::bounded_residuals(e, m); },
              s_.iteration, /*want_centre=*/true);
          if (at_x == nullptr) at_x = &s_.cache.emplace(x, d.centre).first->second;
          s_.jacobian_x = x;
          s_.jacobian = d.jacobian;
          ++s_.jacobians;
        }
        std::copy(s_.jacobian.begin(), s_.jacobian.end(), jacobian);  // row-major m x n
      } else if (at_x == nullptr) {
        at_x = &s_.cache.emplace(x, ctx.evaluate_one(x, s_.iteration)).first->second;
      }
      const std::vector<double> r = designers::bounded_residuals(*at_x, s_.m);
      std::copy(r.begin(), r.end(), residuals);
      return true;
    } catch (const BudgetExhausted& b) {
      s_.stopped = true;
      s_.why = b.why;
    } catch (...) {
      s_.error = std::current_exception();
    }
    return false;
  }
  bool iteration(int iteration) override {
    s_.iteration = iteration + 1;
    try {
      s_.ctx->end_iteration(iteration);
    } catch (...) {
      s_.error = std::current_exception();
    }
    return !(s_.stopped || s_.error);
  }

 private:
  SolveState& s_;
};

class CeresDesigner : public Designer {
 public:
  CeresDesigner(const CeresOptions& o, const DesignerArgs& args) : o_(o) {
    o_.file = args.file;
    o_.path = args.path;
  }
  // deterministic from its start point, which the seed draws only with random_start
  bool uses_seed() const override { return o_.start.uses_seed(); }
  // the residuals and their finite-difference Jacobian at the start point
  long evaluations_per_iteration(int n) const override {
    return designers::gradient_evaluations(o_.fd_scheme, n);
  }

 private:
  std::string explain_unsupported(const Objective& objective) const override {
    return objective.residual_count() > 0
               ? ""
               : "designer 'ceres' needs residuals; the objective has none";
  }

  DesignReport run(DesignContext& ctx) override {
    const int n = ctx.dimension();
    Point x = o_.start.point(ctx, o_.file, o_.path);
    SolveState state;
    state.ctx = &ctx;
    state.fd.scheme = o_.fd_scheme;
    state.fd.step = o_.fd_step;
    state.m = ctx.objective().residual_count();

    ceres_bridge::Settings settings;
    settings.dimension = n;
    settings.residuals = state.m;
    settings.lower = ctx.lower().data();
    settings.upper = ctx.upper().data();
    settings.dogleg = o_.trust_region == "dogleg";
    settings.subspace_dogleg = o_.dogleg_type == "subspace";
    settings.max_iterations = o_.max_iterations;
    settings.function_tolerance = o_.function_tolerance;
    settings.gradient_tolerance = o_.gradient_tolerance;
    settings.parameter_tolerance = o_.parameter_tolerance;
    settings.initial_trust_region_radius = o_.initial_trust_region_radius;
    FiniteDifferenceResiduals problem(state);
    const ceres_bridge::Outcome summary = ceres_bridge::solve(settings, x.data(), problem);
    if (state.error) std::rethrow_exception(state.error);

    const std::string& tname = summary.termination;
    DesignReport r;
    r.details["ceres_report"] = summary.brief_report;
    r.details["ceres_termination"] = tname;
    r.details["ceres_message"] = summary.message;
    r.details["ceres_iterations"] = summary.iterations;
    r.details["jacobian_evaluations"] = state.jacobians;
    r.details["trust_region"] = o_.trust_region;
    r.details["fd_scheme"] = o_.fd_scheme;
    r.details["fd_step"] = o_.fd_step;
    r.details["neg_log_fitness_cap"] = designers::kNegLogFitnessCap;
    if (state.stopped) {
      r.termination = state.why;
    } else {
      switch (summary.end) {
        case ceres_bridge::End::convergence:
          r.termination = Termination::converged;
          break;
        case ceres_bridge::End::no_convergence:
          r.termination = Termination::max_iterations;
          break;
        default:
          r.termination = Termination::failed;
          break;
      }
    }
    const std::string counts = std::to_string(state.iteration) + " Ceres iterations and " +
                               std::to_string(ctx.used()) + " evaluations";
    const std::string status = tname + ": " + summary.message;
    r.message = state.stopped ? designers::budget_stop_message(state.why, counts, "Ceres", status)
                              : "Ceres " + o_.trust_region + " returned " + tname + " (" +
                                    summary.message + ") after " + counts;
    return r;
  }
  CeresOptions o_;
};

const DesignerRegistration registration{designer_entry<CeresDesigner, CeresOptions>(
    "ceres",
    "Ceres bounded trust-region least squares (Levenberg-Marquardt or dogleg) on the residuals, "
    "finite-difference Jacobian as one parallel batch")};

}  // namespace
}  // namespace ismc
