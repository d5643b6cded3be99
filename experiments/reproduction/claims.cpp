// The paper's claims (abstract and conclusion) against this run's numbers, each with a verdict.
#include <cmath>
#include <sstream>

#include "core/util/format.hpp"
#include "core/control/gains.hpp"
#include "experiments/reproduction/reproduction.hpp"

namespace ismc::repro {
namespace {

std::string g(double v) { return format_number(v, 3); }

// axes where a's MSE is below b's
int axes_better(const Metrics& a, const Metrics& b, std::string& detail) {
  int n = 0;
  std::ostringstream os;
  for (int i = 0; i < 6; ++i) {
    n += a.mse[i] < b.mse[i];
    os << (i ? ", " : "") << kAxisNames[i] << " " << g(a.mse[i]) << " vs " << g(b.mse[i]);
  }
  detail = os.str();
  return n;
}

std::string by_count(int n, int of) {
  return n == of ? "reproduced" : (n >= (of + 1) / 2 ? "partly" : "not reproduced");
}

}  // namespace

std::vector<Claim> assess_claims(const Reproduction& r) {
  std::vector<Claim> out;
  const Metrics& task = find_run(r, "task-ismc (paper gains)").result.metrics;
  const Metrics& task_ga = find_run(r, "task-ismc (GA gains)").result.metrics;
  const Metrics& hyb = find_run(r, "hybrid-ismc (paper gains)").result.metrics;
  const Metrics& smc = find_run(r, "smc").result.metrics;
  const Metrics& pid = find_run(r, "pid").result.metrics;
  std::string d1, d2, d3, d4, d5;

  {  // 1. task-space GA-ISMC beats simple SMC and PID
    const int a = axes_better(task_ga, smc, d1), b = axes_better(task_ga, pid, d2);
    out.push_back({"The GA-designed (task-space) ISMC performs better than simple SMC and PID",
                   "abstract, conclusion", by_count(a + b, 12),
                   "MSE lower than SMC in " + std::to_string(a) + "/6 axes (" + d1 +
                       "); lower than PID in " + std::to_string(b) + "/6 axes (" + d2 + ")"});
  }
  {  // 2. the hybrid is also much better than simple SMC
    const int a = axes_better(hyb, smc, d3);
    out.push_back({"The joint/task hybrid ISMC also performs much better than simple SMC",
                   "section VI.B", by_count(a, 6),
                   "hybrid MSE lower than SMC in " + std::to_string(a) + "/6 axes (" + d3 + ")"});
  }
  {  // 3. hybrid: slightly bigger MSE in some directions
    int worse = 0;
    double max_ratio = 0;
    for (int i = 0; i < 6; ++i) {
      worse += hyb.mse[i] > task.mse[i];
      max_ratio = std::max(max_ratio, hyb.mse[i] / task.mse[i]);
    }
    axes_better(hyb, task, d4);
    std::string v = worse == 0 ? "not reproduced"
                    : (worse < 6 || max_ratio <= 2.0) ? "reproduced"
                                                      : "partly";
    out.push_back({"The hybrid gives a slightly bigger MSE than the task-space ISMC in some "
                   "directions",
                   "abstract", v,
                   "hybrid MSE above task-space in " + std::to_string(worse) +
                       "/6 axes, up to " + g(max_ratio) + " times (" + d4 + ")" +
                       (v == "partly" ? "; bigger in every axis and by more than 'slightly'" : "")});
  }
  {  // 4. hybrid needs less control effort
    const bool energy = hyb.control_energy < task.control_energy;
    const bool rms = hyb.force_rms < task.force_rms;
    out.push_back({"The hybrid needs a smaller control effort than the task-space ISMC",
                   "abstract, conclusion",
                   energy && rms ? "reproduced" : (energy || rms ? "partly" : "not reproduced"),
                   "control energy " + g(hyb.control_energy) + " vs " + g(task.control_energy) +
                       " N^2 s; RMS leg force " + g(hyb.force_rms) + " vs " + g(task.force_rms) +
                       " N"});
  }
  {  // 5. ISMC reduces chattering compared to SMC
    const bool tv = task.tv_tau < smc.tv_tau;
    const bool tv1 = task.tv_u1 < smc.tv_u1;
    out.push_back({"The GA-designed ISMC reduces chattering compared to simple SMC (smooth, "
                   "realisable control signals)",
                   "introduction, section VI", tv && tv1 ? "reproduced" : (tv || tv1 ? "partly" : "not reproduced"),
                   "total variation of the leg forces " + g(task.tv_tau) + " vs " + g(smc.tv_tau) +
                       " N; of the switching part " + g(task.tv_u1) + " vs " + g(smc.tv_u1) + " N"});
  }
  {  // 6. the GA finds the paper's gains (eq. 43-44)
    const Point& x = r.design.result.best_x;
    const Vec6 c = paper_C1(), k = paper_K();
    double worst = 0;
    for (int i = 0; i < 6; ++i) {
      worst = std::max(worst, std::abs(x[i] - c[i]) / c[i]);
      worst = std::max(worst, std::abs(x[6 + i] - k[i]) / k[i]);
    }
    const double f_ga = r.design.result.best.fitness, f_paper = r.design.reference.fitness;
    out.push_back({"A GA with the paper's settings designs the surface gains of eq. 43-44",
                   "section VI.A", worst <= 0.2 ? "reproduced" : "not reproduced",
                   "largest relative difference of a GA gain from the paper's: " + g(worst) +
                       "; GA fitness " + g(f_ga) + " vs " + g(f_paper) +
                       " for the paper's gains (the paper's own C1_3 = 87 is outside its stated "
                       "box [100, 400])"});
  }
  {  // 7. conclusion: hybrid is the better controller (reasonable tracking, less effort)
    double max_ratio = 0;
    for (int i = 0; i < 6; ++i) max_ratio = std::max(max_ratio, hyb.mse[i] / task.mse[i]);
    const bool effort = hyb.control_energy < task.control_energy;
    const bool reasonable = max_ratio <= 10.0;
    out.push_back({"The hybrid results in a better controller: reasonable performance with less "
                   "control effort",
                   "conclusion",
                   effort && reasonable ? "reproduced" : (effort || reasonable ? "partly" : "not reproduced"),
                   "hybrid/task MSE ratio up to " + g(max_ratio) + " (reasonable: <= 10); "
                       "control energy ratio " + g(hyb.control_energy / task.control_energy)});
  }
  return out;
}

}  // namespace ismc::repro
