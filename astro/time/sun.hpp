#pragma once
// Low-precision geocentric position of the Sun.
// Source: [AstronomicalAlmanac] low-precision formulae (p. C5 / C24 in recent editions), as [Vallado2013]
//   Alg. 29: with T = (JD − 2451545.0)/36525,
//   λ_M = 280.460° + 36000.771 T (mean longitude), M = 357.5291092° + 35999.05034 T (mean anomaly),
//   λ_ecl = λ_M + 1.914666471° sin M + 0.019994643° sin 2M, β_ecl = 0,
//   r = 1.000140612 − 0.016708617 cos M − 0.000139589 cos 2M  [AU],  ε = 23.439291° − 0.0130042 T,
//   r_sun = r [cos λ, cos ε sin λ, sin ε sin λ].
// Frame: equator and equinox of date, used as ECI (DESIGN §3: ECI without precession over a run; the of-date
//   vs EME2000 offset grows 0.014°/yr, immaterial for the drag bulge and eclipse use it serves). Units: m.
// Validity: 1950–2050, accuracy about 0.01° in direction (the Almanac's figure); distance ~1e-4 AU.
#include "astro/time/epoch.hpp"
#include "astro/types.hpp"

namespace ffsim::astro::time {

inline constexpr double kAstronomicalUnit_m = 149597870700.0;  // IAU 2012 Resolution B2

// Sun position in ECI (of date), m. The epoch is UTC; TT − UTC (~69 s) moves the Sun by < 1e-3° and is
// ignored.
Vec3 sun_position_eci_m(const Epoch& epoch);

// Right ascension and declination of the Sun, rad (convenience for tests and for the Harris–Priester bulge).
struct SunDirection {
  double right_ascension_rad;
  double declination_rad;
  double distance_m;
};
SunDirection sun_direction(const Epoch& epoch);

}  // namespace ffsim::astro::time
