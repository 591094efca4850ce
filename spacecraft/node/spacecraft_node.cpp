#include "spacecraft/node/spacecraft_node.hpp"

#include <unistd.h>

#include <chrono>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <thread>

#include <fmt/core.h>
#include <spdlog/spdlog.h>

#include "astro/packed_covariance.hpp"
#include "services/bus/endpoint.hpp"
#include "services/bus/playback.hpp"
#include "services/bus/ready.hpp"
#include "services/bus/step_buffer.hpp"
#include "spacecraft/core/flight_core.hpp"

namespace ffsim::fsw {
namespace {
using Clock = std::chrono::steady_clock;

template <class A>
astro::Vec3 vec3(const A& a) {
  return astro::Vec3(a[0], a[1], a[2]);
}
template <class A>
void put3(A& a, const astro::Vec3& v) {
  for (int i = 0; i < 3; ++i) a[i] = v[i];
}

nav::GnssFix from_wire(const ffsim::GnssFix& g) {
  return {g.valid(), g.t(), vec3(g.pos_eci_m()), vec3(g.vel_eci_mps())};
}

PeerReport peer_report(const ffsim::NavState& n) {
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
}  // namespace

int run_spacecraft(const scenario::FlightSoftwareConfig& cfg, const SpacecraftNodeOptions& o,
                   const std::atomic<bool>& stop) {
  const std::uint32_t self = cfg.sc_id;
  FlightCore core(cfg);
  const auto member_timeout =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(cfg.member_timeout_s));

  bus::ParticipantOptions po;
  po.domain_id = o.domain_id;
  po.participant_id = o.participant_id;
  po.identity = {bus::ParticipantKind::spacecraft, self};
  po.multi_host = o.multi_host;
  po.qos_file = o.qos_file;
  bus::Participant participant(po);
  std::atomic<std::uint32_t> foreign{0};

  std::atomic<bool> dropped{false};  // a frame flagged `dropped` came from the world (DESIGN §4)
  bus::StepBuffer<ffsim::SensorFrame> frames;
  bus::Reader<ffsim::SensorFrame> sensor_reader(
      participant, bus::topic::sensors,
      [&](const ffsim::SensorFrame& f, const bus::SampleOrigin& origin) {
        if (!bus::spoken_by(origin, bus::ParticipantKind::world, 0) || f.sc_id() != self) return;
        if (f.dropped()) {
          dropped = true;
          frames.wake();
        } else {
          frames.put(self, f.step(), f);
        }
      },
      bus::EndpointOptions::for_spacecraft(self));
  // Peers' NavState (DESIGN §4). Every peer's (PeerData::every_peer), read in their partitions sc/<peer>, so
  // our own sample never comes back to us (a self-match cost a delivery per step, measured in
  // bench/lockstep); or only the chief's (chief_only), read in sc/chief, where the chief in force writes: N −
  // 1 deliveries a step instead of N(N − 1). There our own samples, while we are the chief, do come back, and
  // are dropped.
  const PeerData peer_data = core.peer_data();
  const bool chief_only = peer_data == PeerData::chief_only;
  std::vector<std::uint32_t> peer_ids;
  for (const auto id : cfg.member_ids)
    if (id != self) peer_ids.push_back(id);
  bus::StepBuffer<ffsim::NavState> navs;
  std::optional<bus::Reader<ffsim::NavState>> nav_reader;
  if (!peer_ids.empty()) {
    nav_reader.emplace(
        participant, bus::topic::nav,
        [&](const ffsim::NavState& n, const bus::SampleOrigin& origin) {
          if (!bus::spoken_by(origin, bus::ParticipantKind::spacecraft, n.sc_id())) return void(++foreign);
          if (n.sc_id() == self) return;  // ours, back from sc/chief
          navs.put(n.sc_id(), n.step(), n);
        },
        bus::EndpointOptions{chief_only ? bus::chief_partition : bus::spacecraft_partitions(peer_ids),
                             std::nullopt});
  }
  std::mutex decisions_mutex;
  std::map<std::uint32_t, ffsim::ChiefAssignment> chiefs;      // by epoch
  std::map<std::uint32_t, ffsim::FormationGuidance> guidance;  // own, by version
  bus::Reader<ffsim::ChiefAssignment> chief_reader(
      participant, bus::topic::chief, [&](const ffsim::ChiefAssignment& a, const bus::SampleOrigin& origin) {
        if (!bus::spoken_by(origin, bus::ParticipantKind::ground, 0)) return;
        std::lock_guard lock(decisions_mutex);
        chiefs[a.epoch()] = a;
      });
  bus::Reader<ffsim::FormationGuidance> guidance_reader(
      participant, bus::topic::guidance,
      [&](const ffsim::FormationGuidance& g, const bus::SampleOrigin& origin) {
        if (!bus::spoken_by(origin, bus::ParticipantKind::ground, 0) || g.sc_id() != self) return;
        std::lock_guard lock(decisions_mutex);
        guidance[g.version()] = g;
      });
  // Ground commands (DESIGN §3): held by cmd_id until answered and effective; every one gets CommandAcks.
  std::mutex commands_mutex;
  std::map<std::uint32_t, ffsim::Command> commands;  // received, not yet completed or rejected
  bus::Reader<ffsim::Command> command_reader(
      participant, bus::topic::command,
      [&](const ffsim::Command& c, const bus::SampleOrigin& origin) {
        if (!bus::spoken_by(origin, bus::ParticipantKind::ground, 0) || c.sc_id() != self)
          return void(++foreign);
        std::lock_guard lock(commands_mutex);
        commands.try_emplace(c.cmd_id(), c);
      },
      bus::EndpointOptions::for_spacecraft(self));
  bus::Writer<ffsim::CommandAck> ack_writer(participant, bus::topic::ack,
                                            bus::EndpointOptions::for_spacecraft(self));
  std::set<std::uint32_t> accepted;  // cmd_ids answered ACK_ACCEPTED
  const auto send_ack = [&](const ffsim::Command& c, std::uint64_t step, std::uint8_t status,
                            const std::string& reason) {
    ffsim::CommandAck a;
    a.sc_id(self);
    a.cmd_id(c.cmd_id());
    a.step(step);
    a.status(status);
    a.reason(reason.substr(0, 128));
    ack_writer.write(a);
    spdlog::info("k={} command {} ({}) {}: {}", step, c.cmd_id(), c.text(),
                 status == ffsim::ACK_REJECTED   ? "rejected"
                 : status == ffsim::ACK_ACCEPTED ? "accepted"
                                                 : "completed",
                 reason);
  };
  // What we keep past the ground's watermark of our telemetry, replayed to a ground of a new session (DESIGN
  // §6, services/bus/playback.hpp). A ManeuverReport is not part of the watermark: kept a quarter longer.
  bus::PlaybackSource playback(participant, self);
  bus::PlaybackChannel<ffsim::Housekeeping> playback_hk(participant, bus::topic::playback_housekeeping,
                                                        cfg.recorder_max_steps);
  bus::PlaybackChannel<ffsim::NavState> playback_nav(participant, bus::topic::playback_nav,
                                                     cfg.recorder_max_steps);
  bus::PlaybackChannel<ffsim::ManeuverReport> playback_maneuver(
      participant, bus::topic::playback_maneuver, cfg.recorder_max_steps, cfg.recorder_max_steps / 4);
  bus::Writer<ffsim::NavState> nav_writer(participant, bus::topic::nav,
                                          bus::EndpointOptions::for_spacecraft(self));
  // chief_only: our NavState while we are the chief, in sc/chief (the ground reads sc/* and so both).
  std::optional<bus::Writer<ffsim::NavState>> chief_nav_writer;
  if (chief_only && !peer_ids.empty())
    chief_nav_writer.emplace(participant, bus::topic::nav,
                             bus::EndpointOptions{bus::chief_partition, std::nullopt});
  bus::Writer<ffsim::Housekeeping> hk_writer(participant, bus::topic::housekeeping);
  bus::Writer<ffsim::ManeuverReport> maneuver_writer(participant, bus::topic::maneuver);
  bus::Writer<ffsim::Actuation> actuation_writer(participant, bus::topic::actuation);
  bus::Writer<ffsim::Ready> ready_writer(participant, bus::topic::ready);

  // A Ready must not go out before every peer has matched (a lost step-0 sample): the nav reader needs every
  // peer's writer, the nav writer every peer's reader and the ground's. In chief_only, anyone may become the
  // chief: every spacecraft's sc/chief writer and reader match each other, ours included.
  const int peers = static_cast<int>(peer_ids.size());
  const int ground = o.expect_ground ? 1 : 0;
  const int self_match = chief_only && peers > 0 ? 1 : 0;
  std::vector<bus::MatchRequirement> req = {
      {"reader ffsim/sim/sensors", [&] { return sensor_reader.matched(); }, 1},
      {"writer ffsim/sim/actuation", [&] { return actuation_writer.matched(); }, 1},
      {"reader ffsim/formation/nav", [&] { return nav_reader ? nav_reader->matched() : 0; },
       peers + self_match},
      {"writer ffsim/formation/nav", [&] { return nav_writer.matched(); },
       chief_only ? ground : peers + ground},
      {"writer ffsim/formation/nav (sc/chief)",
       [&] { return chief_nav_writer ? chief_nav_writer->matched() : 0; },
       chief_nav_writer ? peers + self_match + ground : 0},
      {"writer ffsim/tm/housekeeping", [&] { return hk_writer.matched(); }, ground},
      {"reader ffsim/ground/chief", [&] { return chief_reader.matched(); }, ground},
      {"reader ffsim/ground/command", [&] { return command_reader.matched(); }, ground},
      {"writer ffsim/tm/ack", [&] { return ack_writer.matched(); }, ground},
  };
  ffsim::Ready ready;
  ready.kind(bus::to_wire(bus::ParticipantKind::spacecraft));
  ready.id(self);
  ready.pid(static_cast<std::uint32_t>(::getpid()));
  bus::announce_ready(ready_writer, ready, req, std::chrono::seconds(30));
  // Destroyed first on every way out, before the endpoints and the participant: tells main the exit code.
  struct LoopEnd {
    const SpacecraftNodeOptions& o;
    int code = 1;
    ~LoopEnd() {
      if (o.on_loop_end) o.on_loop_end(code);
    }
  } end{o};

  std::uint64_t k = 0;
  std::uint32_t previous_chief = 0;         // the chief in force at step k − 1
  std::optional<ffsim::NavState> last_nav;  // chief_only: our NavState(k − 1), republished if we become chief
  for (; k < cfg.steps && !stop; ++k) {
    const std::uint32_t self_id[] = {self};
    auto got_frame = frames.wait_for_all(self_id, k, Clock::now() + 3 * member_timeout,
                                         [&](std::uint32_t) { return dropped.load(); });
    if (got_frame.samples.empty()) {
      if (dropped) break;
      spdlog::error("no SensorFrame k={} within {} s: the world is gone", k, 3 * cfg.member_timeout_s);
      return end.code = 1;
    }
    const ffsim::SensorFrame& frame = got_frame.samples.front().second;
    // The chief epoch and guidance version in force must be held (DESIGN §4): wait for them, bounded.
    const auto until = Clock::now() + member_timeout;
    ffsim::ChiefAssignment chief;
    std::optional<ffsim::FormationGuidance> slot;
    for (;;) {
      {
        std::lock_guard lock(decisions_mutex);
        const bool have_chief = frame.chief_epoch() == 0 || chiefs.contains(frame.chief_epoch());
        const bool have_guidance =
            frame.guidance_version() == 0 || guidance.contains(frame.guidance_version());
        if (have_chief && have_guidance) {
          if (frame.chief_epoch() != 0) chief = chiefs.at(frame.chief_epoch());
          if (frame.guidance_version() != 0) slot = guidance.at(frame.guidance_version());
          break;
        }
      }
      if (Clock::now() > until) {
        spdlog::error("chief epoch {} / guidance version {} never arrived k={}", frame.chief_epoch(),
                      frame.guidance_version(), k);
        return end.code = 1;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    const std::uint32_t chief_id = frame.chief_epoch() != 0 ? chief.chief_id() : frame.chief_id();
    // chief_only: a new chief's NavState(k−1) went to the ground alone; the deputies re-reference from it
    // (FlightCore::change_chief), so it goes out again, unchanged, in sc/chief.
    if (chief_nav_writer && chief_id == self && previous_chief != self && last_nav)
      chief_nav_writer->write(*last_nav);
    // Peers' reports of step k−1, from peers in the live set only; none at k = 0.
    std::vector<PeerReport> reports;
    if (k > 0) {
      const auto wait_for = peers_to_wait_for(peer_data, self, frame.live_ids(), chief_id, previous_chief);
      const auto got = navs.wait_for_all(wait_for, k - 1, Clock::now() + member_timeout);
      if (!got.missing.empty())
        spdlog::warn("peer data of k={} missing from {} peers", k - 1, got.missing.size());
      for (const auto& [id, n] : got.samples) reports.push_back(peer_report(n));
      navs.drop_before(k - 1);
    }
    previous_chief = chief_id;
    StepInputs in;
    in.k = k;
    in.t_s = frame.t();
    in.own.gnss = from_wire(frame.gnss());
    for (const auto& r : frame.ranging()) {
      in.own.ranges.push_back({r.to_id(), r.valid(), r.valid(), r.range_m(), r.range_rate_mps()});
    }
    in.peers = reports;
    in.chief_id = chief_id;
    in.chief_epoch = frame.chief_epoch();
    if (slot) {
      in.guidance.version = slot->version();
      in.guidance.rho_m = slot->rho_m();
      in.guidance.alpha0_rad = slot->alpha0_rad();
      in.guidance.alpha_dot_radps = slot->alpha_dot_radps();
      in.guidance.ref_t_s = slot->ref_t();
      in.guidance.at_reference = slot->rho_m() == 0.0 && slot->along_track_m() == 0.0;
      in.guidance.along_track_m = slot->along_track_m();
    } else {
      in.guidance.at_reference = cfg.slot.at_reference;
      in.guidance.rho_m = cfg.slot.rho_m;
      in.guidance.alpha0_rad = cfg.slot.alpha0_rad;
      in.guidance.along_track_m = cfg.slot.along_track_m;
    }
    // Commands: answer the new ones, apply those effective now (the last one's mode wins), in cmd_id order.
    std::vector<ffsim::Command> effective;
    {
      std::vector<std::pair<ffsim::Command, std::string>> rejected;
      std::vector<ffsim::Command> fresh;
      {
        std::lock_guard lock(commands_mutex);
        for (auto it = commands.begin(); it != commands.end();) {
          const auto& c = it->second;
          const bool known = c.kind() == ffsim::CMD_MODE_SAFE || c.kind() == ffsim::CMD_MODE_KEEP ||
                             c.kind() == ffsim::CMD_MODE_STANDBY;
          if (!known) {
            rejected.emplace_back(c, fmt::format("unknown command kind {}", c.kind()));
            it = commands.erase(it);
            continue;
          }
          if (!accepted.contains(c.cmd_id())) fresh.push_back(c);
          if (c.effective_step() <= k) {
            effective.push_back(c);
            it = commands.erase(it);
          } else {
            ++it;
          }
        }
      }
      for (const auto& [c, why] : rejected) send_ack(c, k, ffsim::ACK_REJECTED, why);
      for (const auto& c : fresh) {
        accepted.insert(c.cmd_id());
        send_ack(c, k, ffsim::ACK_ACCEPTED, fmt::format("effective at step {}", c.effective_step()));
      }
    }
    for (const auto& c : effective) {
      in.commanded_mode = c.kind() == ffsim::CMD_MODE_SAFE   ? Mode::safe
                          : c.kind() == ffsim::CMD_MODE_KEEP ? Mode::formation_keeping
                                                             : Mode::standby;
    }
    in.safe_mode_commanded = dropped.load();
    auto out = core.step(in);
    if (!out) {
      spdlog::error("flight software failed k={}: {}", k, out.error().message);
      return end.code = 1;
    }
    for (const auto& c : effective) {
      std::string how = fmt::format("mode {} from step {}", to_string(core.mode()), k);
      if (c.effective_step() < k) how += fmt::format(" (late: effective step was {})", c.effective_step());
      send_ack(c, k, ffsim::ACK_COMPLETED, how);
    }
    const double t = frame.t();
    ffsim::NavState ns;
    ns.sc_id(self);
    ns.step(k);
    ns.t(t);
    ns.raw_gnss(frame.gnss());
    for (const auto& r : out->ranges) {
      ffsim::RangeLink l;
      l.to_id(r.partner_id);
      l.valid(r.range_valid);
      l.range_m(r.range_m);
      l.range_rate_mps(r.range_rate_mps);
      ns.links().push_back(l);
    }
    ns.abs_valid(out->nav.abs_valid);
    put3(ns.abs_pos_eci_m(), out->nav.abs.pos_eci_m);
    put3(ns.abs_vel_eci_mps(), out->nav.abs.vel_eci_mps);
    astro::pack_upper(out->nav.abs_cov, ns.abs_cov());
    ns.rel_valid(out->nav.rel_valid);
    ns.chief_id(in.chief_id);
    ns.chief_epoch(in.chief_epoch);
    put3(ns.rel_pos_lvlh_m(), out->nav.rel_lvlh.head<3>());
    put3(ns.rel_vel_lvlh_mps(), out->nav.rel_lvlh.tail<3>());
    astro::pack_upper(out->nav.rel_cov, ns.rel_cov());
    ns.range_bias_m(out->nav.range_bias_m);
    put3(ns.burn_dv_lvlh_mps(), out->burn ? out->burn->dv_lvlh_mps : astro::Vec3::Zero());
    (chief_nav_writer && chief_id == self ? *chief_nav_writer : nav_writer).write(ns);
    playback_nav.keep(ns, k);
    if (chief_nav_writer) last_nav = std::move(ns);
    const auto& h = out->health;
    ffsim::Housekeeping hk;
    hk.sc_id(self);
    hk.step(k);
    hk.t(t);
    hk.mode(static_cast<std::uint8_t>(h.mode));
    hk.role(h.chief ? ffsim::ROLE_CHIEF : ffsim::ROLE_DEPUTY);
    hk.fuel_kg(h.fuel_kg);
    hk.mass_kg(h.mass_kg);
    hk.dv_used_mps(h.dv_used_mps);
    hk.dv_used_l1_mps(h.dv_used_l1_mps);
    hk.nav_sigma_pos_m(h.nav_sigma_pos_m);
    hk.nav_sigma_vel_mps(h.nav_sigma_vel_mps);
    hk.nis(h.nis);
    hk.rejected_count(h.rejected);
    hk.foreign_rejected_count(foreign.load());
    hk.chief_id(in.chief_id);
    hk.chief_epoch(in.chief_epoch);
    hk.guidance_version(frame.guidance_version());
    hk_writer.write(hk);
    playback_hk.keep(hk, k);
    ffsim::Actuation act;
    act.sc_id(self);
    act.step(k);
    act.t(t);
    act.kind(ffsim::ACTUATION_NONE);
    act.safe_mode(h.mode == Mode::safe);
    if (out->burn) {
      ffsim::ManeuverReport m;
      m.sc_id(self);
      m.step(k);
      m.t(t);
      m.maneuver_id(out->burn->maneuver_id);
      put3(m.dv_lvlh_mps(), out->burn->dv_lvlh_mps);
      m.duration_s(0.0);
      m.fuel_used_kg(out->burn->fuel_used_kg);
      m.fuel_left_kg(out->burn->fuel_left_kg);
      maneuver_writer.write(m);
      playback_maneuver.keep(m, k);
      act.kind(ffsim::ACTUATION_IMPULSE);
      put3(act.dv_lvlh_mps(), out->burn->dv_lvlh_mps);
    }
    actuation_writer.write(act);  // last: it ends our step
    playback.service(playback_hk, playback_nav, playback_maneuver);
    frames.drop_before(k + 1);
    if (dropped) break;
  }
  if (dropped) {
    spdlog::warn("dropped by the world at k={}: safe mode, exiting 3", k);
    return end.code = 3;
  }
  // A replay still going on when the run ends is finished first (bounded).
  playback.finish(Clock::now() + member_timeout, playback_hk, playback_nav, playback_maneuver);
  // Our last samples must be delivered before the participant goes: the world's last Actuation, the peers'
  // last NavState, and the telemetry of a ground that may lag behind the lockstep.
  const auto ack_timeout = std::chrono::duration_cast<std::chrono::milliseconds>(member_timeout);
  const bool acked = actuation_writer.wait_for_acknowledgments(ack_timeout) &&
                     nav_writer.wait_for_acknowledgments(ack_timeout) &&
                     (!chief_nav_writer || chief_nav_writer->wait_for_acknowledgments(ack_timeout)) &&
                     hk_writer.wait_for_acknowledgments(ack_timeout) &&
                     maneuver_writer.wait_for_acknowledgments(ack_timeout) &&
                     ack_writer.wait_for_acknowledgments(ack_timeout) &&
                     playback_hk.wait_for_acknowledgments(ack_timeout) &&
                     playback_nav.wait_for_acknowledgments(ack_timeout) &&
                     playback_maneuver.wait_for_acknowledgments(ack_timeout);
  if (!acked) spdlog::warn("telemetry not acknowledged by every reader before exit");
  if (foreign > 0) spdlog::warn("foreign samples rejected count={}", foreign.load());
  return end.code = stop ? 1 : 0;
}

}  // namespace ffsim::fsw
