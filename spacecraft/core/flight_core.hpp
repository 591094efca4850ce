#pragma once
// Flight software of one spacecraft, DDS-free (DESIGN §4, STYLE §3): absolute GNSS filter, the relative
// navigator about the chief (deputies), two-impulse formation keeping (book 10.5) toward the guidance slot,
// fuel and Δv bookkeeping, mode and role. It never sees truth: only its own sensors, the peers' step-(k−1)
// reports and the ground's chief and guidance. spacecraft_node.cpp is its shell. Determinism: same
// configuration and inputs → the same outputs, bit for bit.
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "astro/types.hpp"
#include "base/result.hpp"
#include "services/scenario/scenario.hpp"
#include "spacecraft/control/gve_impulsive.hpp"
#include "spacecraft/control/lqr.hpp"
#include "spacecraft/control/thruster.hpp"
#include "spacecraft/nav/absolute_filter.hpp"
#include "spacecraft/nav/formation_navigator.hpp"
#include "spacecraft/nav/relative_navigator.hpp"

namespace ffsim::fsw {

enum class Mode : std::uint8_t { standby = 0, formation_keeping = 1, reconfiguring = 2, safe = 3 };
// "standby", "keep", "reconfiguring", "safe" (the words of the ground's mode_name and the console).
std::string_view to_string(Mode m);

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

struct NavOutput {
  nav::GnssFix raw_fix;
  bool abs_valid = false;
  astro::StateEci abs;
  astro::Mat6 abs_cov = astro::Mat6::Zero();
  bool rel_valid = false;
  std::uint32_t chief_id = 0;
  astro::Vec6 rel_lvlh = astro::Vec6::Zero();
  astro::Mat6 rel_cov = astro::Mat6::Zero();
  double range_bias_m = 0.0;
  astro::Vec3 burn_dv_lvlh_mps = astro::Vec3::Zero();  // impulse executed at t_k⁺ (own LVLH), zero if none
};

// What a peer published for step k−1 in its NavState: the NavOutput it computed, stamped with its id and
// time, and its range links.
struct PeerReport : NavOutput {
  std::uint32_t sc_id = 0;
  double t_s = 0.0;
  std::vector<nav::RangeObservation> links;  // its own measurements, partner_id = the far end
};

struct StepInputs {
  std::uint64_t k = 0;
  double t_s = 0.0;
  OwnSensors own;
  std::span<const PeerReport> peers;  // the live peers' step-(k−1) reports it needs (PeerData); none at k = 0
  std::uint32_t chief_id = 0;
  std::uint32_t chief_epoch = 0;
  Guidance guidance;
  std::optional<Mode> commanded_mode;  // a ground Command effective at this step (safe, keep, standby)
  bool safe_mode_commanded = false;    // dropped by the world: safe, whatever was commanded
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
  NavOutput nav;
  std::vector<nav::RangeObservation> ranges;  // what we publish in NavState(k).links
  Health health;
  std::optional<Burn> burn;
};

class FlightCore {
 public:
  explicit FlightCore(const scenario::FlightSoftwareConfig& cfg);
  Result<StepOutputs> step(const StepInputs& in);
  std::uint32_t sc_id() const { return cfg_.sc_id; }
  std::uint32_t relative_cold_starts() const { return cold_starts_; }
  Mode mode() const { return mode_; }
  PeerData peer_data() const;

 private:
  nav::RelativeNavConfig relative_config() const;
  std::size_t deputies() const;
  std::optional<astro::Vec3> control(const StepInputs& in, const PeerReport* chief,
                                     const astro::Vec6& rel_at_chief_t);
  std::optional<astro::Vec3> lqr_control(const StepInputs& in, const PeerReport* chief);
  void change_chief(const StepInputs& in);
  void change_chief_cooperative(const StepInputs& in);
  Result<void> cooperative_navigation(const StepInputs& in, const PeerReport* chief,
                                      std::optional<astro::Vec6>& rel_at_chief_t);
  // The relative estimate in use: the joint filter's own block (nav.cooperative) or the deputy's filter.
  bool relative_ready() const;
  nav::RelVec relative_state() const;
  nav::RelMat relative_covariance() const;
  nav::RelativeNavDiagnostics relative_diagnostics() const;

  scenario::FlightSoftwareConfig cfg_;
  astro::EarthConstants earth_;
  nav::AbsoluteFilter absolute_;
  // Exactly one of the two runs (scenario::joint_filter_runs): the joint filter of the whole formation, or
  // one filter per deputy.
  std::optional<nav::RelativeNavigator> relative_;
  std::optional<nav::FormationNavigator> formation_;
  control::TwoImpulseKeeper keeper_;
  std::optional<control::DlqrKeeper> dlqr_;  // control.law lqr: built at the first decision
  control::DeltaVLedger ledger_;
  Mode mode_ = Mode::formation_keeping;
  std::optional<nav::GnssFix> last_own_fix_;  // own fix of step k−1, differenced with the chief's
  std::uint32_t maneuvers_ = 0;
  std::uint32_t last_chief_id_ = 0;     // the chief of the previous step (0 before the first)
  std::uint32_t guidance_version_ = 0;  // the slot's FormationGuidance version last seen
  double reconfigure_until_s_ = -1.0;   // reconfiguring: until the arc planned for the new slot ends
  struct AbsoluteAt {
    double t_s = 0.0;
    astro::StateEci state;
    astro::Mat6 cov = astro::Mat6::Zero();
  };
  std::optional<AbsoluteAt> last_abs_;  // own absolute estimate as published last step
  std::uint32_t cold_starts_ = 0;       // chief changes that had to restart the relative filter
  std::uint32_t rejected_ = 0;
  double last_nis_ = 0.0;
};

}  // namespace ffsim::fsw
