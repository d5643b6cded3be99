// `ipopt`: a bounded nonlinear program on -ln f (capped at designers::kNegLogFitnessCap for a
// penalised point), solved by Ipopt's interior-point method with a limited-memory (L-BFGS) Hessian
// (docs/designers.md). Ipopt works on the box mapped to [0, 1]^n (x = lo + u (hi - lo)), so
// variables of very different ranges (C1 and K of the paper) are alike to it. The gradient is a
// finite difference (designers/common/finite_differences.hpp: central by default, one-sided at an
// active bound so no point leaves the box, step relative to each range) evaluated as ONE batch
// through ctx.evaluate: it runs in parallel and counts against the budget. Every point evaluated is
// cached, so the objective and the gradient at the same point share one evaluation, and the last
// gradient is kept (Ipopt may ask for it again at the same point).
// When the budget (or the wall time) runs out, the objective, gradient and iteration callbacks
// return false, so Ipopt stops cleanly; the wrapper keeps the best point seen. Ipopt's status is
// reported in the message and in details. Ipopt itself is in a module loaded on the first solve
// (ipopt_bridge.hpp), so that no other ismc run loads it.
#include <cmath>
#include <exception>
#include <map>

#include "core/design/designer_registry.hpp"
#include "designers/common/budget_stop.hpp"
#include "designers/common/finite_differences.hpp"
#include "designers/common/objective_values.hpp"
#include "designers/common/start_options.hpp"
#include "designers/ipopt/ipopt_bridge.hpp"

namespace ismc {
namespace {

using designers::kNegLogFitnessCap;

struct IpoptOptions {
  designers::StartOptions start;      // start, random_start (designers/common/start_options.hpp)
  std::string fd_scheme = "central";  // central | forward
  double fd_step = 1e-3;              // relative to each variable's range (h_i = fd_step (hi - lo))
  // Ipopt's derivative checker (none | first-order): compares this gradient with Ipopt's own
  // forward differences at the start point (its evaluations count against the budget) and prints
  // the table on stdout, so print_level is raised to at least 4 when it is on
  std::string derivative_test = "none";
  int print_level = 0;  // Ipopt's print_level (0: quiet)
  double tol = 1e-8;    // Ipopt's tol
  int max_iter = 3000;  // Ipopt's max_iter (the budget usually stops it first)
  int limited_memory_max_history = 6;
  std::string mu_strategy = "monotone";  // monotone | adaptive
  std::string file, path;
};
template <class V>
void visit(V& v, IpoptOptions& o) {
  designers::visit_start(v, o.start);
  v.field("fd_scheme", o.fd_scheme, {"central", "forward"});
  v.field("fd_step", o.fd_step, Range{0.0, 0.25, true, false});
  v.field("derivative_test", o.derivative_test, {"none", "first-order"});
  v.field("print_level", o.print_level, closed(0, 12));
  v.field("tol", o.tol, positive());
  v.field("max_iter", o.max_iter, closed(0, 1e9));
  v.field("limited_memory_max_history", o.limited_memory_max_history, closed(1, 1000));
  v.field("mu_strategy", o.mu_strategy, {"monotone", "adaptive"});
}

// The NLP: minimise -ln f(lo + u (hi - lo)) over u in [0, 1]^n, no constraints, as Ipopt's module
// asks for it (ipopt_bridge.hpp).
class Nlp : public ipopt_bridge::Problem {
 public:
  Nlp(DesignContext& ctx, const IpoptOptions& o, Point x0) : ctx_(ctx), o_(o), x0_(std::move(x0)) {
    fd_.scheme = o.fd_scheme;
    fd_.step = o.fd_step;
  }

  bool stopped = false;  // the budget or the wall time is spent
  Termination why = Termination::budget;
  std::exception_ptr error;
  int iterations = 0;
  long gradients = 0;

  int dimension() const override { return ctx_.dimension(); }
  double upper(int i) const override { return range(i) > 0 ? 1.0 : 0.0; }
  double start(int i) const override {
    return range(i) > 0 ? (x0_[i] - ctx_.lower()[i]) / range(i) : 0.0;
  }
  bool objective(const double* u, double& obj) override {
    const Evaluation* e = evaluation(to_x(u));
    if (e == nullptr) return false;
    obj = designers::capped_neg_log_fitness(*e);
    return true;
  }
  bool gradient(const double* u, double* grad) override {
    if (stopped || error) return false;
    const Point x = to_x(u);
    const int n = dimension();
    const auto it = cache_.find(x);
    try {
      if (x != gradient_x_ || gradient_.empty()) {
        const fd::Derivatives d = fd::gradient(
            ctx_, x, it == cache_.end() ? nullptr : &it->second, fd_,
            [](const Evaluation& e) { return designers::capped_neg_log_fitness(e); }, iterations);
        if (d.has_centre && it == cache_.end()) cache_.emplace(x, d.centre);
        gradient_x_ = x;
        gradient_ = d.jacobian;
        ++gradients;
      }
      for (int i = 0; i < n; ++i) grad[i] = gradient_[i] * range(i);  // d/du = d/dx dx/du
      return true;
    } catch (const BudgetExhausted& b) {
      stop(b);
    } catch (...) {
      error = std::current_exception();
    }
    return false;
  }
  bool iteration(int iter) override {
    iterations = iter;
    ctx_.end_iteration(iter);
    return !stopped && !error;
  }

 private:
  double range(int i) const { return ctx_.upper()[i] - ctx_.lower()[i]; }
  Point to_x(const double* u) const {
    Point x(dimension());
    for (int i = 0; i < dimension(); ++i) x[i] = ctx_.lower()[i] + u[i] * range(i);
    return designers::clip_to_box(x, ctx_.lower(), ctx_.upper());
  }
  // The evaluation at x (cached, or one new evaluation); null once the budget is spent.
  const Evaluation* evaluation(const Point& x) {
    if (stopped || error) return nullptr;
    const auto it = cache_.find(x);
    if (it != cache_.end()) return &it->second;
    try {
      return &cache_.emplace(x, ctx_.evaluate_one(x, iterations)).first->second;
    } catch (const BudgetExhausted& b) {
      stop(b);
    } catch (...) {
      error = std::current_exception();
    }
    return nullptr;
  }
  void stop(const BudgetExhausted& b) {
    stopped = true;
    why = b.why;
  }

  DesignContext& ctx_;
  const IpoptOptions& o_;
  Point x0_;
  fd::Options fd_;
  std::map<Point, Evaluation> cache_;
  Point gradient_x_;  // the last gradient (in x): Ipopt may ask again at the same point
  std::vector<double> gradient_;
};

class IpoptDesigner : public Designer {
 public:
  IpoptDesigner(const IpoptOptions& o, const DesignerArgs& args) : o_(o) {
    o_.file = args.file;
    o_.path = args.path;
  }
  // deterministic from its start point, which the seed draws only with random_start
  bool uses_seed() const override { return o_.start.uses_seed(); }
  // the objective and its finite-difference gradient at the start point
  long evaluations_per_iteration(int n) const override {
    return designers::gradient_evaluations(o_.fd_scheme, n);
  }

 private:
  DesignReport run(DesignContext& ctx) override {
    const Point x0 = o_.start.point(ctx, o_.file, o_.path);
    Nlp nlp(ctx, o_, x0);
    ipopt_bridge::Settings settings;
    settings.limited_memory_max_history = o_.limited_memory_max_history;
    settings.print_level = o_.print_level;
    settings.tol = o_.tol;
    settings.max_iter = o_.max_iter;
    settings.mu_strategy = o_.mu_strategy;
    settings.derivative_test = o_.derivative_test;
    const ipopt_bridge::Outcome status = ipopt_bridge::solve(settings, nlp);
    if (nlp.error) std::rethrow_exception(nlp.error);

    const std::string& sname = status.status_name;
    DesignReport r;
    r.details["ipopt_status"] = sname;
    r.details["ipopt_status_code"] = status.status;
    r.details["ipopt_iterations"] = nlp.iterations;
    r.details["gradient_evaluations"] = nlp.gradients;
    r.details["fd_scheme"] = o_.fd_scheme;
    r.details["fd_step"] = o_.fd_step;
    r.details["derivative_test"] = o_.derivative_test;
    r.details["neg_log_fitness_cap"] = kNegLogFitnessCap;
    if (status.finalised && std::isfinite(status.final_objective))
      r.details["ipopt_objective"] = status.final_objective;
    if (nlp.stopped) {
      r.termination = nlp.why;
    } else {
      switch (status.end) {
        case ipopt_bridge::End::converged:
          r.termination = Termination::converged;
          break;
        case ipopt_bridge::End::max_iterations:
          r.termination = Termination::max_iterations;
          break;
        case ipopt_bridge::End::stalled:
          r.termination = Termination::stalled;
          break;
        case ipopt_bridge::End::failed:
          r.termination = Termination::failed;
          break;
      }
    }
    const std::string counts = std::to_string(nlp.iterations) + " Ipopt iterations and " +
                               std::to_string(ctx.used()) + " evaluations";
    // a budget stop is not a solver failure: the status Ipopt gives when its callbacks refuse
    // to evaluate only says that it was cut off
    r.message = nlp.stopped ? designers::budget_stop_message(nlp.why, counts, "Ipopt", sname)
                            : "Ipopt returned " + sname + " after " + counts;
    return r;
  }
  IpoptOptions o_;
};

const DesignerRegistration registration{designer_entry<IpoptDesigner, IpoptOptions>(
    "ipopt",
    "Ipopt interior point on -ln f in the box, L-BFGS Hessian, finite-difference gradient as one "
    "parallel batch")};

}  // namespace
}  // namespace ismc
