#include "services/world/node/wire.hpp"

namespace ffsim::world::wire {

ThrustCommand from_wire(const ffsim::Actuation& a) {
  ThrustCommand c;
  if (a.safe_mode()) return c;
  if (a.kind() == ffsim::ACTUATION_IMPULSE) {
    c.kind = ThrustCommand::Kind::impulse;
    c.dv_lvlh_mps = astro::Vec3(a.dv_lvlh_mps()[0], a.dv_lvlh_mps()[1], a.dv_lvlh_mps()[2]);
  } else if (a.kind() == ffsim::ACTUATION_FINITE) {
    c.kind = ThrustCommand::Kind::finite;
    c.thrust_lvlh_n = astro::Vec3(a.thrust_lvlh_n()[0], a.thrust_lvlh_n()[1], a.thrust_lvlh_n()[2]);
    c.duration_s = a.duration_s();
  }
  return c;
}

ffsim::SensorFrame to_wire(const SensorOutput& so, const FrameStamp& stamp,
                           const std::vector<std::uint32_t>& live) {
  ffsim::SensorFrame f;
  f.sc_id(so.sc_id);
  f.step(stamp.step);
  f.t(stamp.t_s);
  f.gnss().valid(so.gnss.valid);
  f.gnss().t(stamp.t_s);
  for (int i = 0; i < 3; ++i) {
    f.gnss().pos_eci_m()[i] = so.gnss.pos_eci_m[i];
    f.gnss().vel_eci_mps()[i] = so.gnss.vel_eci_mps[i];
  }
  for (const auto& l : so.links) {
    ffsim::RawRange r;
    r.to_id(l.to_id);
    r.valid(l.obs.valid);
    r.range_m(l.obs.range_m);
    r.range_rate_mps(l.obs.range_rate_mps);
    if (f.ranging().size() < ffsim::MAX_LINKS) f.ranging().push_back(r);
  }
  f.live_ids(live);
  f.chief_id(stamp.chief_id);
  f.chief_epoch(stamp.chief_epoch);
  f.guidance_version(stamp.guidance_version);
  return f;
}

ffsim::SensorFrame dropped_notice(std::uint32_t sc_id, std::uint64_t step, double t_s,
                                  const std::vector<std::uint32_t>& live) {
  ffsim::SensorFrame notice;
  notice.sc_id(sc_id);
  notice.step(step);
  notice.t(t_s);
  notice.live_ids(live);
  notice.dropped(true);
  return notice;
}

ffsim::TruthState to_wire(const TruthOutput& truth, std::uint64_t step, double t_s) {
  ffsim::TruthState s;
  s.sc_id(truth.sc_id);
  s.step(step);
  s.t(t_s);
  for (int i = 0; i < 3; ++i) {
    s.pos_eci_m()[i] = truth.state.pos_eci_m[i];
    s.vel_eci_mps()[i] = truth.state.vel_eci_mps[i];
  }
  s.mass_kg(truth.mass_kg);
  return s;
}

}  // namespace ffsim::world::wire
