#include "core/design/bound_diagnostics.hpp"

#include <cmath>
#include <sstream>

namespace ismc {

BoundDiagnostics find_active_bounds(const std::vector<double>& x, const std::vector<double>& lower,
                                    const std::vector<double>& upper, double tolerance) {
  BoundDiagnostics d;
  d.tolerance = tolerance;
  for (std::size_t i = 0; i < x.size() && i < lower.size() && i < upper.size(); ++i) {
    const double width = upper[i] - lower[i];
    if (!(width > 0)) continue;  // a fixed variable has no inside
    const double near = tolerance * width;
    ActiveBound b;
    b.index = static_cast<int>(i);
    b.name = "x_" + std::to_string(i + 1);
    b.value = x[i];
    // the nearer bound, if within reach
    if (x[i] - lower[i] <= near && x[i] - lower[i] <= upper[i] - x[i]) {
      b.side = "lower";
      b.bound = lower[i];
    } else if (upper[i] - x[i] <= near) {
      b.side = "upper";
      b.bound = upper[i];
    } else {
      continue;
    }
    d.active.push_back(b);
  }
  return d;
}

BoundDiagnostics diagnose_bounds(const Objective& objective, const Point& x, double f_x, bool probe,
                                 double tolerance, double step) {
  const auto& lo = objective.lower();
  const auto& hi = objective.upper();
  BoundDiagnostics d = find_active_bounds(x, lo, hi, tolerance);
  d.step = step;
  for (auto& b : d.active) b.name = objective.variable_names()[b.index];
  if (!probe || d.active.empty()) return d;
  std::vector<Point> pts;
  for (const auto& b : d.active) {
    Point p = x;
    const double h = step * (hi[b.index] - lo[b.index]);
    p[b.index] = b.side == "lower" ? std::min(x[b.index] + h, hi[b.index])
                                   : std::max(x[b.index] - h, lo[b.index]);
    pts.push_back(p);
  }
  const std::vector<Evaluation> ev = objective.evaluate_batch(pts);
  d.evaluations = static_cast<long>(ev.size());
  for (std::size_t k = 0; k < d.active.size(); ++k) {
    d.active[k].probed = true;
    d.active[k].inward_fitness = ev[k].fitness;
    d.active[k].binds = ev[k].fitness < f_x;
  }
  return d;
}

nlohmann::json to_json(const BoundDiagnostics& d) {
  nlohmann::json j;
  j["tolerance"] = d.tolerance;
  j["step"] = d.step;
  j["diagnostic_evaluations"] = d.evaluations;
  j["count"] = d.active.size();
  j["variables"] = nlohmann::json::array();
  long binding = 0;
  bool probed = false;
  for (const auto& b : d.active) {
    nlohmann::json v = {{"name", b.name}, {"side", b.side}, {"value", b.value}, {"bound", b.bound}};
    if (b.probed) {
      v["binds"] = b.binds;
      v["inward_fitness"] = b.inward_fitness;
      binding += b.binds;
      probed = true;
    } else {
      v["binds"] = nullptr;  // not probed (ismc design without --diagnose-bounds)
    }
    j["variables"].push_back(v);
  }
  j["binding"] = probed ? nlohmann::json(binding) : nlohmann::json(nullptr);
  j["note"] =
      "on a bound: within tolerance x box width; binds: a step of `step` x box width "
      "inward lowers the fitness; diagnostic evaluations are not part of `evaluations`";
  return j;
}

std::string bound_warning(const BoundDiagnostics& d, int dimension) {
  const int n = static_cast<int>(d.active.size());
  if (dimension <= 0 || 2 * n <= dimension) return {};
  int lower = 0;
  for (const auto& b : d.active) lower += b.side == "lower";
  std::ostringstream os;
  os << "design: warning: " << n << " of " << dimension << " variables end on a bound (" << lower
     << " lower, " << n - lower << " upper): the box, not the fitness, may decide this design "
     << "(see active_bounds in result.json)";
  return os.str();
}

}  // namespace ismc
