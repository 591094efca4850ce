#pragma once
// Classical and nonsingular orbital elements and their conversions to and from ECI states.
// Source: [Alfriend2010] Sec. 2.2–2.4: classical α = {a, e, i, Ω, ω, M} (2.42); DCM T_P^I = T3(Ω)T2(i)T1(ω)
//   (2.38)–(2.39); r, v (2.40)–(2.41); eccentricity vector (2.27)–(2.28); nonsingular set {a, θ, i, q1, q2,
//   Ω} with θ = ω + f, q1 = e cos ω, q2 = e sin ω (Sec. 2.4 item 1, as used by Ex 3.1 and App. E).
//   Nonsingular → r, v written in the node frame (n̂, m̂ = ĥ × n̂, ĥ): r = p/(1 + q1 cos θ + q2 sin θ)
//   [cos θ, sin θ, 0], v = √(μ/p) [−(sin θ + q2), cos θ + q1, 0] — (2.40)–(2.41) regrouped, no ω or f needed.
// Frame/units: ECI; m, m/s, rad.
// Validity: elliptic orbits (0 ≤ e < 1, a > 0; Result error otherwise). Classical ω and M are undefined for e
//   = 0 (ω := 0 there, M measured from the node) and Ω for i = 0 (Ω := 0, node along x̂); the nonsingular set
//   is regular at e = 0 but still singular at i = 0.
#include "astro/types.hpp"
#include "base/result.hpp"

namespace ffsim::astro::elements {

struct ClassicalElements {
  double a_m = 0.0;
  double e = 0.0;
  double i_rad = 0.0;
  double raan_rad = 0.0;
  double argp_rad = 0.0;
  double mean_anomaly_rad = 0.0;
};

struct NonsingularElements {
  double a_m = 0.0;
  double theta_rad = 0.0;  // true argument of latitude ω + f
  double i_rad = 0.0;
  double q1 = 0.0;  // e cos ω
  double q2 = 0.0;  // e sin ω
  double raan_rad = 0.0;
};

// Classical ↔ ECI.
Result<StateEci> to_state(const ClassicalElements& el, double mu_m3ps2);
Result<ClassicalElements> to_classical(const StateEci& s, double mu_m3ps2);

// Nonsingular ↔ ECI.
Result<StateEci> to_state(const NonsingularElements& el, double mu_m3ps2);
Result<NonsingularElements> to_nonsingular(const StateEci& s, double mu_m3ps2);

// Classical ↔ nonsingular (Kepler's equation inside; Result for e ≥ 1 or no convergence).
Result<NonsingularElements> to_nonsingular(const ClassicalElements& el);
Result<ClassicalElements> to_classical(const NonsingularElements& el);

// Mean argument of latitude λ = M + ω from (θ, q1, q2), unwrapped to lie within π of θ.
double mean_argument_of_latitude(const NonsingularElements& el);
// θ from λ (inverse of the above; Kepler's equation inside).
Result<double> true_argument_of_latitude(double lambda_rad, double q1, double q2);

// Perifocal → ECI DCM T_P^I(Ω, i, ω) (2.39).
Mat3 perifocal_to_eci_dcm(double raan_rad, double i_rad, double argp_rad);

}  // namespace ffsim::astro::elements
