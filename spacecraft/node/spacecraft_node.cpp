#include "spacecraft/node/spacecraft_node.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>

#include <spdlog/spdlog.h>

#include "base/stall_watch.hpp"
#include "services/bus/endpoint.hpp"
#include "services/bus/playback.hpp"
#include "services/bus/ready.hpp"
#include "services/bus/step_buffer.hpp"
#include "spacecraft/core/flight_core.hpp"
#include "spacecraft/node/intake.hpp"
#include "spacecraft/wire/wire.hpp"

namespace ffsim::fsw {
namespace {
using Clock = std::chrono::steady_clock;
constexpr auto kSlice = std::chrono::milliseconds(5);  // the frame wait, between two services of the replay
constexpr auto kStalled = std::chrono::seconds(1);     // a slice this long: the process was stopped

Clock::duration seconds(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

template <class Endpoint>
bus::MatchRequirement matched_by(const Endpoint& e, int at_least, const char* note = "") {
  auto r = bus::all_matched(e).front();
  r.endpoint += note;
  r.at_least = at_least;
  return r;
}

// Every endpoint of one spacecraft (the topic table of spacecraft_node.hpp).
struct Endpoints {
  Endpoints(bus::Participant& p, const scenario::FlightSoftwareConfig& cfg, bool chief_only, Inbox& in)
      : self(cfg.sc_id),
        peer_ids(peers_of(cfg)),
        limits(IntakeLimits::of(cfg)),
        sensor_reader(
            p, bus::topic::sensors,
            [&in, this](const ffsim::SensorFrame& f, const bus::SampleOrigin& origin) {
              take_sensor_frame(f, origin, limits, in);
            },
            bus::EndpointOptions::for_spacecraft(self)),
        chief_reader(p, bus::topic::chief,
                     [&in, this](const ffsim::ChiefAssignment& a, const bus::SampleOrigin& origin) {
                       take_chief(a, origin, limits, in);
                     }),
        guidance_reader(p, bus::topic::guidance,
                        [&in, this](const ffsim::FormationGuidance& g, const bus::SampleOrigin& origin) {
                          take_guidance(g, origin, limits, in);
                        }),
        command_reader(
            p, bus::topic::command,
            [&in, this](const ffsim::Command& c, const bus::SampleOrigin& origin) {
              take_command(c, origin, limits, in);
            },
            bus::EndpointOptions::for_spacecraft(self)),
        ack(p, bus::topic::ack, bus::EndpointOptions::for_spacecraft(self)),
        playback(p, self),
        playback_hk(p, bus::topic::playback_housekeeping, cfg.recorder_max_steps),
        playback_nav(p, bus::topic::playback_nav, cfg.recorder_max_steps),
        playback_maneuver(p, bus::topic::playback_maneuver, cfg.recorder_max_steps,
                          cfg.recorder_max_steps / 4),
        nav(p, bus::topic::nav, bus::EndpointOptions::for_spacecraft(self)),
        hk(p, bus::topic::housekeeping),
        maneuver(p, bus::topic::maneuver),
        actuation(p, bus::topic::actuation),
        ready(p, bus::topic::ready),
        on_peer(p, [this](bus::PeerEvent event, const bus::PeerInfo& peer) {
          playback.on_peer(event, peer);
          if (!peer.identity || peer.identity->kind != bus::ParticipantKind::world) return;
          std::lock_guard lock(world_mutex);
          if (event != bus::PeerEvent::discovered)
            lost_world = peer.key;
          else if (lost_world == peer.key)
            world_back = true;
        }) {
    // Peers' NavState (DESIGN §4). Every peer's (PeerData::every_peer), read in their partitions sc/<peer>, so
    // our own sample never comes back to us (a self-match cost a delivery per step, measured in
    // bench/lockstep); or only the chief's (chief_only), read in sc/chief, where the chief in force writes:
    // N − 1 deliveries a step instead of N(N − 1). There our own samples, while we are the chief, do come
    // back, and are dropped.
    if (peer_ids.empty()) return;
    nav_reader.emplace(
        p, bus::topic::nav,
        [&in, this](const ffsim::NavState& n, const bus::SampleOrigin& origin) {
          take_nav(n, origin, limits, in);
        },
        bus::EndpointOptions{chief_only ? bus::chief_partition : bus::spacecraft_partitions(peer_ids),
                             std::nullopt});
    // chief_only: our NavState while we are the chief, in sc/chief (the ground reads sc/* and so both).
    if (chief_only)
      chief_nav.emplace(p, bus::topic::nav, bus::EndpointOptions{bus::chief_partition, std::nullopt});
  }

  static std::vector<std::uint32_t> peers_of(const scenario::FlightSoftwareConfig& cfg) {
    std::vector<std::uint32_t> ids;
    for (const auto id : cfg.member_ids)
      if (id != cfg.sc_id) ids.push_back(id);
    return ids;
  }

  // A Ready must not go out before every peer has matched (a lost step-0 sample): the nav reader needs every
  // peer's writer, the nav writer every peer's reader and the ground's. In chief_only, anyone may become the
  // chief: every spacecraft's sc/chief writer and reader match each other, ours included.
  std::vector<bus::MatchRequirement> ready_requirements(bool expect_ground) const {
    const int peers = static_cast<int>(peer_ids.size());
    const int ground = expect_ground ? 1 : 0;
    const int self_match = chief_nav ? 1 : 0;
    auto req = bus::all_matched(sensor_reader, actuation);
    if (nav_reader) req.push_back(matched_by(*nav_reader, peers + self_match));
    req.push_back(matched_by(nav, chief_nav ? ground : peers + ground));
    if (chief_nav) req.push_back(matched_by(*chief_nav, peers + self_match + ground, " (sc/chief)"));
    for (auto r : {matched_by(hk, ground), matched_by(chief_reader, ground),
                   matched_by(command_reader, ground), matched_by(ack, ground)})
      req.push_back(std::move(r));
    return req;
  }

  // Our last samples must be delivered before the participant goes: the world's last Actuation, the peers'
  // last NavState, and the telemetry of a ground that may lag behind the lockstep.
  bool acknowledged(std::chrono::milliseconds timeout) {
    return actuation.wait_for_acknowledgments(timeout) && nav.wait_for_acknowledgments(timeout) &&
           (!chief_nav || chief_nav->wait_for_acknowledgments(timeout)) &&
           hk.wait_for_acknowledgments(timeout) && maneuver.wait_for_acknowledgments(timeout) &&
           ack.wait_for_acknowledgments(timeout) && playback_hk.wait_for_acknowledgments(timeout) &&
           playback_nav.wait_for_acknowledgments(timeout) &&
           playback_maneuver.wait_for_acknowledgments(timeout);
  }

  std::uint32_t self;
  std::vector<std::uint32_t> peer_ids;
  const IntakeLimits limits;
  bus::Reader<ffsim::SensorFrame> sensor_reader;
  std::optional<bus::Reader<ffsim::NavState>> nav_reader;
  bus::Reader<ffsim::ChiefAssignment> chief_reader;
  bus::Reader<ffsim::FormationGuidance> guidance_reader;
  bus::Reader<ffsim::Command> command_reader;
  bus::Writer<ffsim::CommandAck> ack;
  // What we keep past the ground's watermark of our telemetry, replayed to a ground of a new session (DESIGN
  // §6, services/bus/playback.hpp). A ManeuverReport is not part of the watermark: kept a quarter longer.
  bus::PlaybackSource playback;
  bus::PlaybackChannel<ffsim::Housekeeping> playback_hk;
  bus::PlaybackChannel<ffsim::NavState> playback_nav;
  bus::PlaybackChannel<ffsim::ManeuverReport> playback_maneuver;
  bus::Writer<ffsim::NavState> nav;
  std::optional<bus::Writer<ffsim::NavState>> chief_nav;
  bus::Writer<ffsim::Housekeeping> hk;
  bus::Writer<ffsim::ManeuverReport> maneuver;
  bus::Writer<ffsim::Actuation> actuation;
  bus::Writer<ffsim::Ready> ready;
  // The world's participant lost and found again (it was stopped past the lease): our last Actuation, sent
  // while it was unmatched (a volatile writer sends it to no one), goes out again.
  std::mutex world_mutex;
  std::optional<bus::ParticipantKey> lost_world;
  std::atomic<bool> world_back{false};
  const bus::PeerCallbackScope on_peer;  // last: a ground back after a partition gets our replay
};
}  // namespace

int run_spacecraft(const scenario::FlightSoftwareConfig& cfg, const SpacecraftNodeOptions& o,
                   const std::atomic<bool>& stop) {
  const std::uint32_t self = cfg.sc_id;
  FlightCore core(cfg);
  const auto member_timeout = seconds(cfg.member_timeout_s);

  bus::ParticipantOptions po;
  po.domain_id = o.domain_id;
  po.participant_id = o.participant_id;
  po.identity = {bus::ParticipantKind::spacecraft, self};
  po.multi_host = o.multi_host;
  po.qos_file = o.qos_file;
  bus::Participant participant(po);
  Inbox inbox;
  Endpoints ep(participant, cfg, core.peer_data() == PeerData::chief_only, inbox);

  ffsim::Ready ready;
  ready.kind(bus::to_wire(bus::ParticipantKind::spacecraft));
  ready.id(self);
  ready.pid(static_cast<std::uint32_t>(::getpid()));
  bus::announce_ready(ep.ready, ready, ep.ready_requirements(o.expect_ground),
                      std::chrono::duration_cast<std::chrono::milliseconds>(seconds(cfg.ready_timeout_s)));
  // Destroyed first on every way out, before the endpoints and the participant: tells main the exit code.
  struct LoopEnd {
    const SpacecraftNodeOptions& o;
    int code = 1;
    ~LoopEnd() {
      if (o.on_loop_end) o.on_loop_end(code);
    }
  } end{o};

  const StallWatch stall;
  std::uint64_t k = 0;
  bool bound_fired = false;                  // a wall-clock bound of ours fired (a peer's data missing)
  std::optional<ffsim::Actuation> last_act;  // our last step's, sent again to a world that was cut off
  std::optional<ffsim::NavState> last_nav;  // chief_only: our NavState(k − 1), republished if we become chief
  for (; k < cfg.steps && !stop; ++k) {
    const std::uint32_t self_id[] = {self};
    // The world may hold step k for the archive (back-pressure, DESIGN §4): meanwhile our replay goes on.
    auto frame_deadline = Clock::now() + 3 * member_timeout;
    Clock::duration stood_still{0};  // the longest stop of this process during the wait
    auto got_frame = inbox.frames.wait_for_all(self_id, k, std::min(frame_deadline, Clock::now() + kSlice),
                                               [&](std::uint32_t) { return inbox.dropped.load(); });
    for (auto last = Clock::now();
         got_frame.samples.empty() && !inbox.dropped && !stop && Clock::now() < frame_deadline;) {
      // A slice far longer than it should be: we were stopped (SIGSTOP), not the world silent. The silence
      // was ours: the deadline is re-armed, so a world that dropped us meanwhile can say so (exit 3).
      if (const auto now = Clock::now(); now - last > kStalled) {
        frame_deadline = now + 3 * member_timeout;
        stood_still = std::max(stood_still, now - last);
      }
      last = Clock::now();
      if (last_act && ep.actuation.matched() > 0 && ep.world_back.exchange(false)) {
        spdlog::warn("the world is back: Actuation k={} again", last_act->step());
        ep.actuation.write(*last_act);
      }
      // The world asks again for a step we answered (our Actuation went to no one): the same answer.
      if (last_act && inbox.frame_again.exchange(Inbox::kNoStep) == last_act->step()) {
        spdlog::warn("the world asks again for k={}: our Actuation again", last_act->step());
        ep.actuation.write(*last_act);
      }
      ep.playback.service(ep.playback_hk, ep.playback_nav, ep.playback_maneuver);
      got_frame = inbox.frames.wait_for_all(self_id, k, std::min(frame_deadline, Clock::now() + kSlice),
                                            [&](std::uint32_t) { return inbox.dropped.load(); });
    }
    if (got_frame.samples.empty()) {
      if (inbox.dropped) break;
      if (stop) {
        spdlog::warn("stopped while waiting for SensorFrame k={}", k);
        return end.code = 1;
      }
      // Silent past the member timeout ourselves, we were dropped (DESIGN §4), and the world, which may have
      // ended meanwhile, had no way to tell us: the exit says the drop.
      if (const auto g = stall.ended_within(4 * member_timeout + std::chrono::seconds(1)))
        stood_still = std::max(stood_still, *g);
      if (stood_still > member_timeout) {
        spdlog::warn(
            "this process stood still {:.1f} s (past the member timeout) and no SensorFrame k={} came "
            "within {} s after: dropped by the world, safe mode, exiting 3",
            std::chrono::duration<double>(stood_still).count(), k, 3 * cfg.member_timeout_s);
        return end.code = 3;
      }
      spdlog::error("no SensorFrame k={} within {} s: the world is gone", k, 3 * cfg.member_timeout_s);
      return end.code = 1;
    }
    const ffsim::SensorFrame& frame = got_frame.samples.front().second;
    const auto decided = inbox.wait_for_decisions(frame, Clock::now() + member_timeout);
    if (!decided) {
      spdlog::error("chief epoch {} / guidance version {} never arrived k={}", frame.chief_epoch(),
                    frame.guidance_version(), k);
      return end.code = 1;
    }
    StepInputs in;
    in.chief = wire::from_wire(frame, decided->chief);
    const std::uint32_t chief_id = resolve_chief(in.chief);
    // chief_only: a new chief's NavState(k−1) went to the ground alone; the deputies re-reference from it
    // (nav/relative_estimator.cpp), so it goes out again, unchanged, in sc/chief.
    if (ep.chief_nav && chief_id == self && core.chief_id() != self && last_nav)
      ep.chief_nav->write(*last_nav);
    // Peers' reports of step k−1, from peers in the live set only; none at k = 0.
    std::vector<PeerReport> reports;
    if (k > 0) {
      const auto wait_for = core.peers_to_wait_for(frame.live_ids(), chief_id);
      const auto got = inbox.navs.wait_for_all(wait_for, k - 1, Clock::now() + member_timeout);
      if (!got.missing.empty()) {
        // A wall-clock bound fired: we go on with partial data, and the run is no longer deterministic (the
        // world learns it from our Actuation, DESIGN §4).
        std::string who;
        for (const auto id : got.missing) who += (who.empty() ? "" : ", ") + std::to_string(id);
        spdlog::warn(
            "peer data of k={} missing from sc {} after {} s: going on without it (not deterministic)", k - 1,
            who, cfg.member_timeout_s);
        bound_fired = true;
      }
      for (const auto& [id, n] : got.samples) reports.push_back(wire::from_wire(n));
      inbox.navs.drop_before(k - 1);
    }
    const std::vector<GroundCommand> commands = inbox.take_commands();
    in.k = k;
    in.t_s = frame.t();
    in.own = wire::from_wire(frame);
    in.peers = reports;
    if (decided->guidance) in.guidance = wire::from_wire(*decided->guidance);
    in.commands = commands;
    in.dropped = inbox.dropped.load();
    auto out = core.step(in);
    if (!out) {
      spdlog::error("flight software failed k={}: {}", k, out.error().message);
      return end.code = 1;
    }
    for (const auto& a : out->acks) {
      ep.ack.write(wire::to_wire(a, self));
      spdlog::info("k={} command {} ({}) {}: {}", k, a.cmd_id, a.text, to_string(a.status), a.reason);
    }
    if (out->control_error) spdlog::warn("control degraded k={}: {}", k, out->control_error->message);
    const wire::Stamp stamp{self, k, frame.t()};
    ffsim::NavState ns = wire::to_wire(*out, stamp);
    (ep.chief_nav && chief_id == self ? *ep.chief_nav : ep.nav).write(ns);
    ep.playback_nav.keep(ns, k);
    if (ep.chief_nav) last_nav = std::move(ns);
    const ffsim::Housekeeping hk = wire::housekeeping(*out, stamp, inbox.foreign.load());
    ep.hk.write(hk);
    ep.playback_hk.keep(hk, k);
    if (out->burn) {
      const ffsim::ManeuverReport m = wire::to_wire(*out->burn, stamp);
      ep.maneuver.write(m);
      ep.playback_maneuver.keep(m, k);
    }
    ffsim::Actuation act = wire::actuation(*out, stamp);
    act.bound_fired(bound_fired);
    ep.actuation.write(act);  // last: it ends our step
    last_act = act;
    ep.playback.service(ep.playback_hk, ep.playback_nav, ep.playback_maneuver);
    inbox.frames.drop_before(k + 1);
    if (inbox.dropped) break;
  }
  // Honest end (DESIGN §6), also for a member the world dropped (its steps before the drop are the run's):
  // a replay still going on is finished first (bounded), then we wait until the ground's watermark covers what
  // we keep; what it does not cover is not in the archive, and is said.
  ep.playback.finish(Clock::now() + member_timeout, ep.playback_hk, ep.playback_nav, ep.playback_maneuver);
  bool delivered = true;
  if (!ep.acknowledged(std::chrono::duration_cast<std::chrono::milliseconds>(member_timeout))) {
    spdlog::error("sc {}: final samples (up to step {}) not acknowledged by every reader within {} s", self,
                  k == 0 ? 0 : k - 1, cfg.member_timeout_s);
    delivered = false;
  }
  if (o.expect_ground) {
    ep.playback.settle(Clock::now() + bus::final_watermark_wait(member_timeout), ep.playback_hk,
                       ep.playback_nav, ep.playback_maneuver);
    for (const auto& [name, lost] : {std::pair{"housekeeping", ep.playback_hk.unarchived()},
                                     std::pair{"nav", ep.playback_nav.unarchived()},
                                     std::pair{"maneuver", ep.playback_maneuver.unarchived()}}) {
      if (lost.count == 0) continue;
      const auto c = ep.playback.committed();
      spdlog::error("not archived: {} {} samples of sc {} (steps {}..{}): the ground's watermark stops at {}",
                    lost.count, name, self, lost.first_step, lost.last_step,
                    c == bus::kNothingCommitted ? std::string("none") : std::to_string(c));
      delivered = false;
    }
  }
  if (inbox.foreign > 0) spdlog::warn("foreign samples rejected count={}", inbox.foreign.load());
  if (inbox.rejected > 0)
    spdlog::warn("ill-formed or out-of-range samples rejected count={}", inbox.rejected.load());
  if (inbox.dropped) {
    spdlog::warn("dropped by the world at k={}: safe mode, exiting 3", k);
    return end.code = 3;
  }
  return end.code = stop || !delivered ? 1 : 0;
}

}  // namespace ffsim::fsw
