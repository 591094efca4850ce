#pragma once
// Flight software of one spacecraft, DDS-free (DESIGN §4, STYLE §3): absolute GNSS filter, one relative
// estimator about the chief (nav/relative_estimator.hpp: the joint filter or one per deputy), two-impulse
// formation keeping (book 10.5) or LQR toward the guidance slot, fuel and Δv bookkeeping, the mode machine
// (modes/mode_machine.hpp), the ground commands' lifecycle, and which chief and slot are in force. It never
// sees truth: only its own sensors, the peers' step-(k−1) reports and the ground's chief, guidance and
// commands. spacecraft/node is its shell, spacecraft/wire its conversions. Determinism: same configuration
// and inputs → the same outputs, bit for bit.
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "astro/types.hpp"
#include "base/result.hpp"
#include "services/scenario/scenario.hpp"
#include "spacecraft/control/gve_impulsive.hpp"
#include "spacecraft/control/lqr.hpp"
#include "spacecraft/control/thruster.hpp"
#include "spacecraft/modes/mode_machine.hpp"
#include "spacecraft/nav/absolute_filter.hpp"
#include "spacecraft/nav/relative_estimator.hpp"

namespace ffsim::fsw {

using modes::Mode;
using modes::to_string;
using NavOutput = nav::NavReport;  // what we publish in NavState(k)
using PeerReport = nav::PeerReport;

struct OwnSensors {
  nav::GnssFix gnss;                          // own raw fix at t_k
  std::vector<nav::RangeObservation> ranges;  // own raw range/range-rate to each partner at t_k
};

struct Guidance {
  std::uint32_t version = 0;
  double rho_m = 0.0;
  double alpha0_rad = 0.0;
  double alpha_dot_radps = 0.0;
  double ref_t_s = 0.0;
  bool at_reference = false;
  double along_track_m = 0.0;  // leader–follower: the slot's along-track offset from the chief
};

// Which chief is in force at step k: the ground's ChiefAssignment of the SensorFrame's epoch, or, before the
// ground assigned one (epoch 0), the SensorFrame's own chief_id.
struct ChiefInForce {
  std::uint32_t epoch = 0;           // SensorFrame.chief_epoch
  std::uint32_t frame_chief_id = 0;  // SensorFrame.chief_id
  std::uint32_t assigned_id = 0;     // ChiefAssignment(epoch).chief_id; unused at epoch 0
};
std::uint32_t resolve_chief(const ChiefInForce& c);

// A ground Command (DESIGN §3). Kinds the flight software does not know are rejected.
enum class CommandKind : std::uint8_t { mode_safe, mode_keep, mode_standby, unknown };
struct GroundCommand {
  std::uint32_t cmd_id = 0;
  std::uint64_t effective_step = 0;
  CommandKind kind = CommandKind::unknown;
  std::uint32_t wire_kind = 0;  // the kind as sent (named in a rejection)
  std::string text;             // the operator's command line (for the shell's log)
};
enum class AckStatus : std::uint8_t { accepted, rejected, completed };
struct CommandAck {
  std::uint32_t cmd_id = 0;
  std::uint64_t step = 0;
  AckStatus status = AckStatus::accepted;
  std::string reason;
  std::string text;  // the command's
};
std::string_view to_string(AckStatus s);  // "accepted", "rejected", "completed"

struct StepInputs {
  std::uint64_t k = 0;
  double t_s = 0.0;
  OwnSensors own;
  std::span<const PeerReport> peers;  // the live peers' step-(k−1) reports it needs (PeerData); none at k = 0
  ChiefInForce chief;
  std::optional<Guidance> guidance;  // the ground's FormationGuidance in force; none: the designed slot
  std::span<const GroundCommand> commands;  // received since the previous step
  bool dropped = false;                     // dropped by the world: safe, whatever was commanded
};

// Whose NavState(k−1) a step needs (DESIGN §4): the joint filter and the partner-link rule fuse every peer's;
// the per-deputy filter otherwise fuses only the chief's (and at a chief change the old chief's as well).
enum class PeerData { every_peer, chief_only };

// The peers to wait for at step k > 0: live ones, never ourselves. With chief_only a deputy waits for the
// chief in force and, at a chief change, the previous chief; the chief waits for nobody (it needs no peer).
std::vector<std::uint32_t> peers_to_wait_for(PeerData need, std::uint32_t self,
                                             std::span<const std::uint32_t> live_ids, std::uint32_t chief_id,
                                             std::uint32_t previous_chief_id);

struct Health {
  Mode mode = Mode::standby;
  bool chief = false;
  double fuel_kg = 0.0;
  double mass_kg = 0.0;
  double dv_used_mps = 0.0;     // Σ‖Δv‖₂
  double dv_used_l1_mps = 0.0;  // Σ‖Δv‖₁
  double nav_sigma_pos_m = 0.0;
  double nav_sigma_vel_mps = 0.0;
  double nis = 0.0;
  std::uint32_t rejected = 0;
};

struct Burn {
  std::uint32_t maneuver_id = 0;
  astro::Vec3 dv_lvlh_mps = astro::Vec3::Zero();
  double fuel_used_kg = 0.0;
  double fuel_left_kg = 0.0;
};

struct StepOutputs {
  NavOutput nav;                              // nav.chief_id: the chief in force
  std::uint32_t chief_epoch = 0;              // in force at this step
  std::uint32_t guidance_version = 0;         // in force at this step (0: the designed slot)
  std::vector<nav::RangeObservation> ranges;  // what we publish in NavState(k).links
  Health health;
  std::optional<Burn> burn;
  std::vector<CommandAck> acks;        // rejected, then accepted, then completed; each in cmd_id order
  std::optional<Error> control_error;  // the LQR gain could not be computed (the first time only; retried)
};

class FlightCore {
 public:
  explicit FlightCore(const scenario::FlightSoftwareConfig& cfg);
  Result<StepOutputs> step(const StepInputs& in);
  std::uint32_t sc_id() const { return cfg_.sc_id; }
  Mode mode() const { return modes_.mode(); }
  PeerData peer_data() const;
  // The chief in force at the last step (0 before the first).
  std::uint32_t chief_id() const { return last_chief_id_; }
  // peers_to_wait_for at the next step, whose chief in force is chief_id.
  std::vector<std::uint32_t> peers_to_wait_for(std::span<const std::uint32_t> live_ids,
                                               std::uint32_t chief_id) const;

 private:
  std::size_t deputies() const;
  std::optional<Mode> take_commands(const StepInputs& in, std::vector<CommandAck>& acks,
                                    std::vector<GroundCommand>& effective);
  std::optional<astro::Vec3> control(const StepInputs& in, const Guidance& g, const PeerReport* chief,
                                     const astro::Vec6& rel_at_chief_t, StepOutputs& out);
  std::optional<astro::Vec3> lqr_control(const StepInputs& in, const Guidance& g, const PeerReport* chief,
                                         StepOutputs& out);

  scenario::FlightSoftwareConfig cfg_;
  astro::EarthConstants earth_;
  nav::AbsoluteFilter absolute_;
  std::unique_ptr<nav::RelativeEstimator> relative_;
  control::TwoImpulseKeeper keeper_;
  std::optional<control::DlqrKeeper> dlqr_;  // control.law lqr: built at the first decision
  bool dlqr_failed_ = false;                 // its gain failed once (reported once, retried each period)
  control::DeltaVLedger ledger_;
  modes::ModeMachine modes_;
  std::map<std::uint32_t, GroundCommand> commands_;  // received, not yet completed or rejected
  std::set<std::uint32_t> accepted_;                 // cmd_ids answered ACCEPTED
  std::optional<nav::GnssFix> last_own_fix_;         // own fix of step k−1, differenced with the chief's
  std::optional<nav::OwnAbsolute> last_abs_;         // own absolute estimate as published last step
  std::uint32_t maneuvers_ = 0;
  std::uint32_t last_chief_id_ = 0;  // the chief of the previous step (0 before the first)
  std::uint32_t rejected_ = 0;
  double last_nis_ = 0.0;
};

}  // namespace ffsim::fsw
