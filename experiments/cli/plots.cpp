#include "experiments/cli/plots.hpp"

#include <cstdlib>
#include <filesystem>

#include "core/util/errors.hpp"

namespace ismc::cli {

void run_plot_script(const std::string& script, const std::string& dir) {
  // Debian's interpreter has python3-matplotlib; a user's PATH may put another python3 first
  const std::string python =
      std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const std::string cmd =
      python + " '" + std::string(ISMC_PLOTS_DIR) + "/" + script + "' '" + dir + "'";
  if (std::system(cmd.c_str()) != 0)
    throw RuntimeFailure("plotting failed: " + cmd + " (needs python3-matplotlib)");
}

}  // namespace ismc::cli
