#pragma once
// RelativeNavigator: a deputy's estimate of its state relative to the current chief, in the chief's LVLH,
// plus its own range bias: x = [x y z ẋ ẏ ż b] (7 states), EKF or UKF-A, prediction model selectable.
// Source: issue 5 item 1 and DESIGN §4, the navigation order of step k:
//   1. fuse_peer_step(k−1 data) at t_(k−1): own and chief raw GNSS fixes of the same epoch, differenced
//      (measurements/gnss.hpp), then the partners' step-(k−1) range-rates (and optionally ranges) to us —
//      their instrument, so no own-bias term (see fuse_partner_range); a non-chief partner's link uses its
//      relative estimate and covariance (measurements/isl_range.hpp);
//   2. propagate_to(t_k) (relative_prediction.hpp; the partners' estimates are carried along with the same
//   model);
//   3. fuse_own(step-k range and range-rate), the own bias state applying.
//   Initialisation: from the first differenced fix pair (position; velocity from the fixes' velocities),
//   P0 = diag(p0_pos², p0_vel², p0_bias²) — never from anything the world knows. Chief change: rereference()
//   (rereference.hpp) with `relaxed` gating for rereference_settle_steps propagations.
// Every measurement is screened (NaN/inf), gated (chi2_gate.hpp) and fused in Joseph form; rejections are
// counted by reason in diagnostics(). No logging, no I/O: the shell logs what diagnostics() returns.
// Frame/units: LVLH of astro/frames/lvlh.hpp (ω_x from the chief's modelled J2 acceleration when
// use_chief_j2_accel), m, m/s; times in s past the scenario epoch.
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "astro/constants.hpp"
#include "astro/relative/relative_model.hpp"
#include "astro/types.hpp"
#include "base/result.hpp"
#include "spacecraft/nav/filters/chi2_gate.hpp"
#include "spacecraft/nav/filters/ekf.hpp"
#include "spacecraft/nav/filters/ukf.hpp"
#include "spacecraft/nav/measurements/gnss.hpp"
#include "spacecraft/nav/measurements/isl_range.hpp"
#include "spacecraft/nav/relative_prediction.hpp"
#include "spacecraft/nav/rereference.hpp"

namespace ffsim::fsw::nav {

inline constexpr int kRelStates = 7;  // 6 LVLH + range bias
inline constexpr int kBiasIndex = 6;
using RelVec = StateVec<kRelStates>;
using RelMat = StateMat<kRelStates>;

enum class FilterKind { ekf, ukf };

struct RelativeNavConfig {
  FilterKind filter = FilterKind::ekf;
  PredictionModel model = PredictionModel::hcw;
  astro::EarthConstants earth = astro::kEgm96;
  double p0_pos_m = 10.0;        // nav.p0_pos_m
  double p0_vel_mps = 0.05;      // nav.p0_vel_mps
  double p0_bias_m = 0.5;        // prior σ of the range bias (the default bias is 0.2 m)
  double q_accel_m2ps3 = 1e-10;  // differential unmodelled acceleration PSD (HCW vs J2 at km: ~1e-7 m/s²)
  double q_bias_m2ps = 1e-10;    // range-bias random walk
  GnssNoise own_gnss{0.5, 0.05, false};  // white part only: the common error cancels
  GnssNoise chief_gnss{0.5, 0.05, false};
  IslNoise isl{};
  // Ranges measured by a partner carry the partner's constant bias, which this 7-state filter does not model.
  // Treated as white it biases the own-bias estimate (measured: 0.09 m off, 10σ, over one orbit), so by
  // default only the partners' range-rates are fused; with fuse_partner_range their ranges too, with
  // partner_bias_sigma_m² added to R (knowingly optimistic for a constant bias).
  bool fuse_partner_range = false;
  double partner_bias_sigma_m = 0.2;
  bool use_chief_j2_accel = true;
  double fix_epoch_tol_s = 1e-6;  // own and chief fixes must share the epoch
  Chi2GateConfig gate{};
  UkfParams ukf{};
  double rereference_inflation = 4.0;  // nav.rereference_inflation
  int rereference_settle_steps = 30;   // nav.rereference_settle_steps
  double nonlinear_max_step_s = 2.0;
};

// What the chief published for step k−1 (its NavState).
struct ChiefData {
  bool abs_valid = false;
  double t_s = 0.0;
  astro::StateEci abs;  // absolute estimate
  astro::Mat6 abs_cov = astro::Mat6::Zero();
  GnssFix raw_fix;  // raw fix of the same step
};

// A non-chief partner's relative estimate (its NavState), w.r.t. the same chief.
struct PartnerEstimate {
  std::uint32_t id = 0;
  double t_s = 0.0;
  astro::Vec6 rel_lvlh = astro::Vec6::Zero();
  astro::Mat6 rel_cov = astro::Mat6::Zero();
};

struct PeerStepInputs {
  double t_s = 0.0;                                  // t_(k−1)
  GnssFix own_fix;                                   // own raw fix of step k−1
  ChiefData chief;                                   // chief's NavState of step k−1
  std::span<const PartnerEstimate> partners;         // non-chief partners' NavState(k−1)
  std::span<const RangeObservation> ranges_to_self;  // partners' NavState(k−1) range links to us
                                                     // (partner_id = the measuring spacecraft)
};

struct FuseSummary {
  int accepted = 0;
  int rejected = 0;
  int skipped = 0;  // links with nothing valid or no partner estimate (not counted as rejections)
  bool initialized_now = false;
  double max_nis = 0.0;
};

struct RelativeNavDiagnostics {
  RejectionCounts counts;
  double last_gnss_nis = 0.0;
  double last_range_nis = 0.0;
  double sigma_pos_m = 0.0;  // √trace of the position block
  double sigma_vel_mps = 0.0;
  double sigma_bias_m = 0.0;
  bool relaxed = false;
  int settle_steps_left = 0;
  int ukf_jitter_events = 0;
};

// Shared by RelativeNavigator and FormationNavigator (formation_navigator.hpp).
namespace detail {
bool finite_state(const astro::StateEci& s);
// The chief's state the differenced fixes of epoch t_s are rotated with: its absolute estimate of that epoch,
// else its raw fix; nullopt if neither is usable.
std::optional<astro::StateEci> differencing_frame(const ChiefData& c, double t_s, double epoch_tol_s);
void tally(FuseSummary& s, const UpdateReport& r);
// Counts and NIS from the gate, σ from the own 7-state covariance p (nullptr: not initialised).
RelativeNavDiagnostics diagnostics_of(const Chi2Gate& gate, double gnss_nis, double range_nis,
                                      const RelMat* p, int settle_left, int ukf_jitter_events);
}  // namespace detail

class RelativeNavigator {
 public:
  RelativeNavigator(const RelativeNavConfig& cfg, std::uint32_t chief_id);

  void reset(std::uint32_t chief_id);
  bool initialized() const { return initialized_; }
  std::uint32_t chief_id() const { return chief_id_; }
  double time_s() const { return t_s_; }

  FuseSummary fuse_peer_step(const PeerStepInputs& in);
  Result<void> propagate_to(double t_s);
  FuseSummary fuse_own(double t_s, std::span<const RangeObservation> own_ranges);

  // Chief change at effective step E, called with both estimates at t_(E−1) = time_s(): new_chief_rel is the
  // new chief's relative estimate w.r.t. the old chief; the absolute estimates fix both frames.
  Result<void> rereference(std::uint32_t new_chief_id, const PartnerEstimate& new_chief_rel,
                           const astro::StateEci& old_chief_abs, const astro::StateEci& new_chief_abs);
  // The old chief becomes a deputy: start from its absolute estimate minus the new chief's.
  void initialize_from_absolute(std::uint32_t new_chief_id, double t_s, const astro::StateEci& self_abs,
                                const astro::Mat6& p_self, const astro::StateEci& new_chief_abs,
                                const astro::Mat6& p_new_chief);

  // An own impulse Δv executed at the current time (own LVLH; for |ρ| ≪ r it equals the chief's LVLH to
  // |ρ|/r ≈ 1e-4 rad, negligible against the gate): the relative velocity jumps by it.
  void apply_own_impulse(const astro::Vec3& dv_lvlh_mps);
  RelVec state() const;
  RelMat covariance() const;
  astro::Vec6 rel_state_lvlh() const { return state().head<6>(); }
  double range_bias_m() const { return state()(kBiasIndex); }
  RelativeNavDiagnostics diagnostics() const;
  const RelativeNavConfig& config() const { return cfg_; }

 private:
  UpdateReport update(const Measurement<kRelStates>& m);
  void fuse_link(const RangeObservation& r, const IslNoise& noise, int bias_index, FuseSummary& s);
  void reset_filter(const RelVec& x, const RelMat& p);
  const astro::Vec3* chief_accel(const astro::StateEci& chief, astro::Vec3& storage) const;
  void start_settle();

  RelativeNavConfig cfg_;
  std::uint32_t chief_id_ = 0;
  Ekf<kRelStates> ekf_;
  Ukf<kRelStates> ukf_;
  Chi2Gate gate_;
  bool initialized_ = false;
  double t_s_ = 0.0;
  std::optional<ChiefData> chief_;         // latest chief data (frame and prediction reference)
  std::vector<PartnerEstimate> partners_;  // carried to t_k for the own links
  int settle_left_ = 0;
  double last_gnss_nis_ = 0.0, last_range_nis_ = 0.0;
};

}  // namespace ffsim::fsw::nav
