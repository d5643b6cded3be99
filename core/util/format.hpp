#pragma once
// Numbers in messages and reports: shortest text at a given number of significant digits.
#include <sstream>
#include <string>

namespace ismc {

inline std::string format_number(double v, int significant = 10) {
  std::ostringstream os;
  os.precision(significant);
  os << v;
  return os.str();
}

}  // namespace ismc
