#include "ground/node/ground_node.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <ctime>
#include <deque>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <variant>

#include <fastrtps/config.h>
#include <fmt/core.h>
#include <spdlog/spdlog.h>

#include "ground/archive/archive.hpp"
#include "ground/core/ground_core.hpp"
#include "ground/node/intake.hpp"
#include "ground/node/wire.hpp"
#include "services/bus/endpoint.hpp"
#include "services/bus/readmission.hpp"
#include "services/bus/ready.hpp"
#include "services/bus/recorder.hpp"

namespace ffsim::ground {
namespace {
using Clock = std::chrono::steady_clock;
constexpr auto kAckWait = std::chrono::milliseconds(2000);
constexpr auto kIdleCommit = std::chrono::milliseconds(250);

const bus::EndpointOptions archive_qos{"", bus::QosRow::archive_reader};
const bus::EndpointOptions nav_qos{"sc/*", bus::QosRow::archive_reader};  // every spacecraft's partition

// Every endpoint of the ground (the topic list of ground_node.hpp); callbacks only fill Receipts.
struct Endpoints {
  template <class T>
  using Reader = bus::Reader<T>;
  Endpoints(bus::Participant& p, const scenario::Scenario& s, Receipts& rx)
      : hk(p, bus::topic::housekeeping, on_telemetry<ffsim::Housekeeping>(rx, &Receipts::hk_seen),
           archive_qos),
        nav(p, bus::topic::nav, on_telemetry<ffsim::NavState>(rx, &Receipts::nav_seen), nav_qos),
        maneuver(p, bus::topic::maneuver, from_spacecraft<ffsim::ManeuverReport>(rx), archive_qos),
        truth(p, bus::topic::truth, from_world<ffsim::TruthFrame>(rx), archive_qos),
        status(p, bus::topic::step_status, on_status(rx), archive_qos),
        ack(p, bus::topic::ack, from_spacecraft<ffsim::CommandAck>(rx), nav_qos),
        // Playback (DESIGN §6): what the spacecraft and the world kept past our watermark, replayed to a
        // resumed ground; archived like the live samples (INSERT OR IGNORE: one row for both).
        // Replayed telemetry counts for the decision barrier too: a ground cut off and back (same session)
        // decides the steps it missed from it.
        playback_hk(p, bus::topic::playback_housekeeping,
                    on_telemetry<ffsim::Housekeeping>(rx, &Receipts::hk_seen), archive_qos),
        playback_nav(p, bus::topic::playback_nav, on_telemetry<ffsim::NavState>(rx, &Receipts::nav_seen),
                     archive_qos),
        playback_maneuver(p, bus::topic::playback_maneuver, from_spacecraft<ffsim::ManeuverReport>(rx),
                          archive_qos),
        playback_truth(p, bus::topic::playback_truth, from_world<ffsim::TruthFrame>(rx), archive_qos),
        playback_status(p, bus::topic::playback_step_status, from_world<ffsim::StepStatus>(rx), archive_qos),
        request(p, bus::topic::console_request, on_request(rx)),
        reply(p, bus::topic::console_reply),
        chief(p, bus::topic::chief),
        guidance(p, bus::topic::guidance),
        ground_step(p, bus::topic::ground_step),
        watermark(p, bus::topic::watermark),
        ready(p, bus::topic::ready),
        on_peer(p, [&rx](bus::PeerEvent event, const bus::PeerInfo& peer) {
          if (!peer.identity) return;
          const bool found = event == bus::PeerEvent::discovered;
          if (peer.identity->kind == bus::ParticipantKind::world) rx.world_lost = !found;
          if (found) rx.peer_returned = true;
          if (peer.identity->kind != bus::ParticipantKind::spacecraft) return;
          // A spacecraft cut off past the lease and back is present again (the world's live set says
          // whether it is still a member).
          std::lock_guard lock(rx.mutex);
          if (found)
            rx.lost.erase(peer.identity->id);
          else
            rx.lost.insert(peer.identity->id);
        }) {
    for (const auto& sc : s.spacecraft)
      command[sc.sc_id] = std::make_unique<bus::Writer<ffsim::Command>>(
          p, bus::topic::command, bus::EndpointOptions::for_spacecraft(sc.sc_id));
  }

  // Ready (DESIGN §4): n spacecraft (a resumed ground: the live ones) and the world on every endpoint.
  std::vector<bus::MatchRequirement> requirements(int n) const {
    auto req = bus::all_matched(hk, nav, playback_hk, playback_nav, ack, chief);
    for (auto& r : req) r.at_least = n;
    req.back().at_least = n + 1;  // chief: every spacecraft and the world
    for (auto& r : bus::all_matched(truth, status, playback_truth, ground_step)) req.push_back(std::move(r));
    if (command.empty()) return req;
    req.push_back({fmt::format("{} (one writer per spacecraft)", command.begin()->second->row().name),
                   [this] {
                     int m = 0;
                     for (const auto& [id, w] : command) m += std::min(w->matched(), 1);
                     return m;
                   },
                   n});
    return req;
  }

  Reader<ffsim::Housekeeping> hk;
  Reader<ffsim::NavState> nav;
  Reader<ffsim::ManeuverReport> maneuver;
  Reader<ffsim::TruthFrame> truth;
  Reader<ffsim::StepStatus> status;
  Reader<ffsim::CommandAck> ack;
  Reader<ffsim::Housekeeping> playback_hk;
  Reader<ffsim::NavState> playback_nav;
  Reader<ffsim::ManeuverReport> playback_maneuver;
  Reader<ffsim::TruthFrame> playback_truth;
  Reader<ffsim::StepStatus> playback_status;
  Reader<ffsim::OperatorRequest> request;
  bus::Writer<ffsim::OperatorReply> reply;
  bus::Writer<ffsim::ChiefAssignment> chief;
  bus::Writer<ffsim::FormationGuidance> guidance;
  bus::Writer<ffsim::GroundStep> ground_step;
  bus::Writer<ffsim::ArchiveWatermark> watermark;
  bus::Writer<ffsim::Ready> ready;
  std::map<std::uint32_t, std::unique_ptr<bus::Writer<ffsim::Command>>> command;  // by sc_id
  const bus::PeerCallbackScope on_peer;
};

// Writes and archives one step's decisions; with `wait`, waits until every reader acknowledged them (the
// world among them, before GroundStep lets it go on). False when an acknowledgment bound fired.
bool deliver(const Decisions& d, Endpoints& ep, Archive& archive, std::uint64_t k, bool wait) {
  for (const auto& note : d.log)
    spdlog::log(note.warning ? spdlog::level::warn : spdlog::level::info, "{}", note.text);
  for (const auto& c : d.chief) {
    const auto a = to_wire(c);
    ep.chief.write(a);
    archive.insert(a);
  }
  for (const auto& g : d.guidance) {
    const auto w = to_wire(g);
    ep.guidance.write(w);
    archive.insert(w);
  }
  std::set<std::uint32_t> commanded;
  for (const auto& c : d.commands) {
    const auto w = to_wire(c);
    ep.command.at(c.sc_id)->write(w);
    archive.insert_command(w, c.issued_step);
    commanded.insert(c.sc_id);
  }
  for (const auto& e : d.events) archive.insert(to_archive(e));
  for (const auto& a : d.answers) ep.reply.write(to_wire(a));
  if (!wait) return true;
  bool in_time = true;
  if (!d.chief.empty() && !ep.chief.wait_for_acknowledgments(kAckWait)) {
    spdlog::warn("k={} chief assignment not acknowledged by every reader within 2 s", k);
    in_time = false;
  }
  if (!d.guidance.empty() && !ep.guidance.wait_for_acknowledgments(kAckWait)) {
    spdlog::warn("k={} formation guidance not acknowledged by every reader within 2 s", k);
    in_time = false;
  }
  for (const auto id : commanded) {
    if (ep.command.at(id)->wait_for_acknowledgments(kAckWait)) continue;
    spdlog::warn("k={} command to sc {} not acknowledged within 2 s", k, id);
    in_time = false;
  }
  return in_time;
}

void answer_undecided(Endpoints& ep, std::span<const PendingRequest> requests, GroundCore::Undecided why) {
  for (const auto& a : GroundCore::answer_undecided(requests, why)) ep.reply.write(to_wire(a));
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

RunInfo first_run_info(const scenario::Scenario& s, const GroundNodeOptions& o) {
  RunInfo info;
  info.scenario = o.scenario_text;
  for (const auto& line : s.overrides) info.overrides += line + "\n";
  info.seed = s.seed;
  info.git_hash = o.git_hash;
  info.dds_versions = fmt::format("fastrtps {}", FASTRTPS_VERSION_STR);
  info.domain = o.domain_id;
  info.ground_session = 1;
  info.wall_start = utc_now();
  return info;
}

// What a resumed ground takes from its archive (DESIGN §6).
GroundStart resume_state(const Archive& archive, const scenario::Scenario& s) {
  GroundStart start;
  if (const auto c = archive.last_chief_assignment(1)) start.chief = from_wire(*c);
  for (const auto& sc : s.spacecraft) {
    const auto w = archive.last_guidance(sc.sc_id);
    if (!w) continue;
    const auto g = from_wire(*w);
    if (!g)
      throw InputError(fmt::format("--resume: {}: guidance of sc {} has geometry {}, no GEOMETRY_*",
                                   archive.path(), sc.sc_id, w->geometry()));
    start.guidance[sc.sc_id] = *g;
  }
  start.last_cmd_id = archive.max_cmd_id().value_or(0);
  return start;
}

std::uint32_t resumed_session(const std::map<std::string, std::string>& run_info, const std::string& path) {
  const auto it = run_info.find("ground_session");
  if (it == run_info.end())
    throw RuntimeError(fmt::format("--resume: {} holds no run to resume (no run_info)", path));
  const auto session = parse_ground_session(it->second);
  if (!session) throw InputError(fmt::format("--resume: {}: {}", path, session.error().message));
  return *session + 1;
}
}  // namespace

GroundRunSummary run_ground(const scenario::Scenario& s, const GroundNodeOptions& o,
                            const std::atomic<bool>& stop) {
  Archive archive(o.archive_path);
  // A resumed ground (DESIGN §6: `ffsim run` restarts a crashed one with --resume) continues the archive it
  // finds, as the next session; a first one writes run_info.
  std::uint32_t session = 1;
  if (o.resume) {
    session = resumed_session(archive.run_info(), o.archive_path);
    archive.set_run_info("ground_session", std::to_string(session));
    archive.commit();
    spdlog::warn("ground resumed: session {} on {}", session, o.archive_path);
  } else {
    archive.write_run_info(first_run_info(s, o));
  }
  auto created = GroundCore::create(s, o.resume ? resume_state(archive, s) : GroundStart{});
  if (!created) throw RuntimeError(created.error().message);
  GroundCore& core = *created;

  bus::ParticipantOptions po;
  po.domain_id = o.domain_id;
  po.participant_id = o.participant_id;
  po.identity = {bus::ParticipantKind::ground, 0};
  po.multi_host = o.multi_host;
  po.qos_file = o.qos_file;
  bus::Participant participant(po);
  Receipts rx;
  rx.limits = IntakeLimits::of(s);
  for (const auto& sc : s.spacecraft) rx.live.push_back(sc.sc_id);
  Endpoints ep(participant, s, rx);

  // Step 0 decisions (the scenario's chief, epoch 1, and every slot, version 1), or for a resumed ground the
  // ones in force from the archive, published again (transient-local state: the same samples).
  deliver(core.initial(), ep, archive, 0, false);
  archive.commit();

  const auto ready_timeout = std::chrono::milliseconds(static_cast<int>(s.lockstep.ready_timeout_s * 1000));
  // A resumed ground joins a formation in flight: the live set of the world's StepStatus is what must match.
  std::uint64_t resume_step = 0;  // the step of the first StepStatus a resumed ground saw
  int n = static_cast<int>(s.spacecraft.size());
  if (o.resume) {
    const auto until = Clock::now() + ready_timeout;
    while (!stop && Clock::now() < until &&
           ep.status.wait_for_matched(1, std::chrono::milliseconds(100)) < 1) {
    }
    if (ep.status.matched() < 1 || !rx.first_status.wait(ready_timeout, resume_step, stop)) {
      if (stop) throw RuntimeError("--resume: stopped while waiting for the world's first StepStatus");
      throw bus::Timeout("--resume: no StepStatus from the world (is the run still going?)");
    }
    n = static_cast<int>(rx.live_ids().size());
    spdlog::info("resuming at step {} with {} live spacecraft", resume_step, n);
  }
  ffsim::Ready ready;
  ready.kind(bus::to_wire(bus::ParticipantKind::ground));
  ready.id(0);
  ready.pid(static_cast<std::uint32_t>(::getpid()));
  ready.ground_session(session);
  bus::announce_ready(ep.ready, ready, ep.requirements(n), ready_timeout);

  GroundRunSummary summary;
  Ledger ledger(s, archive, summary, rx.live_ids());
  bool ground_in_time = true;  // no wall-clock bound of the ground fired
  if (o.resume) {
    summary.last_step = resume_step;
    archive.insert(ArchiveEvent{resume_step, static_cast<double>(resume_step) * s.dt_s, "ground",
                                "ground_resumed", fmt::format("session={}", session)});
  }
  const auto member_timeout =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s.lockstep.member_timeout_s));
  const std::uint64_t period = s.ground.decision_period_steps;
  // A resumed ground decides from the first decision step whose telemetry it is sure to get whole (its
  // readers matched at Ready; the world takes it back into the barrier a decision period after that Ready).
  std::uint64_t next_decision = 0;
  if (o.resume && period > 0) next_decision = bus::ground_readmission_step(resume_step, period);
  if (period > 0) rx.decision_due = next_decision;
  std::uint64_t last_commit_step = 0;
  auto last_commit_at = Clock::now();
  const auto publish_watermarks = [&](const std::vector<Watermark>& moved) {
    for (const auto& w : moved) {
      ffsim::ArchiveWatermark m;
      m.sc_id(w.source);
      m.committed_step(w.committed_step);
      m.ground_session(session);
      ep.watermark.write(m);
    }
  };
  // A resumed ground announces its session with every source's watermark, as restored from the archive
  // (kNothingCommitted for a source with none): each source replays what it kept (DESIGN §6).
  if (o.resume) {
    std::vector<Watermark> restored;
    for (const auto& sc : s.spacecraft)
      restored.push_back({sc.sc_id, archive.committed_step(sc.sc_id).value_or(bus::kNothingCommitted)});
    restored.push_back({ffsim::WORLD_SOURCE_ID,
                        archive.committed_step(ffsim::WORLD_SOURCE_ID).value_or(bus::kNothingCommitted)});
    publish_watermarks(restored);
  }
  const auto drain = [&](std::chrono::milliseconds wait) {
    for (const auto& sample : rx.inbox.take(wait)) ledger.take(sample);
  };
  const auto since_status = [&] {
    return Clock::now() - Clock::time_point(Clock::duration(rx.last_status_at.load()));
  };
  rx.last_status_at = Clock::now().time_since_epoch().count();
  bool world_gone = false;
  while (!stop && !summary.final_step_seen) {
    drain(std::chrono::milliseconds(20));
    // The world left before its final step (killed, or the run ended before a late resumed ground heard
    // it): its participant went and no StepStatus came for 3 × the member timeout (as a spacecraft waits for
    // its SensorFrame: a world stopped a while comes back). The ground ends (exit 1).
    if (rx.world_lost && since_status() > 3 * member_timeout) {
      drain(std::chrono::milliseconds(0));
      spdlog::error(
          "the world is gone: no StepStatus for {} s since step {} and its participant left; "
          "the run ended without its final step",
          3 * s.lockstep.member_timeout_s, summary.last_step);
      world_gone = true;
      break;
    }
    // A source cut off past the lease and back (a partition, a stop) hears every watermark again: a source
    // replays what it keeps past it (services/bus/playback.hpp).
    if (rx.peer_returned.exchange(false)) publish_watermarks(archive.watermarks());
    if (period > 0 && rx.step_complete(next_decision)) {
      drain(std::chrono::milliseconds(0));  // the step's telemetry into the snapshot
      const auto requests = rx.take_requests();
      const Decisions d = core.decide(ledger.snapshot(next_decision, rx), requests);
      ground_in_time = deliver(d, ep, archive, next_decision, true) && ground_in_time;
      ffsim::GroundStep gs;
      gs.step(next_decision);
      gs.ground_session(session);
      gs.bound_fired(!ground_in_time);
      ep.ground_step.write(gs);
      spdlog::debug("ground step k={}", next_decision);
      next_decision += period;
      rx.decision_due = next_decision;
      rx.forget_before(next_decision - period);
    }
    if (period == 0)  // no decision steps: nothing can be carried out
      answer_undecided(ep, rx.take_requests(), GroundCore::Undecided::no_decision_steps);
    // Every commit_period_steps of the world's steps; and, with rows pending, every 0.25 s of wall time: a
    // world holding its next step for our watermark (back-pressure, DESIGN §4) sends no StepStatus while a
    // replay comes in. Commit times do not change what the tables hold.
    const bool idle_rows = archive.pending_rows() > 0 && Clock::now() - last_commit_at > kIdleCommit;
    if (summary.last_step >= last_commit_step + s.recorder.commit_period_steps || idle_rows) {
      publish_watermarks(archive.commit());
      last_commit_step = summary.last_step;
      last_commit_at = Clock::now();
    }
  }
  // The final StepStatus can overtake telemetry still queued behind a lagging writer: drain until the tail of
  // every live spacecraft is in, bounded by the member timeout.
  const auto tail_deadline = Clock::now() + member_timeout;
  while (summary.final_step_seen && !ledger.tail_complete() && Clock::now() < tail_deadline) {
    drain(std::chrono::milliseconds(50));
  }
  if (summary.final_step_seen && !ledger.tail_complete()) {
    summary.tail_missing = ledger.tail_missing();
    spdlog::error("archive tail incomplete at the end of the run after {} s: missing {}",
                  s.lockstep.member_timeout_s, summary.tail_missing);
    ground_in_time = false;
  }
  if (!summary.final_step_seen) {
    spdlog::error(
        "archive incomplete: the run's final step never reached the ground ({}; last StepStatus "
        "step {}): the steps after it are not in the archive",
        world_gone ? "the world is gone" : "stopped", summary.last_step);
    ground_in_time = false;
  }
  answer_undecided(ep, rx.take_requests(), GroundCore::Undecided::run_ended);
  (void)ep.reply.wait_for_acknowledgments(std::chrono::milliseconds(500));
  drain(std::chrono::milliseconds(0));
  publish_watermarks(archive.commit());
  // The sources wait for this final watermark before they judge what is archived (honest ends, DESIGN §6): it
  // is delivered, repairs included, before our participant goes (on an impaired link a first send can be lost
  // or late, and the repair needs the writer alive: fault suite, delay and jitter cases).
  if (!ep.watermark.wait_for_acknowledgments(
          std::chrono::duration_cast<std::chrono::milliseconds>(member_timeout)))
    spdlog::warn("final watermark not acknowledged by every source within {} s", s.lockstep.member_timeout_s);
  // run_info.deterministic (written 1 at the start): 0 once the world said a wall-clock bound fired, or one
  // of the ground's own did (an acknowledgment wait, the tail drain).
  if (!ledger.world_deterministic() || !ground_in_time) {
    spdlog::warn("run not deterministic: world {} ground bounds {}", ledger.world_deterministic(),
                 ground_in_time ? "none fired" : "fired");
    archive.set_run_info("deterministic", "0");
  }
  archive.set_run_info("wall_end", utc_now());
  archive.close();  // throws when the last commit fails (the node exits 1)
  if (rx.foreign > 0) spdlog::warn("foreign samples rejected count={}", rx.foreign.load());
  if (rx.rejected > 0)
    spdlog::warn("ill-formed or out-of-range samples rejected count={}", rx.rejected.load());
  // The archive is committed: only the DDS teardown is left, which main bounds (base/teardown_deadline.hpp).
  if (o.on_loop_end) o.on_loop_end(summary.complete() ? 0 : 1);
  return summary;
}

}  // namespace ffsim::ground
