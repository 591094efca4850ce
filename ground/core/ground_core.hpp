#pragma once
// The ground's decisions as one pure core (DESIGN §4 item 4, §5): GroundCore owns what the ground has in
// force (the chief, every spacecraft's guidance, the last command id, the keep-out memory, the cursor of the
// scenario's ground_command events) and maps the snapshot of decision step k plus the operator requests
// received since the last decision step to the decisions of that step, as values. ground/node writes them
// (wire.hpp converts to the IDL types), archives them and waits for their delivery; the core sees no DDS, no
// archive, no clock and logs nothing (its log notes are for the shell to print).
//
// Decision step k, in this order (each policy in ground/policy, the order matters through the snapshot):
//   1. health (health.hpp);
//   2. the chief (chief_policy.hpp): lost → the best candidate, every slot re-expressed about it, the lost
//      chief's last absolute estimate as the virtual chief's reference (DESIGN §5); refused → an event;
//   3. the scenario's ground_command events of steps ≤ k not yet carried out, then the operator's requests in
//      arrival order (operator_command.hpp), each answered (the scripted ones with an event only);
//   4. fuel balancing by chief rotation (fuel_policy.hpp), declines archived once per change of reason;
//   5. keep-out (keep_out.hpp): an event when a pair enters alert, its closing spacecraft commanded to safe
//      mode once.
// Everything decided at k is effective at k + 1.
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "astro/elements/orbital_elements.hpp"
#include "base/result.hpp"
#include "ground/policy/formation_snapshot.hpp"
#include "ground/policy/operator_command.hpp"
#include "ground/policy/slots.hpp"
#include "services/scenario/scenario.hpp"

namespace ffsim::ground {

// FormationGuidance.geometry (ground.idl GEOMETRY_*, the values checked in ground/node/wire.cpp).
enum class GuidanceGeometry : std::uint8_t { pco = 0, gco = 1, along_track = 2, in_track = 3 };

// The chief in force (ground.idl ChiefAssignment).
struct ChiefInForce {
  std::uint32_t formation_id = 1;
  std::uint32_t epoch = 1;
  std::uint32_t chief_id = 0;
  std::string reason = "initial";  // "initial" or a chief_policy.hpp kReason*
  std::uint64_t decided_step = 0;
  std::uint64_t effective_step = 0;
};

// One spacecraft's slot about the formation reference (ground.idl FormationGuidance).
struct Guidance {
  std::uint32_t sc_id = 0;
  std::uint32_t formation_id = 1;
  std::uint32_t version = 1;
  std::uint64_t effective_step = 0;
  GuidanceGeometry geometry = GuidanceGeometry::pco;
  Slot slot;                 // ρ, along-track offset, α0, α̇ and ref_t (the epoch of ref_mean too)
  double rho_cross_m = 0.0;  // cross-track amplitude: ρ for a PCO, √3/2 ρ for a GCO (cross_track_amplitude_m)
  bool virtual_chief = false;                   // the reference is a virtual chief (DESIGN §5)
  astro::elements::ClassicalElements ref_mean;  // reference Brouwer mean elements at slot.ref_t_s
};

// The cross-track amplitude of a slot of in-plane size ρ: PCO ρ_z = ρ ([Alfriend2010] (6.69)–(6.74)), GCO
// ρ_z = √3/2 ρ (Sec. 5.1, astro/formation/element_formations.hpp), 0 for the other geometries' ρ = 0 slots.
double cross_track_amplitude_m(GuidanceGeometry geometry, double rho_m);

// Command.kind (ground.idl CMD_MODE_*, the values checked in ground/node/wire.cpp).
enum class CommandKind : std::uint8_t { mode_safe = 1, mode_keep = 2, mode_standby = 3 };

// A command to one spacecraft (ground.idl Command).
struct GroundCommand {
  std::uint32_t sc_id = 0;
  std::uint32_t cmd_id = 0;
  std::uint64_t issued_step = 0;  // the decision step k
  std::uint64_t effective_step = 0;
  CommandKind kind = CommandKind::mode_keep;
  std::array<double, 6> args{};
  std::string text;  // ≤ 128 characters (Command.text)
};

// An archive event (ground/archive ArchiveEvent).
struct GroundEvent {
  std::uint64_t step = 0;
  double t_s = 0.0;
  std::string source;  // "ground", "console-<id>"
  std::string kind;    // "chief_assigned", "keep_out", "operator_command", ...
  std::string detail;
};

// An operator's request (console.idl OperatorRequest), waiting for the next decision step.
struct PendingRequest {
  std::uint32_t console_id = 0;
  std::uint32_t request_id = 0;
  std::string text;
};

// console.idl REPLY_* (the values checked in ground/node/wire.cpp).
enum class ReplyStatus : std::uint8_t { ok = 0, rejected = 1, error = 2 };

// The answer to a PendingRequest (console.idl OperatorReply).
struct OperatorAnswer {
  std::uint32_t console_id = 0;
  std::uint32_t request_id = 0;
  ReplyStatus status = ReplyStatus::ok;
  std::uint64_t effective_step = 0;  // k + 1 when ok, else 0
  std::string text;                  // ≤ 1024 characters (OperatorReply.text)
};

// A line for the shell's log.
struct LogNote {
  bool warning = false;
  std::string text;
};

// The decisions of one step, each list in decision order: the shell writes and archives them in that order.
struct Decisions {
  std::vector<ChiefInForce> chief;  // new assignments (the last one is in force)
  std::vector<Guidance> guidance;   // new versions (a spacecraft can appear more than once)
  std::vector<GroundCommand> commands;
  std::vector<GroundEvent> events;
  std::vector<OperatorAnswer> answers;
  std::vector<LogNote> log;
};

// What a resumed ground takes from its archive (DESIGN §6); empty for a first ground.
struct GroundStart {
  std::optional<ChiefInForce> chief;           // the last ChiefAssignment archived
  std::map<std::uint32_t, Guidance> guidance;  // the last FormationGuidance archived, by sc_id
  std::uint32_t last_cmd_id = 0;               // the largest cmd_id archived
};

// run_info.ground_session as the archive holds it (decimal text) → the session number; an error naming the key
// and the value when it is not a number in [1, UINT32_MAX − 1] (a resumed ground takes the next one).
Result<std::uint32_t> parse_ground_session(const std::string& value);

class GroundCore {
 public:
  // The scenario's chief (epoch 1) and every spacecraft's initial slot (version 1), or the ones of `start`.
  // Error: formation rotation without a phase rate (fuel_policy.hpp formation_phase_rates).
  static Result<GroundCore> create(const scenario::Scenario& scenario, const GroundStart& start = {});

  // The chief and every guidance in force, to publish at start (transient-local state), and a log note.
  Decisions initial() const;

  // Decision step snapshot.step (the header's order). The core fills the snapshot's formation_id, chief_id
  // and chief_epoch from the chief in force; the caller fills step, t_s and the telemetry.
  Decisions decide(FormationSnapshot snapshot, std::span<const PendingRequest> requests);

  // The answers to requests no decision step will carry out: rejected when the ground makes no decisions
  // (ground.decision_period_steps 0), an error when the run ended before the next decision step.
  enum class Undecided { no_decision_steps, run_ended };
  static std::vector<OperatorAnswer> answer_undecided(std::span<const PendingRequest> requests,
                                                      Undecided why);

  const ChiefInForce& chief() const { return chief_; }
  const std::map<std::uint32_t, Guidance>& guidance() const { return guidance_; }
  std::uint32_t last_cmd_id() const { return last_cmd_id_; }
  std::size_t scripted_done() const { return scripted_done_; }  // ground_command events carried out

 private:
  struct Step;  // one decision step's working state (ground_core.cpp)

  GroundCore(const scenario::Scenario& scenario, double alpha_dot_radps);
  void assign_chief(Step& st, std::uint32_t chief_id, std::uint32_t epoch, const std::string& reason,
                    const std::string& detail);
  int reexpress_slots(Step& st, std::uint32_t new_chief, std::optional<std::uint32_t> lost_chief);
  std::uint32_t issue_command(Step& st, std::uint32_t sc_id, SpacecraftMode mode, const std::string& text);
  std::pair<ReplyStatus, std::string> execute(Step& st, const std::string& text);
  std::pair<ReplyStatus, std::string> set_formation(Step& st, const FormationSetCommand& f);
  void rotate_chief(Step& st);
  void keep_out(Step& st);

  scenario::Scenario scenario_;
  double alpha_dot_radps_ = 0.0;  // formation rotation rate at the start (0: none)
  double reference_n_radps_ = 0.0;
  ChiefInForce chief_;
  std::map<std::uint32_t, Guidance> guidance_;  // by sc_id
  std::uint32_t last_cmd_id_ = 0;
  std::vector<std::size_t> scripted_;  // the ground_command events (indices into scenario_.events), by step
  std::size_t scripted_done_ = 0;
  std::set<std::pair<std::uint32_t, std::uint32_t>> keep_out_pairs_;  // in alert at the last decision
  std::set<std::uint32_t> keep_out_safed_;  // commanded to safe mode by keep-out (once each)
  std::string last_rotation_decline_;       // the chief-rotation decline last archived
};

}  // namespace ffsim::ground
