// The Ipopt module (ipopt_bridge.hpp): the NLP of a Problem as an Ipopt TNLP, solved by Ipopt's
// interior-point method with a limited-memory (L-BFGS) Hessian.
#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

#include <algorithm>
#include <sstream>

#include "designers/ipopt/ipopt_bridge.hpp"

namespace ismc::ipopt_bridge {
namespace {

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

End end_of(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded:
    case Ipopt::Solved_To_Acceptable_Level:
      return End::converged;
    case Ipopt::Maximum_Iterations_Exceeded:
      return End::max_iterations;
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return End::stalled;
    default:
      return End::failed;
  }
}

class Nlp : public Ipopt::TNLP {
 public:
  explicit Nlp(Problem& p) : p_(p) {}
  bool finalised = false;
  double final_objective = 0.0;

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override {
    n = p_.dimension();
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
      x_u[i] = p_.upper(i);
    }
    return true;
  }
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* u, bool init_z,
                          Ipopt::Number*, Ipopt::Number*, Ipopt::Index, bool init_lambda,
                          Ipopt::Number*) override {
    if (!init_x || init_z || init_lambda) return false;
    for (Ipopt::Index i = 0; i < n; ++i) u[i] = p_.start(i);
    return true;
  }
  bool eval_f(Ipopt::Index, const Ipopt::Number* u, bool, Ipopt::Number& obj) override {
    return p_.objective(u, obj);
  }
  bool eval_grad_f(Ipopt::Index, const Ipopt::Number* u, bool, Ipopt::Number* grad) override {
    return p_.gradient(u, grad);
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
    return p_.iteration(iter);
  }
  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index, const Ipopt::Number*,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Index,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Number obj_value,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    final_objective = obj_value;
    finalised = true;
  }

 private:
  Problem& p_;
};

Outcome module_solve(const Settings& s, Problem& problem) {
  Ipopt::SmartPtr<Nlp> nlp = new Nlp(problem);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  auto opts = app->Options();
  opts->SetStringValue("hessian_approximation", "limited-memory");
  opts->SetIntegerValue("limited_memory_max_history", s.limited_memory_max_history);
  const bool checking = s.derivative_test != "none";
  opts->SetIntegerValue("print_level", checking ? std::max(4, s.print_level) : s.print_level);
  opts->SetStringValue("sb", "yes");  // no banner
  opts->SetNumericValue("tol", s.tol);
  opts->SetIntegerValue("max_iter", s.max_iter);
  opts->SetStringValue("mu_strategy", s.mu_strategy);
  // iterates strictly inside the original bounds: no point outside the box is ever evaluated
  opts->SetNumericValue("bound_relax_factor", 0.0);
  opts->SetStringValue("honor_original_bounds", "yes");
  opts->SetStringValue("derivative_test", s.derivative_test);
  if (checking) {
    opts->SetStringValue("derivative_test_print_all", "yes");
    // Ipopt's own perturbation, relative; its extra evaluations count against the budget
    opts->SetNumericValue("derivative_test_perturbation", 1e-6);
  }
  std::istringstream no_options_file;  // never read ./ipopt.opt
  Ipopt::ApplicationReturnStatus status = app->Initialize(no_options_file);
  if (status == Ipopt::Solve_Succeeded) status = app->OptimizeTNLP(nlp);
  Outcome out;
  out.status = static_cast<int>(status);
  out.status_name = status_name(status);
  out.end = end_of(status);
  out.finalised = nlp->finalised;
  out.final_objective = nlp->final_objective;
  return out;
}

}  // namespace
}  // namespace ismc::ipopt_bridge

extern "C" __attribute__((visibility("default"))) const ismc::ipopt_bridge::ModuleEntry*
ismc_ipopt_module_entry() {
  using namespace ismc::ipopt_bridge;
  static const ModuleEntry entry{kModuleAbi, sizeof(Settings), &module_solve};
  return &entry;
}
