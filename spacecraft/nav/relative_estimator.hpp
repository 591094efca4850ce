#pragma once
// RelativeEstimator: the one relative-navigation interface FlightCore holds, over either filter of
// nav.cooperative (scenario::joint_filter_runs): the joint formation filter (formation_navigator.hpp), which
// every member, the chief too, runs on everyone's raw data; or one filter per deputy (relative_navigator.hpp),
// which a deputy runs on its own and the chief's data (and, with partner_links, the partners' links to it).
// One step() is DESIGN §4's navigation order: at a chief change re-reference (or cold-start) from the peers'
// step-(k−1) reports; fuse those at t_(k−1); propagate to t_k; fuse the own step-k links. Frames and units
// as the filters: the chief's LVLH, m, m/s, bias m. No logging, no I/O.
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "astro/types.hpp"
#include "base/result.hpp"
#include "spacecraft/nav/relative_navigator.hpp"

namespace ffsim::fsw::nav {

// What a spacecraft publishes about its navigation at a step (NavState, less its stamps).
struct NavReport {
  GnssFix raw_fix;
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

// A peer's NavState of step k−1: its report, its id and time, and its range links.
struct PeerReport : NavReport {
  std::uint32_t sc_id = 0;
  double t_s = 0.0;
  std::vector<RangeObservation> links;  // its own measurements, partner_id = the far end
};

// The own absolute estimate as published at step k−1.
struct OwnAbsolute {
  double t_s = 0.0;
  astro::StateEci state;
  astro::Mat6 cov = astro::Mat6::Zero();
};

struct RelativeStepInputs {
  double t_s = 0.0;                              // t_k
  std::uint32_t chief_id = 0;                    // the chief in force at step k
  std::uint32_t previous_chief_id = 0;           // at step k−1; 0 before the first step
  std::span<const PeerReport> peers;             // the peers' step-(k−1) reports the step waited for
  std::optional<GnssFix> own_fix;                // own raw fix of step k−1 (none at the first step)
  std::optional<OwnAbsolute> own_abs;            // own absolute estimate of step k−1
  std::span<const RangeObservation> own_ranges;  // own links of step k
};

struct RelativeStepResult {
  std::optional<double> max_nis;              // of the peer data fused at t_(k−1), if any were
  std::optional<astro::Vec6> rel_at_chief_t;  // own LVLH state at the chief's report time, for the controller
};

class RelativeEstimator {
 public:
  virtual ~RelativeEstimator() = default;
  virtual Result<RelativeStepResult> step(const RelativeStepInputs& in) = 0;
  // An own impulse executed at t_k⁺ (own LVLH): the estimate follows it.
  virtual void apply_own_impulse(const astro::Vec3& dv_lvlh_mps) = 0;
  virtual bool initialized() const = 0;  // an own estimate exists
  virtual RelVec state() const = 0;      // own [ρ ρ̇ b]; requires initialized()
  virtual RelMat covariance() const = 0;
  virtual RelativeNavDiagnostics diagnostics() const = 0;
};

// joint: the formation filter (else one filter per deputy); partner_links: a per-deputy filter fuses the
// partners' estimates and links too (the joint filter always does).
std::unique_ptr<RelativeEstimator> make_relative_estimator(const RelativeNavConfig& cfg, bool joint,
                                                           std::uint32_t self_id, std::uint32_t chief_id,
                                                           bool partner_links);

}  // namespace ffsim::fsw::nav
