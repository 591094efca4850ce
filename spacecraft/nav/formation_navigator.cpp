#include "spacecraft/nav/formation_navigator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "astro/range/range.hpp"
#include "astro/relative/nonlinear.hpp"
#include "spacecraft/nav/filters/process_noise.hpp"

namespace ffsim::fsw::nav {

using astro::Mat6;
using astro::Vec3;
using astro::Vec6;
using Dyn = Measurement<Eigen::Dynamic>;

namespace {
constexpr int kBlock = 6;

using detail::finite_state;
using detail::tally;

// A link a → b measured by a: [|ρ_a − ρ_b| + b_a; (ρ_a − ρ_b)·(ρ̇_a − ρ̇_b)/|ρ_a − ρ_b|], the chief's block
// being the origin (index −1). Geometry and partials: astro/range/range.hpp, as IslRange.
class JointLink final : public Dyn {
 public:
  JointLink(const RangeObservation& obs, const IslNoise& noise, int from_block, int to_block, int bias, int n)
      : Dyn(link_value(obs), link_noise(obs, noise)),
        from_(from_block),
        to_(to_block),
        bias_(bias),
        n_(n),
        use_range_(obs.range_valid),
        use_rate_(obs.rate_valid) {}

  MeasVec predict(const JointVec& x) const override {
    const auto g = astro::range::range_and_rate(block(x, to_), block(x, from_));
    if (!g) return MeasVec::Constant(dim(), std::numeric_limits<double>::quiet_NaN());
    MeasVec h(dim());
    int row = 0;
    if (use_range_) h(row++) = g->range_m + x(bias_);
    if (use_rate_) h(row++) = g->range_rate_mps;
    return h;
  }
  MeasJac<Eigen::Dynamic> jacobian(const JointVec& x) const override {
    MeasJac<Eigen::Dynamic> hj = MeasJac<Eigen::Dynamic>::Zero(dim(), n_);
    const auto g = astro::range::range_and_rate(block(x, to_), block(x, from_));
    if (!g) return MeasJac<Eigen::Dynamic>::Constant(dim(), n_, std::numeric_limits<double>::quiet_NaN());
    int row = 0;
    const auto put = [&](const auto& d_from, const auto& d_to) {
      if (from_ >= 0) hj.row(row).segment<kBlock>(from_) = d_from;
      if (to_ >= 0) hj.row(row).segment<kBlock>(to_) = d_to;
    };
    if (use_range_) {
      put(g->d_range_d_state2, g->d_range_d_state1);
      hj(row, bias_) = 1.0;
      ++row;
    }
    if (use_rate_) put(g->d_rate_d_state2, g->d_rate_d_state1);
    return hj;
  }

 private:
  static Vec6 block(const JointVec& x, int at) {
    return at >= 0 ? Vec6(x.segment<kBlock>(at)) : Vec6::Zero();
  }
  int from_, to_, bias_, n_;
  bool use_range_, use_rate_;
};

int index_in(const std::vector<std::uint32_t>& ids, std::uint32_t id) {
  const auto it = std::lower_bound(ids.begin(), ids.end(), id);
  return it != ids.end() && *it == id ? static_cast<int>(it - ids.begin()) : -1;
}
}  // namespace

FormationNavigator::FormationNavigator(const RelativeNavConfig& cfg, std::uint32_t self_id,
                                       std::uint32_t chief_id)
    : cfg_(cfg), self_id_(self_id), chief_id_(chief_id), ukf_(cfg.ukf), gate_(cfg.gate) {}

void FormationNavigator::reset(std::uint32_t chief_id) {
  chief_id_ = chief_id;
  started_ = false;
  t_s_ = 0.0;
  chief_.reset();
  deputies_.clear();
  instruments_.clear();
  pending_own_dv_.setZero();
  settle_left_ = 0;
  gate_.set_relaxed(false);
  set(JointVec(), JointMat());
}

bool FormationNavigator::initialized() const { return started_ && block_of(self_id_) >= 0; }

const JointVec& FormationNavigator::x() const {
  return cfg_.filter == FilterKind::ekf ? ekf_.state() : ukf_.state();
}
const JointMat& FormationNavigator::p() const {
  return cfg_.filter == FilterKind::ekf ? ekf_.covariance() : ukf_.covariance();
}
void FormationNavigator::set(const JointVec& x, const JointMat& p) {
  if (cfg_.filter == FilterKind::ekf)
    ekf_.reset(x, p);
  else
    ukf_.reset(x, p);
}
UpdateReport FormationNavigator::update(const Dyn& m) {
  return cfg_.filter == FilterKind::ekf ? ekf_.update(m, &gate_) : ukf_.update(m, &gate_);
}

int FormationNavigator::block_of(std::uint32_t id) const {
  const int i = index_in(deputies_, id);
  return i < 0 ? -1 : kBlock * i;
}
int FormationNavigator::bias_of(std::uint32_t id) const {
  const int i = index_in(instruments_, id);
  return i < 0 ? -1 : kBlock * static_cast<int>(deputies_.size()) + i;
}

// Marginalises out every block and bias whose spacecraft is not live.
void FormationNavigator::keep_only(std::span<const std::uint32_t> live) {
  const auto is_live = [&](std::uint32_t id) {
    return std::find(live.begin(), live.end(), id) != live.end();
  };
  std::vector<int> keep;
  std::vector<std::uint32_t> deps, insts;
  for (std::uint32_t id : deputies_) {
    if (!is_live(id) || id == chief_id_) continue;
    deps.push_back(id);
    for (int k = 0; k < kBlock; ++k) keep.push_back(block_of(id) + k);
  }
  for (std::uint32_t id : instruments_) {
    if (!is_live(id)) continue;
    insts.push_back(id);
    keep.push_back(bias_of(id));
  }
  if (deps.size() == deputies_.size() && insts.size() == instruments_.size()) return;
  const JointVec x0 = x();
  const JointMat p0 = p();
  deputies_ = std::move(deps);
  instruments_ = std::move(insts);
  set(x0(keep), p0(keep, keep));
}

void FormationNavigator::add_bias(std::uint32_t id) {
  if (bias_of(id) >= 0) return;
  const JointVec x0 = x();
  const JointMat p0 = p();
  const Eigen::Index n = x0.size();
  auto insts = instruments_;
  insts.insert(std::lower_bound(insts.begin(), insts.end(), id), id);
  const auto at = static_cast<Eigen::Index>(kBlock * deputies_.size() + index_in(insts, id));
  JointVec x1(n + 1);
  JointMat p1 = JointMat::Zero(n + 1, n + 1);
  const auto old_of = [&](Eigen::Index i) { return i < at ? i : i - 1; };
  for (Eigen::Index i = 0; i <= n; ++i) {
    if (i == at) continue;
    x1(i) = x0(old_of(i));
    for (Eigen::Index j = 0; j <= n; ++j)
      if (j != at) p1(i, j) = p0(old_of(i), old_of(j));
  }
  x1(at) = 0.0;
  p1(at, at) = cfg_.p0_bias_m * cfg_.p0_bias_m;
  instruments_ = std::move(insts);
  set(x1, p1);
  started_ = true;
}

void FormationNavigator::add_block(std::uint32_t id, const Vec6& x0_lvlh) {
  const JointVec x0 = x();
  const JointMat p0 = p();
  const Eigen::Index n = x0.size();
  auto deps = deputies_;
  deps.insert(std::lower_bound(deps.begin(), deps.end(), id), id);
  const Eigen::Index at = kBlock * index_in(deps, id);
  JointVec x1(n + kBlock);
  JointMat p1 = JointMat::Zero(n + kBlock, n + kBlock);
  const auto old_of = [&](Eigen::Index i) { return i < at ? i : i - kBlock; };
  const auto is_new = [&](Eigen::Index i) { return i >= at && i < at + kBlock; };
  for (Eigen::Index i = 0; i < n + kBlock; ++i) {
    if (is_new(i)) continue;
    x1(i) = x0(old_of(i));
    for (Eigen::Index j = 0; j < n + kBlock; ++j)
      if (!is_new(j)) p1(i, j) = p0(old_of(i), old_of(j));
  }
  x1.segment<kBlock>(at) = x0_lvlh;
  for (int k = 0; k < 3; ++k) {
    p1(at + k, at + k) = cfg_.p0_pos_m * cfg_.p0_pos_m;
    p1(at + 3 + k, at + 3 + k) = cfg_.p0_vel_mps * cfg_.p0_vel_mps;
  }
  deputies_ = std::move(deps);
  set(x1, p1);
  started_ = true;
}

// Every deputy block's differenced fix of this epoch as one measurement: its errors share the chief's white
// error (covariance σ_c² I between any two differences), so the stack is whitened with the Cholesky factor L
// of its R (y' = L⁻¹y, H' = L⁻¹H, R' = I) and fused three rows at a time — the same update as the stack at
// once, in the filters' measurement size. Members without a block start from their first fix here.
void FormationNavigator::fuse_gnss(const FormationStepInputs& in, const astro::StateEci& frame,
                                   FuseSummary& s) {
  const GnssFix& chief_fix = in.chief.raw_fix;
  if (!chief_fix.valid || !chief_fix.pos_eci_m.allFinite() ||
      std::fabs(chief_fix.t_s - in.t_s) > cfg_.fix_epoch_tol_s)
    return;
  Vec3 acc_storage;
  const Vec3* acc = nullptr;
  if (cfg_.use_chief_j2_accel) {
    acc_storage = astro::relative::j2_gravity_eci(frame.pos_eci_m, cfg_.earth);
    acc = &acc_storage;
  }
  std::vector<std::pair<std::uint32_t, const GnssFix*>> fixes;
  if (!is_chief()) fixes.emplace_back(self_id_, &in.own_fix);
  for (const auto& m : in.peers)
    if (m.id != chief_id_) fixes.emplace_back(m.id, &m.fix);
  std::vector<std::pair<int, DifferencedFix>> rows;  // (block, difference) of the existing blocks
  std::map<std::uint32_t, Vec6> starts;
  for (const auto& [id, fix] : fixes) {
    if (!fix->valid || std::fabs(fix->t_s - in.t_s) > cfg_.fix_epoch_tol_s) continue;
    const int b = block_of(id);
    if (b >= 0) {
      DifferencedFix d = difference_fixes(*fix, chief_fix, frame, acc, cfg_.own_gnss, cfg_.chief_gnss);
      if (!d.y.allFinite() || !d.r.allFinite()) {
        gate_.count(RejectReason::non_finite);
        ++s.rejected;
        continue;
      }
      rows.emplace_back(b, std::move(d));
    } else {
      GnssNoise own_v = cfg_.own_gnss, chief_v = cfg_.chief_gnss;
      own_v.use_velocity = chief_v.use_velocity = true;
      const DifferencedFix d = difference_fixes(*fix, chief_fix, frame, acc, own_v, chief_v);
      if (d.y.size() == 6 && d.y.allFinite()) starts[id] = Vec6(d.y);
    }
  }
  if (!rows.empty()) {
    const auto m = static_cast<Eigen::Index>(rows.size());
    const Eigen::Index n = x().size();
    Eigen::VectorXd y(3 * m);
    Eigen::MatrixXd h = Eigen::MatrixXd::Zero(3 * m, n);
    const double common = cfg_.chief_gnss.sigma_pos_m * cfg_.chief_gnss.sigma_pos_m;
    Eigen::MatrixXd r = Eigen::MatrixXd::Zero(3 * m, 3 * m);
    for (Eigen::Index i = 0; i < m; ++i) {
      y.segment<3>(3 * i) = rows[i].second.y.head<3>();
      h.block<3, 3>(3 * i, rows[i].first).setIdentity();
      for (Eigen::Index j = 0; j < m; ++j)
        r.block<3, 3>(3 * i, 3 * j) = i == j ? Eigen::Matrix3d(rows[i].second.r.topLeftCorner<3, 3>())
                                             : Eigen::Matrix3d(common * astro::Mat3::Identity());
    }
    const Eigen::LLT<Eigen::MatrixXd> llt(r);
    if (llt.info() != Eigen::Success) {
      gate_.count(RejectReason::singular);
      ++s.rejected;
    } else {
      const Eigen::VectorXd yw = llt.matrixL().solve(y);
      const Eigen::MatrixXd hw = llt.matrixL().solve(h);
      for (Eigen::Index i = 0; i < m; ++i) {
        const LinearMeasurement<Eigen::Dynamic> chunk(MeasVec(yw.segment<3>(3 * i)),
                                                      MeasJac<Eigen::Dynamic>(hw.middleRows<3>(3 * i)),
                                                      MeasMat(MeasMat::Identity(3, 3)));
        const UpdateReport u = update(chunk);
        if (u.accepted) last_gnss_nis_ = u.nis;
        tally(s, u);
      }
    }
  }
  for (const auto& [id, x0] : starts) {
    add_block(id, x0);
    if (id == self_id_) s.initialized_now = true;
  }
}

void FormationNavigator::fuse_link(std::uint32_t from_id, const RangeObservation& r, FuseSummary& s) {
  if (!r.range_valid && !r.rate_valid) {
    ++s.skipped;
    return;
  }
  const int from = from_id == chief_id_ ? -1 : block_of(from_id);
  const int to = r.partner_id == chief_id_ ? -1 : block_of(r.partner_id);
  const int bias = bias_of(from_id);
  if ((from < 0 && from_id != chief_id_) || (to < 0 && r.partner_id != chief_id_) || bias < 0 || from == to) {
    ++s.skipped;  // an end without a state yet
    return;
  }
  const UpdateReport u = update(JointLink(r, cfg_.isl, from, to, bias, static_cast<int>(x().size())));
  if (u.accepted) last_range_nis_ = u.nis;
  tally(s, u);
}

void FormationNavigator::add_velocity(std::uint32_t id, const Vec3& dv, JointVec& xs) const {
  if (id == chief_id_) {
    for (std::size_t i = 0; i < deputies_.size(); ++i) xs.segment<3>(kBlock * i + 3) -= dv;
    return;
  }
  if (const int b = block_of(id); b >= 0) xs.segment<3>(b + 3) += dv;
}

FuseSummary FormationNavigator::fuse_peer_step(const FormationStepInputs& in) {
  FuseSummary s;
  const ChiefData& c = in.chief;
  if (c.abs_valid && finite_state(c.abs) && std::isfinite(c.t_s)) chief_ = c;
  const std::optional<astro::StateEci> frame = detail::differencing_frame(c, in.t_s, cfg_.fix_epoch_tol_s);

  if (started_ && in.t_s != t_s_ && !propagate_to(in.t_s)) return s;
  t_s_ = in.t_s;
  // Membership: self, the chief and the live peers.
  std::vector<std::uint32_t> live{self_id_, chief_id_};
  for (const auto& m : in.peers) live.push_back(m.id);
  keep_only(live);
  for (std::uint32_t id : live) add_bias(id);

  if (frame) fuse_gnss(in, *frame, s);
  for (const auto& m : in.peers)
    for (const auto& link : m.links) fuse_link(m.id, link, s);

  // The burns of t_(k−1)⁺, after the measurements taken before them (the state is reset only if there was
  // one).
  const auto burned = [](const Vec3& dv) { return dv.allFinite() && dv.squaredNorm() > 0.0; };
  bool any = burned(pending_own_dv_);
  for (const auto& m : in.peers) any = any || burned(m.burn_dv_lvlh_mps);
  if (any) {
    JointVec xs = x();
    if (burned(pending_own_dv_)) add_velocity(self_id_, pending_own_dv_, xs);
    for (const auto& m : in.peers)
      if (burned(m.burn_dv_lvlh_mps)) add_velocity(m.id, m.burn_dv_lvlh_mps, xs);
    set(xs, p());
  }
  pending_own_dv_.setZero();
  return s;
}

Result<void> FormationNavigator::propagate_to(double t_s) {
  if (!started_) return make_error(ErrorCode::invalid_argument, "FormationNavigator: not started");
  if (!std::isfinite(t_s))
    return make_error(ErrorCode::invalid_argument, "FormationNavigator: t_s not finite");
  const double t0 = t_s_;
  if (t_s == t0) return {};
  const auto d = static_cast<Eigen::Index>(deputies_.size());
  const Eigen::Index n = x().size();
  JointMat q = JointMat::Zero(n, n);
  const double dt = t_s - t0;
  for (Eigen::Index i = 0; i < d; ++i)
    q.block<kBlock, kBlock>(kBlock * i, kBlock * i) = white_acceleration_q(cfg_.q_accel_m2ps3, dt);
  for (Eigen::Index i = kBlock * d; i < n; ++i) q(i, i) = cfg_.q_bias_m2ps * dt;
  if (d > 0) {
    if (!chief_) return make_error(ErrorCode::invalid_argument, "FormationNavigator: no chief estimate yet");
    auto model =
        make_relative_model(cfg_.model, chief_->abs, chief_->t_s, cfg_.earth, cfg_.nonlinear_max_step_s);
    if (!model) return tl::unexpected(model.error());
    const astro::relative::RelativeModel& mdl = **model;
    const auto phi6 = mdl.stm(t0, t_s);
    if (!phi6) return tl::unexpected(phi6.error());
    bool ok = true;
    const auto f = [&](const JointVec& s) {
      JointVec o = s;
      for (Eigen::Index i = 0; i < d; ++i) {
        const auto r = mdl.propagate(Vec6(s.segment<kBlock>(kBlock * i)), t0, t_s);
        if (!r) {
          ok = false;
          return JointVec(JointVec::Constant(s.size(), std::numeric_limits<double>::quiet_NaN()));
        }
        o.segment<kBlock>(kBlock * i) = *r;
      }
      return o;
    };
    if (cfg_.filter == FilterKind::ekf) {
      JointMat phi = JointMat::Identity(n, n);
      for (Eigen::Index i = 0; i < d; ++i) phi.block<kBlock, kBlock>(kBlock * i, kBlock * i) = *phi6;
      const JointVec xp = f(ekf_.state());
      if (!ok) return make_error(ErrorCode::solver_failure, "FormationNavigator: prediction failed");
      ekf_.predict(xp, phi, q);
    } else if (!ukf_.predict(f, q) || !ok) {
      return make_error(ErrorCode::solver_failure, "FormationNavigator: UKF prediction failed");
    }
  } else {
    set(x(), JointMat(p() + q));
  }
  t_s_ = t_s;
  if (settle_left_ > 0) --settle_left_;
  gate_.set_relaxed(settle_left_ > 0);
  return {};
}

FuseSummary FormationNavigator::fuse_own(double t_s, std::span<const RangeObservation> own_links) {
  FuseSummary s;
  if (!started_) return s;
  if (t_s != t_s_ && !propagate_to(t_s)) return s;
  for (const auto& r : own_links) fuse_link(self_id_, r, s);
  return s;
}

void FormationNavigator::apply_own_impulse(const Vec3& dv_lvlh_mps) { pending_own_dv_ += dv_lvlh_mps; }

Result<void> FormationNavigator::rereference(std::uint32_t new_chief_id, const astro::StateEci& old_chief_abs,
                                             const astro::StateEci& new_chief_abs, bool old_chief_live) {
  const int c = block_of(new_chief_id);
  if (!started_ || c < 0)
    return make_error(ErrorCode::invalid_argument,
                      "rereference: the new chief has no block in the joint state");
  if (!finite_state(old_chief_abs) || !finite_state(new_chief_abs))
    return make_error(ErrorCode::invalid_argument, "rereference: non-finite input");
  Vec3 ao, an;
  const Vec3* pao = nullptr;
  const Vec3* pan = nullptr;
  if (cfg_.use_chief_j2_accel) {
    ao = astro::relative::j2_gravity_eci(old_chief_abs.pos_eci_m, cfg_.earth);
    an = astro::relative::j2_gravity_eci(new_chief_abs.pos_eci_m, cfg_.earth);
    pao = &ao;
    pan = &an;
  }
  const Mat6 t = rereference_transform(old_chief_abs, new_chief_abs, pao, pan);
  const std::uint32_t old_chief = chief_id_;
  std::vector<std::uint32_t> deps;
  for (std::uint32_t id : deputies_)
    if (id != new_chief_id) deps.push_back(id);
  if (old_chief_live) deps.insert(std::lower_bound(deps.begin(), deps.end(), old_chief), old_chief);
  const auto nd = static_cast<Eigen::Index>(deps.size());
  const auto nb = static_cast<Eigen::Index>(instruments_.size());
  const Eigen::Index n0 = x().size(), n1 = kBlock * nd + nb;
  // x' = A x: x_m/new = T (x_m − x_c) for the kept blocks, x_old/new = −T x_c, biases unchanged.
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n1, n0);
  for (Eigen::Index i = 0; i < nd; ++i) {
    const Eigen::Index row = kBlock * i;
    if (deps[i] != old_chief || !old_chief_live) a.block<kBlock, kBlock>(row, block_of(deps[i])) = t;
    a.block<kBlock, kBlock>(row, c) -= t;
  }
  for (Eigen::Index j = 0; j < nb; ++j)
    a(kBlock * nd + j, kBlock * static_cast<Eigen::Index>(deputies_.size()) + j) = 1.0;
  const JointVec x1 = a * x();
  JointMat p1 = a * p() * a.transpose();
  // × inflation on the kinematic states: congruence with diag(√s on them, 1 on the biases) keeps P positive.
  JointVec dscale = JointVec::Ones(n1);
  dscale.head(kBlock * nd).setConstant(std::sqrt(cfg_.rereference_inflation));
  p1 = dscale.asDiagonal() * p1 * dscale.asDiagonal();
  deputies_ = std::move(deps);
  chief_id_ = new_chief_id;
  set(x1, 0.5 * (p1 + p1.transpose()));
  ChiefData nc;
  nc.abs_valid = true;
  nc.t_s = t_s_;
  nc.abs = new_chief_abs;
  chief_ = nc;
  settle_left_ = cfg_.rereference_settle_steps;
  gate_.set_relaxed(settle_left_ > 0);
  return {};
}

RelVec FormationNavigator::state() const {
  RelVec out = RelVec::Zero();
  const int b = block_of(self_id_);
  const int bias = bias_of(self_id_);
  if (b < 0) return out;
  const JointVec xs = x();
  out.head<6>() = xs.segment<kBlock>(b);
  out.segment<3>(3) += pending_own_dv_;
  if (bias >= 0) out(kBiasIndex) = xs(bias);
  return out;
}

RelMat FormationNavigator::covariance() const {
  RelMat out = RelMat::Identity();
  const int b = block_of(self_id_);
  const int bias = bias_of(self_id_);
  if (b < 0 || bias < 0) return out;
  std::vector<int> idx;
  for (int k = 0; k < kBlock; ++k) idx.push_back(b + k);
  idx.push_back(bias);
  out = p()(idx, idx);
  return out;
}

std::optional<Vec6> FormationNavigator::member_state(std::uint32_t id) const {
  const int b = block_of(id);
  if (b < 0) return std::nullopt;
  Vec6 s = x().segment<kBlock>(b);
  if (id == self_id_) s.tail<3>() += pending_own_dv_;
  return s;
}

std::optional<double> FormationNavigator::bias_m(std::uint32_t instrument_id) const {
  const int b = bias_of(instrument_id);
  if (b < 0) return std::nullopt;
  return x()(b);
}

RelativeNavDiagnostics FormationNavigator::diagnostics() const {
  const RelMat p = covariance();
  return detail::diagnostics_of(gate_, last_gnss_nis_, last_range_nis_, initialized() ? &p : nullptr,
                                settle_left_, ukf_.jitter_events());
}

}  // namespace ffsim::fsw::nav
