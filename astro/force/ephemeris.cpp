#include "astro/force/ephemeris.hpp"

#include <cmath>
#include <numbers>

namespace ffsim::astro::force {
namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kArcsec = kDeg / 3600.0;
double deg_mod(double x_deg) { return std::fmod(x_deg, 360.0) * kDeg; }
}  // namespace

EclipticPosition sun_ecliptic(double t) {
  const double m = deg_mod(357.5256 + 35999.049 * t);
  const double lon = 282.9400 * kDeg + m + (6892.0 * std::sin(m) + 72.0 * std::sin(2.0 * m)) * kArcsec;
  const double r_km = (149.619 - 2.499 * std::cos(m) - 0.021 * std::cos(2.0 * m)) * 1e6;
  return {lon, 0.0, r_km * 1e3};
}

EclipticPosition moon_ecliptic(double t) {
  const double l0 = deg_mod(218.31617 + 481267.88088 * t - 1.3972 * t);
  const double l = deg_mod(134.96292 + 477198.86753 * t);
  const double lp = deg_mod(357.52543 + 35999.04944 * t);
  const double f = deg_mod(93.27283 + 483202.01873 * t);
  const double d = deg_mod(297.85027 + 445267.11135 * t);
  using std::cos;
  using std::sin;
  const double dlon = 22640.0 * sin(l) + 769.0 * sin(2.0 * l) - 4586.0 * sin(l - 2.0 * d) +
                      2370.0 * sin(2.0 * d) - 668.0 * sin(lp) - 412.0 * sin(2.0 * f) -
                      212.0 * sin(2.0 * l - 2.0 * d) - 206.0 * sin(l + lp - 2.0 * d) +
                      192.0 * sin(l + 2.0 * d) - 165.0 * sin(lp - 2.0 * d) + 148.0 * sin(l - lp) -
                      125.0 * sin(d) - 110.0 * sin(l + lp) - 55.0 * sin(2.0 * f - 2.0 * d);
  const double lon = l0 + dlon * kArcsec;
  const double lat = (18520.0 * sin(f + lon - l0 + (412.0 * sin(2.0 * f) + 541.0 * sin(lp)) * kArcsec) -
                      526.0 * sin(f - 2.0 * d) + 44.0 * sin(l + f - 2.0 * d) - 31.0 * sin(-l + f - 2.0 * d) -
                      25.0 * sin(-2.0 * l + f) - 23.0 * sin(lp + f - 2.0 * d) + 21.0 * sin(-l + f) +
                      11.0 * sin(-lp + f - 2.0 * d)) *
                     kArcsec;
  const double r_km = 385000.0 - 20905.0 * cos(l) - 3699.0 * cos(2.0 * d - l) - 2956.0 * cos(2.0 * d) -
                      570.0 * cos(2.0 * l) + 246.0 * cos(2.0 * l - 2.0 * d) - 205.0 * cos(lp - 2.0 * d) -
                      171.0 * cos(l + 2.0 * d) - 152.0 * cos(l + lp - 2.0 * d);
  return {lon, lat, r_km * 1e3};
}

Vec3 ecliptic_to_equatorial(const EclipticPosition& p, double eps) {
  const double cb = std::cos(p.latitude_rad), sb = std::sin(p.latitude_rad);
  const double x = p.distance_m * cb * std::cos(p.longitude_rad);
  const double y = p.distance_m * cb * std::sin(p.longitude_rad);
  const double z = p.distance_m * sb;
  const double ce = std::cos(eps), se = std::sin(eps);
  return Vec3(x, ce * y - se * z, se * y + ce * z);
}

Vec3 sun_position_j2000_m(const time::Epoch& epoch) {
  return ecliptic_to_equatorial(sun_ecliptic(epoch.julian_centuries_since_j2000()),
                                kObliquityJ2000_deg * kDeg);
}

Vec3 moon_position_j2000_m(const time::Epoch& epoch) {
  return ecliptic_to_equatorial(moon_ecliptic(epoch.julian_centuries_since_j2000()),
                                kObliquityJ2000_deg * kDeg);
}

}  // namespace ffsim::astro::force
