#include "benchmarks/harness/suite_tables.hpp"

#include <algorithm>

#include "benchmarks/harness/stats.hpp"
#include "core/util/format.hpp"

namespace ismc::bench {
namespace {

std::string fmt(double v) { return format_number(v, 6); }

bool tested(const DesignerRuns& d) { return d.uses_seed && d.finals.size() >= 2; }

}  // namespace

const char* fixed_budget_header() {
  return "problem,designer,runs,median,q1,q3,best,median_ci_lo,median_ci_hi,uses_seed,"
         "on_bounds_median,binding_median,dimension\n";
}

const char* rank_sum_header() {
  return "problem,designer_a,designer_b,n_a,n_b,u,z,p,p_holm,a12,a_better\n";
}

void write_fixed_budget(std::ostream& md, std::ostream& csv, const std::string& problem,
                        const std::vector<DesignerRuns>& designers) {
  md << "| designer | runs | median | 95 % CI of the median | Q1 | Q3 | best | on a bound |\n"
        "|---|---|---|---|---|---|---|---|\n";
  for (const auto& d : designers) {
    const std::string mark = d.uses_seed ? "" : " (1)";
    if (d.finals.empty()) {
      md << "| " << d.name << mark << " | 0 | | | | | | |\n";
      continue;
    }
    const auto& f = d.finals;
    const double med = quantile(f, 0.5), q1 = quantile(f, 0.25), q3 = quantile(f, 0.75),
                 best = *std::max_element(f.begin(), f.end());
    const bool ci = f.size() >= 2;
    const Interval iv = ci ? bootstrap_median_ci(f, kBootstrapSeed) : Interval{med, med};
    const double ob = d.on_bounds.empty() ? -1 : quantile(d.on_bounds, 0.5);
    const double bind = d.binding.empty() ? -1 : quantile(d.binding, 0.5);
    md << "| " << d.name << mark << " | " << f.size() << " | " << fmt(med) << " | "
       << (ci ? "[" + fmt(iv.lo) + ", " + fmt(iv.hi) + "]" : "- (one run)") << " | " << fmt(q1)
       << " | " << fmt(q3) << " | " << fmt(best) << " | ";
    if (ob >= 0) {
      md << fmt(ob) << " of " << d.dimension;
      if (bind >= 0) md << " (" << fmt(bind) << " binding)";
    }
    md << " |\n";
    csv << problem << "," << d.name << "," << f.size() << "," << med << "," << q1 << "," << q3
        << "," << best << "," << iv.lo << "," << iv.hi << "," << (d.uses_seed ? 1 : 0) << ","
        << (ob >= 0 ? fmt(ob) : "") << "," << (bind >= 0 ? fmt(bind) : "") << "," << d.dimension
        << "\n";
  }
  md << "\nCI: percentile bootstrap of the median, 2000 resamples, seed " << kBootstrapSeed
     << ". On a bound: median over runs of the variables of the best design within 1e-3 of the "
        "box width of a bound (binding: an inward step of 1 % of the width lowers the fitness).\n";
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
  md << "Pairwise two-sided Mann-Whitney rank-sum tests on the final best fitness, between "
        "designers that use the seed (independent runs only; a designer marked (1) has one run and "
        "is not tested). p_Holm: Holm's step-down correction over the "
     << rows.size()
     << " tests of this problem (p_Holm < 0.05 in bold). A12: Vargha-Delaney "
        "effect size, P(A > B) + P(A = B)/2.\n\n"
        "| A | B | n_A | n_B | U | p | p_Holm | A12 | better "
        "|\n|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const auto& r = rows[k];
    const auto &A = designers[r.a], &B = designers[r.b];
    const bool sig = adj[k] < 0.05;
    const std::string better = r.t.z > 0 ? A.name : (r.t.z < 0 ? B.name : "-");
    csv << problem << "," << A.name << "," << B.name << "," << A.finals.size() << ","
        << B.finals.size() << "," << r.t.u << "," << r.t.z << "," << r.t.p << "," << adj[k] << ","
        << r.a12 << "," << (r.t.z > 0 ? 1 : 0) << "\n";
    md << "| " << A.name << " | " << B.name << " | " << A.finals.size() << " | " << B.finals.size()
       << " | " << r.t.u << " | " << fmt(r.t.p) << " | " << (sig ? "**" : "") << fmt(adj[k])
       << (sig ? "**" : "") << " | " << fmt(r.a12) << " | " << better << " |\n";
  }
  md << "\n";
}

}  // namespace ismc::bench
