#pragma once
// The door to Ipopt: the family's designer (ipopt_designer.cpp) states the NLP through Problem, and
// the Ipopt module (libismc_ipopt_module.so: ipopt_module.cpp with Ipopt and its libraries)
// solves it. The module is loaded on the first solve (ipopt_loader.cpp), so that no other ismc run
// loads Ipopt. Only standard types cross, so the module needs none of the program's symbols.
#include <string>

namespace ismc::ipopt_bridge {

// Ipopt's options that the designer sets (the rest are fixed in the module: L-BFGS Hessian, no
// banner, bounds never relaxed, no options file).
struct Settings {
  int limited_memory_max_history = 6;
  int print_level = 0;
  double tol = 1e-8;
  int max_iter = 3000;
  std::string mu_strategy = "monotone";
  std::string derivative_test = "none";
};

// The NLP: minimise over u in [0, upper]^n (upper 1, or 0 for a variable with no range), no
// constraints. A method returning false stops Ipopt (the budget is spent, or an error is kept).
class Problem {
 public:
  virtual ~Problem() = default;
  virtual int dimension() const = 0;
  virtual double upper(int i) const = 0;
  virtual double start(int i) const = 0;
  virtual bool objective(const double* u, double& f) = 0;
  virtual bool gradient(const double* u, double* g) = 0;
  virtual bool iteration(int iter) = 0;
};

// How Ipopt's status ends a design that was not stopped by the budget.
enum class End { converged, max_iterations, stalled, failed };

struct Outcome {
  int status = 0;           // Ipopt's ApplicationReturnStatus
  std::string status_name;  // its name, e.g. "Solve_Succeeded"
  End end = End::failed;
  double final_objective = 0.0;
  bool finalised = false;  // final_objective was set by Ipopt
};

Outcome solve(const Settings& settings, Problem& problem);

// What the module hands the loader. The size catches a module built from other headers.
constexpr int kModuleAbi = 1;
constexpr const char* kModuleEntrySymbol = "ismc_ipopt_module_entry";
struct ModuleEntry {
  int abi;
  unsigned long settings_size;
  Outcome (*solve)(const Settings&, Problem&);
  bool compatible() const { return abi == kModuleAbi && settings_size == sizeof(Settings); }
};

}  // namespace ismc::ipopt_bridge
