// Boundary-layer occupancy (issue 11, acceptance 3): max |s_i|/phi per axis and the fraction of
// control samples with some |s_i| > phi. A layer far wider than s never saturates (occupancy 0);
// the sign law (phi = 0) is "outside" whenever s != 0, i.e. at every sample after the first.
// Each metric is also recomputed from the logged time series (every sample is logged on the
// quick scenario), independently of the accumulator.
#include <gtest/gtest.h>

#include "core/control/controller_registry.hpp"
#include "core/io/scenario.hpp"
#include "core/sim/simulation.hpp"

namespace ismc {
namespace {

SimulationResult run(const std::string& controller, const std::string& phi) {
  const Scenario s = load_scenario("experiments/scenarios/quick.yaml",
                                   {"controllers." + controller + ".phi=" + phi});
  const ClosedLoop loop(s);
  auto c = make_controller(s, loop.nominal(), controller);
  RunOptions opt;
  opt.log = true;
  return loop.run(*c, opt);
}

// from the series: (max_t |s_i| per axis, fraction of samples with max_i |s_i| > phi)
std::pair<Vec6, double> from_series(const TimeSeries& ts, double phi) {
  Vec6 m = Vec6::Zero();
  long outside = 0;
  for (const Vec6& s : ts.s) {
    m = m.cwiseMax(s.cwiseAbs());
    outside += s.cwiseAbs().maxCoeff() > phi;
  }
  return {m, static_cast<double>(outside) / ts.s.size()};
}

TEST(Occupancy, HugeBoundaryLayerIsNeverLeft) {
  for (const char* c : {"task-ismc", "hybrid-ismc"}) {
    const SimulationResult r = run(c, "1e6");
    ASSERT_TRUE(r.ok()) << c << ": " << r.reason();
    ASSERT_EQ(static_cast<long>(r.series.s.size()), r.metrics.samples) << c;
    const auto [max_s, outside] = from_series(r.series, 1e6);
    EXPECT_EQ(r.metrics.time_outside_layer, 0.0) << c;
    EXPECT_EQ(outside, 0.0) << c;
    for (int i = 0; i < 6; ++i) {
      EXPECT_GT(max_s[i], 0.0) << c << " axis " << i;  // s moves: the ratio is not trivially 0
      EXPECT_LT(r.metrics.max_abs_s_over_phi[i], 1e-3) << c << " axis " << i;
      EXPECT_NEAR(r.metrics.max_abs_s_over_phi[i], max_s[i] / 1e6, 1e-15) << c;
    }
  }
}

TEST(Occupancy, SignLawIsOutsideTheLayerAtEverySampleButTheFirst) {
  for (const char* c : {"task-ismc", "hybrid-ismc"}) {
    const SimulationResult r = run(c, "0");
    ASSERT_TRUE(r.ok()) << c << ": " << r.reason();
    const auto [max_s, outside] = from_series(r.series, 0.0);
    const double n = static_cast<double>(r.metrics.samples);
    EXPECT_GE(r.metrics.time_outside_layer, (n - 1) / n - 1e-12) << c;  // s(0) = 0 exactly
    EXPECT_DOUBLE_EQ(r.metrics.time_outside_layer, outside) << c;
    for (int i = 0; i < 6; ++i) EXPECT_TRUE(std::isinf(r.metrics.max_abs_s_over_phi[i])) << c;
  }
}

// The paper's phi = 1 sits in between: a value the two bounds above do not force.
TEST(Occupancy, PaperBoundaryLayerRatioMatchesTheSeries) {
  const SimulationResult r = run("task-ismc", "1");
  ASSERT_TRUE(r.ok()) << r.reason();
  const auto [max_s, outside] = from_series(r.series, 1.0);
  EXPECT_DOUBLE_EQ(r.metrics.time_outside_layer, outside);
  for (int i = 0; i < 6; ++i) EXPECT_DOUBLE_EQ(r.metrics.max_abs_s_over_phi[i], max_s[i]);
}

}  // namespace
}  // namespace ismc
