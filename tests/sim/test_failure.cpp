// A simulation failure is a value (kind, leg, value, limit, time) with one message(), the text
// every result records: the scalar loop and the lock-step kernels both report it, so the texts
// below are the ones committed results and histories hold.
#include <gtest/gtest.h>

#include <cmath>

#include "core/io/scenario.hpp"
#include "core/sim/failure.hpp"
#include "core/sim/simulation.hpp"

namespace ismc {
namespace {

TEST(SimulationFailure, EachKindHasTheMessageResultsRecord) {
  EXPECT_EQ(SimulationFailure{}.message(), "");
  EXPECT_FALSE(SimulationFailure{}.failed());
  EXPECT_EQ(SimulationFailure::fk_failed(0.25, 1.234567e-3, 1e-3).message(),
            "forward kinematics failed at t = 0.25 s (residual 0.00123457 m)");
  EXPECT_EQ(SimulationFailure::nonfinite_force(0.051).message(),
            "controller produced a non-finite leg force at t = 0.051 s");
  EXPECT_EQ(SimulationFailure::nonfinite_state(1.5).message(),
            "non-finite plant state at t = 1.5 s");
  const SimulationFailure leg = SimulationFailure::leg_length(2, 0.7654321, 0.43, 0.75, 0.126);
  EXPECT_EQ(leg.message(), "leg 3 length 0.765432 m outside [0.43, 0.75] m at t = 0.126 s");
  EXPECT_EQ(leg.kind, FailureKind::leg_length);
  EXPECT_EQ(leg.leg, 2);
  EXPECT_EQ(leg.lower, 0.43);
  EXPECT_EQ(leg.upper, 0.75);
  EXPECT_TRUE(leg.failed());
  EXPECT_EQ(SimulationFailure::condition(1234.5678, 1000, 2).message(),
            "Jacobian condition number 1234.57 above 1000 at t = 2 s");
}

class NanController : public Controller {
 public:
  void reset(const Measurement&, const TrajectoryPoint&) override {}
  Vec6 control(double t, const Measurement&, const TrajectoryPoint&) override {
    return t > 0.05 ? Vec6::Constant(std::nan("")) : Vec6::Constant(93.0);
  }
};

TEST(SimulationFailure, TheClosedLoopRecordsItsFailureAsAValueAndItsMessage) {
  const Scenario s = load_scenario("experiments/scenarios/quick.yaml");  // step 1e-3, control 1
  NanController c;
  const SimulationResult r = ClosedLoop(s).run(c);
  EXPECT_EQ(r.failure.kind, FailureKind::nonfinite_force);
  EXPECT_EQ(r.failure.time, 51 * 1e-3);  // the first control sample after 0.05 s
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.reason(), "controller produced a non-finite leg force at t = 0.051 s");
}

}  // namespace
}  // namespace ismc
