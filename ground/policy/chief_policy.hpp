#pragma once
// Chief reassignment (DESIGN §5 "Ground": chief lost → new chief effective within one decision period; fuel
// policy; operator). Pure: decide_chief maps what the ground knows at decision step k to keep / change /
// refuse, with effective_step = k + 1 (DESIGN §4 item 4). ground_node.cpp writes a change as ChiefAssignment
// {epoch, chief_id, reason, decided_step, effective_step}, archives reason and detail, and answers an
// operator with the reason of a refusal. The book gives no chief-reassignment rule ([Alfriend2010] Ch. 10
// treats the chief as a non-maneuvering reference; digest seed-001-book-ch9-10.md §7.2), so the rule below is
// ours.
//
// Triggers, one per call (the node calls them in this order at a decision step, updating the snapshot's
// chief_id/chief_epoch after a change):
//   automatic         change only if the chief in force is lost (health.hpp) → reason "chief lost".
//   operator_request  `candidate_id` named: change to it if it is a chief candidate, else refuse saying why
//                     (unknown, lost, stale, navigation not healthy, safe mode, already chief). Not named:
//                     the ranked choice below among the candidates other than the chief → "operator request".
//   fuel_balance      `candidate_id` from decide_chief_rotation (fuel_policy.hpp), checked like an operator's
//                     → "fuel balance".
//
// Chief candidate: alive, not stale, navigation healthy, Housekeeping present, not in safe mode.
// Ranked choice (automatic and unnamed operator requests), first rule that separates wins:
//   1. most fuel left (Housekeeping.fuel_kg): the chief is the formation's navigation reference for the rest
//      of the mission, so the one with the longest life takes it; values within fuel_tie_kg of the best tie.
//   2. geometry: closest to the formation centre, i.e. smallest |NavState.rel_pos_lvlh_m| about the chief in
//      force or, once it is lost, about the virtual chief that continues its reference (DESIGN §5); a
//      spacecraft without a valid relative estimate about that chief ranks last here; within distance_tie_m
//      of the closest tie.
//   3. lowest sc_id.
//
// Epochs: ChiefAssignment.epoch increases by one at every change, also across ground restarts: the next epoch
// is 1 + the largest epoch known anywhere (archive, the one in force, every epoch spacecraft report in
// Housekeeping and NavState — a spacecraft may hold an epoch the archive lost in a crash).
#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "base/result.hpp"
#include "ground/policy/formation_snapshot.hpp"
#include "ground/policy/health.hpp"

namespace ffsim::ground {

struct ChiefPolicyConfig {
  double fuel_tie_kg = 1e-3;    // fuel left within 1 g of the best counts as equal
  double distance_tie_m = 1.0;  // distances to the centre within 1 m count as equal (nav σ is metres)
};

enum class ChiefTrigger { automatic, operator_request, fuel_balance };

struct ChiefRequest {
  ChiefTrigger trigger = ChiefTrigger::automatic;
  std::optional<std::uint32_t> candidate_id;  // operator's named spacecraft, or the fuel policy's proposal
};

enum class ChiefOutcome { keep, change, refuse };

// Reason strings as written to ChiefAssignment.reason (≤ 64 characters).
inline constexpr const char* kReasonChiefLost = "chief lost";
inline constexpr const char* kReasonFuelBalance = "fuel balance";
inline constexpr const char* kReasonOperator = "operator request";
inline constexpr const char* kReasonNoCandidate = "no healthy candidate";

struct ChiefDecision {
  ChiefOutcome outcome = ChiefOutcome::keep;
  std::uint32_t chief_id = 0;  // change: the new chief; keep/refuse: the chief in force
  std::uint32_t epoch = 0;     // change: the next epoch; keep/refuse: the epoch in force
  std::string reason;          // change: kReasonChiefLost | kReasonFuelBalance | kReasonOperator;
                               // refuse: why, e.g. kReasonNoCandidate, "sc 4 is lost"; keep: "chief alive"
  std::string detail;          // how the choice was made, for the log and the archive
  std::uint64_t decided_step = 0;    // k
  std::uint64_t effective_step = 0;  // k + 1

  bool changed() const { return outcome == ChiefOutcome::change; }
};

// Why `sc_id` cannot be chief now, or nullopt if it is a candidate (the rule above).
std::optional<std::string> chief_ineligibility(const FormationSnapshot& snapshot, const HealthReport& health,
                                               std::uint32_t sc_id);

ChiefDecision decide_chief(const FormationSnapshot& snapshot, const HealthReport& health,
                           const ChiefRequest& request, const ChiefPolicyConfig& config = {});

// 1 + max(known); 1 (the scenario's initial assignment) when nothing is known. Error when the largest known
// epoch is already UINT32_MAX (no next epoch fits ChiefAssignment.epoch).
Result<std::uint32_t> next_chief_epoch(std::span<const std::uint32_t> known_epochs);
// The largest epoch in a snapshot: chief_epoch, archive_max_epoch, and every Housekeeping/NavState
// chief_epoch.
std::uint32_t max_known_epoch(const FormationSnapshot& snapshot);

}  // namespace ffsim::ground
