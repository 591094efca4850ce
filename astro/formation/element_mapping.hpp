#pragma once
// Relative LVLH state ↔ differential nonsingular elements, the linear map of the Gim–Alfriend geometric
// method. Source: [Alfriend2010] Sec. 7.3.2: x = Σ(t) δæ (7.61) with the Keplerian part A(t) (App. A,
// (7.85)–(7.102)):
//   x = δr, y = r0(δθ + δΩ cos i0), z = r0(δi sin θ0 − δΩ sin i0 cos θ0) to first order; Cartesian and
//   curvilinear LVLH coordinates agree to first order, so one matrix serves both. Hill's circular form (6.68)
//   is provided for design (near-circular chief, mean elements, δλ-based).
// Implementation: the matrix is the Jacobian of the exact map "deputy elements = chief + δæ → ECI
//   (astro/elements) → chief LVLH (astro/frames/lvlh.hpp)", by central differences with steps 1e-7 (a:
//   1e-7·a), which reproduces the closed forms of App. A to ~1e-8 relative without transcribing them (digest
//   ch6-8 §2.3.2 implementation advice).
// Elements δæ = [δa δθ δi δq1 δq2 δΩ] (m, rad, –), θ = ω + f true argument of latitude (book 2.4);
// state [x y z ẋ ẏ ż] in m, m/s, two-body frame rate (ωx = 0). Valid: e0 < 1, i0 ≠ 0 (the set is singular
// there).
#include "astro/elements/orbital_elements.hpp"
#include "astro/formation/element_formations.hpp"
#include "astro/types.hpp"
#include "base/result.hpp"

namespace ffsim::astro::formation {

using DeltaNonsingular = Vec6;  // [δa δθ δi δq1 δq2 δΩ]

// Exact relative LVLH state of deputy w.r.t. chief from two osculating element sets (two-body frame rate).
Result<Vec6> lvlh_from_elements(const elements::NonsingularElements& chief,
                                const elements::NonsingularElements& deputy, double mu_m3ps2);
// Σ_Kepler = ∂x_lvlh / ∂δæ at the chief, and its use both ways.
Result<Mat6> lvlh_from_delta_elements_matrix(const elements::NonsingularElements& chief, double mu_m3ps2);
Result<Vec6> lvlh_from_delta_elements(const elements::NonsingularElements& chief, const DeltaNonsingular& d,
                                      double mu_m3ps2);
Result<DeltaNonsingular> delta_elements_from_lvlh(const elements::NonsingularElements& chief,
                                                  const Vec6& x_lvlh, double mu_m3ps2);
// Exact inverse: deputy = chief LVLH state ⊕ x → ECI → elements; returns deputy − chief (angles wrapped to
// ±π).
Result<DeltaNonsingular> delta_elements_from_lvlh_exact(const elements::NonsingularElements& chief,
                                                        const Vec6& x_lvlh, double mu_m3ps2);

// Hill's first-order solution (6.68) and its time derivative at chief argument of latitude θ0, t = t0:
// circular chief (a0, i0, n0), differential mean elements with δλ.
Vec6 hill_lvlh_from_differential(const DifferentialElements& d, double a0_m, double i0_rad, double theta0_rad,
                                 double n0_radps);
// λ-based differential mean elements → θ-based δæ about a chief with mean (a0, λ0, i0, q10, q20, Ω0) (exact
// difference of θ(λ) of both, Kepler inside).
Result<DeltaNonsingular> to_delta_theta(const elements::NonsingularElements& chief_theta_based,
                                        const DifferentialElements& d);

}  // namespace ffsim::astro::formation
