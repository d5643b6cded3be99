#include "benchmarks/harness/suite_tables.hpp"

#include <algorithm>

#include "benchmarks/harness/stats.hpp"
#include "core/util/format.hpp"

namespace ismc::bench {
namespace {

bool tested(const DesignerRuns& d) { return d.uses_seed && !d.same_best && d.finals.size() >= 2; }

std::string mark(const DesignerRuns& d) {
  if (!d.uses_seed) return " (1)";
  if (d.same_best) return " (=)";
  return "";
}

}  // namespace

const char* fixed_budget_header() {
  return "problem,designer,runs,median,q1,q3,best,median_ci_lo,median_ci_hi,median_ci_coverage,"
         "uses_seed,same_best_runs,distinct_median,on_bounds_median,binding_median,dimension\n";
}

const char* rank_sum_header() {
  return "problem,designer_a,designer_b,n_a,n_b,u,z,p,p_holm,a12,a_better,method,p_min,"
         "significant\n";
}

bool collapse_same_best(DesignerRuns& d, const std::vector<std::string>& keys) {
  if (!d.uses_seed || d.finals.size() < 2 || keys.size() != d.finals.size()) return false;
  for (std::size_t i = 1; i < keys.size(); ++i)
    if (keys[i] != keys[0] || d.finals[i] != d.finals[0]) return false;
  d.same_best = true;
  d.same_best_runs = static_cast<int>(d.finals.size());
  d.finals.resize(1);
  if (d.distinct.size() > 1) d.distinct.assign(1, quantile(d.distinct, 0.5));
  if (d.on_bounds.size() > 1) d.on_bounds.resize(1);
  if (d.binding.size() > 1) d.binding.resize(1);
  return true;
}

void write_fixed_budget(std::ostream& md, std::ostream& csv, const std::string& problem,
                        const std::vector<DesignerRuns>& designers) {
  md << "| designer | runs | median | interval of the median (coverage) | Q1 | Q3 | best | "
        "distinct points | on a bound |\n"
        "|---|---|---|---|---|---|---|---|---|\n";
  double lowest_coverage = 1;
  for (const auto& d : designers) {
    if (d.finals.empty()) {
      md << "| " << d.name << mark(d) << " | 0 | | | | | | | |\n";
      continue;
    }
    const auto& f = d.finals;
    const double med = quantile(f, 0.5), q1 = quantile(f, 0.25), q3 = quantile(f, 0.75),
                 best = *std::max_element(f.begin(), f.end());
    const bool ci = f.size() >= 2;
    const Interval iv = ci ? median_interval(f, kMedianIntervalLevel) : Interval{med, med, 0};
    if (ci) lowest_coverage = std::min(lowest_coverage, iv.coverage);
    const double ob = d.on_bounds.empty() ? -1 : quantile(d.on_bounds, 0.5);
    const double bind = d.binding.empty() ? -1 : quantile(d.binding, 0.5);
    const double distinct = d.distinct.empty() ? -1 : quantile(d.distinct, 0.5);
    const std::string runs = d.same_best ? "1 (" + std::to_string(d.same_best_runs) + " seeds)"
                                         : std::to_string(f.size());
    md << "| " << d.name << mark(d) << " | " << runs << " | " << format_number(med, digits::summary)
       << " | "
       << (ci ? "[" + format_number(iv.lo, digits::summary) + ", " +
                    format_number(iv.hi, digits::summary) + "] (" + format_percent(iv.coverage) +
                    ")"
              : "- (one run)")
       << " | " << format_number(q1, digits::summary) << " | " << format_number(q3, digits::summary)
       << " | " << format_number(best, digits::summary) << " | "
       << (distinct >= 0 ? format_number(distinct, digits::summary) : "") << " | ";
    if (ob >= 0) {
      md << format_number(ob, digits::summary) << " of " << d.dimension;
      if (bind >= 0) md << " (" << format_number(bind, digits::summary) << " binding)";
    }
    md << " |\n";
    csv << problem << "," << d.name << "," << f.size() << "," << med << "," << q1 << "," << q3
        << "," << best << "," << iv.lo << "," << iv.hi << ","
        << (ci ? format_number(iv.coverage, digits::summary) : "") << "," << (d.uses_seed ? 1 : 0)
        << "," << d.same_best_runs << ","
        << (distinct >= 0 ? format_number(distinct, digits::summary) : "") << ","
        << (ob >= 0 ? format_number(ob, digits::summary) : "") << ","
        << (bind >= 0 ? format_number(bind, digits::summary) : "") << "," << d.dimension << "\n";
  }
  md << "\nInterval of the median: distribution-free, between order statistics [x_(j), "
        "x_(n+1-j)] with the largest j whose coverage (binomial, stated) is at least "
     << format_percent(kMedianIntervalLevel) << "; with fewer than 6 runs no interval reaches it";
  if (lowest_coverage < kMedianIntervalLevel)
    md << " (here the lowest coverage is " << format_percent(lowest_coverage) << ")";
  md << ". Distinct points: median over runs of the distinct designs evaluated (the budget counts "
        "every evaluation, repeats included). On a bound: median over runs of the variables of "
        "the best design within 1e-3 of the box width of a bound (binding: an inward step of 1 % "
        "of the width lowers the fitness).\n";
}

void write_rank_sum_tests(std::ostream& md, std::ostream& csv, const std::string& problem,
                          const std::vector<DesignerRuns>& designers) {
  struct Row {
    std::size_t a, b;
    RankSum t;
    double a12;
  };
  std::vector<Row> rows;
  for (std::size_t a = 0; a < designers.size(); ++a)
    for (std::size_t b = a + 1; b < designers.size(); ++b)
      if (tested(designers[a]) && tested(designers[b]))
        rows.push_back({a, b, rank_sum_test(designers[a].finals, designers[b].finals),
                        bench::a12(designers[a].finals, designers[b].finals)});
  std::vector<double> p;
  for (const auto& r : rows) p.push_back(r.t.p);
  const std::vector<double> adj = holm(p);
  bool any_normal = false, any_unreachable = false;
  double smallest_p_min = 1;
  for (const auto& r : rows) {
    any_normal |= r.t.method == RankSumMethod::normal;
    any_unreachable |= r.t.p_min >= kSignificance;
    smallest_p_min = std::min(smallest_p_min, r.t.p_min);
  }
  if (rows.empty()) {
    md << "No rank-sum tests: no two designers have two or more independent runs each.\n\n";
    return;
  }
  md << "Pairwise two-sided Mann-Whitney rank-sum tests on the final best fitness, between "
        "designers with independent runs (a designer marked (1) or (=) has one run and is not "
        "tested). p: exact (no ties: the null distribution of U over every split of the pooled "
        "ranks) or permutation (ties: every split of the midranks)"
     << (any_normal
             ? ", normal approximation beyond " + std::to_string(kExactRankSumSize) + " pooled runs"
             : "")
     << "; the smallest p these sample sizes allow is "
     << format_number(smallest_p_min, digits::summary)
     << ". p_Holm: Holm's step-down correction over the " << rows.size()
     << " tests of this problem (p_Holm < " << format_number(kSignificance, digits::summary)
     << " in bold; better is named only there). A12: Vargha-Delaney effect size, P(A > B) + "
        "P(A = B)/2.\n\n"
        "| A | B | n_A | n_B | U | p | p_Holm | A12 | better "
        "|\n|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const auto& r = rows[k];
    const auto &A = designers[r.a], &B = designers[r.b];
    const bool sig = adj[k] < kSignificance;
    const bool reachable = r.t.p_min < kSignificance;
    const std::string better = !reachable  ? "- (cannot reach significance)"
                               : !sig      ? "-"
                               : r.t.z > 0 ? A.name
                                           : B.name;
    csv << problem << "," << A.name << "," << B.name << "," << A.finals.size() << ","
        << B.finals.size() << "," << r.t.u << "," << r.t.z << "," << r.t.p << "," << adj[k] << ","
        << r.a12 << "," << (r.t.z > 0 ? 1 : 0) << "," << method_name(r.t.method) << "," << r.t.p_min
        << "," << (sig ? 1 : 0) << "\n";
    md << "| " << A.name << " | " << B.name << " | " << A.finals.size() << " | " << B.finals.size()
       << " | " << r.t.u << " | " << format_number(r.t.p, digits::summary) << " | "
       << (sig ? "**" : "") << format_number(adj[k], digits::summary) << (sig ? "**" : "") << " | "
       << format_number(r.a12, digits::summary) << " | " << better << " |\n";
  }
  if (any_unreachable)
    md << "\nA pair marked \"cannot reach significance\" has too few runs: even complete "
          "separation gives p >= "
       << format_number(kSignificance, digits::summary) << ".\n";
  md << "\n";
}

}  // namespace ismc::bench
