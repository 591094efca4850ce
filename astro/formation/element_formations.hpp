#pragma once
// Formation design in differential mean nonsingular elements, and the J2 drift conditions.
// Sources: [Alfriend2010] Sec. 6.4 PCO in differential elements (6.68)–(6.74) (Hill's first-order solution,
//   near-circular chief); Sec. 8.1 no along-track drift under J2 (8.15) (= (8.12) dimensional; (8.48) as
//   printed has a spurious 2 in (3η0+4)/(2η0⁵), errata table seed-001-book-ch6-8.md §6), mean-circular form
//   (7.140); no nodal drift ("J2-invariant", Schaub–Alfriend) (8.14), no perigee drift (8.13); δη exact as
//   √(1−(e0+δe)²) − η0 (8.52), which is what the book's own examples use.
// Elements: δ of {a, λ, i, q1, q2, Ω}, λ = ω + M the mean argument of latitude, q1 = e cos ω, q2 = e sin ω
//   (book 2.4 (2.43)); all mean (orbit-averaged, Brouwer) elements; m and rad. η = √(1 − e²).
// Valid: first order in the differences; δΩ ∝ 1/sin i0 is singular for equatorial chiefs (error returned);
//   (8.13) is singular at the critical inclination 63.435° (error returned).
#include "astro/constants.hpp"
#include "base/result.hpp"

namespace ffsim::astro::formation {

struct DifferentialElements {
  double da_m = 0.0;
  double dlambda_rad = 0.0;  // mean argument of latitude
  double di_rad = 0.0;
  double dq1 = 0.0;
  double dq2 = 0.0;
  double draan_rad = 0.0;
};

// PCO of radius ρ and phase α about a near-circular chief (a0, i0): (6.69)–(6.74) with δa = 0.
Result<DifferentialElements> pco_elements(double rho_m, double alpha_rad, double a0_m, double i0_rad);
// GCO (3-D circle of radius R): ρz = √3 R/2 in place of ρ; δλ = −δΩ cos i0 keeps the along-track centre at 0.
Result<DifferentialElements> gco_elements(double radius_m, double alpha_rad, double a0_m, double i0_rad);
// Leader–follower along-track separation: δλ = dy/a0.
DifferentialElements along_track_elements(double dy_m, double a0_m);

// δa for no along-track drift under J2 (8.15), given δη and δi (mean). Units m.
double no_drift_delta_a(double a0_m, double e0, double i0_rad, double deta, double di_rad,
                        const EarthConstants& earth);
// Same, from differential q's: δη = −(q10 δq1 + q20 δq2)/η0 (linear), (8.61) corrected.
double no_drift_delta_a_q(double a0_m, double q10, double q20, double i0_rad, const DifferentialElements& d,
                          const EarthConstants& earth);
// Mean-circular chief (7.140): δa = −(7/2) J2 (Re/a0)² sin 2i0 δi · a0.
double no_drift_delta_a_circular(double a0_m, double i0_rad, double di_rad, const EarthConstants& earth);
// Returns d with da_m set by (8.61) for the chief (a0, q10, q20, i0).
DifferentialElements with_no_drift(DifferentialElements d, double a0_m, double q10, double q20, double i0_rad,
                                   const EarthConstants& earth);

// J2-invariant (no differential nodal drift, (8.14)): δη = −(η0 tan i0 / 4) δi, with the deputy eccentricity
// e1 = √(1 − (η0 + δη)²) exact. Error infeasible if η0 + δη > 1 (e.g. near-polar, small e0 and large δi; book
// Fig 8.1) or the chief is polar (tan i0 infinite).
struct J2InvariantDesign {
  double deta;    // δη
  double de;      // e1 − e0 (exact)
  double di_rad;  // δi
  double da_m;    // from (8.15)
};
Result<J2InvariantDesign> j2_invariant_from_di(double a0_m, double e0, double i0_rad, double di_rad,
                                               const EarthConstants& earth);
Result<J2InvariantDesign> j2_invariant_from_de(double a0_m, double e0, double i0_rad, double de,
                                               const EarthConstants& earth);
// No differential perigee drift (8.13): δη = 5η0 sin 2i0 δi / (4(1 − 5cos² i0)); error at the critical
// inclination.
Result<double> no_perigee_drift_deta(double e0, double i0_rad, double di_rad);

}  // namespace ffsim::astro::formation
