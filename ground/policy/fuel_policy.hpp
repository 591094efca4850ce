#pragma once
// Fuel balancing (DESIGN §5 "Ground": formation rotation for PCO/GCO, chief rotation for leader–follower).
// Pure functions; ground_node.cpp publishes a rotation as FormationGuidance.alpha_dot_radps (new version) and
// a swap through decide_chief (chief_policy.hpp, trigger fuel_balance).
//
// (a) Formation rotation. Source: [Alfriend2010] Sec. 8.7–8.8, Eqs. (8.92)–(8.98), (8.115)–(8.119), and
//     Sec. 10.5.2, Eq. (10.52); digests seed-001-book-ch6-8.md §3.8 (AC8-7, AC8-8) and
//     seed-001-book-ch9-10.md §6.3, §7.1 (AC10-2). Instead of cancelling the differential nodal
//     precession, every deputy's PCO phase advances at one common rate α̇ = O(J2), so each spends
//     equal time in the expensive (α = 0°/180°) and cheap (α = 90°/270°) slots.
//     With k = −1.5 J2 (Re/p̄)² n̄ (8.94) and ω̇0 = −k(2 − 2.5 sin²ī) (8.92):
//       (8.118)  α̇_opt,Formation = (16/17)(ω̇0 + ½ k sin²ī)      phase λ0 + α (ω̇0 absorbed)
//       (10.52)  α̇*_Formation = −(16/17)(¾ J n̄ sin²ī) − ω̇0/17   phase θ + α; = (8.118) − ω̇0
//     The spacecraft's two-impulse keeper (spacecraft/control/gve_impulsive.hpp, PcoSlot) uses
//     the §10.5 phase θ + α, so FormationGuidance.alpha_dot_radps carries (10.52):
//     PhaseRates::alpha_dot_radps.
//     Inputs: the MEAN reference orbit (Brouwer ā, ē, ī: FormationGuidance.ref_*), Earth constants
//     in force. Independent of ρ. Derived for a PCO (ρ_z = ρ); used as is for a GCO.
//     Valid: near-circular (the book's derivation has e0 = 0). For ē > 0 the rates use
//     p̄ = ā(1 − ē²) as the secular rates (2.115) do (astro/elements/secular.hpp), a first-order
//     extension; ē ≥ 0.1 is refused.
//
// (b) Chief rotation (leader–follower). The book has no rule (Ch. 1 L221 only says roles can be
//     interchanged; digest seed-001-book-ch9-10.md §7.2); ours, with its cost model:
//     - Trigger: the fuel-USED spread (scenario load − Housekeeping.fuel_kg) across the alive,
//       non-stale spacecraft, chief included, exceeds spread_threshold_kg.
//     - Candidate: the chief candidate (chief_policy.hpp chief_ineligibility) other than the
//       chief that has used the MOST fuel (ties within 1 g → lowest sc_id). The chief keeps no
//       slot of its own and does not maneuver (flight_core.cpp does not control a slot at the
//       reference; the book's chief is non-maneuvering, Ch. 10 L5729), so making the heaviest
//       user chief lets it rest while the others catch up. (decide_chief's "most fuel" ranking
//       is for a chief that must be replaced, not for balancing.)
//     - Saving: fuel_used(candidate) − fuel_used(chief), the gap between the two roles that the
//       swap lets close: afterwards the old chief takes up the deputy's spending and the new chief
//       stops, so at equal deputy rates that much future spending moves off the heaviest user.
//     - Cost, by SwapRelocation:
//       re_reference: roles swap in place; the reference is re-centred on the new chief and every
//         slot is re-expressed about it (leader–follower; DESIGN §5 "the new chief keeps its own
//         slot"): no Δv, cost 0.
//       centre_chief: the chief must sit at the formation centre (a PCO/GCO about a real chief).
//         The new chief flies from its slot to the centre, the old chief from the centre into the
//         vacated slot. Each is a CW two-impulse transfer, astro/relative/cw.hpp (5.38)–(5.41),
//         from the candidate's relative state x (its NavState propagated to t_k) to rest at the
//         origin; by linearity the old chief's transfer (−x to the slot's trajectory) costs the
//         same Δv. The transfer time is the cheapest of t_f = s, 2s, … ≤ max_transfer_orbits
//         orbits (s = transfer_step_orbits), skipping the singular t_f. For a PCO of radius ρ
//         this is ≈ 1.2 nρ per spacecraft (≈ 1.2 m/s at ρ = 1 km, 7100 km).
//       kg by the rocket equation with each spacecraft's mass and I_sp (astro/force/thrust.hpp).
//     - Decline with reason exactly "swap cost exceeds budget" when
//       cost_kg > budget_fraction · saving_kg.
#include <cstdint>
#include <optional>
#include <string>

#include "astro/constants.hpp"
#include "astro/types.hpp"
#include "base/result.hpp"
#include "ground/policy/formation_snapshot.hpp"
#include "ground/policy/health.hpp"

namespace ffsim::ground {

// ---- choosing the method ----------------------------------------------------------------------------------
enum class FormationGeometry { pco, gco, along_track, in_track, explicit_elements };  // scenario Geometry
enum class FuelBalancing {
  none,
  formation_rotation,
  chief_rotation,
  automatic
};  // scenario ground.fuel_balancing
enum class FuelMethod { none, formation_rotation, chief_rotation };

// automatic: PCO/GCO → formation rotation; along-track/in-track → chief rotation; explicit elements → none.
FuelMethod fuel_balancing_method(FuelBalancing mode, FormationGeometry geometry);

// ---- (a) formation rotation -------------------------------------------------------------------------------
struct MeanOrbit {
  double a_m = 0.0;    // Brouwer mean semimajor axis ā
  double e = 0.0;      // ē
  double i_rad = 0.0;  // ī
};

struct PhaseRates {
  double n_radps = 0.0;         // n̄ = √(μ/ā³)
  double k_radps = 0.0;         // k = −1.5 J2 (Re/p̄)² n̄                                  (8.94)
  double argp_dot_radps = 0.0;  // ω̇0 = −k(2 − 2.5 sin²ī)                                 (8.92)
  double alpha_dot_z_ave_radps = 0.0;  // (α̇z)_ave = ½ k sin²ī                                   (8.98)
  double alpha_dot_ch8_radps = 0.0;    // α̇_opt,Formation, phase λ0 + α                          (8.118)
  double alpha_dot_radps = 0.0;        // α̇*_Formation, phase θ + α: FormationGuidance            (10.52)
  double sin2_i = 0.0;                 // sin²ī, for the costs below
};

// Error (invalid_argument) for ā ≤ 0, ē ∉ [0, 0.1), ī ∉ [0, π] or non-finite inputs.
Result<PhaseRates> formation_phase_rates(const MeanOrbit& reference, const astro::EarthConstants& earth);

// Per-satellite optimum (8.119), phase λ0 + α: (16/17)(ω̇0 + k sin²ī cos²α(0)).
double satellite_phase_rate_ch8_radps(const PhaseRates& rates, double alpha0_rad);

// Orbit-averaged mean-square control, no radial thrust, m²/s⁴ (× seconds → the book's m²/s³ per year):
// per satellite (8.115) and per satellite averaged over α(0) (8.117); alpha_dot in the Ch. 8 convention.
double pco_cost_per_satellite_m2ps4(const PhaseRates& rates, double rho_m, double alpha0_rad,
                                    double alpha_dot_ch8_radps);
double pco_cost_formation_m2ps4(const PhaseRates& rates, double rho_m, double alpha_dot_ch8_radps);

struct FormationRotationConfig {
  std::optional<double> alpha_dot_override_radps;  // scenario ground.alpha_dot_deg_per_day; absent: (10.52)
  double update_tolerance_radps = 1e-11;  // publish a new rate only if it moved more (≈ 5e-5 °/day)
};

struct FormationRotationDecision {
  bool update = false;           // publish new FormationGuidance with alpha_dot_radps
  double alpha_dot_radps = 0.0;  // the rate to be in force (§10.5 phase θ + α)
  std::string reason;            // "fuel balance" on update; otherwise why not
  std::string detail;
};

// current_alpha_dot_radps: the rate in force (FormationGuidance.alpha_dot_radps last published).
FormationRotationDecision decide_formation_rotation(const MeanOrbit& reference,
                                                    const astro::EarthConstants& earth,
                                                    double current_alpha_dot_radps,
                                                    const FormationRotationConfig& config = {});

// ---- (b) chief rotation -----------------------------------------------------------------------------------
enum class SwapRelocation { re_reference, centre_chief };

struct ChiefRotationConfig {
  double spread_threshold_kg = 0.05;  // scenario ground.chief_rotation_spread_kg
  double budget_fraction = 1.0;       // swap only if cost ≤ budget_fraction · saving
  double transfer_step_orbits = 0.05;
  double max_transfer_orbits = 1.5;
  double fuel_tie_kg = 1e-3;
};

inline constexpr const char* kReasonSwapTooCostly = "swap cost exceeds budget";

// The cheapest CW two-impulse transfer from x_lvlh to rest at the origin over t_f = s, 2s, … ≤ max orbits.
struct RelocationCost {
  double dv_mps = 0.0;  // |Δv_I| + |Δv_II|
  double transfer_s = 0.0;
};
Result<RelocationCost> relocation_cost(const astro::Vec6& x_lvlh, double n_radps, double transfer_step_orbits,
                                       double max_transfer_orbits);

struct SwapEstimate {
  double dv_new_chief_mps = 0.0;
  double dv_old_chief_mps = 0.0;
  double transfer_s = 0.0;
  double cost_kg = 0.0;
  double saving_kg = 0.0;
};

enum class ChiefRotationOutcome { none, swap, decline };

struct ChiefRotationDecision {
  ChiefRotationOutcome outcome = ChiefRotationOutcome::none;
  std::uint32_t candidate_id = 0;  // swap/decline: the proposed new chief
  double spread_kg = 0.0;          // max − min fuel used across alive, non-stale spacecraft
  SwapEstimate estimate;
  std::string reason;  // swap: "fuel balance"; decline: kReasonSwapTooCostly; none: why not
  std::string detail;
};

// n_radps: mean motion of the reference orbit (centre_chief cost only).
ChiefRotationDecision decide_chief_rotation(const FormationSnapshot& snapshot, const HealthReport& health,
                                            SwapRelocation relocation, double n_radps,
                                            const ChiefRotationConfig& config = {});

}  // namespace ffsim::ground
