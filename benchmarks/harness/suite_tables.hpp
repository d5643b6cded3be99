#pragma once
// The statistical tables of a suite summary, from the final results alone (no files): the
// fixed-budget table with bootstrap intervals for the median and the variables on a bound, and
// the pairwise rank-sum tests, Holm-corrected, with Vargha-Delaney A12.
//
// No pseudo-replication: a designer that does not use the seed has exactly one run per problem,
// which is reported as one run and left out of the tests (repeating it per seed would make a
// constant look like ten independent samples and shrink every p-value).
#include <ostream>
#include <string>
#include <vector>

namespace ismc::bench {

struct DesignerRuns {
  std::string name;
  bool uses_seed = true;
  std::vector<double> finals;     // best fitness of each independent run
  std::vector<double> on_bounds;  // variables on a bound in each run's best design
  std::vector<double> binding;    // of those, how many bind (runs that probed them)
  int dimension = 0;              // design variables
};

// Seed of the bootstrap resampling (fixed: the summary is a function of the run files).
constexpr unsigned kBootstrapSeed = 1;

// Markdown table rows and fixed_budget.csv rows for one problem.
void write_fixed_budget(std::ostream& md, std::ostream& csv, const std::string& problem,
                        const std::vector<DesignerRuns>& designers);
// Markdown table and ranksum.csv rows for one problem: every pair of designers that use the seed
// and have at least two runs each; p-values Holm-corrected over that family.
void write_rank_sum_tests(std::ostream& md, std::ostream& csv, const std::string& problem,
                          const std::vector<DesignerRuns>& designers);

// CSV headers of the two files.
const char* fixed_budget_header();
const char* rank_sum_header();

}  // namespace ismc::bench
