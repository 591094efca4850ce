#pragma once
// Keep-out monitoring (DESIGN §5 "Ground": keep-out monitoring). At a decision step the ground predicts, for
// every pair of monitored spacecraft, the minimum separation over the next `horizon_orbits` orbits and raises
// an alert when it falls below keep_out_m; the alert names the spacecraft to command to safe mode.
//
// Model: Clohessy–Wiltshire, closed form, about the chief in force: astro/relative/cw.hpp, [Alfriend2010]
// Sec. 5.1, STM (5.16). Frame: the chief's LVLH (x radial, y along-track, z orbit normal); states
// [x y z ẋ ẏ ż] in m, m/s, as NavState.rel_pos_lvlh_m / rel_vel_lvlh_mps. The chief itself sits at the origin
// at rest. CW is linear, so a pair's separation is Φ(t)(x_b − x_a), exact within CW.
// Valid: near-circular chief, separations ≪ a; over one orbit, J2 and drag move a 1 km formation by metres
// (digest seed-001-book-ch6-8.md Ex 8.2: 4.5 m/orbit for ρ = 1 km), so keep_out_m should carry that margin.
//
// Monitored: alive spacecraft (health.hpp) — the chief, if alive, at the origin; each deputy from its latest
// NavState with rel_valid and chief_id = the chief in force (alive or virtual), propagated by CW from
// NavState.t to the snapshot's t_k. Others are listed in `unmonitored`.
//
// Minimum search. Under CW the separation is r(t) = a + b t + c cos nt + d sin nt (b: the pair's
// differential along-track drift), so |r|² has harmonics up to 2n and g(t) = r·ṙ = ½ d|r|²/dt has at
// most 4 zeros per orbit when b = 0. The horizon is sampled `samples_per_orbit` times per orbit
// (default 720: 0.5° of orbit, 1/180 of the half period of the 2n harmonic). Each interval where g goes
// from < 0 to ≥ 0 brackets a local minimum, refined by bisection on g (exact, from the same STM) to
// tca_tolerance_s; the grid ends are candidates too. A minimum escapes the brackets only if g has two
// zeros inside one interval of length h; its |r|² then lies at most M h²/4 below the smaller end value,
// M = max|d²|r|²/dt²| ≤ 2(|ṙ|²max + |r|max |r̈|max), r̈ from the CW system matrix (5.13). Every
// interval whose certified lower bound min(|r_k|², |r_k+1|²) − 1.1 M h²/4 is below keep_out_m² is
// rescanned on 64 sub-samples (the 1.1 covers the sampled maxima under-estimating the true ones by
// O((nh)²) ≈ 1e-4). So no minimum below keep_out_m is missed by more than M (h/64)²/4 in |r|².
//
// The closing spacecraft, the one to command to safe mode. At the TCA the pair's relative velocity is
// normal to the line of sight, so "who moves toward the other at the TCA" is degenerate: both
// line-of-sight components are equal and opposite, and zero when one of them is at rest. We attribute
// the approach instead:
//   closure_s = ∫₀^TCA v_s(t)·û_s→o(t) dt   (m),
// how much of the gap spacecraft s's own motion in the chief's LVLH frame closed, û_s→o the unit
// vector from s to the other; closure_a + closure_b = |r(0)| − |r(TCA)| (trapezoid on the grid, error
// O(h²)). The closing spacecraft has the larger closure; within closure_tie_m, the higher sc_id. The
// chief (at rest at the origin, closure 0) is never chosen when the other is a deputy.
#include <cstdint>
#include <string>
#include <vector>

#include "astro/types.hpp"
#include "ground/policy/formation_snapshot.hpp"
#include "ground/policy/health.hpp"

namespace ffsim::ground {

struct KeepOutConfig {
  double keep_out_m = 50.0;       // scenario ground.keep_out_m
  double horizon_orbits = 1.0;    // scenario ground.keep_out_horizon_orbits; > 0
  int samples_per_orbit = 720;    // ≥ 16 (see "Minimum search")
  double tca_tolerance_s = 1e-3;  // bisection stops when the bracket is shorter
  double closure_tie_m = 1e-3;    // closures closer than this tie (→ higher sc_id)
};

// One pair, both states at the same time ("now"), in the chief's LVLH frame.
struct ClosestApproach {
  double separation_now_m = 0.0;
  double min_separation_m = 0.0;
  double time_to_ca_s = 0.0;  // from now, in [0, horizon]; the earliest if the minimum repeats
  double closure_a_m = 0.0;   // the part of |r(0)| − |r(TCA)| closed by a's own motion
  double closure_b_m = 0.0;
};

ClosestApproach closest_approach(const astro::Vec6& a_lvlh, const astro::Vec6& b_lvlh, double n_radps,
                                 double horizon_s, const KeepOutConfig& config = {});

struct KeepOutAlert {
  std::uint32_t sc_a = 0;  // the pair, sc_a < sc_b
  std::uint32_t sc_b = 0;
  double separation_now_m = 0.0;
  double min_separation_m = 0.0;
  double tca_t_s = 0.0;          // time of closest approach, s past the scenario epoch
  double time_to_ca_s = 0.0;     // tca_t_s − t_k
  std::uint32_t closing_id = 0;  // the spacecraft to command to safe mode
  double closure_a_m = 0.0;
  double closure_b_m = 0.0;
  std::string detail;  // one line: pair, min separation, TCA, who closes and why
};

struct KeepOutReport {
  std::vector<KeepOutAlert> alerts;        // ordered by tca_t_s, then (sc_a, sc_b)
  std::vector<std::uint32_t> monitored;    // ascending sc_id
  std::vector<std::uint32_t> unmonitored;  // alive but without a usable relative estimate, ascending
};

// n_radps: mean motion of the chief's (reference) orbit, e.g. CwModel::from_chief(reference).n_radps().
KeepOutReport monitor_keep_out(const FormationSnapshot& snapshot, const HealthReport& health, double n_radps,
                               const KeepOutConfig& config = {});

// The closing spacecraft of a pair by the rule above (chief_id: the chief in force, never chosen vs a
// deputy).
std::uint32_t closing_spacecraft(std::uint32_t sc_a, std::uint32_t sc_b, const ClosestApproach& approach,
                                 std::uint32_t chief_id, double closure_tie_m);

}  // namespace ffsim::ground
