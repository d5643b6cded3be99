#pragma once
// Figures are drawn by the matplotlib scripts in experiments/plots/.
#include <string>

namespace ismc::cli {
// Run experiments/plots/<script> on a result directory; RuntimeFailure if it fails.
void run_plot_script(const std::string& script, const std::string& dir);
}  // namespace ismc::cli
