// The kernel's sine, cosine and tanh (core/sim/lane_math.hpp) against the C library, an
// implementation that shares no code with them (glibc's, correctly rounded or within 1 ulp on
// these ranges), and across lane types: the plain one lane and every instruction set of the
// machine must give the same bits.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>

#include "core/sim/lockstep.hpp"

namespace ismc {
namespace {

// Distance in units in the last place between two finite doubles of the same sign region.
double ulps(double a, double b) {
  if (a == b) return 0;
  std::int64_t ia, ib;
  std::memcpy(&ia, &a, sizeof a);
  std::memcpy(&ib, &b, sizeof b);
  if (ia < 0) ia = INT64_MIN - ia;
  if (ib < 0) ib = INT64_MIN - ib;
  return std::abs(static_cast<double>(ia - ib));
}

// The kernel's arguments: Euler angles of a few radians (sin, cos), leg rates over the Coulomb
// velocity up to the kernel's saturation at 19.1 (tanh); a wide sample, and the edges of the
// reduction and of tanh's two forms.
std::vector<double> arguments() {
  std::vector<double> x;
  std::mt19937_64 rng(20261217);
  std::uniform_real_distribution<double> u(-20.0, 20.0);
  for (int i = 0; i < 200000; ++i) x.push_back(u(rng));
  std::uniform_real_distribution<double> small(-1e-3, 1e-3);
  for (int i = 0; i < 20000; ++i) x.push_back(small(rng));
  for (double e : {0.0, 1e-300, 1e-8, 0.625, std::nextafter(0.625, 0.0), M_PI_4, M_PI_2, M_PI,
                   3 * M_PI_2, 19.1})
    for (double v : {e, -e}) x.push_back(v);
  return x;
}

TEST(LaneMath, SineCosineAndTanhAreWithinTwoUlpsOfTheCLibraryOnTheKernelsRange) {
  if (simd_set() == SimdSet::none) GTEST_SKIP() << "this build has no lock-step evaluator";
  const std::vector<double> x = arguments();
  const LaneMath m = probe_lane_math(x, SimdSet::none);
  double worst_sin = 0, worst_cos = 0, worst_tanh = 0, abs_sin = 0, abs_cos = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    // near a zero of sin or cos an absolute error is what a reduction by pi/2 can keep
    const double s = std::sin(x[i]), c = std::cos(x[i]);
    (std::abs(s) > 1e-3 ? worst_sin : abs_sin) =
        std::max(std::abs(s) > 1e-3 ? worst_sin : abs_sin,
                 std::abs(s) > 1e-3 ? ulps(m.sin[i], s) : std::abs(m.sin[i] - s));
    (std::abs(c) > 1e-3 ? worst_cos : abs_cos) =
        std::max(std::abs(c) > 1e-3 ? worst_cos : abs_cos,
                 std::abs(c) > 1e-3 ? ulps(m.cos[i], c) : std::abs(m.cos[i] - c));
    worst_tanh = std::max(worst_tanh, ulps(m.tanh[i], std::tanh(x[i])));
  }
  RecordProperty("sin_ulps", std::to_string(worst_sin));
  RecordProperty("cos_ulps", std::to_string(worst_cos));
  RecordProperty("tanh_ulps", std::to_string(worst_tanh));
  std::cout << "largest error: sin " << worst_sin << " ulp, cos " << worst_cos << " ulp, tanh "
            << worst_tanh << " ulp; near zeros sin " << abs_sin << ", cos " << abs_cos << "\n";
  EXPECT_LE(worst_sin, 2.0);
  EXPECT_LE(worst_cos, 2.0);
  EXPECT_LE(worst_tanh, 2.0);
  // |x| <= 20: the reduced argument's error is about 2^-53 k (pi/2) ulp(DP3)
  EXPECT_LE(abs_sin, 1e-16);
  EXPECT_LE(abs_cos, 1e-16);
}

TEST(LaneMath, EveryLaneTypeGivesTheOneLanesBits) {
  if (simd_set() == SimdSet::none) GTEST_SKIP() << "this build has no lock-step evaluator";
  std::vector<double> x = arguments();
  x.resize(20003);  // not a multiple of any width: the last pack is partial
  const LaneMath one = probe_lane_math(x, SimdSet::none);
  for (SimdSet set : {SimdSet::sse2, SimdSet::avx2, SimdSet::avx512}) {
    if (static_cast<int>(set) > static_cast<int>(simd_set())) {
      std::cout << "[ skipped  ] " << to_string(set) << ": not on this machine or build\n";
      continue;
    }
    const LaneMath m = probe_lane_math(x, set);
    EXPECT_EQ(std::memcmp(m.sin.data(), one.sin.data(), x.size() * sizeof(double)), 0)
        << to_string(set);
    EXPECT_EQ(std::memcmp(m.cos.data(), one.cos.data(), x.size() * sizeof(double)), 0)
        << to_string(set);
    EXPECT_EQ(std::memcmp(m.tanh.data(), one.tanh.data(), x.size() * sizeof(double)), 0)
        << to_string(set);
  }
}

}  // namespace
}  // namespace ismc
