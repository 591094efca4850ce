#include "services/world/node/world_node.hpp"

#include <signal.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <mutex>
#include <thread>

#include <fmt/core.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include "base/stall_watch.hpp"
#include "services/bus/backpressure.hpp"
#include "services/bus/endpoint.hpp"
#include "services/bus/error.hpp"
#include "services/bus/playback.hpp"
#include "services/bus/readmission.hpp"
#include "services/bus/ready.hpp"
#include "services/bus/step_buffer.hpp"
#include "services/world/core/world_core.hpp"
#include "services/world/node/intake.hpp"
#include "services/world/node/wire.hpp"

namespace ffsim::world {
namespace {
using Clock = std::chrono::steady_clock;

// Members whose participant disappeared (DESIGN §4: dropped at once, not after the timeout). A spacecraft
// lost is lost for good; the ground is lost while no ground participant is present (a restarted ground is a
// new participant: DESIGN §6).
class LostMembers {
 public:
  // A spacecraft lost within kSuspect of a stall of ours is only suspect: lost if it is not found again
  // within kSuspect.
  static constexpr auto kSuspect = std::chrono::seconds(5);
  explicit LostMembers(const StallWatch& stall) : stall_(stall) {}
  void lose(const bus::PeerIdentity& who, const bus::ParticipantKey& key) {
    std::lock_guard lock(mutex_);
    if (who.kind == bus::ParticipantKind::spacecraft) {
      if (stall_.stalled_now() || stall_.ended_within(kSuspect)) {
        suspect_.emplace(who.id, Clock::now());
        spdlog::warn(
            "sc {} participant lost right after this process stood still: lost unless it is back "
            "within {} s",
            who.id, std::chrono::duration<double>(kSuspect).count());
      } else {
        spacecraft_.insert(who.id);
      }
    }
    if (who.kind == bus::ParticipantKind::ground) {
      lost_ground_ = key;
      grounds_present_ = std::max(0, grounds_present_ - 1);
      ground_ = grounds_present_ == 0;
    }
  }
  void found(const bus::PeerIdentity& who, const bus::ParticipantKey& key) {
    std::lock_guard lock(mutex_);
    if (who.kind == bus::ParticipantKind::spacecraft) suspect_.erase(who.id);
    if (who.kind != bus::ParticipantKind::ground) return;
    // The same participant lost and back (a partition, a stop past the lease); a restarted ground is another.
    if (ground_ && lost_ground_ == key) ++ground_returns_;
    ++grounds_present_;
    ground_ = false;
  }
  // How often a ground participant came back after the ground was lost.
  int ground_returns() const {
    std::lock_guard lock(mutex_);
    return ground_returns_;
  }
  bool spacecraft(std::uint32_t id) const {
    std::lock_guard lock(mutex_);
    if (const auto it = suspect_.find(id); it != suspect_.end() && Clock::now() - it->second > kSuspect)
      return true;
    return spacecraft_.contains(id);
  }
  bool ground() const {
    std::lock_guard lock(mutex_);
    return ground_;
  }

 private:
  const StallWatch& stall_;
  mutable std::mutex mutex_;
  std::set<std::uint32_t> spacecraft_;
  std::map<std::uint32_t, Clock::time_point> suspect_;  // lost right after a stall of ours: since when
  bool ground_ = false;
  int grounds_present_ = 0;
  int ground_returns_ = 0;
  std::optional<bus::ParticipantKey> lost_ground_;
};

bus::ParticipantOptions participant_options(const WorldNodeOptions& o) {
  bus::ParticipantOptions po;
  po.domain_id = o.domain_id;
  po.participant_id = 0;
  po.identity = {bus::ParticipantKind::world, 0};
  po.multi_host = o.multi_host;
  po.qos_file = o.qos_file;
  return po;
}

// The world's endpoints and what their callbacks collect. Members are built in this order and torn down in
// reverse: a callback only touches members declared before its endpoint.
struct Endpoints {
  Endpoints(const scenario::Scenario& s, const WorldNodeOptions& o, const std::vector<std::uint32_t>& ids)
      : limits(IntakeLimits::of(s)),
        participant(participant_options(o)),
        sensors(sensor_writers(participant, ids)),
        truth(participant, bus::topic::truth),
        status(participant, bus::topic::step_status),
        playback(participant, ffsim::WORLD_SOURCE_ID),
        playback_truth(participant, bus::topic::playback_truth, s.recorder.max_steps),
        playback_status(participant, bus::topic::playback_step_status, s.recorder.max_steps),
        watermark_reader(participant, bus::topic::watermark,
                         [this](const ffsim::ArchiveWatermark& w, const bus::SampleOrigin& origin) {
                           if (bus::spoken_by(origin, bus::ParticipantKind::ground, 0))
                             watermarks.put(w.sc_id(), w.committed_step());
                         }),
        actuation_reader(participant, bus::topic::actuation,
                         [this](const ffsim::Actuation& a, const bus::SampleOrigin& origin) {
                           take_actuation(a, origin, limits, actuations, counts);
                         }),
        ground_step_reader(participant, bus::topic::ground_step,
                           [this](const ffsim::GroundStep& g, const bus::SampleOrigin& origin) {
                             take_ground_step(g, origin, limits, ground_steps, counts);
                           }),
        chief_reader(participant, bus::topic::chief,
                     [this](const ffsim::ChiefAssignment& a, const bus::SampleOrigin& origin) {
                       take_chief(a, origin, limits, decisions, counts);
                     }),
        guidance_reader(participant, bus::topic::guidance,
                        [this](const ffsim::FormationGuidance& g, const bus::SampleOrigin& origin) {
                          take_guidance(g, origin, limits, decisions, counts);
                        }),
        ready(participant),
        on_peer(participant, [this](bus::PeerEvent event, const bus::PeerInfo& info) {
          if (!info.identity) return;
          playback.on_peer(event, info);
          if (event == bus::PeerEvent::discovered) return lost.found(*info.identity, info.key);
          lost.lose(*info.identity, info.key);
          actuations.wake();
          ground_steps.wake();
        }) {}

  static std::map<std::uint32_t, std::unique_ptr<bus::Writer<ffsim::SensorFrame>>> sensor_writers(
      bus::Participant& participant, const std::vector<std::uint32_t>& ids) {
    std::map<std::uint32_t, std::unique_ptr<bus::Writer<ffsim::SensorFrame>>> out;
    for (auto id : ids) {
      out[id] = std::make_unique<bus::Writer<ffsim::SensorFrame>>(participant, bus::topic::sensors,
                                                                  bus::EndpointOptions::for_spacecraft(id));
    }
    return out;
  }

  const IntakeLimits limits;
  bus::Participant participant;
  std::map<std::uint32_t, std::unique_ptr<bus::Writer<ffsim::SensorFrame>>> sensors;
  bus::Writer<ffsim::TruthFrame> truth;
  bus::Writer<ffsim::StepStatus> status;
  // What we keep past the ground's watermark of our own samples, replayed to a ground of a new session
  // (DESIGN §6, services/bus/playback.hpp).
  bus::PlaybackSource playback;
  bus::PlaybackChannel<ffsim::TruthFrame> playback_truth;
  bus::PlaybackChannel<ffsim::StepStatus> playback_status;
  IntakeCounts counts;
  bus::StepBuffer<ffsim::Actuation> actuations;
  bus::StepBuffer<ffsim::GroundStep> ground_steps;
  Decisions decisions;
  StallWatch stall;
  LostMembers lost{stall};
  // Every source's watermark, for the back-pressure (services/bus/backpressure.hpp).
  bus::WatermarkBoard watermarks;
  bus::Reader<ffsim::ArchiveWatermark> watermark_reader;
  bus::Reader<ffsim::Actuation> actuation_reader;
  bus::Reader<ffsim::GroundStep> ground_step_reader;
  bus::Reader<ffsim::ChiefAssignment> chief_reader;
  bus::Reader<ffsim::FormationGuidance> guidance_reader;
  bus::ReadyTracker ready;
  bus::PeerCallbackScope on_peer;
};

// Ready handshake (DESIGN §4): every member, then our own endpoints matched to them; with a ground, its
// initial ChiefAssignment and every spacecraft's initial slot (a SensorFrame must stamp the same guidance
// version in every run).
void wait_for_members(Endpoints& e, const scenario::Scenario& s, const WorldNodeOptions& o,
                      const std::vector<std::uint32_t>& ids) {
  std::vector<bus::MemberKey> expected;
  for (auto id : ids) expected.push_back({bus::ParticipantKind::spacecraft, id});
  if (o.expect_ground) expected.push_back({bus::ParticipantKind::ground, 0});
  const auto timeout = std::chrono::milliseconds(static_cast<int>(s.lockstep.ready_timeout_s * 1000));
  const auto missing = e.ready.wait_for(expected, timeout);
  if (!missing.empty()) {
    std::vector<std::string> names;
    for (const auto& m : missing) names.push_back(bus::describe_member(m));
    throw bus::Timeout(
        fmt::format("no Ready after {} s from: {}", s.lockstep.ready_timeout_s, fmt::join(names, ", ")));
  }
  std::vector<bus::MatchRequirement> required;
  for (const auto& [id, w] : e.sensors) required.push_back(bus::all_matched(*w).front());
  required.push_back(bus::all_matched(e.actuation_reader).front());
  required.back().at_least = static_cast<int>(ids.size());  // one writer per spacecraft
  if (o.expect_ground) {
    for (auto& r : bus::all_matched(e.status, e.truth)) required.push_back(std::move(r));
  }
  bus::wait_matched(required, timeout);
  if (!o.expect_ground) return;
  const auto until = Clock::now() + timeout;
  while (!e.decisions.has_chief() && Clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  if (!e.decisions.has_chief()) throw bus::Timeout("no initial ChiefAssignment from the ground");
  for (auto id : ids) {
    while (e.decisions.guidance_version_at(id, 0) == 0 && Clock::now() < until)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    if (e.decisions.guidance_version_at(id, 0) == 0)
      throw bus::Timeout(fmt::format("no initial FormationGuidance for spacecraft {} from the ground", id));
  }
}

// Which members are in the barrier, and what StepStatus says about the ones that left.
struct Membership {
  std::vector<std::uint32_t> live;
  std::vector<ffsim::DroppedMember> dropped;
  bool ground_present = false;
  std::uint32_t barrier_session = 1;        // the ground session the barrier waits for
  std::optional<std::uint64_t> readmit_at;  // a returned ground joins the barrier at this step
  int ground_returns_seen = 0;              // LostMembers::ground_returns() taken into account

  void drop(std::uint32_t id, std::uint64_t k, std::uint8_t reason, WorldRunSummary& summary) {
    ffsim::DroppedMember d;
    d.kind(bus::to_wire(bus::ParticipantKind::spacecraft));
    d.id(id);
    d.step(k);
    d.reason(reason);
    dropped.push_back(d);
    summary.dropped.insert(id);
    live.erase(std::remove(live.begin(), live.end(), id), live.end());
    spdlog::warn("member dropped k={} sc={} reason={}", k, id,
                 reason == ffsim::DROP_TIMEOUT ? "timeout" : "participant_lost");
  }
};

// The scenario's events of step k: the core applies those acting on the plant; kills are ours (SIGKILL to
// the pid the spacecraft announced in its Ready).
void apply_events(WorldCore& core, Endpoints& e, const scenario::Scenario& s, std::uint64_t k) {
  for (const auto& ev : core.apply_events(k)) {
    spdlog::info("event k={} kind={} sc={} value={}", k, scenario::to_string(ev.kind), ev.sc_id, ev.value);
  }
  for (const auto& ev : s.events) {
    if (ev.step != k || ev.kind != scenario::EventKind::kill_spacecraft) continue;
    if (auto r = e.ready.ready_of({bus::ParticipantKind::spacecraft, ev.sc_id}); r && r->pid() > 0) {
      spdlog::info("event k={} kind=kill_spacecraft sc={} pid={}", k, ev.sc_id, r->pid());
      ::kill(static_cast<pid_t>(r->pid()), SIGKILL);
    }
  }
}

// A ground that came back (a new session's Ready, DESIGN §6) rejoins the barrier at the second decision step
// from now: it decides from (its first StepStatus / period + 2) · period, and that StepStatus is not later
// than this step. On a decision step, waits for the ground (bounded; without it the ground is absent).
void ground_barrier(Endpoints& e, Membership& m, const WorldNodeOptions& o, std::uint64_t period,
                    std::uint64_t k, Clock::duration member_timeout, WorldRunSummary& summary) {
  if (!m.ground_present && o.expect_ground && period > 0 && !m.readmit_at && !e.lost.ground()) {
    // A new session's Ready, or the same session's participant back after it was lost (the ground
    // decides the steps it missed from the replay and catches up: ground_node.cpp).
    const auto r = e.ready.ready_of({bus::ParticipantKind::ground, 0});
    const int returns = e.lost.ground_returns();
    const bool new_session = r && r->ground_session() > m.barrier_session;
    if (new_session || returns > m.ground_returns_seen) {
      m.readmit_at = bus::ground_readmission_step(k, period);
      if (new_session) m.barrier_session = r->ground_session();
      m.ground_returns_seen = returns;
      spdlog::warn("ground session {} is back k={}: in the barrier from step {}", m.barrier_session, k,
                   *m.readmit_at);
    }
  }
  if (m.readmit_at && k >= *m.readmit_at) {
    m.ground_present = true;
    m.readmit_at.reset();
  }
  if (!(period > 0 && k % period == 0 && m.ground_present)) return;
  const auto g = e.ground_steps.wait_for_all(std::vector<std::uint32_t>{0}, k, Clock::now() + member_timeout,
                                             [&](std::uint32_t) { return e.lost.ground(); });
  if (!g.samples.empty() && g.samples.front().second.bound_fired()) summary.deterministic = false;
  if (!g.missing.empty()) {
    m.ground_present = false;
    if (!e.lost.ground()) summary.deterministic = false;
    spdlog::warn("ground_absent k={}", k);
  }
}

// Back-pressure (DESIGN §4, §6): before step k, while a source (we, or a live spacecraft) has
// recorder.max_steps steps past the ground's watermark, step k waits, replaying and trimming what we keep, and
// repeating the last StepStatus every 0.5 s (a restarted ground joins the run at the StepStatus it hears). It
// ends when the watermark catches up (every backlog at most half the bound) or the ground is gone for good
// (no restart: ground.restart never), and fails the run after 2 × lockstep.member_timeout_s without the
// watermark moving.
void hold_for_archive(Endpoints& e, const scenario::Scenario& s, const WorldNodeOptions& o,
                      const Membership& m, std::uint64_t k,
                      const std::optional<ffsim::StepStatus>& last_status, Clock::duration member_timeout) {
  if (!o.expect_ground || k == 0) return;
  std::vector<std::uint32_t> sources{ffsim::WORLD_SOURCE_ID};
  sources.insert(sources.end(), m.live.begin(), m.live.end());
  auto full = e.watermarks.first_full(sources, k, s.recorder.max_steps);
  if (!full) return;
  const auto describe = [](std::uint32_t source) {
    return source == ffsim::WORLD_SOURCE_ID ? std::string("world") : fmt::format("sc {}", source);
  };
  spdlog::warn(
      "archive back-pressure k={}: {} has {} steps past the ground's watermark (recorder.max_steps {}): "
      "holding step {}",
      k, describe(full->source), full->backlog_steps, s.recorder.max_steps, k);
  const auto bound = 2 * member_timeout;
  const auto started = Clock::now();
  auto progress_at = started, announced_at = started;
  std::uint64_t watermark = full->committed_step;
  while (full) {
    e.playback.service(e.playback_truth, e.playback_status);
    if (e.lost.ground() && s.ground.restart == scenario::RestartPolicy::never) {
      spdlog::error(
          "archive back-pressure k={}: the ground is gone for good (ground.restart never): going on, "
          "{} keeps {} unarchived steps",
          k, describe(full->source), full->backlog_steps);
      return;
    }
    const auto now = Clock::now();
    if (now - progress_at > bound) {
      throw RuntimeError(fmt::format(
          "archive back-pressure: {} at step {} has {} steps (from step {}) past the ground's watermark, the "
          "bound recorder.max_steps is {}, and the watermark has not moved for {:.0f} s (2 × "
          "lockstep.member_timeout_s): the run fails rather than drop them",
          describe(full->source), k, full->backlog_steps,
          full->committed_step == bus::kNothingCommitted ? 0 : full->committed_step + 1, s.recorder.max_steps,
          std::chrono::duration<double>(bound).count()));
    }
    if (last_status && now - announced_at > std::chrono::milliseconds(500)) {
      e.status.write(*last_status);
      announced_at = now;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    // Released at half the bound, not one step under it: a hold per step while a replay catches up is noise.
    full = e.watermarks.first_full(sources, k, std::max<std::uint64_t>(1, s.recorder.max_steps / 2));
    if (full && full->committed_step != watermark) {
      watermark = full->committed_step;
      progress_at = Clock::now();
    }
  }
  spdlog::warn("archive back-pressure k={}: released after {:.1f} s", k,
               std::chrono::duration<double>(Clock::now() - started).count());
}

// Every live spacecraft's Actuation of step k, bounded by the member timeout, which a stall of ours re-arms
// (the members' silence while we stood still was ours). A lost participant ends the wait for it at once.
// A member still silent after kAskAgain gets its SensorFrame k again (DESIGN §4): a frame written while the
// two participants had lost each other (a lease that ran out under load, then discovery again) went to no
// one, since a volatile writer keeps nothing for a reader that matches later. A member that had already
// answered repeats its Actuation k (spacecraft_node.cpp); a repeat replaces the same (id, step), so a
// normal run is unchanged.
constexpr auto kAskAgain = std::chrono::seconds(1);
bus::StepBuffer<ffsim::Actuation>::Gathered gather_actuations(
    Endpoints& e, const std::vector<std::uint32_t>& live, std::uint64_t k,
    const std::map<std::uint32_t, ffsim::SensorFrame>& frames, Clock::duration member_timeout) {
  const auto gone = [&](std::uint32_t id) { return e.lost.spacecraft(id); };
  const auto started = Clock::now();
  auto deadline = started + member_timeout, asked_at = started;
  for (;;) {
    const auto slice = std::min(deadline, Clock::now() + std::chrono::milliseconds(250));
    auto g = e.actuations.wait_for_all(live, k, slice, gone);
    const auto now = Clock::now();
    if (g.missing.empty() || std::all_of(g.missing.begin(), g.missing.end(), gone)) return g;
    if (e.stall.stalled_now() || e.stall.ended_within(member_timeout))
      deadline = std::max(deadline, now + member_timeout);
    if (now >= deadline) return g;
    if (now - asked_at < kAskAgain) continue;
    asked_at = now;
    for (const auto id : g.missing) {
      if (gone(id) || e.sensors.at(id)->matched() == 0) continue;
      spdlog::warn("no Actuation k={} from sc {} after {:.1f} s: its SensorFrame again", k, id,
                   std::chrono::duration<double>(now - started).count());
      e.sensors.at(id)->write(frames.at(id));
    }
  }
}

// Calls on_loop_end on every way out of run_world, before the endpoints and the participant go.
struct LoopEnd {
  const WorldNodeOptions& o;
  int code = 1;
  ~LoopEnd() {
    if (o.on_loop_end) o.on_loop_end(code);
  }
};
}  // namespace

WorldRunSummary run_world(const scenario::Scenario& s, const WorldNodeOptions& o,
                          const std::atomic<bool>& stop) {
  auto created = WorldCore::create(s);
  if (!created) throw RuntimeError(created.error().message);
  WorldCore& core = **created;
  const auto member_timeout =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s.lockstep.member_timeout_s));
  Endpoints e(s, o, core.ids());
  LoopEnd end{o};
  wait_for_members(e, s, o, core.ids());
  Membership m;
  m.live = core.ids();
  m.ground_present = o.expect_ground;
  spdlog::info("lockstep start spacecraft={} ground={} steps={} dt={}", m.live.size(), m.ground_present,
               s.steps(), s.dt_s);

  WorldRunSummary summary;
  const auto wall_start = Clock::now();
  const std::uint64_t steps = s.steps();
  std::optional<ffsim::StepStatus> last_status;
  for (std::uint64_t k = 0; k < steps && !stop; ++k) {
    hold_for_archive(e, s, o, m, k, last_status, member_timeout);
    const double t = core.t_s();
    if (o.realtime_factor > 0) {
      std::this_thread::sleep_until(wall_start +
                                    std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(
                                        static_cast<double>(k) * s.dt_s / o.realtime_factor)));
    }
    apply_events(core, e, s, k);
    const auto chief = e.decisions.chief_at(k, s.initial_chief_id);
    // Spacecraft do not read StepStatus: a dropped one learns it from a frame flagged `dropped`, sent every
    // step, since one stalled past its participant lease is unmatched and misses a single notice (it matches
    // again when it runs); to a spacecraft that is gone it costs no delivery.
    for (const auto id : summary.dropped) e.sensors.at(id)->write(wire::dropped_notice(id, k, t, m.live));
    ffsim::TruthFrame tf;
    tf.step(k);
    tf.t(t);
    std::map<std::uint32_t, ffsim::SensorFrame> frames;
    for (auto id : m.live) {
      const wire::FrameStamp stamp{k, t, chief.first, chief.second, e.decisions.guidance_version_at(id, k)};
      const auto& frame = frames[id] = wire::to_wire(core.sensors(id, m.live), stamp, m.live);
      e.sensors.at(id)->write(frame);
      tf.spacecraft().push_back(wire::to_wire(core.truth(id), k, t));
    }
    e.truth.write(tf);
    e.playback_truth.keep(tf, k);
    const auto gathered = gather_actuations(e, m.live, k, frames, member_timeout);
    std::map<std::uint32_t, ThrustCommand> commands;
    for (const auto& [id, a] : gathered.samples) {
      commands[id] = wire::from_wire(a);
      if (a.bound_fired()) summary.deterministic = false;  // a spacecraft's wall-clock bound fired
    }
    for (auto id : gathered.missing) {
      const bool participant_gone = e.lost.spacecraft(id);
      if (!participant_gone) summary.deterministic = false;  // a wall-clock bound fired
      m.drop(id, k, participant_gone ? ffsim::DROP_PARTICIPANT_LOST : ffsim::DROP_TIMEOUT, summary);
    }
    if (auto r = core.advance(commands, m.live); !r) throw RuntimeError(r.error().message);
    e.actuations.drop_before(k + 1);
    ground_barrier(e, m, o, s.ground.decision_period_steps, k, member_timeout, summary);

    ffsim::StepStatus st;
    st.step(k);
    st.t(t);
    st.live_ids(m.live);
    st.dropped(m.dropped);
    st.ground_present(m.ground_present);
    st.deterministic(summary.deterministic);
    st.final_step(k + 1 == steps || m.live.empty());
    e.status.write(st);
    e.playback_status.keep(st, k);
    last_status = st;
    e.playback.service(e.playback_truth, e.playback_status);
    summary.steps_done = k + 1;
    if (o.progress && (k % 10 == 0 || k + 1 == steps)) {
      std::printf("{\"step\":%llu,\"steps\":%llu,\"t\":%.3f,\"live\":%zu}\n",
                  static_cast<unsigned long long>(k), static_cast<unsigned long long>(steps), t,
                  m.live.size());
      std::fflush(stdout);
    }
    if (m.live.empty()) break;
  }
  if (e.counts.foreign > 0)
    spdlog::warn("foreign actuation samples rejected count={}", e.counts.foreign.load());
  if (e.counts.rejected > 0)
    spdlog::warn("ill-formed or out-of-range samples rejected count={}", e.counts.rejected.load());
  // A replay still going on when the run ends is finished first (bounded).
  e.playback.finish(Clock::now() + member_timeout, e.playback_truth, e.playback_status);
  // The final StepStatus and the truth must reach everyone (the ground may lag) before the participant goes.
  const auto ack_timeout = std::chrono::duration_cast<std::chrono::milliseconds>(member_timeout);
  bool delivered = true;
  for (const auto& [name, acked] :
       {std::pair{"truth", e.truth.wait_for_acknowledgments(ack_timeout)},
        std::pair{"step status", e.status.wait_for_acknowledgments(ack_timeout)},
        std::pair{"playback truth", e.playback_truth.wait_for_acknowledgments(ack_timeout)},
        std::pair{"playback step status", e.playback_status.wait_for_acknowledgments(ack_timeout)}}) {
    if (acked) continue;
    spdlog::error("{} samples not acknowledged by every reader within {} s (last step {})", name,
                  s.lockstep.member_timeout_s, summary.steps_done == 0 ? 0 : summary.steps_done - 1);
    delivered = false;
  }
  // Honest end (DESIGN §6): what the ground's last watermark does not cover is not in the archive.
  if (o.expect_ground) {
    e.playback.settle(Clock::now() + bus::final_watermark_wait(member_timeout), e.playback_truth,
                      e.playback_status);
    for (const auto& [name, lost] : {std::pair{"truth", e.playback_truth.unarchived()},
                                     std::pair{"step status", e.playback_status.unarchived()}}) {
      if (lost.count == 0) continue;
      spdlog::error(
          "not archived: {} {} samples of the world (steps {}..{}): the ground's watermark stops at {}",
          lost.count, name, lost.first_step, lost.last_step,
          e.playback.committed() == bus::kNothingCommitted ? std::string("none")
                                                           : std::to_string(e.playback.committed()));
      delivered = false;
    }
  }
  summary.delivered = delivered;
  end.code = stop || !delivered ? 1 : 0;
  return summary;
}

}  // namespace ffsim::world
