#pragma once
// Point-mass third-body (Sun, Moon) perturbation of an Earth orbit.
// Source: [MontenbruckGill2000] Sec. 3.3.1 (quoted from memory, equation numbers not checked):
//     a = GM [ (s − r)/|s − r|³ − s/|s|³ ],   s the body's geocentric position, r the spacecraft's;
//   the second (indirect) term is the body's attraction of the Earth, since the frame is geocentric.
//   For |r| ≪ |s| it tends to the tidal term GM/|s|³ [3 (ŝᵀr) ŝ − r] ([Vallado2013] Sec. 8.6.3; the
//   expansion of the first term to first order in r/s), third_body_tidal_accel.
// Frame/units: ECI; m, m/s², m³/s².
// Validity: point masses; the direct−indirect difference loses log10(s/r) digits (≈ 4 for the Sun at LEO), so
//   the acceleration keeps ~12 significant digits, far beyond the ephemerides'.
#include "astro/types.hpp"

namespace ffsim::astro::force {

Vec3 third_body_accel(const Vec3& pos_eci_m, const Vec3& body_eci_m, double gm_m3ps2);
Vec3 third_body_tidal_accel(const Vec3& pos_eci_m, const Vec3& body_eci_m, double gm_m3ps2);

}  // namespace ffsim::astro::force
