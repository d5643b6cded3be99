// The Ceres module (ceres_bridge.hpp): a Problem as one residual block with the box as parameter
// bounds, solved by Ceres' trust-region minimiser. Only the headers of the API used here: none of
// them pulls in Eigen, so this module shares no Eigen code with libceres.
#include <ceres/cost_function.h>
#include <ceres/iteration_callback.h>
#include <ceres/problem.h>
#include <ceres/solver.h>
#include <ceres/types.h>
#include <glog/logging.h>

#include "designers/ceres/ceres_bridge.hpp"

namespace ismc::ceres_bridge {
namespace {

class Residuals : public ceres::CostFunction {
 public:
  Residuals(const Settings& s, Problem& p) : p_(p) {
    set_num_residuals(s.residuals);
    mutable_parameter_block_sizes()->push_back(s.dimension);
  }
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    return p_.evaluate(parameters[0], residuals, jacobians ? jacobians[0] : nullptr);
  }

 private:
  Problem& p_;
};

class Iterations : public ceres::IterationCallback {
 public:
  explicit Iterations(Problem& p) : p_(p) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
    return p_.iteration(summary.iteration) ? ceres::SOLVER_CONTINUE : ceres::SOLVER_ABORT;
  }

 private:
  Problem& p_;
};

// Ceres logs "Terminating: Residual and Jacobian evaluation failed" through glog when the cost
// function returns false, which is how the budget ends a solve; the designer's message says it
// already, so glog stays quiet below FATAL during the solve.
struct QuietGlog {
  QuietGlog() : saved(FLAGS_minloglevel) { FLAGS_minloglevel = google::GLOG_FATAL; }
  ~QuietGlog() { FLAGS_minloglevel = saved; }
  QuietGlog(const QuietGlog&) = delete;
  QuietGlog& operator=(const QuietGlog&) = delete;
  int saved;
};

End end_of(ceres::TerminationType t) {
  switch (t) {
    case ceres::CONVERGENCE:
      return End::convergence;
    case ceres::NO_CONVERGENCE:
      return End::no_convergence;
    case ceres::USER_SUCCESS:
      return End::user_success;
    case ceres::USER_FAILURE:
      return End::user_failure;
    default:
      return End::failure;
  }
}

std::string termination_name(ceres::TerminationType t) {
  switch (t) {
    case ceres::CONVERGENCE:
      return "CONVERGENCE";
    case ceres::NO_CONVERGENCE:
      return "NO_CONVERGENCE";
    case ceres::FAILURE:
      return "FAILURE";
    case ceres::USER_SUCCESS:
      return "USER_SUCCESS";
    case ceres::USER_FAILURE:
      return "USER_FAILURE";
  }
  return "UNKNOWN";
}

Outcome module_solve(const Settings& s, double* x, Problem& p) {
  ceres::Problem problem;
  problem.AddResidualBlock(new Residuals(s, p), nullptr, x);
  for (int i = 0; i < s.dimension; ++i) {
    problem.SetParameterLowerBound(x, i, s.lower[i]);
    problem.SetParameterUpperBound(x, i, s.upper[i]);
  }
  Iterations callback(p);
  ceres::Solver::Options options;
  options.minimizer_type = ceres::TRUST_REGION;
  options.trust_region_strategy_type = s.dogleg ? ceres::DOGLEG : ceres::LEVENBERG_MARQUARDT;
  options.dogleg_type = s.subspace_dogleg ? ceres::SUBSPACE_DOGLEG : ceres::TRADITIONAL_DOGLEG;
  options.linear_solver_type = ceres::DENSE_QR;
  // On a bounded problem Ceres follows each trust-region step with a projected Armijo line
  // search; with its default cubic interpolation every trial step needs the gradient, i.e. a
  // whole finite-difference Jacobian. Quadratic interpolation uses values only: one evaluation
  // per trial step.
  options.line_search_interpolation_type = ceres::QUADRATIC;
  options.num_threads = 1;  // parallelism comes from the designer's batch of finite differences
  options.max_num_iterations = s.max_iterations;
  options.function_tolerance = s.function_tolerance;
  options.gradient_tolerance = s.gradient_tolerance;
  options.parameter_tolerance = s.parameter_tolerance;
  options.initial_trust_region_radius = s.initial_trust_region_radius;
  options.max_solver_time_in_seconds = 1e9;  // the designer enforces the wall-time budget
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  options.callbacks.push_back(&callback);

  ceres::Solver::Summary summary;
  {
    const QuietGlog quiet;
    ceres::Solve(options, &problem, &summary);
  }
  Outcome out;
  out.end = end_of(summary.termination_type);
  out.termination = termination_name(summary.termination_type);
  out.message = summary.message;
  out.brief_report = summary.BriefReport();
  out.iterations = static_cast<long>(summary.iterations.size());
  return out;
}

}  // namespace
}  // namespace ismc::ceres_bridge

extern "C" __attribute__((visibility("default"))) const ismc::ceres_bridge::ModuleEntry*
ismc_ceres_module_entry() {
  using namespace ismc::ceres_bridge;
  static const ModuleEntry entry{kModuleAbi, sizeof(Settings), &module_solve};
  return &entry;
}
