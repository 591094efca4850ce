#pragma once
// Cannonball solar radiation pressure.
// Source: [MontenbruckGill2000] Sec. 3.4 (quoted from memory, equation numbers not checked):
//     a = −ν P⊙ C_R (A/m) (AU/|s|)² ŝ,   s = r_sun − r (spacecraft → Sun), ŝ = s/|s|,
//   P⊙ = 4.56e-6 N/m² the solar radiation pressure at 1 AU (M&G: the solar flux 1367 W/m² over c), C_R the
//   radiation pressure coefficient (1: absorbing, 2: mirror-like, normal incidence), ν the shadow function
//   (shadow.hpp).
// Frame/units: ECI; m, m/s², C_R A/m in m²/kg.
// Validity: a sphere (attitude-independent cross-section A); constant solar flux (±0.2 % over the solar
//   cycle); Earth albedo and infrared pressure left out (~10–30 % of the direct pressure at LEO, [MontenbruckGill2000]
//   Sec. 3.4).
#include "astro/types.hpp"

namespace ffsim::astro::force {

inline constexpr double kSolarPressure_Npm2 = 4.56e-6;  // at 1 AU

// shadow_nu: ν in [0, 1].
Vec3 srp_accel(const Vec3& pos_eci_m, const Vec3& sun_eci_m, double cr_area_over_mass_m2pkg, double shadow_nu,
               double pressure_npm2 = kSolarPressure_Npm2);

}  // namespace ffsim::astro::force
