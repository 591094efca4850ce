#pragma once
// The Earth's shadow: the fraction ν of the solar disc a spacecraft sees (1 sunlight, 0 umbra).
// Source: conical — [MontenbruckGill2000] Sec. 3.4.2 (the shadow function; quoted from memory, equation numbers
//   not checked): with s = r_sun − r the spacecraft→Sun vector,
//     a = asin(R_sun/|s|) (apparent radius of the Sun), b = asin(R_e/|r|) (of the Earth),
//     c = acos(−rᵀs / (|r| |s|)) (their apparent separation);
//     a + b ≤ c: ν = 1; c < b − a: ν = 0 (umbra); c < a − b: ν = 1 − b²/a² (annular);
//     otherwise x = (c² + a² − b²)/(2c), y = √(a² − x²), A = a² acos(x/a) + b² acos((c − x)/b) − c y,
//     ν = 1 − A/(π a²) (penumbra: the occulted area of two overlapping discs).
//   cylindrical — [Vallado2013] Sec. 5.3 (SHADOW, cylindrical case), [MontenbruckGill2000] Sec. 3.4.1:
//     ν = 0 when rᵀŝ < 0 and |r − (rᵀŝ) ŝ| < R_e, else 1.
// Frame/units: any common inertial frame; m.
// Validity: spherical Earth of radius R_e (the ellipsoid and the atmosphere's refraction and absorption, which
//   move the shadow edge by a few seconds at LEO, are left out), spherical Sun.
#include "astro/types.hpp"

namespace ffsim::astro::force {

enum class ShadowModel { none, cylindrical, conical };

inline constexpr double kSunRadius_m = 6.96e8;  // [MontenbruckGill2000] Sec. 3.4.2

double shadow_function(ShadowModel model, const Vec3& pos_eci_m, const Vec3& sun_eci_m, double earth_radius_m,
                       double sun_radius_m = kSunRadius_m);

}  // namespace ffsim::astro::force
