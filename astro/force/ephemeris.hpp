#pragma once
// Low-precision analytical geocentric positions of the Sun and the Moon, for the third-body and solar
// radiation pressure forces of the truth.
// Source: [MontenbruckGill2000] Sec. 3.3.2 "Low-precision solar and lunar coordinates" (equation numbers not
//   checked against the book here; the formulae are quoted from memory of that section and verified below by
//   reproducing [Vallado2013] Ex. 5-1 and Ex. 5-3, tests/unit/astro/force/ephemeris_test.cpp).
//   T = Julian centuries since J2000.
//   Sun (mean elements of the Earth–Sun orbit, J2000 ecliptic): Ω + ω = 282.9400°, M = 357.5256° + 35999.049° T,
//     λ = Ω + ω + M + 6892″ sin M + 72″ sin 2M, β = 0, r = (149.619 − 2.499 cos M − 0.021 cos 2M)·10⁶ km.
//   Moon (Brown's theory truncated): L0 = 218.31617° + 481267.88088° T − 1.3972° T (mean longitude, J2000),
//     l = 134.96292° + 477198.86753° T, l′ = 357.52543° + 35999.04944° T, F = 93.27283° + 483202.01873° T,
//     D = 297.85027° + 445267.11135° T; λ = L0 + 22640″ sin l + 769″ sin 2l − 4586″ sin(l − 2D) + 2370″ sin 2D
//     − 668″ sin l′ − 412″ sin 2F − 212″ sin(2l − 2D) − 206″ sin(l + l′ − 2D) + 192″ sin(l + 2D)
//     − 165″ sin(l′ − 2D) + 148″ sin(l − l′) − 125″ sin D − 110″ sin(l + l′) − 55″ sin(2F − 2D);
//     β = 18520″ sin(F + λ − L0 + 412″ sin 2F + 541″ sin l′) − 526″ sin(F − 2D) + 44″ sin(l + F − 2D)
//     − 31″ sin(−l + F − 2D) − 25″ sin(−2l + F) − 23″ sin(l′ + F − 2D) + 21″ sin(−l + F) + 11″ sin(−l′ + F − 2D);
//     r = 385000 − 20905 cos l − 3699 cos(2D − l) − 2956 cos 2D − 570 cos 2l + 246 cos(2l − 2D)
//     − 205 cos(l′ − 2D) − 171 cos(l + 2D) − 152 cos(l + l′ − 2D) km.
//   Equatorial = R_x(−ε) ecliptic, ε = 23.43929111° (J2000).
// Frame/units: EME2000 (the project's ECI, DESIGN §3), m. T is taken on the UTC scale (TT − UTC ≈ 69 s moves
//   the Moon by 0.01°, the Sun by 0.0008°: far below the accuracy).
// Validity: a few centuries about 2000; accuracy as [MontenbruckGill2000] states it for these series: Sun
//   ~0.1–1 %, Moon a few arcminutes in direction and a few hundred km in distance. Measured against the
//   Almanac Sun (astro/time/sun.hpp, 0.01°): the Sun's direction drifts 0.32°/century from 2000 (the series
//   holds the perihelion fixed in the J2000 ecliptic), 0.08° in 2025 — 1.3 s of eclipse timing at LEO.
// Not astro/time/sun.hpp: that one is the Almanac's Sun of date (Harris–Priester's bulge; kept so that the
//   drag results of today do not change); the forces here use the J2000 frame of the ECI.
#include "astro/time/epoch.hpp"
#include "astro/types.hpp"

namespace ffsim::astro::force {

// Gravitational parameters: DE405 values as tabulated by [MontenbruckGill2000] (Sun 1.32712440018e20,
// Moon = GM_Earth / 81.30056 = 4.902801e12 m³/s²).
inline constexpr double kGmSun_m3ps2 = 1.32712440018e20;
inline constexpr double kGmMoon_m3ps2 = 4.902801e12;
inline constexpr double kObliquityJ2000_deg = 23.43929111;

struct EclipticPosition {
  double longitude_rad = 0.0;  // λ, J2000 mean equinox unless said otherwise
  double latitude_rad = 0.0;   // β
  double distance_m = 0.0;
};

EclipticPosition sun_ecliptic(double t_centuries);
EclipticPosition moon_ecliptic(double t_centuries);
// r [cos β cos λ, cos β sin λ, sin β] rotated by R_x(−ε).
Vec3 ecliptic_to_equatorial(const EclipticPosition& p, double obliquity_rad);

// Geocentric positions in EME2000, m.
Vec3 sun_position_j2000_m(const time::Epoch& epoch);
Vec3 moon_position_j2000_m(const time::Epoch& epoch);

}  // namespace ffsim::astro::force
