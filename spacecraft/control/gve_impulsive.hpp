#pragma once
// Two-impulse-per-orbit formation keeping on mean differential elements (GVE impulsive control).
// Source: [Alfriend2010] Sec. 10.5 (Vadali/Vaddi, adapted to J2): reference PCO with rotating phase
//   α(t) = α(0) + α̇ t (10.42); desired mean differential elements (10.41a)–(10.41e) with the no-along-track-
//   drift δa (8.15) (mean-circular form (7.140)); per-orbit constraints (10.43a)–(10.43e) with the circular
//   secular partials of (8.90): ∂λ̇/∂a = −3n0/(2a0), ∂λ̇/∂i = −6 J n0 sin 2i0, ∂Ω̇/∂i = (3/2) J n0 sin i0,
//   ω̇ = (3/4) J n0 (5cos²i0 − 1), J = J2 (Re/a0)², γ = √(a0/μ); impulse effects (10.37a)–(10.37f).
//   Closed form: out-of-plane pair θ1,2 from tan θ = D_Ω/D_i (10.44), |Δv_z1,2| = √(D_Ω² + D_i²)/(2γ)
//   (10.45), the small (∂Ω̇/∂i) cos θ_j Δt_fj term of (10.43e) dropped as the book does (L6052); then the 4×4
//   linear system (10.43a), (10.43b), (10.43d) for the radial and along-track components. Errata used
//   (shared/research/seed-001-book-ch9-10.md §9): (10.43b) along-track drift term (2/n0) in place of the
//   printed (2/γ); the sign rule of (10.44)–(10.45) written as θ* = atan2(D_Ω, D_i), θ1 = θ* on [0, π) with
//   +|Δv_z|, else θ* + π with −|Δv_z| (digest §6.2).
// Frame/units: Δv in the deputy's own LVLH (astro/frames/lvlh.hpp: x radial, y along-track, z normal), m/s;
//   elements δ{a, λ, i, q1, q2, Ω} (λ = M + ω mean argument of latitude), m and rad; times s.
// Validity: near-circular chief (e0 ≲ 0.01), |δ| ≪ 1, J2 only in the model; the pair loses accuracy when the
//   impulses are more than 10–15 orbits apart (L6064); not for equatorial chiefs (δΩ ∝ 1/sin i0).
#include <array>
#include <limits>
#include <optional>

#include "astro/constants.hpp"
#include "astro/formation/element_formations.hpp"
#include "astro/types.hpp"
#include "base/result.hpp"
#include "spacecraft/control/thruster.hpp"

namespace ffsim::fsw::control {

using astro::formation::DifferentialElements;

// A deputy's slot (FormationGuidance): PCO radius and phase α(t) = alpha0 + alpha_dot (t − t_epoch) (10.42),
// plus an along-track offset (a leader–follower slot: ρ = 0, δλ = along_track / a0; + ahead of the chief).
struct PcoSlot {
  double rho_m = 0.0;
  double alpha0_rad = 0.0;
  double alpha_dot_radps = 0.0;  // §10.5 convention (phase θ + α; ω̇ not absorbed)
  double t_epoch_s = 0.0;
  double along_track_m = 0.0;
  double alpha_at(double t_s) const { return alpha0_rad + alpha_dot_radps * (t_s - t_epoch_s); }
};

// The chief's mean (Brouwer) orbit at time t_s.
struct ChiefMean {
  double t_s = 0.0;
  double a_m = 0.0;
  double i_rad = 0.0;
  double lambda_rad = 0.0;  // mean argument of latitude M + ω
  double q1 = 0.0;
  double q2 = 0.0;
  double raan_rad = 0.0;
};

// The circular secular J2 rates and partials of (8.90) about the chief's mean (a0, i0).
struct SecularPartials {
  double n0_radps;          // √(μ/a0³)
  double gamma_spm;         // γ = √(a0/μ) (s/m·m = 1/(n0 a0)·… ; Δδ = γ·Δv)
  double lambda_dot_radps;  // chief mean argument-of-latitude rate (first-order J2)
  double argp_dot_radps;    // ω̇
  double dlambdadot_da;     // ∂λ̇/∂a = −3n0/(2a0), rad/s/m
  double dlambdadot_di;     // ∂λ̇/∂i = −6 J n0 sin 2i0, rad/s/rad
  double draandot_di;       // ∂Ω̇/∂i = (3/2) J n0 sin i0, rad/s/rad
};
SecularPartials secular_partials(double a0_m, double i0_rad, const astro::EarthConstants& earth);

// Desired mean differential elements of the slot at time t_s, (10.41) with δa from (7.140)/(8.15).
Result<DifferentialElements> pco_reference(const PcoSlot& slot, double t_s, double a0_m, double i0_rad,
                                           const astro::EarthConstants& earth);

// Mean chief orbit and mean differential elements from two osculating ECI states (Brouwer, App. E, via
// astro/elements/brouwer.hpp; angles differenced and wrapped to ±π).
struct MeanRelativeState {
  ChiefMean chief;
  DifferentialElements d;
};
Result<MeanRelativeState> mean_relative_state(double t_s, const astro::StateEci& chief_eci,
                                              const astro::StateEci& deputy_eci,
                                              const astro::EarthConstants& earth);

struct PlannedImpulse {
  double t_s = 0.0;        // ideal time (chief latitude reaches theta_rad)
  double theta_rad = 0.0;  // chief mean argument of latitude at the impulse
  astro::Vec3 dv_lvlh_mps = astro::Vec3::Zero();
};
struct TwoImpulsePlan {
  double t0_s = 0.0, tf_s = 0.0;          // control arc
  std::array<PlannedImpulse, 2> impulse;  // impulse[0] at θ1 ∈ [0, π), impulse[1] at θ1 + π
  DifferentialElements target;            // desired elements at tf
  double condition = 0.0;                 // 2-norm condition number of the in-plane 4×4 system
  double total_dv_mps() const { return impulse[0].dv_lvlh_mps.norm() + impulse[1].dv_lvlh_mps.norm(); }
};

// One arc of (10.43)–(10.45): from the mean state at chief.t_s to `target` at chief.t_s + arc_s.
// arc_s ≤ 2π/λ̇0 keeps both impulses inside the arc. Error infeasible if the in-plane system is singular.
Result<TwoImpulsePlan> plan_two_impulse(const ChiefMean& chief, const DifferentialElements& current,
                                        const DifferentialElements& target, double arc_s,
                                        const astro::EarthConstants& earth);

struct KeeperConfig {
  double dt_s = 1.0;                 // the caller's step: impulses execute at the nearest step
  ThrusterConfig thruster;           // max thrust (per-step Δv limit) and minimum impulse bit
  int replan_every_orbits = 1;       // 1: every orbit (book Figs 10.13–10.19); 10: Figs 10.20–10.25
  bool carry_across_replan = false;  // keep a sub-MIB residue after a replan (the new plan already
                                     // contains the missing correction, so the default drops it)
  astro::EarthConstants earth = astro::kEgm96;
};

// The stateful keeper of one deputy: replan once per orbit (or every N), execute at the nearest step,
// carry sub-minimum-impulse-bit Δv (and Δv above the per-step thrust limit) over to the next burn.
// Per step t_k the caller does: burn_at(t_k, m) (execute what it returns), then, if replan_due(t_k),
// replan(mean state at t_k) — so an impulse rounded onto the step that starts the next arc is not lost.
class TwoImpulseKeeper {
 public:
  explicit TwoImpulseKeeper(const KeeperConfig& cfg) : cfg_(cfg) {}
  // True when a new arc should be planned at step time t_s (first call: always).
  bool replan_due(double t_s) const;
  // The next replan_due is true whatever the time (a new slot: FormationGuidance of a higher version).
  void replan_now() { next_replan_s_ = -std::numeric_limits<double>::infinity(); }
  // Plans the arc starting now (chief.t_s, a step time) toward the slot at the end of one chief orbit.
  Result<TwoImpulsePlan> replan(const ChiefMean& chief, const DifferentialElements& current,
                                const PcoSlot& slot);
  // Earliest step time ≥ t_s at which burn_at can fire (a planned impulse or a carried residue waiting).
  std::optional<double> next_burn_step_s() const;
  // The Δv to execute at step time t_s (deputy LVLH), or nothing (no impulse due, or below the MIB: then
  // carried). mass_kg is the current mass (MIB and thrust limit).
  std::optional<astro::Vec3> burn_at(double t_s, double mass_kg);
  const astro::Vec3& carried_mps() const { return carry_; }
  double dropped_on_replan_mps() const { return dropped_mps_; }  // Σ‖carry‖ discarded at replans
  const std::optional<TwoImpulsePlan>& plan() const { return plan_; }
  double next_replan_s() const { return next_replan_s_; }

 private:
  double to_step(double t_s) const;
  KeeperConfig cfg_;
  std::optional<TwoImpulsePlan> plan_;
  std::array<double, 2> step_s_{};  // execution steps of the two impulses
  std::array<bool, 2> pending_{};   // not yet executed
  astro::Vec3 carry_ = astro::Vec3::Zero();
  bool carry_waiting_ = false;  // a residue above the thrust limit continues at the next step
  double last_step_s_ = 0.0;
  double next_replan_s_ = 0.0;
  bool planned_once_ = false;
  double dropped_mps_ = 0.0;
};

}  // namespace ffsim::fsw::control
