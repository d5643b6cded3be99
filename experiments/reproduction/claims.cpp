// The paper's claims (abstract, conclusion, sections V-VI) against this run's numbers, each
// judged by one of the written verdict rules (verdict_rules.hpp, printed in REPORT.md).
#include <cmath>
#include <sstream>

#include "core/control/gains.hpp"
#include "core/util/format.hpp"
#include "experiments/reproduction/reproduction.hpp"
#include "experiments/reproduction/verdict_rules.hpp"

namespace ismc::repro {
namespace {

// per axis: how many axes satisfy holds(a_i, b_i), with the numbers
template <class F>
int count_axes(const Vec6& a, const Vec6& b, F holds, std::string& detail) {
  int n = 0;
  std::ostringstream os;
  for (int i = 0; i < 6; ++i) {
    n += holds(a[i], b[i]);
    os << (i ? ", " : "") << kAxisNames[i] << " " << format_number(a[i], digits::coarse) << " vs "
       << format_number(b[i], digits::coarse);
  }
  detail = os.str();
  return n;
}

// switching-part effort of a run: RMS of u1 over legs and time, energy int |u1|^2 dt, TV of u1
struct Switching {
  double rms, energy, tv;
};
Switching switching_part(const Metrics& m, double dt) {
  const double T = m.samples * dt;
  return {T > 0 ? std::sqrt(m.effort / (T * 6)) : 0.0, m.effort, m.tv_u1};
}

}  // namespace

std::vector<Claim> assess_claims(const Reproduction& r) { return assess_claims(r, nullptr); }

std::vector<int> verdict_holds_over_seeds(const Reproduction& r) {
  const std::vector<Claim> own = assess_claims(r);
  std::vector<int> holds(own.size(), 0);
  for (const SeedDesign& sd : r.ga_seeds) {
    const std::vector<Claim> c = assess_claims(r, &sd);
    for (std::size_t i = 0; i < own.size(); ++i) holds[i] += c[i].verdict == own[i].verdict;
  }
  return holds;
}

std::vector<Claim> assess_claims(const Reproduction& r, const SeedDesign* seed) {
  std::vector<Claim> out;
  const Metrics& task = find_run(r, "task-ismc (paper gains)").result.metrics;
  const Metrics& task_ga =
      seed ? seed->metrics : find_run(r, "task-ismc (GA gains)").result.metrics;
  const Point& ga_x = seed ? seed->x : r.design.result.best_x;
  const double ga_fitness = seed ? seed->fitness : r.design.result.best.fitness;
  const Metrics& hyb = find_run(r, "hybrid-ismc (paper gains)").result.metrics;
  const Metrics& smc = find_run(r, "smc").result.metrics;
  const Metrics& pid = find_run(r, "pid").result.metrics;
  const double dt = r.scenario.simulation.control_period();
  std::string d1, d2;

  {  // 1. task-space GA-ISMC beats simple SMC and PID (rule A over 12 comparisons)
    const int a = count_axes(task_ga.mse, smc.mse, smaller, d1);
    const int b = count_axes(task_ga.mse, pid.mse, smaller, d2);
    out.push_back({"The GA-designed (task-space) ISMC performs better than simple SMC and PID",
                   "abstract, conclusion", axes_verdict(a + b, 12),
                   "rule A: MSE smaller than SMC in " + std::to_string(a) + "/6 axes (" + d1 +
                       "); than PID in " + std::to_string(b) + "/6 axes (" + d2 + ")"});
  }
  {  // 2. the hybrid is much better than simple SMC (rule C: direction and magnitude, each by
     // rule A over the axes)
    const int much = count_axes(hyb.mse, smc.mse, much_smaller, d1);
    const int better = count_axes(hyb.mse, smc.mse, smaller, d1);
    out.push_back(
        {"The joint/task hybrid ISMC also performs much better than simple SMC", "section VI.B",
         magnitude_verdict(axes_verdict(better) == kReproduced, axes_verdict(much) == kReproduced),
         "rules C, A, M: hybrid MSE smaller than SMC's in " + std::to_string(better) +
             "/6 axes, at least 10x smaller in " + std::to_string(much) + "/6 (" + d1 + ")"});
  }
  double max_ratio = 0;
  for (int i = 0; i < 6; ++i) max_ratio = std::max(max_ratio, hyb.mse[i] / task.mse[i]);
  const int slight = count_axes(hyb.mse, task.mse, at_most_slightly_bigger, d1);
  {  // 3. hybrid: slightly bigger MSE in some directions (rule A on "at most slightly bigger")
    out.push_back(
        {"The hybrid gives a slightly bigger MSE than the task-space ISMC in some "
         "directions",
         "abstract", axes_verdict(slight),
         "rule A, M: hybrid MSE at most 2x the task-space MSE in " + std::to_string(slight) +
             "/6 axes; largest ratio " + format_number(max_ratio, digits::coarse) + " (" + d1 +
             ")"});
  }
  const Switching sh = switching_part(hyb, dt), st = switching_part(task, dt);
  const int less_effort =
      smaller(sh.rms, st.rms) + smaller(sh.energy, st.energy) + smaller(sh.tv, st.tv);
  {  // 4. hybrid needs less control effort (rules B, E: the switching part)
    out.push_back({"The hybrid needs a smaller control effort than the task-space ISMC",
                   "abstract, conclusion", parts_verdict(less_effort, 3),
                   "rules B, E: switching part u1 smaller in " + std::to_string(less_effort) +
                       "/3: RMS " + format_number(sh.rms, digits::coarse) + " vs " +
                       format_number(st.rms, digits::coarse) + " N, energy " +
                       format_number(sh.energy, digits::coarse) + " vs " +
                       format_number(st.energy, digits::coarse) + " N^2 s, TV " +
                       format_number(sh.tv, digits::coarse) + " vs " +
                       format_number(st.tv, digits::coarse) +
                       " N; total leg force (feed-forward included): RMS " +
                       format_number(hyb.force_rms, digits::coarse) + " vs " +
                       format_number(task.force_rms, digits::coarse) + " N, energy " +
                       format_number(hyb.control_energy, digits::coarse) + " vs " +
                       format_number(task.control_energy, digits::coarse) + " N^2 s"});
  }
  {  // 5. ISMC reduces chattering compared to SMC (rule B: TV of tau and of u1)
    const int n = smaller(task.tv_tau, smc.tv_tau) + smaller(task.tv_u1, smc.tv_u1);
    out.push_back(
        {"The GA-designed ISMC reduces chattering compared to simple SMC (smooth, "
         "realisable control signals)",
         "introduction, section VI", parts_verdict(n, 2),
         "rules B, M: total variation of the leg forces " +
             format_number(task.tv_tau, digits::coarse) + " vs " +
             format_number(smc.tv_tau, digits::coarse) + " N; of the switching part " +
             format_number(task.tv_u1, digits::coarse) + " vs " +
             format_number(smc.tv_u1, digits::coarse) + " N (" + std::to_string(n) +
             "/2 smaller by > 5 %)"});
  }
  {  // 6. the GA finds the paper's gains (rule A over the 12 gains, each within 20 %)
    const Point& x = ga_x;
    const Vec6 c = paper_C1(), k = paper_K();
    std::vector<double> target;
    for (int i = 0; i < 6; ++i) target.push_back(c[i]);
    for (int i = 0; i < 6; ++i) target.push_back(k[i]);
    const double chance =
        chance_matches(r.design_space.lower(), r.design_space.upper(), target, kSameGainWithin);
    int same = 0;
    double worst = 0;
    for (int i = 0; i < 6 && x.size() >= 12; ++i) {
      const double dc = std::abs(x[i] - c[i]) / c[i], dk = std::abs(x[6 + i] - k[i]) / k[i];
      same += (dc <= kSameGainWithin) + (dk <= kSameGainWithin);
      worst = std::max({worst, dc, dk});
    }
    out.push_back({"A GA with the paper's settings designs the surface gains of eq. 43-44",
                   "section VI.A", axes_verdict(same, 12),
                   "rules A, G: " + std::to_string(same) +
                       "/12 GA gains within 20 % of the paper's (largest difference " +
                       format_number(worst, digits::coarse) +
                       "; a point drawn uniformly from the box matches " +
                       format_number(chance, digits::coarse) + " on average); GA fitness " +
                       format_number(ga_fitness, digits::coarse) + " vs " +
                       format_number(r.design.reference.fitness, digits::coarse) +
                       " for the paper's gains (the paper's C1_3 = 87 is outside its box)"});
  }
  {  // 7. conclusion: hybrid is the better controller: reasonable tracking and less effort
    const bool reasonable = axes_verdict(slight) == kReproduced;
    const bool effort = smaller(sh.energy, st.energy);
    out.push_back(
        {"The hybrid results in a better controller: reasonable performance with less "
         "control effort",
         "conclusion", parts_verdict(reasonable + effort, 2),
         "rules B, M: reasonable (MSE at most 2x the task-space one in >= 5/6 axes): " +
             std::string(reasonable ? "yes" : "no") + " (" + std::to_string(slight) + "/6, up to " +
             format_number(max_ratio, digits::coarse) + "x); switching energy smaller: " +
             (effort ? "yes" : "no") + " (" + format_number(sh.energy, digits::coarse) + " vs " +
             format_number(st.energy, digits::coarse) + " N^2 s)"});
  }
  {  // 8. the GA design reduces chattering against the paper's gains
    const int n = smaller(task_ga.tv_u1, task.tv_u1) + smaller(task_ga.tv_tau, task.tv_tau);
    out.push_back(
        {"The GA design (the fitness's chattering goal) reduces chattering against the "
         "paper's gains",
         "abstract, section IV", parts_verdict(n, 2),
         "rules B, M: TV of u1 " + format_number(task_ga.tv_u1, digits::coarse) +
             " (GA gains) vs " + format_number(task.tv_u1, digits::coarse) +
             " N (paper gains); TV of tau " + format_number(task_ga.tv_tau, digits::coarse) +
             " vs " + format_number(task.tv_tau, digits::coarse) + " N (" + std::to_string(n) +
             "/2 smaller)"});
  }
  {  // 9. unmatched uncertainty much smaller in the hybrid (measured for both)
    out.push_back(
        {"The unmatched uncertainty is very much smaller in the joint-space (hybrid) "
         "implementation",
         "abstract", kNotComparable,
         "rule D: u_m = sum norm(P_C d_hat) dt " + format_number(hyb.unmatched, digits::coarse) +
             " (hybrid, leg "
             "space, m/s) vs " +
             format_number(task.unmatched, digits::coarse) +
             " (task space, m/s and rad/s): different spaces and units; their ratio " +
             format_number(task.unmatched / std::max(hyb.unmatched, 1e-300), digits::coarse) +
             " has no physical meaning"});
  }
  {  // 10. the hybrid avoids the forward-kinematics cost (medians of repeated timings)
    const StepTiming& t = r.timing;
    const bool cheaper = smaller(t.hybrid_us, t.task_us + t.fk_us);
    auto iqr = [](const StepTiming::Spread& s) {
      return "IQR " + format_number(s.q1, digits::coarse) + "-" +
             format_number(s.q3, digits::coarse);
    };
    out.push_back(
        {"The hybrid avoids the forward-kinematics computation of the task-space "
         "controller",
         "section V.B", parts_verdict(cheaper, 1),
         "rules B, M: control step, median over " + std::to_string(t.repeats) + " repetitions of " +
             std::to_string(t.samples) + " steps: " + format_number(t.hybrid_us, digits::coarse) +
             " us (hybrid law, " + iqr(t.hybrid_iqr) + ") vs " +
             format_number(t.task_us + t.fk_us, digits::coarse) + " us (task-space law " +
             format_number(t.task_us, digits::coarse) + " us, " + iqr(t.task_iqr) +
             ", + forward kinematics " + format_number(t.fk_us, digits::coarse) + " us, " +
             iqr(t.fk_iqr) + ")" +
             (t.hybrid_us > t.task_us ? "; the hybrid law alone costs more than the task-space law"
                                      : "")});
  }
  {  // 11. the paper's K satisfy eq. 21, K >= |d_m|
    const Vec6 k = paper_K();
    int holds = 0;
    std::ostringstream os;
    for (int i = 0; i < 6; ++i) {
      holds += k[i] >= r.eq21.max_abs[i];
      os << (i ? ", " : "") << kAxisNames[i] << " " << format_number(k[i], digits::coarse) << " vs "
         << format_number(r.eq21.max_abs[i], digits::coarse);
    }
    out.push_back({"The paper's switching gains K satisfy the bound of eq. 21, K >= norm(d_m)",
                   "section V.A, eq. 21", axes_verdict(holds),
                   "rule A: K_i >= max_t abs(d_i) (lumped perturbation of the plant against the "
                   "nominal model along the trajectory, N and N m) in " +
                       std::to_string(holds) + "/6 axes (" + os.str() +
                       "); max_t norm(d) = " + format_number(r.eq21.max_norm, digits::coarse) +
                       " vs min K = " + format_number(k.minCoeff(), digits::coarse)});
  }
  return out;
}

}  // namespace ismc::repro
