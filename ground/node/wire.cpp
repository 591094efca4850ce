#include "ground/node/wire.hpp"

namespace ffsim::ground {
namespace {
// ground/policy/formation_snapshot.hpp SpacecraftMode carries tm.idl MODE_* values.
static_assert(static_cast<std::uint8_t>(SpacecraftMode::standby) == ffsim::MODE_STANDBY);
static_assert(static_cast<std::uint8_t>(SpacecraftMode::formation_keeping) == ffsim::MODE_FORMATION_KEEPING);
static_assert(static_cast<std::uint8_t>(SpacecraftMode::reconfiguring) == ffsim::MODE_RECONFIGURING);
static_assert(static_cast<std::uint8_t>(SpacecraftMode::safe) == ffsim::MODE_SAFE);
// ground_core.hpp's enumerations carry ground.idl and console.idl values.
static_assert(static_cast<std::uint8_t>(GuidanceGeometry::pco) == ffsim::GEOMETRY_PCO);
static_assert(static_cast<std::uint8_t>(GuidanceGeometry::gco) == ffsim::GEOMETRY_GCO);
static_assert(static_cast<std::uint8_t>(GuidanceGeometry::along_track) == ffsim::GEOMETRY_ALONG_TRACK);
static_assert(static_cast<std::uint8_t>(GuidanceGeometry::in_track) == ffsim::GEOMETRY_IN_TRACK);
static_assert(static_cast<std::uint8_t>(CommandKind::mode_safe) == ffsim::CMD_MODE_SAFE);
static_assert(static_cast<std::uint8_t>(CommandKind::mode_keep) == ffsim::CMD_MODE_KEEP);
static_assert(static_cast<std::uint8_t>(CommandKind::mode_standby) == ffsim::CMD_MODE_STANDBY);
static_assert(static_cast<std::uint8_t>(ReplyStatus::ok) == ffsim::REPLY_OK);
static_assert(static_cast<std::uint8_t>(ReplyStatus::rejected) == ffsim::REPLY_REJECTED);
static_assert(static_cast<std::uint8_t>(ReplyStatus::error) == ffsim::REPLY_ERROR);

astro::Vec3 vec3(const std::array<double, 3>& a) { return astro::Vec3(a[0], a[1], a[2]); }
}  // namespace

std::optional<SpacecraftMode> mode_from_wire(std::uint8_t mode) {
  switch (mode) {
    case ffsim::MODE_STANDBY:
      return SpacecraftMode::standby;
    case ffsim::MODE_FORMATION_KEEPING:
      return SpacecraftMode::formation_keeping;
    case ffsim::MODE_RECONFIGURING:
      return SpacecraftMode::reconfiguring;
    case ffsim::MODE_SAFE:
      return SpacecraftMode::safe;
    default:
      return std::nullopt;
  }
}

std::uint8_t to_wire(SpacecraftMode mode) { return static_cast<std::uint8_t>(mode); }
std::uint8_t to_wire(GuidanceGeometry geometry) { return static_cast<std::uint8_t>(geometry); }
std::uint8_t to_wire(CommandKind kind) { return static_cast<std::uint8_t>(kind); }
std::uint8_t to_wire(ReplyStatus status) { return static_cast<std::uint8_t>(status); }

std::optional<GuidanceGeometry> geometry_from_wire(std::uint8_t geometry) {
  switch (geometry) {
    case ffsim::GEOMETRY_PCO:
      return GuidanceGeometry::pco;
    case ffsim::GEOMETRY_GCO:
      return GuidanceGeometry::gco;
    case ffsim::GEOMETRY_ALONG_TRACK:
      return GuidanceGeometry::along_track;
    case ffsim::GEOMETRY_IN_TRACK:
      return GuidanceGeometry::in_track;
    default:
      return std::nullopt;
  }
}

ffsim::ChiefAssignment to_wire(const ChiefInForce& c) {
  ffsim::ChiefAssignment a;
  a.formation_id(c.formation_id);
  a.epoch(c.epoch);
  a.chief_id(c.chief_id);
  a.reason(c.reason.substr(0, 64));
  a.decided_step(c.decided_step);
  a.effective_step(c.effective_step);
  return a;
}

ChiefInForce from_wire(const ffsim::ChiefAssignment& a) {
  return {a.formation_id(),       a.epoch(),        a.chief_id(),
          a.reason().to_string(), a.decided_step(), a.effective_step()};
}

ffsim::FormationGuidance to_wire(const Guidance& g) {
  ffsim::FormationGuidance w;
  w.sc_id(g.sc_id);
  w.formation_id(g.formation_id);
  w.version(g.version);
  w.effective_step(g.effective_step);
  w.geometry(to_wire(g.geometry));
  w.rho_m(g.slot.rho_m);
  w.rho_cross_m(g.rho_cross_m);
  w.along_track_m(g.slot.along_track_m);
  w.alpha0_rad(g.slot.alpha0_rad);
  w.alpha_dot_radps(g.slot.alpha_dot_radps);
  w.virtual_chief(g.virtual_chief);
  w.ref_t(g.slot.ref_t_s);
  w.ref_a_m(g.ref_mean.a_m);
  w.ref_e(g.ref_mean.e);
  w.ref_i_rad(g.ref_mean.i_rad);
  w.ref_raan_rad(g.ref_mean.raan_rad);
  w.ref_argp_rad(g.ref_mean.argp_rad);
  w.ref_mean_anomaly_rad(g.ref_mean.mean_anomaly_rad);
  return w;
}

std::optional<Guidance> from_wire(const ffsim::FormationGuidance& w) {
  const auto geometry = geometry_from_wire(w.geometry());
  if (!geometry) return std::nullopt;
  Guidance g;
  g.sc_id = w.sc_id();
  g.formation_id = w.formation_id();
  g.version = w.version();
  g.effective_step = w.effective_step();
  g.geometry = *geometry;
  g.slot = {w.rho_m(), w.along_track_m(), w.alpha0_rad(), w.alpha_dot_radps(), w.ref_t()};
  g.rho_cross_m = w.rho_cross_m();
  g.virtual_chief = w.virtual_chief();
  g.ref_mean = {w.ref_a_m(),      w.ref_e(),        w.ref_i_rad(),
                w.ref_raan_rad(), w.ref_argp_rad(), w.ref_mean_anomaly_rad()};
  return g;
}

ffsim::Command to_wire(const GroundCommand& c) {
  ffsim::Command w;
  w.sc_id(c.sc_id);
  w.cmd_id(c.cmd_id);
  w.effective_step(c.effective_step);
  w.kind(to_wire(c.kind));
  w.args(c.args);
  w.text(c.text.substr(0, 128));
  return w;
}

ffsim::OperatorReply to_wire(const OperatorAnswer& a) {
  ffsim::OperatorReply r;
  r.console_id(a.console_id);
  r.request_id(a.request_id);
  r.status(to_wire(a.status));
  r.effective_step(a.effective_step);
  r.text(a.text.substr(0, 1024));
  return r;
}

ArchiveEvent to_archive(const GroundEvent& e) { return {e.step, e.t_s, e.source, e.kind, e.detail}; }

std::optional<HousekeepingTm> from_wire(const ffsim::Housekeeping& x) {
  const auto mode = mode_from_wire(x.mode());
  if (!mode) return std::nullopt;
  return HousekeepingTm{x.step(),       *mode,           x.role() == ffsim::ROLE_CHIEF, x.fuel_kg(),
                        x.mass_kg(),    x.dv_used_mps(), x.nav_sigma_pos_m(),           x.chief_id(),
                        x.chief_epoch()};
}

NavTm from_wire(const ffsim::NavState& x) {
  NavTm n;
  n.step = x.step();
  n.t_s = x.t();
  n.rel_valid = x.rel_valid();
  n.chief_id = x.chief_id();
  n.chief_epoch = x.chief_epoch();
  n.rel_pos_lvlh_m = vec3(x.rel_pos_lvlh_m());
  n.rel_vel_lvlh_mps = vec3(x.rel_vel_lvlh_mps());
  n.abs_valid = x.abs_valid();
  n.abs_eci.pos_eci_m = vec3(x.abs_pos_eci_m());
  n.abs_eci.vel_eci_mps = vec3(x.abs_vel_eci_mps());
  return n;
}

}  // namespace ffsim::ground
