#pragma once
// What the ground knows about the formation at decision step k (DESIGN §4 item 4): the plain inputs of
// the ground policies (health.hpp, chief_policy.hpp, fuel_policy.hpp, keep_out.hpp). No DDS:
// ground_node.cpp fills it from the step-stamped samples it buffered, then calls the policies. Units SI,
// frame in the name. Where each SpacecraftTelemetry field comes from:
//   sc_id                  scenario spacecraft[].sc_id
//   in_live_set            sc_id ∈ live_ids of the last ffsim/sim/step_status
//   dropped                sc_id ∈ StepStatus.dropped[] (the world's list is cumulative)
//   participant_present    the participant whose user_data announced `ffsim:sc=<id>` is discovered and
//                          not removed (bus PeerEvent); once removed it stays false
//   fuel_initial_kg        scenario spacecraft[].fuel_kg (for the fuel used)
//   isp_s                  scenario spacecraft[].isp_s (for the kg cost of a Δv)
//   hk                     the latest ffsim/tm/housekeeping sample with step ≤ k, if any
//   nav                    the latest ffsim/formation/nav sample with step ≤ k, if any
//
// One decision step in the node (each call pure; the order matters only through the snapshot):
//   FormationSnapshot snap = …;                                  // step k, t_k, chief in force, telemetry
//   const HealthReport health = assess_health(snap, health_cfg);
//   ChiefDecision d = decide_chief(snap, health, {ChiefTrigger::automatic, std::nullopt});
//   if (d.changed()) { publish(d); snap.chief_id = d.chief_id; snap.chief_epoch = d.epoch; }
//   for (request : operator_requests) … decide_chief(snap, health, {ChiefTrigger::operator_request, id})
//   switch (fuel_balancing_method(mode, geometry)) {                // fuel_policy.hpp
//     formation_rotation: decide_formation_rotation(reference, earth, alpha_dot_in_force, rot_cfg)
//     chief_rotation:     r = decide_chief_rotation(snap, health, relocation, n, rot_cfg);
//                         if swap: decide_chief(snap, health, {ChiefTrigger::fuel_balance, r.candidate_id})
//   }
//   const KeepOutReport ko = monitor_keep_out(snap, health, n, keep_out_cfg);  // safe-mode ko.closing_id
#include <cstdint>
#include <optional>
#include <vector>

#include "astro/types.hpp"

namespace ffsim::ground {

// Housekeeping.mode (tm.idl MODE_*), same numeric values.
enum class SpacecraftMode : std::uint8_t { standby = 0, formation_keeping = 1, reconfiguring = 2, safe = 3 };

// The latest ffsim/tm/housekeeping sample of one spacecraft (tm.idl Housekeeping, the fields the policies
// use).
struct HousekeepingTm {
  std::uint64_t step = 0;  // Housekeeping.step
  SpacecraftMode mode = SpacecraftMode::standby;
  bool is_chief = false;         // Housekeeping.role == ROLE_CHIEF
  double fuel_kg = 0.0;          // fuel left
  double mass_kg = 0.0;          // onboard mass estimate, fuel included
  double dv_used_mps = 0.0;      // Σ‖Δv‖₂ so far
  double nav_sigma_pos_m = 0.0;  // sqrt(trace P_pos): relative filter (deputy) or absolute filter (chief)
  std::uint32_t chief_id = 0;    // the chief this spacecraft follows
  std::uint32_t chief_epoch = 0;
};

// The latest ffsim/formation/nav sample of one spacecraft (formation.idl NavState, relative part).
struct NavTm {
  std::uint64_t step = 0;      // NavState.step
  double t_s = 0.0;            // NavState.t, seconds past the scenario epoch
  bool rel_valid = false;      // false for the chief and before the relative filter is initialised
  std::uint32_t chief_id = 0;  // reference of the relative estimate
  std::uint32_t chief_epoch = 0;
  astro::Vec3 rel_pos_lvlh_m = astro::Vec3::Zero();    // relative to the chief, chief's LVLH (x radial,
  astro::Vec3 rel_vel_lvlh_mps = astro::Vec3::Zero();  // y along-track, z orbit normal)
  bool abs_valid = false;                              // NavState.abs_valid
  astro::StateEci abs_eci;                             // its absolute estimate at t_s (NavState.abs_*)
};

struct SpacecraftTelemetry {
  std::uint32_t sc_id = 0;
  bool in_live_set = true;          // in the last StepStatus.live_ids
  bool dropped = false;             // listed in StepStatus.dropped
  bool participant_present = true;  // its participant has not been removed
  double fuel_initial_kg = 0.0;     // scenario fuel load at the epoch
  double isp_s = 0.0;               // scenario specific impulse (kg cost of a Δv)
  std::optional<HousekeepingTm> hk;
  std::optional<NavTm> nav;

  // Fuel used so far (scenario load − Housekeeping.fuel_kg); 0 without housekeeping.
  double fuel_used_kg() const { return hk ? fuel_initial_kg - hk->fuel_kg : 0.0; }
};

struct FormationSnapshot {
  std::uint64_t step = 0;          // decision step k
  double t_s = 0.0;                // t_k, seconds past the scenario epoch
  std::uint32_t formation_id = 1;  // ChiefAssignment.formation_id
  std::uint32_t chief_id = 0;      // chief in force (last ChiefAssignment written)
  std::uint32_t chief_epoch = 0;   // its epoch
  std::uint32_t archive_max_epoch =
      0;  // highest ChiefAssignment.epoch in the archive (ground restarts), 0: none
  std::vector<SpacecraftTelemetry> spacecraft;  // one per scenario spacecraft, any order

  const SpacecraftTelemetry* find(std::uint32_t sc_id) const;
};

}  // namespace ffsim::ground
