#pragma once
// Atmospheric density models for drag, and the height above the reference ellipsoid they are evaluated at.
// (a) Static exponential model, ρ = ρ0 exp[−(h_ellp − h0)/H]: [Reid2009] App. C (C.1), Table C-1 (=
//     [Vallado2013] Table 8-4, "CIRA-72"), 0–1000+ km, with the thesis's typo corrected: the 50–60 km band
//     has h0 = 50 km (printed "20"; digest seed-000 §2.10 / errata).
// (b) Harris–Priester: [MontenbruckGill2000] Sec. 3.5.2, Eqs. (3.99)–(3.104), Table 3.8 (min/max density for
//     mean solar activity, 100–1000 km), diurnal bulge apex lagging the Sun by 30° in right ascension,
//     ρ = ρ_m(h) + [ρ_M(h) − ρ_m(h)] cos^n(ψ/2), exponential interpolation between table heights; n = 2 for
//     low-inclination, 6 for polar orbits (configurable). Returns 0 above 1000 km (as M&G); below 100 km the
//     first band's scale height is extrapolated.
// Height: [Reid2009] (C.2)–(C.8) = [Vallado2013] Alg. 12, with (C.5)'s sign typo fixed (C = R_e/√(1 − e²
// sin²φ));
//   e_e = 0.081819 (thesis), R_e from the constant set in force.
// Frame/units: position ECI (the ellipsoid is axisymmetric, so ECI or ECEF give the same height); m, kg/m³.
// Validity: static (no solar-flux or geomagnetic variation); accuracy ±50 % or worse, as for any such model.
#include "astro/types.hpp"

namespace ffsim::astro::force {

inline constexpr double kEarthEccentricityReid = 0.081819;  // [Reid2009] L2537

// Height above the ellipsoid (m) and geodetic latitude (rad), by the fixed-point iteration of Alg. 12.
struct GeodeticHeight {
  double height_m;
  double latitude_rad;
  int iterations;
};
GeodeticHeight geodetic_height(const Vec3& pos_m, double radius_m,
                               double eccentricity = kEarthEccentricityReid);

// (a) Exponential table, density at a height above the ellipsoid. Heights < 0 use the 0–25 km band.
double exponential_density_kgpm3(double height_m);

// (b) Harris–Priester. sun_eci_m: the Sun's position (astro/time/sun.hpp); exponent_n: 2 (low i) … 6 (polar).
double harris_priester_density_kgpm3(double height_m, const Vec3& pos_eci_m, const Vec3& sun_eci_m,
                                     double exponent_n = 2.0);

}  // namespace ffsim::astro::force
