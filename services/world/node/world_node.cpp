#include "services/world/node/world_node.hpp"

#include <signal.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <mutex>
#include <thread>

#include <fmt/core.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include "services/bus/endpoint.hpp"
#include "services/bus/error.hpp"
#include "services/bus/playback.hpp"
#include "services/bus/readmission.hpp"
#include "services/bus/ready.hpp"
#include "services/bus/step_buffer.hpp"
#include "services/world/core/world_core.hpp"

namespace ffsim::world {
namespace {
using Clock = std::chrono::steady_clock;

// What the ground has decided, as the world needs it to stamp SensorFrames (DESIGN §4).
class Decisions {
 public:
  void add_chief(const ffsim::ChiefAssignment& a) {
    std::lock_guard lock(mutex_);
    chiefs_.push_back(a);
  }
  void add_guidance(const ffsim::FormationGuidance& g) {
    std::lock_guard lock(mutex_);
    auto& v = guidance_[g.sc_id()];
    v.push_back({g.version(), g.effective_step()});
  }
  bool has_chief() const {
    std::lock_guard lock(mutex_);
    return !chiefs_.empty();
  }
  // The assignment in force at step k: the highest epoch with effective_step <= k.
  std::pair<std::uint32_t, std::uint32_t> chief_at(std::uint64_t k, std::uint32_t fallback_id) const {
    std::lock_guard lock(mutex_);
    std::uint32_t epoch = 0, id = fallback_id;
    for (const auto& a : chiefs_) {
      if (a.effective_step() <= k && a.epoch() >= epoch) {
        epoch = a.epoch();
        id = a.chief_id();
      }
    }
    return {id, epoch};
  }
  std::uint32_t guidance_version_at(std::uint32_t sc_id, std::uint64_t k) const {
    std::lock_guard lock(mutex_);
    std::uint32_t version = 0;
    if (auto it = guidance_.find(sc_id); it != guidance_.end()) {
      for (const auto& [v, eff] : it->second) {
        if (eff <= k) version = std::max(version, v);
      }
    }
    return version;
  }

 private:
  mutable std::mutex mutex_;
  std::vector<ffsim::ChiefAssignment> chiefs_;
  std::map<std::uint32_t, std::vector<std::pair<std::uint32_t, std::uint64_t>>> guidance_;
};

// Members whose participant disappeared (DESIGN §4: dropped at once, not after the timeout). A spacecraft
// lost is lost for good; the ground is lost while no ground participant is present (a restarted ground is a
// new participant: DESIGN §6).
class LostMembers {
 public:
  void lose(const bus::PeerIdentity& who) {
    std::lock_guard lock(mutex_);
    if (who.kind == bus::ParticipantKind::spacecraft) spacecraft_.insert(who.id);
    if (who.kind == bus::ParticipantKind::ground) {
      grounds_present_ = std::max(0, grounds_present_ - 1);
      ground_ = grounds_present_ == 0;
    }
  }
  void found(const bus::PeerIdentity& who) {
    std::lock_guard lock(mutex_);
    if (who.kind != bus::ParticipantKind::ground) return;
    ++grounds_present_;
    ground_ = false;
  }
  bool spacecraft(std::uint32_t id) const {
    std::lock_guard lock(mutex_);
    return spacecraft_.contains(id);
  }
  bool ground() const {
    std::lock_guard lock(mutex_);
    return ground_;
  }

 private:
  mutable std::mutex mutex_;
  std::set<std::uint32_t> spacecraft_;
  bool ground_ = false;
  int grounds_present_ = 0;
};

ThrustCommand to_command(const ffsim::Actuation& a) {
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

ffsim::SensorFrame to_wire(const SensorOutput& so, std::uint64_t k, double t,
                           const std::vector<std::uint32_t>& live,
                           std::pair<std::uint32_t, std::uint32_t> chief, std::uint32_t guidance_version) {
  ffsim::SensorFrame f;
  f.sc_id(so.sc_id);
  f.step(k);
  f.t(t);
  f.gnss().valid(so.gnss.valid);
  f.gnss().t(t);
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
  f.chief_id(chief.first);
  f.chief_epoch(chief.second);
  f.guidance_version(guidance_version);
  return f;
}

ffsim::TruthState truth_of(const TruthOutput& t, std::uint64_t k, double time) {
  ffsim::TruthState s;
  s.sc_id(t.sc_id);
  s.step(k);
  s.t(time);
  for (int i = 0; i < 3; ++i) {
    s.pos_eci_m()[i] = t.state.pos_eci_m[i];
    s.vel_eci_mps()[i] = t.state.vel_eci_mps[i];
  }
  s.mass_kg(t.mass_kg);
  return s;
}
}  // namespace

WorldRunSummary run_world(const scenario::Scenario& s, const WorldNodeOptions& o,
                          const std::atomic<bool>& stop) {
  auto created = WorldCore::create(s);
  if (!created) throw RuntimeError(created.error().message);
  WorldCore& core = **created;
  const auto member_timeout =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s.lockstep.member_timeout_s));

  bus::ParticipantOptions po;
  po.domain_id = o.domain_id;
  po.participant_id = 0;
  po.identity = {bus::ParticipantKind::world, 0};
  po.multi_host = o.multi_host;
  po.qos_file = o.qos_file;
  bus::Participant participant(po);

  std::map<std::uint32_t, std::unique_ptr<bus::Writer<ffsim::SensorFrame>>> sensors;
  for (auto id : core.ids()) {
    sensors[id] = std::make_unique<bus::Writer<ffsim::SensorFrame>>(participant, bus::topic::sensors,
                                                                    bus::EndpointOptions::for_spacecraft(id));
  }
  bus::Writer<ffsim::TruthFrame> truth(participant, bus::topic::truth);
  bus::Writer<ffsim::StepStatus> status(participant, bus::topic::step_status);
  // What we keep past the ground's watermark of our own samples, replayed to a ground of a new session
  // (DESIGN §6, services/bus/playback.hpp).
  bus::PlaybackSource playback(participant, ffsim::WORLD_SOURCE_ID);
  bus::PlaybackChannel<ffsim::TruthFrame> playback_truth(participant, bus::topic::playback_truth,
                                                         s.recorder.max_steps);
  bus::PlaybackChannel<ffsim::StepStatus> playback_status(participant, bus::topic::playback_step_status,
                                                          s.recorder.max_steps);

  std::atomic<std::uint64_t> foreign{0};
  bus::StepBuffer<ffsim::Actuation> actuations;
  bus::Reader<ffsim::Actuation> actuation_reader(
      participant, bus::topic::actuation, [&](const ffsim::Actuation& a, const bus::SampleOrigin& origin) {
        if (!bus::spoken_by(origin, bus::ParticipantKind::spacecraft, a.sc_id())) {
          ++foreign;  // only the participant that announced sc=<id> speaks for it
          return;
        }
        actuations.put(a.sc_id(), a.step(), a);
      });
  bus::StepBuffer<ffsim::GroundStep> ground_steps;
  bus::Reader<ffsim::GroundStep> ground_step_reader(
      participant, bus::topic::ground_step, [&](const ffsim::GroundStep& g, const bus::SampleOrigin& origin) {
        if (bus::spoken_by(origin, bus::ParticipantKind::ground, 0)) ground_steps.put(0, g.step(), g);
      });
  Decisions decisions;
  bus::Reader<ffsim::ChiefAssignment> chief_reader(
      participant, bus::topic::chief, [&](const ffsim::ChiefAssignment& a, const bus::SampleOrigin& origin) {
        if (bus::spoken_by(origin, bus::ParticipantKind::ground, 0)) decisions.add_chief(a);
      });
  bus::Reader<ffsim::FormationGuidance> guidance_reader(
      participant, bus::topic::guidance,
      [&](const ffsim::FormationGuidance& g, const bus::SampleOrigin& origin) {
        if (bus::spoken_by(origin, bus::ParticipantKind::ground, 0)) decisions.add_guidance(g);
      });
  bus::ReadyTracker ready(participant);
  LostMembers lost;
  const bus::PeerCallbackScope on_peer(participant, [&](bus::PeerEvent event, const bus::PeerInfo& info) {
    if (!info.identity) return;
    if (event == bus::PeerEvent::discovered) return lost.found(*info.identity);
    lost.lose(*info.identity);
    actuations.wake();
    ground_steps.wake();
  });

  // Ready handshake (DESIGN §4): every member, then our own endpoints matched to them.
  std::vector<bus::MemberKey> expected;
  for (auto id : core.ids()) expected.push_back({bus::ParticipantKind::spacecraft, id});
  if (o.expect_ground) expected.push_back({bus::ParticipantKind::ground, 0});
  const auto ready_timeout = std::chrono::milliseconds(static_cast<int>(s.lockstep.ready_timeout_s * 1000));
  const auto missing = ready.wait_for(expected, ready_timeout);
  if (!missing.empty()) {
    std::vector<std::string> names;
    for (const auto& m : missing) names.push_back(bus::describe_member(m));
    throw bus::Timeout(
        fmt::format("no Ready after {} s from: {}", s.lockstep.ready_timeout_s, fmt::join(names, ", ")));
  }
  const int n = static_cast<int>(core.ids().size());
  for (auto& [id, w] : sensors) {
    if (w->wait_for_matched(1, ready_timeout) < 1)
      throw bus::Timeout(fmt::format("spacecraft {} sensors unmatched", id));
  }
  if (actuation_reader.wait_for_matched(n, ready_timeout) < n)
    throw bus::Timeout("actuation writers unmatched");
  if (o.expect_ground && status.wait_for_matched(1, ready_timeout) < 1)
    throw bus::Timeout("step_status reader (ground) unmatched");
  bool ground_present = o.expect_ground;
  std::uint32_t barrier_session = 1;        // the ground session the barrier waits for
  std::optional<std::uint64_t> readmit_at;  // a returned ground joins the barrier at this step
  if (ground_present) {
    const auto until = Clock::now() + ready_timeout;
    while (!decisions.has_chief() && Clock::now() < until)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    if (!decisions.has_chief()) throw bus::Timeout("no initial ChiefAssignment from the ground");
    // Every spacecraft's initial slot too: a SensorFrame must stamp the same guidance version in every run.
    for (auto id : core.ids()) {
      while (decisions.guidance_version_at(id, 0) == 0 && Clock::now() < until) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
      if (decisions.guidance_version_at(id, 0) == 0) {
        throw bus::Timeout(fmt::format("no initial FormationGuidance for spacecraft {} from the ground", id));
      }
    }
    if (truth.wait_for_matched(1, ready_timeout) < 1) throw bus::Timeout("truth reader (ground) unmatched");
  }
  spdlog::info("lockstep start spacecraft={} ground={} steps={} dt={}", n, ground_present, s.steps(), s.dt_s);

  WorldRunSummary summary;
  std::vector<std::uint32_t> live = core.ids();
  std::vector<ffsim::DroppedMember> dropped;
  const std::uint32_t fallback_chief = s.initial_chief_id;
  const auto wall_start = Clock::now();
  const auto drop = [&](std::uint32_t id, std::uint64_t k, std::uint8_t reason) {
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
  };

  const std::uint64_t steps = s.steps();
  for (std::uint64_t k = 0; k < steps && !stop; ++k) {
    const double t = core.t_s();
    if (o.realtime_factor > 0) {
      std::this_thread::sleep_until(wall_start +
                                    std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(
                                        static_cast<double>(k) * s.dt_s / o.realtime_factor)));
    }
    for (const auto& e : core.apply_events(k)) {
      spdlog::info("event k={} kind={} sc={} value={}", k, scenario::to_string(e.kind), e.sc_id, e.value);
    }
    for (const auto& e : s.events) {
      if (e.step != k || e.kind != scenario::EventKind::kill_spacecraft) continue;
      if (auto r = ready.ready_of({bus::ParticipantKind::spacecraft, e.sc_id}); r && r->pid() > 0) {
        spdlog::info("event k={} kind=kill_spacecraft sc={} pid={}", k, e.sc_id, r->pid());
        ::kill(static_cast<pid_t>(r->pid()), SIGKILL);
      }
    }
    const auto chief = decisions.chief_at(k, fallback_chief);
    // Spacecraft do not read StepStatus: a dropped one learns it from a frame flagged `dropped`, sent every
    // step, since one stalled past its participant lease is unmatched and misses a single notice (it matches
    // again when it runs); to a spacecraft that is gone it costs no delivery.
    for (const auto id : summary.dropped) {
      ffsim::SensorFrame notice;
      notice.sc_id(id);
      notice.step(k);
      notice.t(t);
      notice.live_ids(live);
      notice.dropped(true);
      sensors.at(id)->write(notice);
    }
    ffsim::TruthFrame tf;
    tf.step(k);
    tf.t(t);
    for (auto id : live) {
      sensors.at(id)->write(
          to_wire(core.sensors(id, live), k, t, live, chief, decisions.guidance_version_at(id, k)));
      tf.spacecraft().push_back(truth_of(core.truth(id), k, t));
    }
    truth.write(tf);
    playback_truth.keep(tf, k);
    const auto gathered = actuations.wait_for_all(live, k, Clock::now() + member_timeout,
                                                  [&](std::uint32_t id) { return lost.spacecraft(id); });
    std::map<std::uint32_t, ThrustCommand> commands;
    for (const auto& [id, a] : gathered.samples) commands[id] = to_command(a);
    for (auto id : gathered.missing) {
      const bool participant_gone = lost.spacecraft(id);
      if (!participant_gone) summary.deterministic = false;  // a wall-clock bound fired
      drop(id, k, participant_gone ? ffsim::DROP_PARTICIPANT_LOST : ffsim::DROP_TIMEOUT);
    }
    if (auto r = core.advance(commands, live); !r) throw RuntimeError(r.error().message);
    actuations.drop_before(k + 1);

    const std::uint64_t period = s.ground.decision_period_steps;
    // A ground that came back (a new session's Ready, DESIGN §6) rejoins the barrier at the second decision
    // step from now: it decides from (its first StepStatus / period + 2) · period, and that StepStatus is
    // not later than this step.
    if (!ground_present && o.expect_ground && period > 0 && !readmit_at && !lost.ground()) {
      if (const auto r = ready.ready_of({bus::ParticipantKind::ground, 0});
          r && r->ground_session() > barrier_session) {
        readmit_at = bus::ground_readmission_step(k, period);
        barrier_session = r->ground_session();
        spdlog::warn("ground session {} is back k={}: in the barrier from step {}", barrier_session, k,
                     *readmit_at);
      }
    }
    if (readmit_at && k >= *readmit_at) {
      ground_present = true;
      readmit_at.reset();
    }
    const bool decision_step = period > 0 && k % period == 0;
    if (decision_step && ground_present) {
      const auto g =
          ground_steps.wait_for_all(std::vector<std::uint32_t>{0}, k, Clock::now() + member_timeout,
                                    [&](std::uint32_t) { return lost.ground(); });
      if (!g.missing.empty()) {
        ground_present = false;
        if (!lost.ground()) summary.deterministic = false;
        spdlog::warn("ground_absent k={}", k);
      }
    }
    ffsim::StepStatus st;
    st.step(k);
    st.t(t);
    st.live_ids(live);
    st.dropped(dropped);
    st.ground_present(ground_present);
    st.deterministic(summary.deterministic);
    st.final_step(k + 1 == steps || live.empty());
    status.write(st);
    playback_status.keep(st, k);
    playback.service(playback_truth, playback_status);
    summary.steps_done = k + 1;
    if (o.progress && (k % 10 == 0 || k + 1 == steps)) {
      std::printf("{\"step\":%llu,\"steps\":%llu,\"t\":%.3f,\"live\":%zu}\n",
                  static_cast<unsigned long long>(k), static_cast<unsigned long long>(steps), t, live.size());
      std::fflush(stdout);
    }
    if (live.empty()) break;
  }
  if (foreign > 0) spdlog::warn("foreign actuation samples rejected count={}", foreign.load());
  // A replay still going on when the run ends is finished first (bounded).
  playback.finish(Clock::now() + member_timeout, playback_truth, playback_status);
  // The final StepStatus and the truth must reach everyone (the ground may lag) before the participant goes.
  const auto ack_timeout = std::chrono::duration_cast<std::chrono::milliseconds>(member_timeout);
  if (!truth.wait_for_acknowledgments(ack_timeout) || !status.wait_for_acknowledgments(ack_timeout) ||
      !playback_truth.wait_for_acknowledgments(ack_timeout) ||
      !playback_status.wait_for_acknowledgments(ack_timeout)) {
    spdlog::warn("truth or step status not acknowledged by every reader before exit");
  }
  return summary;
}

}  // namespace ffsim::world
