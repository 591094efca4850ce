#pragma once
// Brouwer-theory first-order mean ↔ osculating transformation (J2 only) in the nonsingular elements
// {a, θ, i, q1, q2, Ω}.
// Source: [Alfriend2010] Sec. 3.4 and 7.3: e_osc = ē − J2 R_e² (e^(lp) + e^(sp1) + e^(sp2)) (7.120)–(7.123),
//   all terms evaluated at the mean elements, with the long-periodic, first and second short-periodic parts
//   of Appendix E, Eqs. (E.1)–(E.21), auxiliaries (E.24)–(E.27); transcription as verified in digest seed-001
//   Appendix A. Osculating → mean: the first-order inverse is the same map with J2 → −J2 (Ex 3.2); the
//   accurate inverse iterates ē ← ē − (osc(ē) − e_target) to a fixed point (Sec. 3.4.1, digest AC-09).
// Critical inclination: Θ = 1/(1 − 5cos²i) (E.24) is regularised as in the book (L4180, digest AC-11):
//   |1 − 5cos²i| < ε → ε·sign(1 − 5cos²i), ε = 0.05 by default.
// Units: a in m; angles rad. λ (mean argument of latitude) is derived from (θ, q1, q2) through Kepler's
// equation. Validity: first order in J2 (errors O(J2²): mean-a scatter of metres at LEO, digest AC-10); e <
// ~0.2, i not near
//   0 (the set is singular at i = 0); the regularised terms are inaccurate within ~0.2° of 63.43°/116.57°.
#include "astro/constants.hpp"
#include "astro/elements/orbital_elements.hpp"
#include "base/result.hpp"

namespace ffsim::astro::elements {

struct BrouwerOptions {
  bool long_periodic = true;       // include e^(lp) (may be dropped for near-circular orbits, book L4128)
  double critical_epsilon = 0.05;  // critical-inclination regularisation ε
  int max_iterations = 50;         // osculating → mean fixed point
  double tolerance = 1e-13;        // on |Δa|/a and on angles/q (rad, –)
};

// Mean → osculating, first order (App. E).
NonsingularElements mean_to_osculating(const NonsingularElements& mean, const EarthConstants& earth,
                                       const BrouwerOptions& opt = {});

// Osculating → mean, first-order inverse (the same map with J2 → −J2; Ex 3.2).
NonsingularElements osculating_to_mean_first_order(const NonsingularElements& osc,
                                                   const EarthConstants& earth,
                                                   const BrouwerOptions& opt = {});

// Osculating → mean, iterated to a fixed point (Sec. 3.4.1). Error not_converged if it does not converge.
Result<NonsingularElements> osculating_to_mean(const NonsingularElements& osc, const EarthConstants& earth,
                                               const BrouwerOptions& opt = {});

}  // namespace ffsim::astro::elements
