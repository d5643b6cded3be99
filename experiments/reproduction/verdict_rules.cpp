#include "experiments/reproduction/verdict_rules.hpp"

#include <cmath>

#include "core/util/format.hpp"

namespace ismc::repro {

std::vector<std::string> verdict_rule_text() {
  const std::string eq = format_number(100 * kEqualWithin, 3);
  return {
      "**A (per axis).** A claim about the six axes is *reproduced* when its own metric holds in "
      "at least 5 of 6 axes (10 of 12 for two comparisons), *partly* in 3 or 4 (at least half), "
      "*not reproduced* otherwise.",
      "**B (several parts).** A claim made of several scalar statements (e.g. switching-part "
      "RMS, energy and total variation) is *reproduced* when every part holds, *partly* when "
      "some do, *not reproduced* when none does.",
      "**C (magnitude).** A claim with a magnitude word is *reproduced* when the magnitude holds, "
      "*partly* when only the direction holds, *not reproduced* otherwise.",
      "**M (words as numbers).** \"smaller\", \"less\", \"reduces\": lower by more than " + eq +
          " % (within " + eq + " % counts as equal); \"slightly bigger\": at most " +
          format_number(kSlightlyMax, 3) + " times; \"much\": a factor of at least " +
          format_number(kMuchMin, 3) + "; \"reasonable performance\": at most slightly worse.",
      "**E (effort).** Control effort is judged on the switching part u1 (RMS, energy and total "
      "variation), which is what the controllers change; the total leg force is dominated by the "
      "feed-forward, equal for every controller, and is shown beside it."};
}

std::string axes_verdict(int holds, int of) {
  if (of <= 0) return kNotReproduced;
  if (6 * holds >= 5 * of) return kReproduced;
  if (2 * holds >= of) return kPartly;
  return kNotReproduced;
}

std::string parts_verdict(int holds, int of) {
  if (of > 0 && holds >= of) return kReproduced;
  return holds > 0 ? kPartly : kNotReproduced;
}

bool smaller(double a, double b) { return a < (1.0 - kEqualWithin) * b; }
bool much_smaller(double a, double b) { return a > 0 ? b / a >= kMuchMin : b > 0; }
bool at_most_slightly_bigger(double a, double b) { return a <= kSlightlyMax * b; }

std::string magnitude_verdict(bool direction, bool magnitude) {
  if (magnitude && direction) return kReproduced;
  return direction ? kPartly : kNotReproduced;
}

}  // namespace ismc::repro
