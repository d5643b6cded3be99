#pragma once
// Numbers in messages and reports: the shortest text at a number of significant digits, one of
// the named precisions below (what the number is for decides how many digits it shows; committed
// outputs were written with these, so a name's value never changes).
#include <sstream>
#include <stdexcept>
#include <string>

namespace ismc {

namespace digits {
inline constexpr int coarse = 3;       // verdict rules, ETAs: a reader's estimate
inline constexpr int table = 4;        // report tables, R², timings
inline constexpr int summary = 6;      // suite and landscape tables, physical values in messages
inline constexpr int value = 10;       // parameters and fitness terms in messages and files
inline constexpr int check = 12;       // scenario consistency checks
inline constexpr int decimal = 15;     // a decimal as written in a file reads back the same
inline constexpr int round_trip = 17;  // a double reads back bit for bit
}  // namespace digits

inline std::string format_number(double v, int significant = digits::value) {
  std::ostringstream os;
  os.precision(significant);
  os << v;
  return os.str();
}

// A fraction as a percentage: 0.957 -> "95.7 %".
inline std::string format_percent(double fraction, int significant = digits::coarse) {
  return format_number(100 * fraction, significant) + " %";
}

// The shortest text that reads back as exactly v (15 to 17 significant digits).
inline std::string format_round_trip(double v) {
  for (int p = digits::decimal;; ++p) {
    const std::string s = format_number(v, p);
    if (p == digits::round_trip || std::stod(s) == v) return s;
  }
}

}  // namespace ismc
