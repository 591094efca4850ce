#pragma once
// Spacecraft health as the ground sees it at decision step k (DESIGN §1 "watches health", §4 drops).
// Step-based: no clock is read; staleness is counted in steps of the lockstep, so a run replays identically.
//
//   lost   the world dropped it (not in StepStatus.live_ids, or listed in StepStatus.dropped) or its DDS
//          participant was removed. Permanent: the world never readmits a dropped member (DESIGN §4).
//   stale  alive, but no Housekeeping for `stale_after_steps` steps: steps_since_housekeeping = k − hk.step
//          (k + 1 when none ever arrived, i.e. steps 0…k all missing) and stale ⇔ that ≥ stale_after_steps.
//          A late Housekeeping is a deadline miss, not a loss (the spacecraft may be slow, not dead).
//   nav healthy  alive, not stale and Housekeeping.nav_sigma_pos_m finite and < nav_sigma_max_m.
// A spacecraft in safe mode can be alive and navigating; it is only not a chief candidate (chief_policy.hpp).
//
// Example (the node):
//   const HealthReport h = assess_health(snapshot, {cfg.housekeeping_stale_steps, cfg.nav_healthy_sigma_m});
//   if (const auto* c = h.find(snapshot.chief_id); c && c->lost) … decide_chief(…)   // chief lost
#include <cstdint>
#include <string>
#include <vector>

#include "ground/policy/formation_snapshot.hpp"

namespace ffsim::ground {

struct HealthConfig {
  std::uint32_t stale_after_steps = 5;  // scenario ground.housekeeping_stale_steps; ≥ 1
  double nav_sigma_max_m = 10.0;        // scenario ground.nav_healthy_sigma_m; > 0
};

enum class LostCause {
  none,
  dropped_by_world,     // absent from StepStatus.live_ids or listed in StepStatus.dropped
  participant_removed,  // its DDS participant was removed (lease expired, process gone)
};

struct SpacecraftHealth {
  std::uint32_t sc_id = 0;
  bool lost = false;
  LostCause lost_cause = LostCause::none;  // dropped_by_world wins when both hold (the world's word is final)
  bool stale = false;
  std::uint64_t steps_since_housekeeping = 0;
  bool nav_healthy = false;
  std::string detail;  // one line for the log and the archive, e.g. "sc 3 stale: no housekeeping for 7 steps"

  bool alive() const { return !lost; }
};

struct HealthReport {
  std::uint64_t step = 0;
  std::vector<SpacecraftHealth> spacecraft;  // sorted by sc_id

  const SpacecraftHealth* find(std::uint32_t sc_id) const;
};

// Pure: same snapshot and config → same report. FFSIM_ASSERT on a config outside its domain.
HealthReport assess_health(const FormationSnapshot& snapshot, const HealthConfig& config);

}  // namespace ffsim::ground
