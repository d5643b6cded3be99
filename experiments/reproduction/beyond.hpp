#pragma once
// What the reproduction adds beyond the paper's own experiments (docs/reproduction.md#beyond-the-
// paper), each a REPORT.md section: the true unmatched perturbation against the paper's estimate
// (why the C1 pull comes from noise), the paper's gains on lagging leg actuators, and, read from
// the committed suites, the designed hybrid ISMC and the two controllers' fronts.
#include <ostream>
#include <string>
#include <vector>

#include "core/design/scenario.hpp"

namespace ismc::repro {

// The paper's fitness at two points, once with u_m (the estimate) and once with unmatched_true.
struct UnmatchedRow {
  std::string point;  // "paper gains", "C1 = lower bound"
  double c1 = 0;
  double um = 0, um_true = 0;    // the two terms
  double f_est = 0, f_true = 0;  // fitness with [c_s, unmatched] and with [c_s, unmatched_true]
};

// The paper's task-space ISMC gains on legs with a first-order force lag (10 kN limit).
struct ActuatorRow {
  double bandwidth = 0;  // Hz; 0: ideal legs
  bool ok = true;
  std::string reason;
  double rmse_x = 0, rmse_gamma = 0, tv_u1 = 0;
};

struct Beyond {
  std::vector<UnmatchedRow> unmatched;
  std::vector<ActuatorRow> actuators;
};

Beyond beyond_the_paper(const Scenario& s, int threads);

// The REPORT.md sections: from the rows above, and from the committed suites' run files
// (`controllers_suite`: results/suites/controllers; `fronts_suite`: results/suites/fronts;
// `all_fronts`: results/fronts/all-controllers),
// which say so when a folder is missing or unfinished.
void unmatched_true_section(std::ostream& md, const Beyond& b);
void actuator_section(std::ostream& md, const Beyond& b);
void designed_hybrid_section(std::ostream& md, const std::string& controllers_suite);
void fronts_section(std::ostream& md, const std::string& fronts_suite);
// The four controllers' fronts on tracking against leg-force chattering, on the full task and
// held out, from the summary.json of benchmarks/fronts/all_controllers.py.
void all_fronts_section(std::ostream& md, const std::string& all_fronts);

}  // namespace ismc::repro
