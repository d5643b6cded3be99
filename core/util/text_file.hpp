#pragma once
// The whole text of a file: the one reader of run folders, suite files and results.
#include <fstream>
#include <sstream>
#include <string>

namespace ismc {

// The file's bytes; empty if it cannot be opened (a caller that needs the file checks first).
inline std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace ismc
