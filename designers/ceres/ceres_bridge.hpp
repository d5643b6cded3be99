#pragma once
// The door to Ceres: the family's designer (ceres_designer.cpp) states the bounded least-squares
// problem through Problem, and the Ceres module (libismc_ceres_module.so: ceres_module.cpp with
// Ceres, glog and the sparse and dense algebra they bring) solves it. The module is loaded on the
// first solve (ceres_loader.cpp), so that no other ismc run maps those 17 libraries (about 5 ms of
// every start-up, results/scaling/README.md). Only standard types cross, so the module needs none
// of the program's symbols.
#include <string>

namespace ismc::ceres_bridge {

// The solver's options that the designer sets (the rest are fixed in the module: trust region,
// dense QR, quadratic line-search interpolation, one thread, silent).
struct Settings {
  int dimension = 0;
  int residuals = 0;
  const double* lower = nullptr;  // the box, dimension values each
  const double* upper = nullptr;
  bool dogleg = false;  // else Levenberg-Marquardt
  bool subspace_dogleg = false;
  int max_iterations = 1000;
  double function_tolerance = 1e-6;
  double gradient_tolerance = 1e-10;
  double parameter_tolerance = 1e-8;
  double initial_trust_region_radius = 1e4;
};

// The residuals and their Jacobian at a point. A method returning false ends the solve (the budget
// is spent, or an error is kept); neither may throw.
class Problem {
 public:
  virtual ~Problem() = default;
  // residuals (Settings::residuals values) at x; jacobian, if not null, row-major residuals x
  // dimension
  virtual bool evaluate(const double* x, double* residuals, double* jacobian) = 0;
  // after each iteration (Ceres' count, from 0)
  virtual bool iteration(int iteration) = 0;
};

// Ceres' TerminationType.
enum class End { convergence, no_convergence, failure, user_success, user_failure };

struct Outcome {
  End end = End::failure;
  std::string termination;   // its name, e.g. "CONVERGENCE"
  std::string message;       // Summary::message
  std::string brief_report;  // Summary::BriefReport()
  long iterations = 0;       // Summary::iterations.size()
};

// Minimises from x (dimension values), which holds the solution on return.
Outcome solve(const Settings& settings, double* x, Problem& problem);

// What the module hands the loader. The size catches a module built from other headers.
constexpr int kModuleAbi = 1;
constexpr const char* kModuleEntrySymbol = "ismc_ceres_module_entry";
struct ModuleEntry {
  int abi;
  unsigned long settings_size;
  Outcome (*solve)(const Settings&, double*, Problem&);
  bool compatible() const { return abi == kModuleAbi && settings_size == sizeof(Settings); }
};

}  // namespace ismc::ceres_bridge
