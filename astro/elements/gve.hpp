#pragma once
// Gauss' variational equations: the rate of the classical elements under a perturbing acceleration resolved
// in the satellite's own LVLH/RSW frame (R radial, S along-track in-plane, W orbit normal), or, used
// impulsively, the element change for a small Δv (d·dt → Δv). Source: [Alfriend2010] Sec. 2.5.4, Eqs.
// (2.107a)–(2.107f); (2.107f) as checked in the digest against the standard form dM0/dt = [(p cos f − 2 r e)
// d_r − (p + r) sin f d_θ] / (n a² e). Frame/units: d = [d_r, d_θ, d_h] in m/s² (or Δv in m/s); rows a (m),
// e, i, Ω, ω, M0 (rad). Validity: 0 < e < 1 and sin i ≠ 0 (ω and Ω are singular at e = 0 and i = 0; use
// nonsingular elements there).
#include <Eigen/Core>

#include "astro/elements/orbital_elements.hpp"
#include "base/result.hpp"

namespace ffsim::astro::elements {

using GveMatrix = Eigen::Matrix<double, 6, 3>;

// B such that d[a e i Ω ω M0]/dt = B · [d_r d_θ d_h]. Error invalid_argument where the equations are
// singular.
Result<GveMatrix> gve_matrix(const ClassicalElements& el, double mu_m3ps2);

}  // namespace ffsim::astro::elements
