#include "spacecraft/core/flight_core.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

#include "astro/constants.hpp"
#include "astro/formation/lvlh_formations.hpp"
#include "astro/frames/lvlh.hpp"
#include "astro/relative/ss_j2.hpp"

namespace ffsim::fsw {

std::string_view to_string(Mode m) {
  switch (m) {
    case Mode::standby:
      return "standby";
    case Mode::formation_keeping:
      return "keep";
    case Mode::reconfiguring:
      return "reconfiguring";
    case Mode::safe:
      return "safe";
  }
  return "unknown";
}

namespace {
nav::PredictionModel to_nav(scenario::PredictionModel m) {
  switch (m) {
    case scenario::PredictionModel::hcw:
      return nav::PredictionModel::hcw;
    case scenario::PredictionModel::nonlinear_j2:
      return nav::PredictionModel::nonlinear_j2;
    default:
      return nav::PredictionModel::ss_j2;
  }
}

nav::AbsoluteFilterConfig absolute_config(const scenario::FlightSoftwareConfig& c,
                                          const astro::EarthConstants& e) {
  nav::AbsoluteFilterConfig a;
  a.earth = e;
  const auto& g = c.sensors.gnss;
  // The common GNSS error is not white: to the absolute filter it is noise of σ² = white² + common².
  a.gnss.sigma_pos_m = std::sqrt(g.white_sigma_m * g.white_sigma_m + g.common_sigma_m * g.common_sigma_m);
  a.gnss.sigma_vel_mps = std::max(g.white_sigma_vel_mps, 1e-4);
  a.gnss.use_velocity = true;
  return a;
}

std::uint32_t total(const nav::RejectionCounts& c) { return static_cast<std::uint32_t>(c.rejected()); }
}  // namespace

FlightCore::FlightCore(const scenario::FlightSoftwareConfig& cfg)
    : cfg_(cfg),
      earth_(astro::earth_constants_by_name(cfg.constants).value_or(astro::kEgm96)),
      absolute_(absolute_config(cfg, earth_)),
      keeper_(control::KeeperConfig{
          cfg.dt_s,
          {cfg.max_thrust_n, cfg.min_impulse_bit_ns, cfg.isp_s},
          std::max(1, static_cast<int>(std::lround(cfg.control.maintenance_period_orbits))),
          false,
          earth_}),
      ledger_(cfg.mass_kg, cfg.isp_s) {
  if (scenario::joint_filter_runs(cfg.nav, deputies()))
    formation_.emplace(relative_config(), cfg.sc_id, cfg.initial_chief_id);
  else
    relative_.emplace(relative_config(), cfg.initial_chief_id);
}

std::size_t FlightCore::deputies() const { return cfg_.member_ids.empty() ? 0 : cfg_.member_ids.size() - 1; }

PeerData FlightCore::peer_data() const {
  return scenario::reads_every_peer(cfg_.nav, deputies()) ? PeerData::every_peer : PeerData::chief_only;
}

std::vector<std::uint32_t> peers_to_wait_for(PeerData need, std::uint32_t self,
                                             std::span<const std::uint32_t> live_ids, std::uint32_t chief_id,
                                             std::uint32_t previous_chief_id) {
  std::vector<std::uint32_t> out;
  for (const auto id : live_ids) {
    if (id == self) continue;
    const bool wanted =
        need == PeerData::every_peer || (chief_id != self && (id == chief_id || id == previous_chief_id));
    if (wanted) out.push_back(id);
  }
  return out;
}

bool FlightCore::relative_ready() const {
  return formation_ ? formation_->initialized() : relative_->initialized();
}
nav::RelVec FlightCore::relative_state() const {
  return formation_ ? formation_->state() : relative_->state();
}
nav::RelMat FlightCore::relative_covariance() const {
  return formation_ ? formation_->covariance() : relative_->covariance();
}
nav::RelativeNavDiagnostics FlightCore::relative_diagnostics() const {
  return formation_ ? formation_->diagnostics() : relative_->diagnostics();
}

nav::RelativeNavConfig FlightCore::relative_config() const {
  nav::RelativeNavConfig r;
  r.filter = cfg_.nav.filter == scenario::FilterKind::ukf ? nav::FilterKind::ukf : nav::FilterKind::ekf;
  r.model = to_nav(cfg_.nav.prediction);
  r.earth = earth_;
  r.p0_pos_m = cfg_.nav.p0_pos_m;
  r.p0_vel_mps = cfg_.nav.p0_vel_mps;
  r.p0_bias_m = cfg_.nav.p0_range_bias_m;
  const double sa = cfg_.nav.process_noise_accel_mps2;
  r.q_accel_m2ps3 = 2.0 * sa * sa * cfg_.nav.process_noise_tau_s;  // zero-frequency PSD of the GM process
  r.own_gnss.sigma_pos_m = cfg_.sensors.gnss.white_sigma_m;  // the common error cancels in the difference
  r.chief_gnss.sigma_pos_m = cfg_.sensors.gnss.white_sigma_m;
  r.isl.sigma_range_m = cfg_.sensors.ranging.range_sigma_m;
  r.isl.sigma_rate_mps = cfg_.sensors.ranging.range_rate_sigma_mps;
  r.gate.probability = cfg_.nav.gate_probability;
  r.ukf.alpha = cfg_.nav.ukf_alpha;
  r.ukf.beta = cfg_.nav.ukf_beta;
  r.ukf.kappa = cfg_.nav.ukf_kappa;
  r.rereference_inflation = cfg_.nav.rereference_inflation;
  r.rereference_settle_steps = static_cast<int>(cfg_.nav.rereference_settle_steps);
  return r;
}

namespace {
// The chief's argument of latitude u from its (osculating) absolute estimate: the phase origin of a PCO slot
// (phase u + α, the §10.5 convention of PcoSlot).
double argument_of_latitude(const astro::StateEci& s) {
  const astro::Vec3 h = s.pos_eci_m.cross(s.vel_eci_mps).normalized();
  astro::Vec3 node = astro::Vec3::UnitZ().cross(h);
  if (node.norm() < 1e-12) node = astro::Vec3::UnitX();  // equatorial: from the x axis
  node.normalize();
  return std::atan2(node.cross(s.pos_eci_m).dot(h), node.dot(s.pos_eci_m));
}
}  // namespace

// The alternative law (issue 5 item 4): discrete LQR on the SS-J2 model (Sec. 10.2, (10.23)–(10.25)), an
// impulse every lqr_period_steps toward the slot's PCO state at the current phase, with a deadband; the
// gain is computed once, from the chief's first published estimate (SS constants at its radius and
// inclination).
std::optional<astro::Vec3> FlightCore::lqr_control(const StepInputs& in, const PeerReport* chief) {
  const auto period = std::max<std::uint32_t>(1, cfg_.control.lqr_period_steps);
  if (in.k % period != 0 || !relative_ready()) return std::nullopt;
  if (relative_diagnostics().sigma_vel_mps > 1e-3) return std::nullopt;  // as the GVE law: converged only
  const double r = chief->abs.pos_eci_m.norm();
  const double n = std::sqrt(earth_.mu_m3ps2 / (r * r * r));
  if (!dlqr_) {
    const astro::Vec3 h = chief->abs.pos_eci_m.cross(chief->abs.vel_eci_mps);
    const double inc = std::acos(std::clamp(h.z() / h.norm(), -1.0, 1.0));
    control::DlqrConfig c;
    c.sample_s = period * cfg_.dt_s;
    c.no_radial = true;
    c.Q = Eigen::MatrixXd::Zero(6, 6);
    c.Q.diagonal() << Eigen::Vector3d::Constant(cfg_.control.lqr_q_pos),
        Eigen::Vector3d::Constant(cfg_.control.lqr_q_vel);
    c.R = Eigen::MatrixXd::Identity(2, 2) * cfg_.control.lqr_r;
    c.deadband_m = cfg_.control.deadband_m;
    c.thruster = {cfg_.max_thrust_n, cfg_.min_impulse_bit_ns, cfg_.isp_s};
    auto k = control::DlqrKeeper::create(
        astro::relative::ss_system_matrix(astro::relative::ss_constants(r, inc, earth_)), c);
    if (!k) return std::nullopt;
    dlqr_ = std::move(*k);
  }
  // The chief's phase at t_k: its estimate is of t_(k−1).
  const double u = argument_of_latitude(chief->abs) + n * (in.t_s - chief->t_s);
  const double alpha = in.guidance.alpha0_rad + in.guidance.alpha_dot_radps * (in.t_s - in.guidance.ref_t_s);
  const astro::Vec6 ref = astro::formation::pco_lvlh(in.guidance.rho_m, u + alpha, n);
  return dlqr_->command(relative_state().head<6>(), ref, ledger_.mass_kg());
}

std::optional<astro::Vec3> FlightCore::control(const StepInputs& in, const PeerReport* chief,
                                               const astro::Vec6& rel_at_chief_t) {
  if (cfg_.control.enabled && cfg_.control.law == scenario::ControlLaw::lqr && !in.guidance.at_reference &&
      cfg_.formation.geometry == scenario::Geometry::pco) {
    return lqr_control(in, chief);
  }
  const bool covered = cfg_.formation.geometry == scenario::Geometry::pco ||
                       cfg_.formation.geometry == scenario::Geometry::along_track;
  if (!cfg_.control.enabled || cfg_.control.law != scenario::ControlLaw::gve || in.guidance.at_reference ||
      !covered) {
    return std::nullopt;  // the chief, or a slot the two-impulse law does not cover here
  }
  // Plan only from a converged estimate: right after initialisation the relative velocity σ is ~5 cm/s, which
  // as a δa error (2 δv/n) is tens of metres the controller would "correct" into a real slot error.
  constexpr double kPlanMaxSigmaVel_mps = 1e-3;
  if (keeper_.replan_due(chief->t_s)) {
    if (relative_diagnostics().sigma_vel_mps > kPlanMaxSigmaVel_mps) return std::nullopt;
    const astro::StateEci deputy = astro::frames::lvlh_to_eci(chief->abs, rel_at_chief_t);
    if (auto mrs = control::mean_relative_state(chief->t_s, chief->abs, deputy, earth_)) {
      const control::PcoSlot slot{in.guidance.rho_m, in.guidance.alpha0_rad, in.guidance.alpha_dot_radps,
                                  in.guidance.ref_t_s, in.guidance.along_track_m};
      // A failed plan keeps the previous one.
      if (keeper_.replan(mrs->chief, mrs->d, slot) && mode_ == Mode::reconfiguring &&
          reconfigure_until_s_ < 0.0)
        reconfigure_until_s_ = keeper_.next_replan_s();
    }
  }
  return keeper_.burn_at(in.t_s, ledger_.mass_kg());
}

namespace {
const PeerReport* find_peer(std::span<const PeerReport> peers, std::uint32_t id) {
  for (const auto& p : peers)
    if (p.sc_id == id) return &p;
  return nullptr;
}

// The old chief's state when it is gone (the virtual chief): the state c with eci_to_lvlh(c, new) =
// x_new/old, by fixed-point iteration from c = new (each pass shrinks the error by ~|ρ|/r ≈ 1e-4).
astro::StateEci virtual_old_chief(const astro::StateEci& new_chief, const astro::Vec6& new_rel_old) {
  astro::StateEci c = new_chief;
  for (int i = 0; i < 4; ++i) {
    const astro::StateEci d = astro::frames::lvlh_to_eci(c, new_rel_old);
    c.pos_eci_m += new_chief.pos_eci_m - d.pos_eci_m;
    c.vel_eci_mps += new_chief.vel_eci_mps - d.vel_eci_mps;
  }
  return c;
}
}  // namespace

// A higher-epoch ChiefAssignment in force from this step E (issue 5 item 3): re-reference without a cold
// start, with both estimates at t_(E−1) from the peers' step-(E−1) reports. A deputy maps its estimate into
// the new chief's frame (RelativeNavigator::rereference); the old chief, now a deputy, starts from its
// absolute estimate minus the new chief's; the new chief needs no relative estimate. When the old chief is
// gone, its state at t_(E−1) is the virtual chief rebuilt from the new chief's absolute and relative
// estimates. Anything missing → a cold start (counted).
void FlightCore::change_chief(const StepInputs& in) {
  const std::uint32_t old_chief = last_chief_id_;
  if (in.chief_id == cfg_.sc_id) {
    relative_->reset(in.chief_id);
    return;
  }
  const PeerReport* nc = find_peer(in.peers, in.chief_id);
  if (nc == nullptr || !nc->abs_valid) {
    relative_->reset(in.chief_id);
    ++cold_starts_;
    return;
  }
  if (old_chief == cfg_.sc_id) {
    if (last_abs_ && std::fabs(last_abs_->t_s - nc->t_s) < 1e-6) {
      relative_->initialize_from_absolute(in.chief_id, nc->t_s, last_abs_->state, last_abs_->cov, nc->abs,
                                          nc->abs_cov);
    } else {
      relative_->reset(in.chief_id);
      ++cold_starts_;
    }
    return;
  }
  if (!relative_->initialized() || relative_->chief_id() != old_chief || !nc->rel_valid ||
      nc->chief_id != old_chief || std::fabs(relative_->time_s() - nc->t_s) > 1e-6) {
    relative_->reset(in.chief_id);
    ++cold_starts_;
    return;
  }
  const PeerReport* oc = find_peer(in.peers, old_chief);
  const astro::StateEci old_abs =
      oc != nullptr && oc->abs_valid ? oc->abs : virtual_old_chief(nc->abs, nc->rel_lvlh);
  if (!relative_->rereference(in.chief_id, {in.chief_id, nc->t_s, nc->rel_lvlh, nc->rel_cov}, old_abs,
                              nc->abs)) {
    relative_->reset(in.chief_id);
    ++cold_starts_;
  }
}

// The joint filter's chief change (FormationNavigator::rereference) at t_(E−1): the new chief's absolute
// estimate (its NavState, or our own when we are the new chief), the old chief's (its NavState, our own, or
// — gone — the virtual chief rebuilt from the new chief's state and our joint estimate of it).
void FlightCore::change_chief_cooperative(const StepInputs& in) {
  nav::FormationNavigator& f = *formation_;
  const std::uint32_t old_chief = last_chief_id_;
  const PeerReport* nc = find_peer(in.peers, in.chief_id);
  const PeerReport* oc = find_peer(in.peers, old_chief);
  std::optional<astro::StateEci> new_abs, old_abs;
  if (in.chief_id == cfg_.sc_id && last_abs_)
    new_abs = last_abs_->state;
  else if (nc != nullptr && nc->abs_valid)
    new_abs = nc->abs;
  const bool old_live = old_chief == cfg_.sc_id || oc != nullptr;
  if (old_chief == cfg_.sc_id && last_abs_)
    old_abs = last_abs_->state;
  else if (oc != nullptr && oc->abs_valid)
    old_abs = oc->abs;
  else if (new_abs)
    if (const auto x_new = f.member_state(in.chief_id)) old_abs = virtual_old_chief(*new_abs, *x_new);
  if (!new_abs || !old_abs || !f.rereference(in.chief_id, *old_abs, *new_abs, old_live)) {
    f.reset(in.chief_id);
    ++cold_starts_;
  }
}

// Relative navigation with the joint filter (DESIGN §4 order): everyone's step-(k−1) data at t_(k−1), the
// burns of t_(k−1)⁺, propagate to t_k, own step-k links. The chief runs it too (its own data as the chief's),
// so that a chief change is a linear map of one state for everyone.
Result<void> FlightCore::cooperative_navigation(const StepInputs& in, const PeerReport* chief,
                                                std::optional<astro::Vec6>& rel_at_chief_t) {
  nav::FormationNavigator& f = *formation_;
  if (last_chief_id_ != 0 && last_chief_id_ != in.chief_id) change_chief_cooperative(in);
  std::optional<nav::ChiefData> cd;
  if (in.chief_id == cfg_.sc_id) {
    if (last_abs_ && last_own_fix_)
      cd = nav::ChiefData{true, last_abs_->t_s, last_abs_->state, last_abs_->cov, *last_own_fix_};
  } else if (chief != nullptr) {
    cd = nav::ChiefData{chief->abs_valid, chief->t_s, chief->abs, chief->abs_cov, chief->raw_fix};
  }
  if (cd && last_own_fix_) {
    std::vector<nav::MemberReport> peers;
    peers.reserve(in.peers.size());
    for (const auto& p : in.peers) peers.push_back({p.sc_id, p.raw_fix, p.links, p.burn_dv_lvlh_mps});
    const nav::FormationStepInputs step_in{cd->t_s, *last_own_fix_, *cd, peers};
    last_nis_ = f.fuse_peer_step(step_in).max_nis;
    if (f.initialized() && chief != nullptr && chief->abs_valid) rel_at_chief_t = f.rel_state_lvlh();
  }
  if (f.started()) {
    if (auto r = f.propagate_to(in.t_s); !r) return r;
    f.fuse_own(in.t_s, in.own.ranges);
  }
  return {};
}

Result<StepOutputs> FlightCore::step(const StepInputs& in) {
  StepOutputs out;
  const bool is_chief = in.chief_id == cfg_.sc_id;
  if (in.commanded_mode) mode_ = *in.commanded_mode;
  if (in.safe_mode_commanded) mode_ = Mode::safe;
  // A new slot (a guidance version above the first one seen): reconfiguring, on a fresh arc toward it,
  // until that arc has ended; then formation keeping again. Safe and standby stay as they are.
  if (in.guidance.version != guidance_version_) {
    if (guidance_version_ != 0 && mode_ == Mode::formation_keeping) {
      mode_ = Mode::reconfiguring;
      keeper_.replan_now();
      reconfigure_until_s_ = -1.0;  // the GVE law sets it when it plans the new arc
      if (cfg_.control.law != scenario::ControlLaw::gve && absolute_.initialized()) {
        const double r = absolute_.state().pos_eci_m.norm();  // one orbit for the LQR to settle
        reconfigure_until_s_ = in.t_s + 2.0 * std::numbers::pi * std::sqrt(r * r * r / earth_.mu_m3ps2);
      }
    }
    guidance_version_ = in.guidance.version;
  }
  const bool chief_now = in.chief_id == cfg_.sc_id;  // the reference keeps no slot: nothing to reconfigure
  if (mode_ == Mode::reconfiguring &&
      (chief_now || (reconfigure_until_s_ >= 0.0 && in.t_s >= reconfigure_until_s_)))
    mode_ = Mode::formation_keeping;

  // Absolute navigation on the own GNSS fix.
  if (!absolute_.initialized()) {
    if (in.own.gnss.valid) absolute_.initialize(in.own.gnss);
  } else {
    if (auto r = absolute_.propagate_to(in.t_s); !r) return tl::unexpected(r.error());
    if (in.own.gnss.valid) absolute_.fuse(in.own.gnss);
  }

  // Relative navigation about the chief (DESIGN §4 order): peers' step k−1 at t_(k−1), propagate, own step k.
  const PeerReport* chief = nullptr;
  for (const auto& p : in.peers)
    if (p.sc_id == in.chief_id) chief = &p;
  std::optional<astro::Vec6> rel_at_chief_t;
  if (formation_) {
    if (auto r = cooperative_navigation(in, chief, rel_at_chief_t); !r) return tl::unexpected(r.error());
  } else if (!is_chief) {
    if (last_chief_id_ != 0 && last_chief_id_ != in.chief_id) change_chief(in);
    if (chief != nullptr && last_own_fix_) {
      std::vector<nav::PartnerEstimate> partners;
      std::vector<nav::RangeObservation> to_self;
      for (const auto& p : in.peers) {
        if (p.sc_id != in.chief_id && !cfg_.nav.partner_links) continue;  // the chief's data only
        if (p.sc_id != in.chief_id && p.rel_valid && p.chief_id == in.chief_id) {
          partners.push_back({p.sc_id, p.t_s, p.rel_lvlh, p.rel_cov});
        }
        for (const auto& link : p.links) {
          if (link.partner_id != cfg_.sc_id) continue;
          nav::RangeObservation o = link;
          o.partner_id = p.sc_id;
          to_self.push_back(o);
        }
      }
      nav::PeerStepInputs step_in;
      step_in.t_s = chief->t_s;
      step_in.own_fix = *last_own_fix_;
      step_in.chief = {chief->abs_valid, chief->t_s, chief->abs, chief->abs_cov, chief->raw_fix};
      step_in.partners = partners;
      step_in.ranges_to_self = to_self;
      const auto summary = relative_->fuse_peer_step(step_in);
      last_nis_ = summary.max_nis;
      if (relative_->initialized() && chief->abs_valid) rel_at_chief_t = relative_->rel_state_lvlh();
    }
    if (relative_->initialized()) {
      if (auto r = relative_->propagate_to(in.t_s); !r) return tl::unexpected(r.error());
      relative_->fuse_own(in.t_s, in.own.ranges);
    }
  }
  last_own_fix_ = in.own.gnss;
  last_chief_id_ = in.chief_id;

  // Formation keeping (deputies): toward the guidance slot, from the chief's estimate + our relative one.
  const bool thrusting = mode_ == Mode::formation_keeping || mode_ == Mode::reconfiguring;
  if (!is_chief && thrusting && chief != nullptr && rel_at_chief_t) {
    if (auto dv = control(in, chief, *rel_at_chief_t)) {
      const double fuel_before = cfg_.fuel_kg - ledger_.propellant_used_kg();
      const double needed = control::propellant_for_dv_kg(ledger_.mass_kg(), dv->norm(), cfg_.isp_s);
      if (needed <= fuel_before) {
        ledger_.book(*dv);
        if (formation_)
          formation_->apply_own_impulse(*dv);  // the estimates follow the burn executed at t_k⁺
        else
          relative_->apply_own_impulse(*dv);
        if (absolute_.initialized())
          absolute_.apply_impulse(astro::frames::lvlh_vector_to_eci(absolute_.state(), *dv));
        Burn b;
        b.maneuver_id = ++maneuvers_;
        b.dv_lvlh_mps = *dv;
        b.fuel_used_kg = needed;
        b.fuel_left_kg = cfg_.fuel_kg - ledger_.propellant_used_kg();
        out.burn = b;
        out.nav.burn_dv_lvlh_mps = *dv;
      }
    }
  }

  // Outputs.
  out.nav.raw_fix = in.own.gnss;
  out.nav.abs_valid = absolute_.initialized();
  if (out.nav.abs_valid) {
    out.nav.abs = absolute_.state();
    out.nav.abs_cov = absolute_.covariance();
  }
  out.nav.chief_id = in.chief_id;
  if (out.nav.abs_valid) last_abs_ = {in.t_s, out.nav.abs, out.nav.abs_cov};
  out.nav.rel_valid = !is_chief && relative_ready();
  if (out.nav.rel_valid) {
    const nav::RelVec x = relative_state();
    out.nav.rel_lvlh = x.head<6>();
    out.nav.rel_cov = relative_covariance().topLeftCorner<6, 6>();
    out.nav.range_bias_m = x(nav::kBiasIndex);
  }
  out.ranges = in.own.ranges;
  auto& h = out.health;
  h.mode = mode_;
  h.chief = is_chief;
  h.fuel_kg = cfg_.fuel_kg - ledger_.propellant_used_kg();
  h.mass_kg = ledger_.mass_kg();
  h.dv_used_mps = ledger_.total_dv_l2_mps();
  h.dv_used_l1_mps = ledger_.total_dv_l1_mps();
  if (out.nav.rel_valid) {
    const auto d = relative_diagnostics();
    h.nav_sigma_pos_m = d.sigma_pos_m;
    h.nav_sigma_vel_mps = d.sigma_vel_mps;
    rejected_ = total(d.counts);
  } else if (out.nav.abs_valid) {
    h.nav_sigma_pos_m = std::sqrt(absolute_.covariance().topLeftCorner<3, 3>().trace());
    h.nav_sigma_vel_mps = std::sqrt(absolute_.covariance().bottomRightCorner<3, 3>().trace());
  }
  h.nis = last_nis_;
  h.rejected = rejected_ + total(absolute_.counts());
  return out;
}

}  // namespace ffsim::fsw
