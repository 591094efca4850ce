#pragma once
// Formation initial conditions as LVLH Cartesian states, and the Keplerian energy-matching (no-drift) tools.
// Sources: [Alfriend2010] Sec. 5.1 bounded CW motion (5.24)–(5.36): PCO (α_x = α_z, ρ_z = 2ρ_x), GCO (ρ_z =
// √3ρ_x), circular xz projection (α_z = α_x + π/2, ρ_z = ρ_x); energy matching (4.36)–(4.37), Ex 4.1;
// single-impulse energy matching (4.55)–(4.56).
// Frame: LVLH of astro/frames/lvlh.hpp; state [x y z ẋ ẏ ż] in m and m/s; α is the phase at t = 0 measured so
// that x = ρx sin(nt + α) (α = 0: the deputy crosses the chief's orbit plane going up at t = 0 for a PCO).
// Valid: CW generators assume a circular chief and |ρ| ≪ a (larger ρ: element_formations.hpp).
#include "astro/relative/nonlinear.hpp"
#include "astro/types.hpp"
#include "base/result.hpp"

namespace ffsim::astro::formation {

Vec6 pco_lvlh(double rho_m, double alpha_rad, double n_radps);          // projected circular orbit, radius ρ
Vec6 gco_lvlh(double radius_m, double alpha_rad, double n_radps);       // general circular orbit, 3-D circle
Vec6 circular_xz_lvlh(double rho_m, double alpha_rad, double n_radps);  // circular xz projection, radius ρ

// Relative energy difference ℰ1 − ℰ0 (4.36) for a deputy at x_lvlh about a Keplerian chief (m²/s²).
double energy_mismatch(const Vec6& x_lvlh, const relative::ChiefPolar& chief, double mu_m3ps2, double a0_m);
// Solve the energy-matching condition (4.37) for one component (0..5) of x_lvlh by Newton from the given
// value. Error not_converged if Newton fails (no real root near the guess).
Result<Vec6> energy_match(const Vec6& x_lvlh, int component, const relative::ChiefPolar& chief,
                          double mu_m3ps2, double a0_m);
// Minimum-norm impulse (LVLH) giving the deputy the chief's energy (4.55): Δv ∥ deputy inertial velocity.
// Error infeasible if r1 > 2 a0 (4.56 has no real solution).
Result<Vec3> energy_matching_impulse(const Vec6& x_lvlh, const relative::ChiefPolar& chief, double mu_m3ps2,
                                     double a0_m);

}  // namespace ffsim::astro::formation
