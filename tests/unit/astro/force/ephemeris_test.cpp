// Tests of astro/force/ephemeris.hpp (the [MontenbruckGill2000] Sec. 3.3.2 low-precision Sun and Moon) against
// [Vallado2013]'s numbered examples. The examples give mean-of-date (MOD) vectors: the J2000 series are taken to
// the equinox and ecliptic of date here by the general precession in longitude, 1.3972° T (the term the Moon's L0
// subtracts), and the obliquity of date 23.439291° − 0.0130042° T.
#include "astro/force/ephemeris.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

#include "astro/time/sun.hpp"

namespace ffsim::astro::force {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

time::Epoch at(const char* iso) {
  auto e = time::Epoch::parse_iso8601(iso);
  EXPECT_TRUE(e) << iso;
  return *e;
}

Vec3 of_date(EclipticPosition p, double t) {
  p.longitude_rad += 1.3972 * t * kDeg;
  return ecliptic_to_equatorial(p, (23.439291 - 0.0130042 * t) * kDeg);
}

double angle_deg(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)) / kDeg; }

// [Vallado2013] Example 5-1 (Sun position, Alg. 29): 2006 April 2, 00:00 UTC, r⊙ = 0.9771945 I + 0.1924424 J
// + 0.0834308 K AU (MOD). (The example's date is 2006, not 1994: recomputing Alg. 29 for 2006-04-02 00:00
// reproduces it to 1e-6 AU; for 1994-04-02 Alg. 29 gives (0.977564, 0.191001, 0.082812).) The M&G series
// differs here by 0.015° and 1e-6 in distance; the tolerance, 0.05° in direction and 1e-3 in distance, is the
// 0.1 % lower end of the accuracy M&G state for these formulae.
TEST(Ephemeris, SunVallado2013Example5_1) {
  const time::Epoch e = at("2006-04-02T00:00:00Z");
  const Vec3 r = of_date(sun_ecliptic(e.julian_centuries_since_j2000()), e.julian_centuries_since_j2000());
  const Vec3 ref = Vec3(0.9771945, 0.1924424, 0.0834308) * time::kAstronomicalUnit_m;
  EXPECT_LT(angle_deg(r, ref), 0.05);
  EXPECT_NEAR(r.norm() / ref.norm(), 1.0, 1e-3);
}

// [Vallado2013] Example 5-3 (Moon position, Alg. 31, the Almanac's low-precision Moon): 1994 April 28, 0:00 UT,
// r☾ = −134240.626 I − 311571.590 J − 126693.785 K km (MOD). Provenance: recomputed — evaluating Alg. 31 for
// that instant (JD 2449470.5, T = −0.0566 centuries) reproduces these digits to 1 m, which confirms the
// example's values. Alg. 31 itself is good to ~0.3° in longitude and 0.2° in latitude and its parallax to
// 0.003° (0.3 % of the distance); M&G's series (a few arcminutes, a few hundred km) differs from it by 0.11°
// and 82 km. Tolerances: 0.3° and 0.3 %, Alg. 31's own accuracy, the larger of the two theories' errors.
TEST(Ephemeris, MoonVallado2013Example5_3) {
  const time::Epoch e = at("1994-04-28T00:00:00Z");
  const double t = e.julian_centuries_since_j2000();
  const Vec3 r = of_date(moon_ecliptic(t), t);
  const Vec3 ref = Vec3(-134240.626, -311571.590, -126693.785) * 1e3;
  EXPECT_LT(angle_deg(r, ref), 0.3);
  EXPECT_NEAR(r.norm() / ref.norm(), 1.0, 3e-3);
}

// The two Suns of the project (astro/time/sun.hpp, the Almanac's of date, good to 0.01°; this one, J2000) agree
// once the precession is applied, up to the drift of M&G's series: it keeps the longitude of perihelion fixed at
// 282.94° in the J2000 ecliptic, where it moves 1.7195 − 1.3970 = 0.32°/century (the perihelion's motion of date
// less the precession): 0.08° by 2025, within the series' stated 0.1–1 %. Tolerance 0.015° + 0.33° |T|.
TEST(Ephemeris, SunAgreesWithTheAlmanacSunOfDate) {
  for (const char* iso :
       {"2000-03-20T00:00:00Z", "2012-07-01T06:00:00Z", "2025-01-01T00:00:00Z", "2030-10-15T18:00:00Z"}) {
    const time::Epoch e = at(iso);
    const double t = e.julian_centuries_since_j2000();
    EXPECT_LT(angle_deg(of_date(sun_ecliptic(t), t), time::sun_position_eci_m(e)), 0.015 + 0.33 * std::abs(t))
        << iso;
    EXPECT_NEAR(sun_ecliptic(t).distance_m / time::sun_position_eci_m(e).norm(), 1.0, 2e-4) << iso;
  }
}

// Exact properties: the Moon's distance stays within its perigee/apogee extremes (356 400 … 406 700 km, the
// published range of the 20th–21st centuries) and its latitude within the 5.15° ± 0.15° inclination, over a
// year sampled every 6 h; the J2000 Sun lies in the J2000 ecliptic (β = 0 → z = y tan ε).
TEST(Ephemeris, MoonDistanceAndLatitudeBounds) {
  const time::Epoch e0 = at("2025-01-01T00:00:00Z");
  for (int k = 0; k < 4 * 365; ++k) {
    const EclipticPosition m = moon_ecliptic(e0.plus_seconds(k * 21600.0).julian_centuries_since_j2000());
    EXPECT_GT(m.distance_m, 356.4e6);
    EXPECT_LT(m.distance_m, 406.7e6);
    EXPECT_LT(std::abs(m.latitude_rad), 5.31 * kDeg);
  }
  const Vec3 s = sun_position_j2000_m(e0);
  EXPECT_NEAR(s.z(), s.y() * std::tan(kObliquityJ2000_deg * kDeg), 1e-9 * s.norm());
}

}  // namespace
}  // namespace ffsim::astro::force
