#include "core/design/termination.hpp"

#include <array>
#include <utility>

namespace ismc {
namespace {

constexpr std::array<std::pair<Termination, const char*>, 10> kNames{{
    {Termination::finished, "finished"},
    {Termination::budget, "budget"},
    {Termination::wall_time, "wall_time"},
    {Termination::interrupted, "interrupted"},
    {Termination::converged, "converged"},
    {Termination::max_iterations, "max_iterations"},
    {Termination::max_generations, "max_generations"},
    {Termination::stalled, "stalled"},
    {Termination::failed, "failed"},
    {Termination::unsupported, "unsupported"},
}};

}  // namespace

const char* to_string(Termination t) {
  for (const auto& [value, name] : kNames)
    if (value == t) return name;
  return "unknown";
}

std::optional<Termination> termination_from_string(std::string_view name) {
  for (const auto& [value, name_of] : kNames)
    if (name == name_of) return value;
  return std::nullopt;
}

std::vector<std::string> termination_names() {
  std::vector<std::string> names;
  for (const auto& entry : kNames) names.emplace_back(entry.second);
  return names;
}

}  // namespace ismc
