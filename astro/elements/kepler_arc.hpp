#pragma once
// Analytic two-body propagation of a Cartesian state (elliptic): Lagrange f and g functions in the eccentric-
// anomaly difference ΔE.
// Source: [Battin1999] Sec. 4.3–4.4 / [Vallado2013] Sec. 2.3 (f, g) with Kepler's equation written in ΔE:
//   n Δt = ΔE + (σ0/√a)(1 − cos ΔE) − (1 − r0/a) sin ΔE,   σ0 = r0·v0/√μ,
//   r = a + (r0 − a) cos ΔE + σ0 √a sin ΔE,
//   f = 1 − (a/r0)(1 − cos ΔE),  g = (a σ0/√μ)(1 − cos ΔE) + r0 √(a/μ) sin ΔE,
//   ḟ = −√(μa) sin ΔE/(r r0),   ġ = 1 − (a/r)(1 − cos ΔE);  r(t) = f r0 + g v0, v(t) = ḟ r0 + ġ v0.
//   1 − cos ΔE is evaluated as 2 sin²(ΔE/2) (no cancellation for short arcs).
// Frame/units: any inertial frame; m, m/s, s. Validity: elliptic (negative energy) states; any Δt (either
// sign). Used as the Encke reference orbit of astro/propagation/propagator.hpp and as a Kepler truth in
// tests.
#include "astro/types.hpp"
#include "base/result.hpp"

namespace ffsim::astro::elements {

class KeplerArc {
 public:
  // Error invalid_argument for a non-elliptic or degenerate state.
  static Result<KeplerArc> create(const StateEci& s0, double mu_m3ps2);

  StateEci at(double dt_s) const;  // state Δt after s0
  double semi_major_axis_m() const { return a_; }
  double period_s() const;
  const StateEci& initial() const { return s0_; }

 private:
  KeplerArc() = default;
  StateEci s0_;
  double mu_ = 0, a_ = 0, n_ = 0, r0_ = 0, sigma0_ = 0, sqrt_a_ = 0, sqrt_mu_ = 0;
};

}  // namespace ffsim::astro::elements
