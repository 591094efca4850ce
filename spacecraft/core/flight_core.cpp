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

std::uint32_t resolve_chief(const ChiefInForce& c) { return c.epoch != 0 ? c.assigned_id : c.frame_chief_id; }

std::string_view to_string(AckStatus s) {
  switch (s) {
    case AckStatus::accepted:
      return "accepted";
    case AckStatus::rejected:
      return "rejected";
    case AckStatus::completed:
      return "completed";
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

nav::RelativeNavConfig relative_config(const scenario::FlightSoftwareConfig& c,
                                       const astro::EarthConstants& e) {
  nav::RelativeNavConfig r;
  r.filter = c.nav.filter == scenario::FilterKind::ukf ? nav::FilterKind::ukf : nav::FilterKind::ekf;
  r.model = to_nav(c.nav.prediction);
  r.earth = e;
  r.p0_pos_m = c.nav.p0_pos_m;
  r.p0_vel_mps = c.nav.p0_vel_mps;
  r.p0_bias_m = c.nav.p0_range_bias_m;
  const double sa = c.nav.process_noise_accel_mps2;
  r.q_accel_m2ps3 = 2.0 * sa * sa * c.nav.process_noise_tau_s;  // zero-frequency PSD of the GM process
  r.own_gnss.sigma_pos_m = c.sensors.gnss.white_sigma_m;        // the common error cancels in the difference
  r.chief_gnss.sigma_pos_m = c.sensors.gnss.white_sigma_m;
  r.isl.sigma_range_m = c.sensors.ranging.range_sigma_m;
  r.isl.sigma_rate_mps = c.sensors.ranging.range_rate_sigma_mps;
  r.gate.probability = c.nav.gate_probability;
  r.ukf.alpha = c.nav.ukf_alpha;
  r.ukf.beta = c.nav.ukf_beta;
  r.ukf.kappa = c.nav.ukf_kappa;
  r.rereference_inflation = c.nav.rereference_inflation;
  r.rereference_settle_steps = static_cast<int>(c.nav.rereference_settle_steps);
  return r;
}

std::size_t deputies_of(const scenario::FlightSoftwareConfig& c) {
  return c.member_ids.empty() ? 0 : c.member_ids.size() - 1;
}

std::uint32_t total(const nav::RejectionCounts& c) { return static_cast<std::uint32_t>(c.rejected()); }

// No FormationGuidance yet: the slot the scenario designed for us.
Guidance designed_slot(const scenario::Slot& s) {
  Guidance g;
  g.at_reference = s.at_reference;
  g.rho_m = s.rho_m;
  g.alpha0_rad = s.alpha0_rad;
  g.along_track_m = s.along_track_m;
  return g;
}

Mode mode_of(CommandKind k) {
  switch (k) {
    case CommandKind::mode_safe:
      return Mode::safe;
    case CommandKind::mode_keep:
      return Mode::formation_keeping;
    default:
      return Mode::standby;
  }
}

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

FlightCore::FlightCore(const scenario::FlightSoftwareConfig& cfg)
    : cfg_(cfg),
      earth_(astro::earth_constants_by_name(cfg.constants).value_or(astro::kEgm96)),
      absolute_(absolute_config(cfg, earth_)),
      relative_(nav::make_relative_estimator(relative_config(cfg, earth_),
                                             scenario::joint_filter_runs(cfg.nav, deputies_of(cfg)),
                                             cfg.sc_id, cfg.initial_chief_id, cfg.nav.partner_links)),
      keeper_(control::KeeperConfig{
          cfg.dt_s,
          {cfg.max_thrust_n, cfg.min_impulse_bit_ns, cfg.isp_s},
          std::max(1, static_cast<int>(std::lround(cfg.control.maintenance_period_orbits))),
          false,
          earth_}),
      ledger_(cfg.mass_kg, cfg.isp_s) {}

std::size_t FlightCore::deputies() const { return deputies_of(cfg_); }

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

std::vector<std::uint32_t> FlightCore::peers_to_wait_for(std::span<const std::uint32_t> live_ids,
                                                         std::uint32_t chief_id) const {
  return fsw::peers_to_wait_for(peer_data(), cfg_.sc_id, live_ids, chief_id, last_chief_id_);
}

// Ground commands (DESIGN §3), held by cmd_id until effective: ACCEPTED when first seen, REJECTED (and
// dropped) for a kind we do not know; those effective at this step or before (late) are taken, in cmd_id
// order, the last one's mode winning. Their COMPLETED acks follow once the mode is in force.
std::optional<Mode> FlightCore::take_commands(const StepInputs& in, std::vector<CommandAck>& acks,
                                              std::vector<GroundCommand>& effective) {
  for (const auto& c : in.commands) commands_.try_emplace(c.cmd_id, c);
  std::vector<CommandAck> accepted;
  for (auto it = commands_.begin(); it != commands_.end();) {
    const GroundCommand& c = it->second;
    if (c.kind == CommandKind::unknown) {
      acks.push_back({c.cmd_id, in.k, AckStatus::rejected,
                      "unknown command kind " + std::to_string(c.wire_kind), c.text});
      it = commands_.erase(it);
      continue;
    }
    if (accepted_.insert(c.cmd_id).second) {
      accepted.push_back({c.cmd_id, in.k, AckStatus::accepted,
                          "effective at step " + std::to_string(c.effective_step), c.text});
    }
    if (c.effective_step <= in.k) {
      effective.push_back(c);
      it = commands_.erase(it);
    } else {
      ++it;
    }
  }
  acks.insert(acks.end(), accepted.begin(), accepted.end());
  std::optional<Mode> mode;
  for (const auto& c : effective) mode = mode_of(c.kind);
  return mode;
}

// The alternative law (issue 5 item 4): discrete LQR on the SS-J2 model (Sec. 10.2, (10.23)–(10.25)), an
// impulse every lqr_period_steps toward the slot's PCO state at the current phase, with a deadband; the
// gain is computed once, from the chief's first published estimate (SS constants at its radius and
// inclination). A failed gain is reported once (StepOutputs::control_error) and retried the next period.
std::optional<astro::Vec3> FlightCore::lqr_control(const StepInputs& in, const Guidance& g,
                                                   const PeerReport* chief, StepOutputs& out) {
  const auto period = std::max<std::uint32_t>(1, cfg_.control.lqr_period_steps);
  if (in.k % period != 0 || !relative_->initialized()) return std::nullopt;
  if (relative_->diagnostics().sigma_vel_mps > 1e-3) return std::nullopt;  // as the GVE law: converged only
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
    if (!k) {
      if (!dlqr_failed_) {
        out.control_error =
            Error{k.error().code, "LQR gain k=" + std::to_string(in.k) + ": " + k.error().message +
                                      " (no LQR burn until a later period's gain succeeds)"};
      }
      dlqr_failed_ = true;
      return std::nullopt;
    }
    dlqr_ = std::move(*k);
  }
  // The chief's phase at t_k: its estimate is of t_(k−1).
  const double u = argument_of_latitude(chief->abs) + n * (in.t_s - chief->t_s);
  const double alpha = g.alpha0_rad + g.alpha_dot_radps * (in.t_s - g.ref_t_s);
  const astro::Vec6 ref = astro::formation::pco_lvlh(g.rho_m, u + alpha, n);
  return dlqr_->command(relative_->state().head<6>(), ref, ledger_.mass_kg());
}

std::optional<astro::Vec3> FlightCore::control(const StepInputs& in, const Guidance& g,
                                               const PeerReport* chief, const astro::Vec6& rel_at_chief_t,
                                               StepOutputs& out) {
  if (cfg_.control.enabled && cfg_.control.law == scenario::ControlLaw::lqr && !g.at_reference &&
      cfg_.formation.geometry == scenario::Geometry::pco) {
    return lqr_control(in, g, chief, out);
  }
  const bool covered = cfg_.formation.geometry == scenario::Geometry::pco ||
                       cfg_.formation.geometry == scenario::Geometry::along_track;
  if (!cfg_.control.enabled || cfg_.control.law != scenario::ControlLaw::gve || g.at_reference || !covered) {
    return std::nullopt;  // the chief, or a slot the two-impulse law does not cover here
  }
  // Plan only from a converged estimate: right after initialisation the relative velocity σ is ~5 cm/s, which
  // as a δa error (2 δv/n) is tens of metres the controller would "correct" into a real slot error.
  constexpr double kPlanMaxSigmaVel_mps = 1e-3;
  if (keeper_.replan_due(chief->t_s)) {
    if (relative_->diagnostics().sigma_vel_mps > kPlanMaxSigmaVel_mps) return std::nullopt;
    const astro::StateEci deputy = astro::frames::lvlh_to_eci(chief->abs, rel_at_chief_t);
    if (auto mrs = control::mean_relative_state(chief->t_s, chief->abs, deputy, earth_)) {
      const control::PcoSlot slot{g.rho_m, g.alpha0_rad, g.alpha_dot_radps, g.ref_t_s, g.along_track_m};
      // A failed plan keeps the previous one; the first arc toward a new slot ends its reconfiguration.
      if (keeper_.replan(mrs->chief, mrs->d, slot)) modes_.arc_planned(keeper_.next_replan_s());
    }
  }
  return keeper_.burn_at(in.t_s, ledger_.mass_kg());
}

Result<StepOutputs> FlightCore::step(const StepInputs& in) {
  StepOutputs out;
  const std::uint32_t chief_id = resolve_chief(in.chief);
  const bool is_chief = chief_id == cfg_.sc_id;
  const Guidance g = in.guidance ? *in.guidance : designed_slot(cfg_.slot);

  // Modes: the commands effective now, the drop, a new slot (a fresh arc toward it).
  std::vector<GroundCommand> effective;
  modes::ModeInputs mi;
  mi.t_s = in.t_s;
  mi.commanded = take_commands(in, out.acks, effective);
  mi.dropped = in.dropped;
  mi.guidance_version = g.version;
  mi.is_chief = is_chief;
  if (cfg_.control.law != scenario::ControlLaw::gve && absolute_.initialized()) {
    const double r = absolute_.state().pos_eci_m.norm();  // one orbit for the LQR to settle
    mi.settle_s = 2.0 * std::numbers::pi * std::sqrt(r * r * r / earth_.mu_m3ps2);
  }
  if (modes_.step(mi)) keeper_.replan_now();
  for (const auto& c : effective) {
    std::string how = "mode " + std::string(to_string(modes_.mode())) + " from step " + std::to_string(in.k);
    if (c.effective_step < in.k)
      how += " (late: effective step was " + std::to_string(c.effective_step) + ")";
    out.acks.push_back({c.cmd_id, in.k, AckStatus::completed, std::move(how), c.text});
  }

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
    if (p.sc_id == chief_id) chief = &p;
  const auto rel =
      relative_->step({in.t_s, chief_id, last_chief_id_, in.peers, last_own_fix_, last_abs_, in.own.ranges});
  if (!rel) return tl::unexpected(rel.error());
  if (rel->max_nis) last_nis_ = *rel->max_nis;
  last_own_fix_ = in.own.gnss;
  last_chief_id_ = chief_id;

  // Formation keeping (deputies): toward the guidance slot, from the chief's estimate + our relative one.
  if (!is_chief && modes_.thrusting() && chief != nullptr && rel->rel_at_chief_t) {
    if (auto dv = control(in, g, chief, *rel->rel_at_chief_t, out)) {
      const double fuel_before = cfg_.fuel_kg - ledger_.propellant_used_kg();
      const double needed = control::propellant_for_dv_kg(ledger_.mass_kg(), dv->norm(), cfg_.isp_s);
      if (needed <= fuel_before) {
        ledger_.book(*dv);
        relative_->apply_own_impulse(*dv);  // the estimates follow the burn executed at t_k⁺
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
  out.nav.chief_id = chief_id;
  out.chief_epoch = in.chief.epoch;
  out.guidance_version = g.version;
  if (out.nav.abs_valid) last_abs_ = nav::OwnAbsolute{in.t_s, out.nav.abs, out.nav.abs_cov};
  out.nav.rel_valid = !is_chief && relative_->initialized();
  if (out.nav.rel_valid) {
    const nav::RelVec x = relative_->state();
    out.nav.rel_lvlh = x.head<6>();
    out.nav.rel_cov = relative_->covariance().topLeftCorner<6, 6>();
    out.nav.range_bias_m = x(nav::kBiasIndex);
  }
  out.ranges = in.own.ranges;
  auto& h = out.health;
  h.mode = modes_.mode();
  h.chief = is_chief;
  h.fuel_kg = cfg_.fuel_kg - ledger_.propellant_used_kg();
  h.mass_kg = ledger_.mass_kg();
  h.dv_used_mps = ledger_.total_dv_l2_mps();
  h.dv_used_l1_mps = ledger_.total_dv_l1_mps();
  if (out.nav.rel_valid) {
    const auto d = relative_->diagnostics();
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
