#include "spacecraft/wire/wire.hpp"

#include "astro/packed_covariance.hpp"

namespace ffsim::fsw::wire {
namespace {

static_assert(static_cast<std::uint8_t>(Mode::standby) == ffsim::MODE_STANDBY);
static_assert(static_cast<std::uint8_t>(Mode::formation_keeping) == ffsim::MODE_FORMATION_KEEPING);
static_assert(static_cast<std::uint8_t>(Mode::reconfiguring) == ffsim::MODE_RECONFIGURING);
static_assert(static_cast<std::uint8_t>(Mode::safe) == ffsim::MODE_SAFE);
static_assert(static_cast<std::uint8_t>(AckStatus::accepted) == ffsim::ACK_ACCEPTED);
static_assert(static_cast<std::uint8_t>(AckStatus::rejected) == ffsim::ACK_REJECTED);
static_assert(static_cast<std::uint8_t>(AckStatus::completed) == ffsim::ACK_COMPLETED);

template <class A>
astro::Vec3 vec3(const A& a) {
  return astro::Vec3(a[0], a[1], a[2]);
}
template <class A>
void put3(A& a, const astro::Vec3& v) {
  for (int i = 0; i < 3; ++i) a[i] = v[i];
}
}  // namespace

nav::GnssFix from_wire(const ffsim::GnssFix& g) {
  return {g.valid(), g.t(), vec3(g.pos_eci_m()), vec3(g.vel_eci_mps())};
}

ffsim::GnssFix to_wire(const nav::GnssFix& g) {
  ffsim::GnssFix w;
  w.valid(g.valid);
  w.t(g.t_s);
  put3(w.pos_eci_m(), g.pos_eci_m);
  put3(w.vel_eci_mps(), g.vel_eci_mps);
  return w;
}

PeerReport from_wire(const ffsim::NavState& n) {
  PeerReport p;
  p.sc_id = n.sc_id();
  p.t_s = n.t();
  p.raw_fix = from_wire(n.raw_gnss());
  p.abs_valid = n.abs_valid();
  p.abs.pos_eci_m = vec3(n.abs_pos_eci_m());
  p.abs.vel_eci_mps = vec3(n.abs_vel_eci_mps());
  p.abs_cov = astro::unpack_upper(n.abs_cov());
  p.rel_valid = n.rel_valid();
  p.chief_id = n.chief_id();
  p.rel_lvlh << vec3(n.rel_pos_lvlh_m()), vec3(n.rel_vel_lvlh_mps());
  p.rel_cov = astro::unpack_upper(n.rel_cov());
  p.range_bias_m = n.range_bias_m();
  p.burn_dv_lvlh_mps = vec3(n.burn_dv_lvlh_mps());
  for (const auto& l : n.links())
    p.links.push_back({l.to_id(), l.valid(), l.valid(), l.range_m(), l.range_rate_mps()});
  return p;
}

OwnSensors from_wire(const ffsim::SensorFrame& f) {
  OwnSensors s;
  s.gnss = from_wire(f.gnss());
  for (const auto& r : f.ranging())
    s.ranges.push_back({r.to_id(), r.valid(), r.valid(), r.range_m(), r.range_rate_mps()});
  return s;
}

ChiefInForce from_wire(const ffsim::SensorFrame& f, const std::optional<ffsim::ChiefAssignment>& assignment) {
  return {f.chief_epoch(), f.chief_id(), assignment ? assignment->chief_id() : 0};
}

Guidance from_wire(const ffsim::FormationGuidance& g) {
  Guidance out;
  out.version = g.version();
  out.rho_m = g.rho_m();
  out.alpha0_rad = g.alpha0_rad();
  out.alpha_dot_radps = g.alpha_dot_radps();
  out.ref_t_s = g.ref_t();
  out.at_reference = g.rho_m() == 0.0 && g.along_track_m() == 0.0;
  out.along_track_m = g.along_track_m();
  return out;
}

GroundCommand from_wire(const ffsim::Command& c) {
  GroundCommand out;
  out.cmd_id = c.cmd_id();
  out.effective_step = c.effective_step();
  out.wire_kind = c.kind();
  switch (c.kind()) {
    case ffsim::CMD_MODE_SAFE:
      out.kind = CommandKind::mode_safe;
      break;
    case ffsim::CMD_MODE_KEEP:
      out.kind = CommandKind::mode_keep;
      break;
    case ffsim::CMD_MODE_STANDBY:
      out.kind = CommandKind::mode_standby;
      break;
    default:
      out.kind = CommandKind::unknown;
  }
  out.text = c.text();
  return out;
}

std::uint8_t to_wire(Mode m) { return static_cast<std::uint8_t>(m); }
std::uint8_t to_wire(AckStatus s) { return static_cast<std::uint8_t>(s); }

ffsim::CommandAck to_wire(const CommandAck& a, std::uint32_t sc_id) {
  ffsim::CommandAck w;
  w.sc_id(sc_id);
  w.cmd_id(a.cmd_id);
  w.step(a.step);
  w.status(to_wire(a.status));
  w.reason(a.reason.substr(0, 128));
  return w;
}

ffsim::NavState to_wire(const StepOutputs& out, const Stamp& s) {
  ffsim::NavState ns;
  ns.sc_id(s.sc_id);
  ns.step(s.step);
  ns.t(s.t);
  ns.raw_gnss(to_wire(out.nav.raw_fix));
  for (const auto& r : out.ranges) {
    ffsim::RangeLink l;
    l.to_id(r.partner_id);
    l.valid(r.range_valid);
    l.range_m(r.range_m);
    l.range_rate_mps(r.range_rate_mps);
    ns.links().push_back(l);
  }
  ns.abs_valid(out.nav.abs_valid);
  put3(ns.abs_pos_eci_m(), out.nav.abs.pos_eci_m);
  put3(ns.abs_vel_eci_mps(), out.nav.abs.vel_eci_mps);
  astro::pack_upper(out.nav.abs_cov, ns.abs_cov());
  ns.rel_valid(out.nav.rel_valid);
  ns.chief_id(out.nav.chief_id);
  ns.chief_epoch(out.chief_epoch);
  put3(ns.rel_pos_lvlh_m(), out.nav.rel_lvlh.head<3>());
  put3(ns.rel_vel_lvlh_mps(), out.nav.rel_lvlh.tail<3>());
  astro::pack_upper(out.nav.rel_cov, ns.rel_cov());
  ns.range_bias_m(out.nav.range_bias_m);
  put3(ns.burn_dv_lvlh_mps(), out.nav.burn_dv_lvlh_mps);
  return ns;
}

ffsim::Housekeeping housekeeping(const StepOutputs& out, const Stamp& s, std::uint32_t foreign_rejected) {
  const auto& h = out.health;
  ffsim::Housekeeping hk;
  hk.sc_id(s.sc_id);
  hk.step(s.step);
  hk.t(s.t);
  hk.mode(to_wire(h.mode));
  hk.role(h.chief ? ffsim::ROLE_CHIEF : ffsim::ROLE_DEPUTY);
  hk.fuel_kg(h.fuel_kg);
  hk.mass_kg(h.mass_kg);
  hk.dv_used_mps(h.dv_used_mps);
  hk.dv_used_l1_mps(h.dv_used_l1_mps);
  hk.nav_sigma_pos_m(h.nav_sigma_pos_m);
  hk.nav_sigma_vel_mps(h.nav_sigma_vel_mps);
  hk.nis(h.nis);
  hk.rejected_count(h.rejected);
  hk.foreign_rejected_count(foreign_rejected);
  hk.chief_id(out.nav.chief_id);
  hk.chief_epoch(out.chief_epoch);
  hk.guidance_version(out.guidance_version);
  return hk;
}

ffsim::ManeuverReport to_wire(const Burn& b, const Stamp& s) {
  ffsim::ManeuverReport m;
  m.sc_id(s.sc_id);
  m.step(s.step);
  m.t(s.t);
  m.maneuver_id(b.maneuver_id);
  put3(m.dv_lvlh_mps(), b.dv_lvlh_mps);
  m.duration_s(0.0);
  m.fuel_used_kg(b.fuel_used_kg);
  m.fuel_left_kg(b.fuel_left_kg);
  return m;
}

ffsim::Actuation actuation(const StepOutputs& out, const Stamp& s) {
  ffsim::Actuation act;
  act.sc_id(s.sc_id);
  act.step(s.step);
  act.t(s.t);
  act.kind(ffsim::ACTUATION_NONE);
  act.safe_mode(out.health.mode == Mode::safe);
  if (out.burn) {
    act.kind(ffsim::ACTUATION_IMPULSE);
    put3(act.dv_lvlh_mps(), out.burn->dv_lvlh_mps);
  }
  return act;
}

}  // namespace ffsim::fsw::wire
