#include "spacecraft/nav/relative_navigator.hpp"

#include <cmath>
#include <limits>

#include "astro/relative/nonlinear.hpp"
#include "spacecraft/nav/filters/process_noise.hpp"

namespace ffsim::fsw::nav {

using astro::Mat6;
using astro::Vec3;
using astro::Vec6;

namespace detail {
bool finite_state(const astro::StateEci& s) { return s.pos_eci_m.allFinite() && s.vel_eci_mps.allFinite(); }

std::optional<astro::StateEci> differencing_frame(const ChiefData& c, double t_s, double epoch_tol_s) {
  if (c.abs_valid && finite_state(c.abs) && std::fabs(c.t_s - t_s) <= epoch_tol_s) return c.abs;
  if (c.raw_fix.valid && c.raw_fix.pos_eci_m.allFinite() && c.raw_fix.vel_eci_mps.allFinite())
    return astro::StateEci{c.raw_fix.pos_eci_m, c.raw_fix.vel_eci_mps};
  return std::nullopt;
}

void tally(FuseSummary& s, const UpdateReport& r) {
  if (r.accepted) {
    ++s.accepted;
    if (r.nis > s.max_nis) s.max_nis = r.nis;
  } else {
    ++s.rejected;
  }
}

RelativeNavDiagnostics diagnostics_of(const Chi2Gate& gate, double gnss_nis, double range_nis,
                                      const RelMat* p, int settle_left, int ukf_jitter_events) {
  RelativeNavDiagnostics d;
  d.counts = gate.counts();
  d.last_gnss_nis = gnss_nis;
  d.last_range_nis = range_nis;
  if (p) {
    d.sigma_pos_m = std::sqrt(p->topLeftCorner<3, 3>().trace());
    d.sigma_vel_mps = std::sqrt(p->block<3, 3>(3, 3).trace());
    d.sigma_bias_m = std::sqrt((*p)(kBiasIndex, kBiasIndex));
  }
  d.relaxed = gate.relaxed();
  d.settle_steps_left = settle_left;
  d.ukf_jitter_events = ukf_jitter_events;
  return d;
}
}  // namespace detail

using detail::finite_state;
using detail::tally;

RelativeNavigator::RelativeNavigator(const RelativeNavConfig& cfg, std::uint32_t chief_id)
    : cfg_(cfg), chief_id_(chief_id), ukf_(cfg.ukf), gate_(cfg.gate) {}

void RelativeNavigator::reset(std::uint32_t chief_id) {
  chief_id_ = chief_id;
  initialized_ = false;
  t_s_ = 0.0;
  chief_.reset();
  partners_.clear();
  settle_left_ = 0;
  gate_.set_relaxed(false);
}

void RelativeNavigator::reset_filter(const RelVec& x, const RelMat& p) {
  if (cfg_.filter == FilterKind::ekf)
    ekf_.reset(x, p);
  else
    ukf_.reset(x, p);
}

void RelativeNavigator::apply_own_impulse(const astro::Vec3& dv_lvlh_mps) {
  if (!initialized_) return;
  RelVec x = state();
  x.segment<3>(3) += dv_lvlh_mps;
  reset_filter(x, covariance());
}

RelVec RelativeNavigator::state() const {
  return cfg_.filter == FilterKind::ekf ? ekf_.state() : ukf_.state();
}
RelMat RelativeNavigator::covariance() const {
  return cfg_.filter == FilterKind::ekf ? ekf_.covariance() : ukf_.covariance();
}

UpdateReport RelativeNavigator::update(const Measurement<kRelStates>& m) {
  return cfg_.filter == FilterKind::ekf ? ekf_.update(m, &gate_) : ukf_.update(m, &gate_);
}

const Vec3* RelativeNavigator::chief_accel(const astro::StateEci& chief, Vec3& storage) const {
  if (!cfg_.use_chief_j2_accel) return nullptr;
  storage = astro::relative::j2_gravity_eci(chief.pos_eci_m, cfg_.earth);
  return &storage;
}

void RelativeNavigator::start_settle() {
  settle_left_ = cfg_.rereference_settle_steps;
  gate_.set_relaxed(settle_left_ > 0);
}

FuseSummary RelativeNavigator::fuse_peer_step(const PeerStepInputs& in) {
  FuseSummary s;
  const ChiefData& c = in.chief;
  if (c.abs_valid && finite_state(c.abs) && std::isfinite(c.t_s)) chief_ = c;
  const std::optional<astro::StateEci> frame = detail::differencing_frame(c, in.t_s, cfg_.fix_epoch_tol_s);
  const bool pair = in.own_fix.valid && c.raw_fix.valid &&
                    std::fabs(in.own_fix.t_s - c.raw_fix.t_s) <= cfg_.fix_epoch_tol_s &&
                    std::fabs(in.own_fix.t_s - in.t_s) <= cfg_.fix_epoch_tol_s;

  if (!initialized_) {
    if (!pair || !frame) return s;
    // Initialisation from the first differenced fix pair (position and, from the fixes, velocity).
    GnssNoise own_v = cfg_.own_gnss, chief_v = cfg_.chief_gnss;
    own_v.use_velocity = chief_v.use_velocity = true;
    Vec3 acc;
    const DifferencedFix d =
        difference_fixes(in.own_fix, c.raw_fix, *frame, chief_accel(*frame, acc), own_v, chief_v);
    if (!d.y.allFinite()) {
      gate_.count(RejectReason::non_finite);
      ++s.rejected;
      return s;
    }
    RelVec x0;
    x0 << d.y, 0.0;
    RelMat p0 = RelMat::Zero();
    p0.diagonal() << Vec3::Constant(cfg_.p0_pos_m * cfg_.p0_pos_m),
        Vec3::Constant(cfg_.p0_vel_mps * cfg_.p0_vel_mps), cfg_.p0_bias_m * cfg_.p0_bias_m;
    reset_filter(x0, p0);
    t_s_ = in.t_s;
    initialized_ = true;
    s.initialized_now = true;
  } else {
    if (in.t_s != t_s_) {
      if (!propagate_to(in.t_s)) return s;
    }
    if (pair && frame) {
      Vec3 acc;
      const auto m = make_differenced_gnss<kRelStates>(
          in.own_fix, c.raw_fix, *frame, chief_accel(*frame, acc), cfg_.own_gnss, cfg_.chief_gnss);
      const UpdateReport r = update(m);
      if (r.accepted) last_gnss_nis_ = r.nis;
      tally(s, r);
    } else if (in.own_fix.valid || c.raw_fix.valid) {
      ++s.skipped;  // no pair of the same epoch
    }
  }

  partners_.assign(in.partners.begin(), in.partners.end());
  IslNoise foreign = cfg_.isl;
  foreign.extra_range_var_m2 += cfg_.partner_bias_sigma_m * cfg_.partner_bias_sigma_m;
  for (RangeObservation r : in.ranges_to_self) {
    if (!cfg_.fuse_partner_range) r.range_valid = false;  // rate only: see RelativeNavConfig
    if (!r.range_valid && !r.rate_valid) {
      ++s.skipped;
      continue;
    }
    fuse_link(r, foreign, -1, s);  // the partner's own bias is not ours: no bias state
  }
  return s;
}

Result<void> RelativeNavigator::propagate_to(double t_s) {
  if (!initialized_) return make_error(ErrorCode::invalid_argument, "RelativeNavigator: not initialised");
  if (!chief_) return make_error(ErrorCode::invalid_argument, "RelativeNavigator: no chief estimate yet");
  if (!std::isfinite(t_s))
    return make_error(ErrorCode::invalid_argument, "RelativeNavigator: t_s not finite");
  const double t0 = t_s_;
  if (t_s == t0) return {};
  auto model =
      make_relative_model(cfg_.model, chief_->abs, chief_->t_s, cfg_.earth, cfg_.nonlinear_max_step_s);
  if (!model) return tl::unexpected(model.error());
  const astro::relative::RelativeModel& mdl = **model;
  const double dt = t_s - t0;
  const RelMat q = kinematic_with_bias_q<kRelStates>(cfg_.q_accel_m2ps3, cfg_.q_bias_m2ps, dt);
  const auto phi6 = mdl.stm(t0, t_s);
  if (!phi6) return tl::unexpected(phi6.error());
  if (cfg_.filter == FilterKind::ekf) {
    const RelVec x = ekf_.state();
    const auto x6 = mdl.propagate(x.head<6>(), t0, t_s);
    if (!x6) return tl::unexpected(x6.error());
    RelVec xp;
    xp << *x6, x(kBiasIndex);
    RelMat phi = RelMat::Identity();
    phi.topLeftCorner<6, 6>() = *phi6;
    ekf_.predict(xp, phi, q);
  } else {
    auto f = [&](const RelVec& s) {
      const auto r = mdl.propagate(s.head<6>(), t0, t_s);
      if (!r) return RelVec(RelVec::Constant(std::numeric_limits<double>::quiet_NaN()));
      RelVec o;
      o << *r, s(kBiasIndex);
      return o;
    };
    if (!ukf_.predict(f, q))
      return make_error(ErrorCode::solver_failure, "RelativeNavigator: UKF prediction failed");
  }
  // Carry the partners' estimates to t_s with the same model (mean by propagate, covariance by the STM).
  const Mat6 q6 = q.topLeftCorner<6, 6>();
  std::vector<PartnerEstimate> carried;
  for (const auto& p : partners_) {
    if (std::fabs(p.t_s - t0) > cfg_.fix_epoch_tol_s) continue;
    const auto xp = mdl.propagate(p.rel_lvlh, t0, t_s);
    if (!xp) continue;
    PartnerEstimate c = p;
    c.t_s = t_s;
    c.rel_lvlh = *xp;
    c.rel_cov = *phi6 * p.rel_cov * phi6->transpose() + q6;
    carried.push_back(c);
  }
  partners_ = std::move(carried);
  t_s_ = t_s;
  if (settle_left_ > 0) --settle_left_;
  gate_.set_relaxed(settle_left_ > 0);
  return {};
}

// One inter-satellite link: to the chief directly, to another partner through its relative estimate (its
// covariance added to R), skipped when that partner's estimate of the same epoch is missing.
void RelativeNavigator::fuse_link(const RangeObservation& r, const IslNoise& noise, int bias_index,
                                  FuseSummary& s) {
  if (r.partner_id == chief_id_) {
    const UpdateReport u = update(IslRange<kRelStates>::to_chief(r, noise, bias_index));
    if (u.accepted) last_range_nis_ = u.nis;
    tally(s, u);
    return;
  }
  const PartnerEstimate* pj = nullptr;
  for (const auto& p : partners_)
    if (p.id == r.partner_id && std::fabs(p.t_s - t_s_) <= cfg_.fix_epoch_tol_s) pj = &p;
  if (!pj) {
    ++s.skipped;
    return;
  }
  // j's estimate is correlated with ours by an unknown amount (both difference the chief's fix, and j fuses
  // links to us): fused as independent, the deputies fed each other's information back every step and became
  // overconfident without bound (measured: NEES ~ 5e4 with four spacecraft). So a partner link is fused only
  // from a better-informed partner — our variance along the link at least kPartnerAdvantage × j's share
  // J_j P_j J_jᵀ — and with that share counted kPartnerAdvantage times in R. Two deputies can then never both
  // fuse a link along the same direction (each would need to be the better informed), which breaks the
  // feedback loop, and repeated fusion stops at our variance ≥ j's share: the own estimate cannot become more
  // certain along the link than the partner it leans on.
  constexpr double kPartnerAdvantage = 2.0;
  const RelVec x = state();
  const auto m =
      IslRange<kRelStates>::to_partner(r, noise, bias_index, pj->rel_lvlh, pj->rel_cov, x, kPartnerAdvantage);
  const auto h = m.jacobian(x);
  if (h.allFinite() && m.noise().allFinite()) {
    const auto share = IslRange<kRelStates>::partner_share(r, pj->rel_lvlh, pj->rel_cov, x);
    const double own = (h.row(0) * covariance() * h.row(0).transpose())(0, 0);
    if (own < kPartnerAdvantage * share) {
      ++s.skipped;
      return;
    }
  }
  const UpdateReport u = update(m);  // a non-finite link is screened and counted here
  if (u.accepted) last_range_nis_ = u.nis;
  tally(s, u);
}

FuseSummary RelativeNavigator::fuse_own(double t_s, std::span<const RangeObservation> own_ranges) {
  FuseSummary s;
  if (!initialized_) return s;
  if (t_s != t_s_ && !propagate_to(t_s)) return s;
  for (const RangeObservation& r : own_ranges) {
    if (!r.range_valid && !r.rate_valid) {
      ++s.skipped;
      continue;
    }
    fuse_link(r, cfg_.isl, kBiasIndex, s);
  }
  return s;
}

Result<void> RelativeNavigator::rereference(std::uint32_t new_chief_id, const PartnerEstimate& new_chief_rel,
                                            const astro::StateEci& old_chief_abs,
                                            const astro::StateEci& new_chief_abs) {
  if (!initialized_) return make_error(ErrorCode::invalid_argument, "rereference: not initialised");
  if (std::fabs(new_chief_rel.t_s - t_s_) > cfg_.fix_epoch_tol_s)
    return make_error(ErrorCode::invalid_argument, "rereference: the new chief's estimate is not at t_(E-1)");
  if (!finite_state(old_chief_abs) || !finite_state(new_chief_abs) || !new_chief_rel.rel_lvlh.allFinite() ||
      !new_chief_rel.rel_cov.allFinite())
    return make_error(ErrorCode::invalid_argument, "rereference: non-finite input");
  Vec3 ao, an;
  const Mat6 t = rereference_transform(old_chief_abs, new_chief_abs, chief_accel(old_chief_abs, ao),
                                       chief_accel(new_chief_abs, an));
  const RelVec x = state();
  RelVec xn;
  xn << t * (x.head<6>() - new_chief_rel.rel_lvlh), x(kBiasIndex);  // the bias is the own instrument's
  RelMat t7 = RelMat::Identity();
  t7.topLeftCorner<6, 6>() = t;
  RelMat p = t7 * covariance() * t7.transpose();
  p.topLeftCorner<6, 6>() += t * new_chief_rel.rel_cov * t.transpose();
  // × inflation on the kinematic block: congruence with diag(√s·I6, 1) keeps P positive definite.
  RelVec d = RelVec::Constant(std::sqrt(cfg_.rereference_inflation));
  d(kBiasIndex) = 1.0;
  p = d.asDiagonal() * p * d.asDiagonal();
  reset_filter(xn, 0.5 * (p + p.transpose()));
  chief_id_ = new_chief_id;
  ChiefData nc;
  nc.abs_valid = true;
  nc.t_s = t_s_;
  nc.abs = new_chief_abs;
  chief_ = nc;
  partners_.clear();  // they refer to the old chief
  start_settle();
  return {};
}

void RelativeNavigator::initialize_from_absolute(std::uint32_t new_chief_id, double t_s,
                                                 const astro::StateEci& self_abs, const Mat6& p_self,
                                                 const astro::StateEci& new_chief_abs,
                                                 const Mat6& p_new_chief) {
  Vec3 an;
  const RelativeEstimate e =
      relative_from_absolute(new_chief_abs, p_new_chief, self_abs, p_self, cfg_.rereference_inflation,
                             chief_accel(new_chief_abs, an));
  RelVec x;
  x << e.x_lvlh, 0.0;
  RelMat p = RelMat::Zero();
  p.topLeftCorner<6, 6>() = e.p;
  p(kBiasIndex, kBiasIndex) = cfg_.p0_bias_m * cfg_.p0_bias_m;
  reset_filter(x, p);
  initialized_ = true;
  t_s_ = t_s;
  chief_id_ = new_chief_id;
  ChiefData nc;
  nc.abs_valid = true;
  nc.t_s = t_s;
  nc.abs = new_chief_abs;
  nc.abs_cov = p_new_chief;
  chief_ = nc;
  partners_.clear();
  start_settle();
}

RelativeNavDiagnostics RelativeNavigator::diagnostics() const {
  const RelMat p = covariance();
  return detail::diagnostics_of(gate_, last_gnss_nis_, last_range_nis_, &p, settle_left_,
                                ukf_.jitter_events());
}

}  // namespace ffsim::fsw::nav
