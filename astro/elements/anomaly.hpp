#pragma once
// Kepler's equation and the true ↔ eccentric ↔ mean anomaly conversions (elliptic orbits).
// Source: [Alfriend2010] (2.26) M = E − e sin E; tan(f/2) = √((1+e)/(1−e)) tan(E/2) (standard, from
// (2.34)–(2.35));
//   Newton iteration on (2.26) with the starting value E0 = M + e sin M (E0 = π for e > 0.8, [Vallado2013]
//   Alg. 2).
// Units: rad. Outputs are wrapped to the branch of the input (E and f stay within π of M, so angles unwrap
//   continuously along an orbit).
// Validity: 0 ≤ e < 1 (Result error otherwise).
#include "base/result.hpp"

namespace ffsim::astro::elements {

struct KeplerOptions {
  double tolerance_rad = 1e-14;
  int max_iterations = 50;
};

// Solves M = E − e sin E for E. Error: e outside [0, 1) (invalid_argument) or no convergence (not_converged).
Result<double> solve_kepler(double mean_anomaly_rad, double e, const KeplerOptions& opt = {});

double eccentric_from_true(double true_anomaly_rad, double e);
double true_from_eccentric(double eccentric_anomaly_rad, double e);
double mean_from_eccentric(double eccentric_anomaly_rad, double e);
double mean_from_true(double true_anomaly_rad, double e);
Result<double> true_from_mean(double mean_anomaly_rad, double e, const KeplerOptions& opt = {});

// Wraps an angle into [0, 2π).
double wrap_two_pi(double angle_rad);
// Returns angle + 2πk closest to reference.
double unwrap_near(double angle_rad, double reference_rad);

}  // namespace ffsim::astro::elements
