#pragma once
// FormationNavigator: the cooperative relative filter (nav.cooperative). Every spacecraft, the chief too,
// estimates the whole formation about the current chief from everyone's raw data, as one joint state
//   x = [ρ_m ρ̇_m for each deputy m, ids ascending (self included unless it is the chief);
//        b_a for each ranging instrument a, ids ascending (the chief's included)]     (n = 7 D + 1)
// in the chief's LVLH (m, m/s; biases m). Its own block and bias are what it publishes (NavState).
// Why a joint state (DESIGN §4): with one filter per deputy (RelativeNavigator), a deputy's range bias and
//   the scale of its relative orbit are nearly the same observable (range to the chief = |ρ| + b, and a PCO
//   scaled by (1 + s) is again a PCO: its range differs from |ρ| + sρ only by the 12 % ellipticity), so the
//   line of sight stays as uncertain as the GNSS average (measured: bias 4–16 mm off after one orbit); and
//   the links between deputies cannot be fused from the partners' published estimates, which are correlated
//   with one's own by an unknown amount. In the joint state a link a→b is an ordinary measurement of |ρ_a −
//   ρ_b| + b_a (ρ_chief = 0): the links of a chief and its deputies fix the formation's shape and every bias,
//   and the cross-covariances are carried instead of guessed.
// Step k, in the order of DESIGN §4:
//   1. fuse_peer_step at t_(k−1): every member's raw fix of step k−1 differenced with the chief's — one
//      stacked measurement, whitened (the chief's white error is common to all differences) — then every
//      peer's step-(k−1) links (measured before that step's burns); then the burns executed at t_(k−1)⁺, the
//      own one (held pending since step k−1) included;
//   2. propagate_to(t_k): each deputy block with the prediction model (relative_prediction.hpp), Φ block
//      diagonal, white-acceleration Q per block, random-walk biases;
//   3. fuse_own: the own step-k links.
// A member that leaves the live set is marginalised out (its rows and columns dropped); one that joins starts
// from its first differenced fix (P0 of nav.p0_*); a new instrument's bias from nav.p0_range_bias_m.
// Chief change (issue 5 item 3): x_m/new = T (x_m/old − x_new/old) for every block and x_old/new = −T
// x_new/old for a live old chief, an exact linear map A of the joint state, so P = A P Aᵀ with the true
// cross-terms (the inflation still applies to the kinematic states, for the frame errors of T). Cost per
// step, n = 7 D + 1: the prediction O(n³); each of the ~D² link updates O(n²) for the EKF (joseph_update),
// O(n³) for the UKF (2n + 1 sigma points, a Cholesky each) — so FlightCore uses it up to
// nav.cooperative_max_deputies deputies. Measurements are screened, gated and counted as in
// RelativeNavigator. No logging, no I/O.
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "spacecraft/nav/relative_navigator.hpp"

namespace ffsim::fsw::nav {

using JointVec = StateVec<Eigen::Dynamic>;
using JointMat = StateMat<Eigen::Dynamic>;

// One spacecraft's step-(k−1) report as the joint filter uses it (its NavState).
struct MemberReport {
  std::uint32_t id = 0;
  GnssFix fix;                              // its raw fix of step k−1
  std::span<const RangeObservation> links;  // measured by it at t_(k−1); partner_id = the far end
  astro::Vec3 burn_dv_lvlh_mps = astro::Vec3::Zero();  // executed at t_(k−1)⁺, its own LVLH
};

struct FormationStepInputs {
  double t_s = 0.0;                     // t_(k−1)
  GnssFix own_fix;                      // own raw fix of step k−1
  ChiefData chief;                      // the chief's NavState of step k−1 (unused when self is chief)
  std::span<const MemberReport> peers;  // every live peer's report of step k−1 (the chief included)
};

class FormationNavigator {
 public:
  FormationNavigator(const RelativeNavConfig& cfg, std::uint32_t self_id, std::uint32_t chief_id);

  void reset(std::uint32_t chief_id);
  std::uint32_t chief_id() const { return chief_id_; }
  bool is_chief() const { return chief_id_ == self_id_; }
  bool started() const { return started_; }  // a joint state exists (at least the own bias)
  bool initialized() const;                  // the own block exists (never for the chief)
  double time_s() const { return t_s_; }

  FuseSummary fuse_peer_step(const FormationStepInputs& in);
  Result<void> propagate_to(double t_s);
  FuseSummary fuse_own(double t_s, std::span<const RangeObservation> own_links);
  // An own impulse executed at the current time t⁺ (own LVLH ≈ the chief's, as in RelativeNavigator): the
  // published estimate includes it at once; the joint state takes it after this epoch's peer data are fused.
  void apply_own_impulse(const astro::Vec3& dv_lvlh_mps);

  // Chief change at t_(E−1) = time_s(): the new chief must be a block of the state, or self.
  Result<void> rereference(std::uint32_t new_chief_id, const astro::StateEci& old_chief_abs,
                           const astro::StateEci& new_chief_abs, bool old_chief_live);

  // The published estimate: own block (+ pending impulse) and own bias; requires initialized().
  RelVec state() const;
  RelMat covariance() const;
  astro::Vec6 rel_state_lvlh() const { return state().head<6>(); }
  // Any member's block (tests, diagnostics); nullopt if it has none.
  std::optional<astro::Vec6> member_state(std::uint32_t id) const;
  std::optional<double> bias_m(std::uint32_t instrument_id) const;
  const std::vector<std::uint32_t>& deputies() const { return deputies_; }
  const std::vector<std::uint32_t>& instruments() const { return instruments_; }
  int dimension() const { return static_cast<int>(x().size()); }
  RelativeNavDiagnostics diagnostics() const;

 private:
  const JointVec& x() const;
  const JointMat& p() const;
  void set(const JointVec& x, const JointMat& p);
  UpdateReport update(const Measurement<Eigen::Dynamic>& m);
  int block_of(std::uint32_t id) const;  // first state index of id's block, −1 if none
  int bias_of(std::uint32_t id) const;   // state index of id's bias, −1 if none
  void keep_only(std::span<const std::uint32_t> live);
  void add_bias(std::uint32_t id);
  void add_block(std::uint32_t id, const astro::Vec6& x0);
  void fuse_gnss(const FormationStepInputs& in, const astro::StateEci& frame, FuseSummary& s);
  void fuse_link(std::uint32_t from_id, const RangeObservation& r, FuseSummary& s);
  void add_velocity(std::uint32_t id, const astro::Vec3& dv_lvlh_mps, JointVec& x) const;

  RelativeNavConfig cfg_;
  std::uint32_t self_id_;
  std::uint32_t chief_id_;
  Ekf<Eigen::Dynamic> ekf_;
  Ukf<Eigen::Dynamic> ukf_;
  Chi2Gate gate_;
  bool started_ = false;
  double t_s_ = 0.0;
  std::optional<ChiefData> chief_;
  std::vector<std::uint32_t> deputies_;     // block order
  std::vector<std::uint32_t> instruments_;  // bias order
  astro::Vec3 pending_own_dv_ = astro::Vec3::Zero();
  int settle_left_ = 0;
  double last_gnss_nis_ = 0.0, last_range_nis_ = 0.0;
};

}  // namespace ffsim::fsw::nav
