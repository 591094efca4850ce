// astro/formation/reference_orbit: the formation reference (virtual chief) carried with the J2 secular rates.
#include "astro/formation/reference_orbit.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "astro/constants.hpp"

namespace ffsim::astro::formation {
namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

// The demo's reference, 500 km at i = 97.4°, is a sun-synchronous orbit: its node advances 360° per tropical
// year, 0.98565°/day (the definition of sun-synchronism). First-order J2 alone gives 0.9871°/day here,
// 0.15 % off (J2² and the higher zonals move the sun-synchronous inclination of 500 km by a few hundredths
// of a degree); 0.5 % is that with margin.
TEST(ReferenceOrbit, DemoNodeAdvancesAtTheSunSynchronousRate) {
  const ReferenceOrbit ref{{6878137.0, 0.0, 97.4 * kDeg, 0.0, 0.0, 0.0}, 100.0};
  const auto m = reference_mean_at(ref, 100.0 + 86400.0, kEgm96);
  EXPECT_NEAR(m.raan_rad / kDeg, 360.0 / 365.2422, 0.005 * 0.98565);
  EXPECT_EQ(m.a_m, ref.mean.a_m);
  EXPECT_EQ(m.i_rad, ref.mean.i_rad);
  const auto at_epoch = reference_mean_at(ref, 100.0, kEgm96);
  EXPECT_EQ(at_epoch.raan_rad, 0.0);
  EXPECT_EQ(at_epoch.mean_anomaly_rad, 0.0);
}

// reference_from_state inverts reference_state_at: the osculating → mean map is iterated to the fixed point
// of the same first-order App. E map (tolerance 1e-13 on |Δa|/a and angles), so the mean orbit comes back to
// ~1e-12 relative: 1e-5 m on a, 1e-11 rad on angles allow for the Kepler solves and the ECI round trip.
TEST(ReferenceOrbit, FromStateInvertsStateAt) {
  const ReferenceOrbit ref{{6878137.0, 0.001, 97.4 * kDeg, 10.0 * kDeg, 30.0 * kDeg, 40.0 * kDeg}, 0.0};
  for (const double t : {0.0, 1234.5, 20000.0}) {
    const auto eci = reference_state_at(ref, t, kEgm96);
    ASSERT_TRUE(eci) << eci.error().message;
    const auto back = reference_from_state(*eci, t, kEgm96);
    ASSERT_TRUE(back) << back.error().message;
    const auto want = reference_mean_at(ref, t, kEgm96);
    EXPECT_EQ(back->t_epoch_s, t);
    EXPECT_NEAR(back->mean.a_m, want.a_m, 1e-5);
    EXPECT_NEAR(back->mean.e, want.e, 1e-11);
    EXPECT_NEAR(back->mean.i_rad, want.i_rad, 1e-11);
    EXPECT_NEAR(std::remainder(back->mean.raan_rad - want.raan_rad, 2 * std::numbers::pi), 0.0, 1e-11);
    EXPECT_NEAR(std::remainder(
                    back->mean.argp_rad + back->mean.mean_anomaly_rad - want.argp_rad - want.mean_anomaly_rad,
                    2 * std::numbers::pi),
                0.0, 1e-10);
  }
}

}  // namespace
}  // namespace ffsim::astro::formation
