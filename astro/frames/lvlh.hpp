#pragma once
// The chief's LVLH (Euler–Hill) frame and ECI ↔ LVLH relative-state transforms. This header is the ONLY place
// an LVLH triad is built (DESIGN §3, STYLE §1 Orekit LOFType habit). Definition: origin at the chief; x̂ =
// r/|r| (radial, outward), ẑ = h/|h| with h = r × v (orbit normal),
//   ŷ = ẑ × x̂ (along-track, toward the velocity for a circular orbit). [Alfriend2010] L447, L1664, DCM
//   (4.99).
// Source: relative state (4.96)–(4.98) written as ρ = C δr, ρ̇ = C δv − ω × ρ with C = T_𝓛^𝓘 (4.99) and ω the
//   angular velocity of LVLH w.r.t. ECI expressed in LVLH:
//     ω = [ r a_z / h,  0,  h / r² ]ᵀ   (a_z: the chief's acceleration along ẑ; ω_x comes from ḣ = r × a,
//     (4.98); ω_y = 0 identically since ḣ ⟂ r).  This is exactly (4.97)–(4.98) with the errata of digest §9
//     (L2178).
// Frame/units: inputs ECI (EME2000) m, m/s, m/s²; relative state [x y z ẋ ẏ ż] in LVLH, m and m/s.
// Validity: any non-degenerate chief (|r| > 0, |h| > 0). Without chief_accel_eci the frame rotates in the
//   orbit plane only (ω_x = 0): exact for two-body (and for any central force), an O(J2) error in ẏ, ż
//   otherwise.
#include "astro/types.hpp"

namespace ffsim::astro::frames {

// Rows are x̂, ŷ, ẑ in ECI: v_lvlh = C v_eci. (4.99)
Mat3 eci_to_lvlh_dcm(const StateEci& chief);

// Angular velocity of the chief's LVLH w.r.t. ECI, expressed in LVLH (rad/s). chief_accel_eci is the chief's
// total (or perturbing: the central term does not change h) acceleration; nullptr → ω_x = 0.
Vec3 lvlh_angular_velocity(const StateEci& chief, const Vec3* chief_accel_eci = nullptr);

// Deputy ECI state → relative state in the chief's LVLH, [ρ; ρ̇] (ρ̇ is the derivative seen in LVLH).
// (4.96)–(4.98)
Vec6 eci_to_lvlh(const StateEci& chief, const StateEci& deputy, const Vec3* chief_accel_eci = nullptr);

// Inverse of eci_to_lvlh: relative LVLH state → deputy ECI state.
StateEci lvlh_to_eci(const StateEci& chief, const Vec6& rel_lvlh, const Vec3* chief_accel_eci = nullptr);

// A free vector (Δv, thrust) given in the LVLH of `self` → ECI, and back. No ω × terms (a vector, not a
// state).
Vec3 lvlh_vector_to_eci(const StateEci& self, const Vec3& vec_lvlh);
Vec3 eci_vector_to_lvlh(const StateEci& self, const Vec3& vec_eci);

}  // namespace ffsim::astro::frames
