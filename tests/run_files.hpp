#pragma once
// Counting the finished runs of a suite folder (a run is finished when its result.json exists).
#include <filesystem>

namespace ismc::test {

inline int count_results(const std::filesystem::path& dir) {
  int n = 0;
  if (!std::filesystem::exists(dir)) return 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    n += e.path().filename() == "result.json";
  return n;
}

}  // namespace ismc::test
