// `ipopt`: a bounded nonlinear program on -ln f (capped at designers::kNegLogFitnessCap for a
// penalised point), solved by Ipopt's interior-point method with a limited-memory (L-BFGS) Hessian
// (docs/designers.md). Ipopt works on the box mapped to [0, 1]^n (x = lo + u (hi - lo)), so
// variables of very different ranges (C1 and K of the paper) are alike to it. The gradient is a
// finite difference (designers/common/finite_differences.hpp: central by default, one-sided at an
// active bound so no point leaves the box, step relative to each range) evaluated as ONE batch
// through ctx.evaluate: it runs in parallel and counts against the budget. Every point evaluated is
// cached, so the objective and the gradient at the same point share one evaluation, and the last
// gradient is kept (Ipopt may ask for it again at the same point).
// When the budget (or the wall time) runs out, eval_f / eval_grad_f return false and
// intermediate_callback returns false, so Ipopt stops cleanly; the wrapper keeps the best point
// seen. Ipopt's status is reported in the message and in details.
#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

#include <algorithm>
#include <cmath>
#include <exception>
#include <map>
#include <sstream>

#include "core/design/designer_registry.hpp"
#include "designers/common/budget_stop.hpp"
#include "designers/common/finite_differences.hpp"
#include "designers/common/objective_values.hpp"
#include "designers/common/start_options.hpp"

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

std::string status_name(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded:
      return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level:
      return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected:
      return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates:
      return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop:
      return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found:
      return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed:
      return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation:
      return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition:
      return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option:
      return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected:
      return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception:
      return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown:
      return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory:
      return "Insufficient_Memory";
    case Ipopt::Internal_Error:
      return "Internal_Error";
  }
  return "status " + std::to_string(static_cast<int>(s));
}

// The NLP: minimise -ln f(lo + u (hi - lo)) over u in [0, 1]^n, no constraints.
class Nlp : public Ipopt::TNLP {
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
  double final_objective = NAN;

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override {
    n = ctx_.dimension();
    m = 0;
    nnz_jac_g = 0;
    nnz_h_lag = 0;
    index_style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index,
                       Ipopt::Number*, Ipopt::Number*) override {
    for (Ipopt::Index i = 0; i < n; ++i) {
      x_l[i] = 0.0;
      x_u[i] = range(i) > 0 ? 1.0 : 0.0;
    }
    return true;
  }
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* u, bool init_z,
                          Ipopt::Number*, Ipopt::Number*, Ipopt::Index, bool init_lambda,
                          Ipopt::Number*) override {
    if (!init_x || init_z || init_lambda) return false;
    for (Ipopt::Index i = 0; i < n; ++i)
      u[i] = range(i) > 0 ? (x0_[i] - ctx_.lower()[i]) / range(i) : 0.0;
    return true;
  }
  bool eval_f(Ipopt::Index n, const Ipopt::Number* u, bool, Ipopt::Number& obj) override {
    const Evaluation* e = evaluation(to_x(u, n));
    if (e == nullptr) return false;
    obj = designers::capped_neg_log_fitness(*e);
    return true;
  }
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* u, bool, Ipopt::Number* grad) override {
    if (stopped || error) return false;
    const Point x = to_x(u, n);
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
      for (Ipopt::Index i = 0; i < n; ++i) grad[i] = gradient_[i] * range(i);  // d/du = d/dx dx/du
      return true;
    } catch (const BudgetExhausted& b) {
      stop(b);
    } catch (...) {
      error = std::current_exception();
    }
    return false;
  }
  bool eval_g(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Index, Ipopt::Number*) override {
    return true;
  }
  bool eval_jac_g(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Index, Ipopt::Index,
                  Ipopt::Index*, Ipopt::Index*, Ipopt::Number*) override {
    return true;
  }
  bool intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index iter, Ipopt::Number, Ipopt::Number,
                             Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                             Ipopt::Number, Ipopt::Number, Ipopt::Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    iterations = iter;
    ctx_.end_iteration(iter);
    return !stopped && !error;
  }
  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index, const Ipopt::Number*,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Index,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Number obj_value,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    final_objective = obj_value;
  }

 private:
  double range(int i) const { return ctx_.upper()[i] - ctx_.lower()[i]; }
  Point to_x(const Ipopt::Number* u, Ipopt::Index n) const {
    Point x(n);
    for (Ipopt::Index i = 0; i < n; ++i) x[i] = ctx_.lower()[i] + u[i] * range(i);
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
    Ipopt::SmartPtr<Nlp> nlp = new Nlp(ctx, o_, x0);
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
    auto opts = app->Options();
    opts->SetStringValue("hessian_approximation", "limited-memory");
    opts->SetIntegerValue("limited_memory_max_history", o_.limited_memory_max_history);
    const bool checking = o_.derivative_test != "none";
    opts->SetIntegerValue("print_level", checking ? std::max(4, o_.print_level) : o_.print_level);
    opts->SetStringValue("sb", "yes");  // no banner
    opts->SetNumericValue("tol", o_.tol);
    opts->SetIntegerValue("max_iter", o_.max_iter);
    opts->SetStringValue("mu_strategy", o_.mu_strategy);
    // iterates strictly inside the original bounds: no point outside the box is ever evaluated
    opts->SetNumericValue("bound_relax_factor", 0.0);
    opts->SetStringValue("honor_original_bounds", "yes");
    opts->SetStringValue("derivative_test", o_.derivative_test);
    if (o_.derivative_test != "none") {
      opts->SetStringValue("derivative_test_print_all", "yes");
      // Ipopt's own perturbation, relative; its extra evaluations count against the budget
      opts->SetNumericValue("derivative_test_perturbation", 1e-6);
    }
    std::istringstream no_options_file;  // never read ./ipopt.opt
    Ipopt::ApplicationReturnStatus status = app->Initialize(no_options_file);
    if (status == Ipopt::Solve_Succeeded) status = app->OptimizeTNLP(nlp);
    if (nlp->error) std::rethrow_exception(nlp->error);

    const std::string sname = status_name(status);
    DesignReport r;
    r.details["ipopt_status"] = sname;
    r.details["ipopt_status_code"] = static_cast<int>(status);
    r.details["ipopt_iterations"] = nlp->iterations;
    r.details["gradient_evaluations"] = nlp->gradients;
    r.details["fd_scheme"] = o_.fd_scheme;
    r.details["fd_step"] = o_.fd_step;
    r.details["derivative_test"] = o_.derivative_test;
    r.details["neg_log_fitness_cap"] = kNegLogFitnessCap;
    if (std::isfinite(nlp->final_objective)) r.details["ipopt_objective"] = nlp->final_objective;
    if (nlp->stopped) {
      r.termination = nlp->why;
    } else {
      switch (status) {
        case Ipopt::Solve_Succeeded:
        case Ipopt::Solved_To_Acceptable_Level:
          r.termination = Termination::converged;
          break;
        case Ipopt::Maximum_Iterations_Exceeded:
          r.termination = Termination::max_iterations;
          break;
        case Ipopt::Search_Direction_Becomes_Too_Small:
          r.termination = Termination::stalled;
          break;
        default:
          r.termination = Termination::failed;
          break;
      }
    }
    const std::string counts = std::to_string(nlp->iterations) + " Ipopt iterations and " +
                               std::to_string(ctx.used()) + " evaluations";
    // a budget stop is not a solver failure: the status Ipopt gives when its callbacks refuse
    // to evaluate only says that it was cut off
    r.message = nlp->stopped ? designers::budget_stop_message(nlp->why, counts, "Ipopt", sname)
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
