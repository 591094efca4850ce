// Tests of astro/time/epoch.hpp: ISO-8601 parsing, Julian dates, epoch arithmetic, IAU-82 GMST.
#include "astro/time/epoch.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace ffsim::astro::time {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

TEST(Epoch, ParsesIsoUtc) {
  auto e = Epoch::parse_iso8601("2025-01-01T00:00:00Z");
  ASSERT_TRUE(e) << e.error().message;
  // MJD of 2025-01-01 is 60676 (JD 2460676.5): exact integer arithmetic.
  EXPECT_EQ(e->mjd_day(), 60676);
  EXPECT_EQ(e->seconds_of_day(), 0.0);
  EXPECT_DOUBLE_EQ(e->julian_date(), 2460676.5);
  auto f = Epoch::parse_iso8601("2025-01-01T12:34:56.250+00:00");
  ASSERT_TRUE(f) << f.error().message;
  EXPECT_DOUBLE_EQ(f->seconds_of_day(), 12 * 3600 + 34 * 60 + 56.25);
  EXPECT_EQ(f->to_iso8601(), "2025-01-01T12:34:56.250Z");
}

TEST(Epoch, RejectsBadText) {
  for (const char* bad : {"", "2025-01-01", "2025-13-01T00:00:00Z", "2025-02-29T00:00:00Z",
                          "2025-01-01T24:00:00Z", "2025-01-01T00:60:00Z", "2025-01-01T00:00:60Z",
                          "2025-01-01T00:00:00", "2025-01-01 00:00:00Z", "2025-01-01T00:00:00+01:00",
                          "2025-1-01T00:00:00Z", "2025-01-01T00:00:00.Z", "abcd-01-01T00:00:00Z"}) {
    auto e = Epoch::parse_iso8601(bad);
    EXPECT_FALSE(e) << bad;
    if (!e) {
      EXPECT_EQ(e.error().code, ErrorCode::parse_error) << bad;
    }
  }
  EXPECT_TRUE(Epoch::parse_iso8601("2024-02-29T00:00:00Z"));  // leap year
}

TEST(Epoch, JulianDateMatchesPublished) {
  // [Vallado2013] Example 3-4: 1996 Oct 26, 14:20:00 UT → JD 2450383.09722222 (printed to 8 decimals → 1e-8).
  auto e = Epoch::from_calendar({1996, 10, 26, 14, 20, 0.0});
  ASSERT_TRUE(e);
  EXPECT_NEAR(e->julian_date(), 2450383.09722222, 1e-8);
  // J2000.0 = 2000-01-01T12:00:00 ↔ JD 2451545.0 by definition (exact).
  auto j2000 = Epoch::parse_iso8601("2000-01-01T12:00:00Z");
  ASSERT_TRUE(j2000);
  EXPECT_EQ(j2000->days_since_j2000(), 0.0);
  const Epoch back = Epoch::from_julian_date(2451545.0, 0.25);
  EXPECT_EQ(back.to_iso8601(), "2000-01-01T18:00:00.000Z");
}

TEST(Epoch, SecondsArithmeticIsExactAcrossDays) {
  auto e0 = Epoch::parse_iso8601("2025-12-31T23:59:30Z");
  ASSERT_TRUE(e0);
  const Epoch e1 = e0->plus_seconds(45.5);
  EXPECT_EQ(e1.to_iso8601(), "2026-01-01T00:00:15.500Z");
  EXPECT_DOUBLE_EQ(e1.seconds_since(*e0), 45.5);
  const Epoch e2 = e0->plus_seconds(-86400.0 * 400.0);
  EXPECT_DOUBLE_EQ(e0->seconds_since(e2), 86400.0 * 400.0);
  // A year of 10 s steps accumulates no error when each epoch is built from the start (seconds past epoch).
  const Epoch e3 = e0->plus_seconds(3.15576e7);
  EXPECT_NEAR(e3.seconds_since(*e0), 3.15576e7, 1e-9);
}

TEST(Gmst, MatchesVallado3_5) {
  // [Vallado2013] Example 3-5: 1992 Aug 20, 12:14:00 UT1 → GMST = 152.578787810° (printed to 1e-9 deg).
  // Tolerance 1e-7 deg (0.02 ms of time): the JD is held split, so only the series' double arithmetic
  // remains.
  auto e = Epoch::from_calendar({1992, 8, 20, 12, 14, 0.0});
  ASSERT_TRUE(e);
  EXPECT_NEAR(gmst_rad(*e) * kRadToDeg, 152.578787810, 1e-7);
}

TEST(Gmst, MatchesJ2000Value) {
  // IAU-82 at J2000.0 (2000-01-01 12:00 UT1): 18h41m50.54841s = 280.46061837504° (the constant term, exact).
  auto e = Epoch::parse_iso8601("2000-01-01T12:00:00Z");
  ASSERT_TRUE(e);
  EXPECT_NEAR(gmst_rad(*e) * kRadToDeg, 280.46061837504, 1e-9);
}

}  // namespace
}  // namespace ffsim::astro::time
