#pragma once
// Benchmarking fronts in a suite (docs/suites.md#fronts): for a problem with objectives
// (fitness.objectives) and a stated normalisation (`front: {ideal, nadir}` in the suite file),
// each run's hypervolume, with every objective normalised by the problem's fixed ideal and nadir
// (never by the run), against the nadir as reference point, so that 1 is the ideal's box:
//   - at fixed budgets (a quarter, a half and all of the suite budget): the fixed-budget table
//     and the Holm-corrected rank-sum tests with A12 of the scalar tables, on hypervolume;
//   - anytime: the fraction of (run, target) pairs reached against the evaluations, the targets
//     the best hypervolume of any run minus {0.1, ..., 0.001} (as bbob-biobj's ECDFs);
//   - the empirical attainment surface of each designer's runs (2 objectives): the median
//     attainment front, the points attained by at least half of the runs.
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "core/design/pareto.hpp"

namespace ismc::bench {

struct SuiteSpec;
struct SuiteProblem;

// A problem's fixed normalisation: objective i maps to (f_i - ideal_i) / (nadir_i - ideal_i).
struct FrontNormalisation {
  std::vector<double> ideal, nadir;
  bool given() const { return !ideal.empty(); }
};

// One run: its objectives in evaluation order (+inf for a penalised evaluation), raw units.
struct FrontRun {
  std::uint64_t seed = 0;
  std::vector<ObjectiveVector> objectives;
};

// The hypervolume of the first `evaluations` points of a run, normalised as `n` says, against
// (1, ..., 1).
double normalised_hypervolume(const FrontRun& run, long evaluations, const FrontNormalisation& n);

// The k-attainment surface of runs' points in 2 objectives: the staircase of the points
// (f1, f2) that at least `k` runs weakly dominate, as its corners sorted by f1 (f2 falling).
std::vector<ObjectiveVector> attainment_surface(const std::vector<FrontRun>& runs, std::size_t k);

// The fronts sections of `p` in summary.md and the rows of hypervolume.csv (per run and budget),
// hypervolume_fixed_budget.csv, hypervolume_ranksum.csv, hypervolume_ecdf.csv and
// attainment.csv; nothing for a problem without a front normalisation.
struct FrontTables {
  std::ostream &md, &runs, &fixed, &ranks, &ecdf, &attainment;
};
void write_fronts(const SuiteSpec& spec, const SuiteProblem& p, const std::string& out,
                  FrontTables t);
const char* hypervolume_runs_header();
const char* hypervolume_ecdf_header();
const char* attainment_header();

}  // namespace ismc::bench
