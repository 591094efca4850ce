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
#include "ground/node/wire.hpp"
#include "services/bus/endpoint.hpp"
#include "services/bus/readmission.hpp"
#include "services/bus/ready.hpp"
#include "services/bus/recorder.hpp"

namespace ffsim::ground {
namespace {
using Clock = std::chrono::steady_clock;
using Sample = std::variant<ffsim::Housekeeping, ffsim::NavState, ffsim::TruthFrame, ffsim::ManeuverReport,
                            ffsim::StepStatus, ffsim::CommandAck>;
constexpr auto kAckWait = std::chrono::milliseconds(2000);
constexpr auto kIdleCommit = std::chrono::milliseconds(250);

// Samples from the middleware threads to the archive thread (SQLite is used from one thread). Only samples
// the loop must act on at once wake it (a StepStatus, a decision step's telemetry, a full batch); the rest
// wait for the next wake, so the archive thread is woken about once per step instead of once per sample.
class Inbox {
 public:
  static constexpr std::size_t batch = 1024;
  void push(Sample s, bool urgent) {
    bool wake = urgent;
    {
      std::lock_guard lock(mutex_);
      queue_.push_back(std::move(s));
      wake = wake || queue_.size() >= batch;
    }
    if (wake) cv_.notify_one();
  }
  std::deque<Sample> take(std::chrono::milliseconds wait) {
    std::unique_lock lock(mutex_);
    cv_.wait_for(lock, wait, [&] { return !queue_.empty(); });
    std::deque<Sample> out;
    out.swap(queue_);
    return out;
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<Sample> queue_;
};

// The step of the first StepStatus heard (a resumed ground joins the formation there).
class FirstStatus {
 public:
  void set(std::uint64_t step) {
    std::lock_guard lock(mutex_);
    if (step_) return;
    step_ = step;
    cv_.notify_all();
  }
  // Bounded by `timeout`, and by `stop` (SIGTERM is honoured during the wait).
  bool wait(std::chrono::milliseconds timeout, std::uint64_t& step, const std::atomic<bool>& stop) {
    const auto until = Clock::now() + timeout;
    std::unique_lock lock(mutex_);
    while (!step_ && !stop && Clock::now() < until)
      cv_.wait_for(lock, std::chrono::milliseconds(100), [&] { return step_.has_value(); });
    if (!step_) return false;
    step = *step_;
    return true;
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  std::optional<std::uint64_t> step_;
};

// What the middleware threads hand the loop: the inbox, step-stamped receipts for the decision barrier
// ((step, sc_id) of Housekeeping and NavState), the world's live set, lost participants, operator requests.
struct Receipts {
  Inbox inbox;
  // The decision step the loop waits for; its telemetry wakes the loop (UINT64_MAX: no decisions).
  std::atomic<std::uint64_t> decision_due{std::numeric_limits<std::uint64_t>::max()};
  std::atomic<std::uint64_t> foreign{0};
  FirstStatus first_status;
  // The world has begun step `reached` (its StepStatus of reached − 1 is in): a decision step is never
  // decided before the world reaches it, whatever telemetry is (not) there.
  std::atomic<std::uint64_t> reached{0};
  std::atomic<Clock::rep> last_status_at{0};  // Clock time of the last StepStatus
  std::atomic<bool> world_lost{false};        // the world's participant left
  std::atomic<bool> peer_returned{false};     // a source's participant came back: watermarks go out again
  mutable std::mutex mutex;                   // guards everything below
  std::set<std::pair<std::uint64_t, std::uint32_t>> hk_seen, nav_seen;
  std::set<std::uint32_t> lost;
  std::vector<std::uint32_t> live;
  std::deque<PendingRequest> requests;  // wait for the next decision step (DESIGN §4 item 4)

  void seen(std::set<std::pair<std::uint64_t, std::uint32_t>>& set, std::uint64_t step, std::uint32_t id) {
    std::lock_guard lock(mutex);
    set.insert({step, id});
  }
  // Decision barrier (DESIGN §4): Housekeeping and NavState of step k from every live spacecraft.
  // Not complete before the world reached step k, nor when no live spacecraft is present (every one lost:
  // nothing was received, and deciding would run ahead of the run on no telemetry).
  bool step_complete(std::uint64_t k) const {
    if (k > reached.load()) return false;
    std::lock_guard lock(mutex);
    bool any = false;
    for (auto id : live) {
      if (lost.contains(id)) continue;
      if (!hk_seen.contains({k, id}) || !nav_seen.contains({k, id})) return false;
      any = true;
    }
    return any;
  }
  void forget_before(std::uint64_t k) {
    std::lock_guard lock(mutex);
    std::erase_if(hk_seen, [&](const auto& p) { return p.first < k; });
    std::erase_if(nav_seen, [&](const auto& p) { return p.first < k; });
  }
  std::vector<PendingRequest> take_requests() {
    std::lock_guard lock(mutex);
    std::vector<PendingRequest> out(requests.begin(), requests.end());
    requests.clear();
    return out;
  }
  std::vector<std::uint32_t> live_ids() const {
    std::lock_guard lock(mutex);
    return live;
  }
  bool present(std::uint32_t id) const {
    std::lock_guard lock(mutex);
    return !lost.contains(id);
  }
};

const bus::EndpointOptions archive_qos{"", bus::QosRow::archive_reader};
const bus::EndpointOptions nav_qos{"sc/*", bus::QosRow::archive_reader};  // every spacecraft's partition

// The readers' callbacks: a sample counts only from the participant entitled to it (bus::spoken_by).
template <class T>
auto from_spacecraft(Receipts& rx) {
  return [&rx](const T& x, const bus::SampleOrigin& origin) {
    if (!bus::spoken_by(origin, bus::ParticipantKind::spacecraft, x.sc_id())) return void(++rx.foreign);
    rx.inbox.push(x, false);
  };
}
template <class T>
auto from_world(Receipts& rx) {
  return [&rx](const T& x, const bus::SampleOrigin& origin) {
    if (bus::spoken_by(origin, bus::ParticipantKind::world, 0)) rx.inbox.push(x, false);
  };
}
template <class T>
auto on_telemetry(Receipts& rx, std::set<std::pair<std::uint64_t, std::uint32_t>> Receipts::*seen) {
  return [&rx, seen](const T& x, const bus::SampleOrigin& origin) {
    if (!bus::spoken_by(origin, bus::ParticipantKind::spacecraft, x.sc_id())) return void(++rx.foreign);
    rx.seen(rx.*seen, x.step(), x.sc_id());
    rx.inbox.push(x, x.step() == rx.decision_due.load());
  };
}
auto on_status(Receipts& rx) {
  return [&rx](const ffsim::StepStatus& st, const bus::SampleOrigin& origin) {
    if (!bus::spoken_by(origin, bus::ParticipantKind::world, 0)) return;
    {
      std::lock_guard lock(rx.mutex);
      rx.live = st.live_ids();
    }
    if (st.step() + 1 > rx.reached.load()) rx.reached = st.step() + 1;
    rx.last_status_at = Clock::now().time_since_epoch().count();
    rx.first_status.set(st.step());
    rx.inbox.push(st, true);
  };
}
auto on_request(Receipts& rx) {
  return [&rx](const ffsim::OperatorRequest& r, const bus::SampleOrigin& origin) {
    if (!bus::spoken_by(origin, bus::ParticipantKind::console, r.console_id())) return void(++rx.foreign);
    std::lock_guard lock(rx.mutex);
    rx.requests.push_back({r.console_id(), r.request_id(), r.text().to_string()});
  };
}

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

// The archive thread's view of the run: every sample archived, the latest telemetry per spacecraft (the
// decision snapshot), the highest step per table and spacecraft (the run's tail), and the world's word on
// determinism.
class Ledger {
 public:
  Ledger(const scenario::Scenario& s, Archive& archive, GroundRunSummary& summary,
         std::vector<std::uint32_t> live)
      : s_(s), archive_(archive), summary_(summary), status_live_(std::move(live)) {}

  void take(const Sample& sample) {
    std::visit([this](const auto& x) { on(x); }, sample);
  }

  FormationSnapshot snapshot(std::uint64_t k, const Receipts& rx) const {
    FormationSnapshot snap;
    snap.step = k;
    snap.t_s = static_cast<double>(k) * s_.dt_s;
    for (const auto& sc : s_.spacecraft) {
      SpacecraftTelemetry tm;
      tm.sc_id = sc.sc_id;
      tm.in_live_set = std::find(status_live_.begin(), status_live_.end(), sc.sc_id) != status_live_.end();
      tm.dropped = dropped_ids_.contains(sc.sc_id);
      tm.participant_present = rx.present(sc.sc_id);
      tm.fuel_initial_kg = sc.fuel_kg;
      tm.isp_s = sc.isp_s;
      if (const auto it = latest_hk_.find(sc.sc_id); it != latest_hk_.end()) tm.hk = it->second;
      if (const auto it = latest_nav_.find(sc.sc_id); it != latest_nav_.end()) tm.nav = it->second;
      snap.spacecraft.push_back(tm);
    }
    return snap;
  }
  // Every live spacecraft's last-step telemetry and truth are in (samples of one writer arrive in order).
  bool tail_complete() const {
    for (auto id : final_live_)
      for (const auto* m : {&last_hk_, &last_nav_, &last_truth_})
        if (const auto it = m->find(id); it == m->end() || it->second < summary_.last_step) return false;
    return true;
  }
  // What tail_complete() misses: per live spacecraft and table, the steps not received.
  std::string tail_missing() const {
    std::string out;
    for (auto id : final_live_) {
      for (const auto& [name, m] : {std::pair{"housekeeping", &last_hk_}, std::pair{"nav", &last_nav_},
                                    std::pair{"truth", &last_truth_}}) {
        const auto it = m->find(id);
        if (it != m->end() && it->second >= summary_.last_step) continue;
        const std::uint64_t from = it == m->end() ? 0 : it->second + 1;
        out += fmt::format("{}sc {} {} steps {}..{}", out.empty() ? "" : "; ", id, name, from,
                           summary_.last_step);
      }
    }
    return out;
  }
  bool world_deterministic() const { return world_deterministic_; }

 private:
  static void note(std::map<std::uint32_t, std::uint64_t>& m, std::uint32_t id, std::uint64_t step) {
    auto [it, fresh] = m.try_emplace(id, step);
    if (!fresh) it->second = std::max(it->second, step);
  }
  void on(const ffsim::CommandAck& x) { archive_.insert_command_ack(x); }
  void on(const ffsim::ManeuverReport& x) { archive_.insert(x); }
  void on(const ffsim::TruthFrame& x) {
    archive_.insert(x);
    for (const auto& one : x.spacecraft()) note(last_truth_, one.sc_id(), x.step());
  }
  void on(const ffsim::Housekeeping& x) {
    archive_.insert(x);
    note(last_hk_, x.sc_id(), x.step());
    const auto it = latest_hk_.find(x.sc_id());
    if (it != latest_hk_.end() && it->second.step > x.step()) return;
    if (const auto tm = from_wire(x))
      latest_hk_.insert_or_assign(x.sc_id(), *tm);
    else
      spdlog::warn("housekeeping of sc {} step {}: mode {} is no MODE_*: not used", x.sc_id(), x.step(),
                   x.mode());
  }
  void on(const ffsim::NavState& x) {
    archive_.insert(x);
    note(last_nav_, x.sc_id(), x.step());
    const auto it = latest_nav_.find(x.sc_id());
    if (it == latest_nav_.end() || it->second.step <= x.step())
      latest_nav_.insert_or_assign(x.sc_id(), from_wire(x));
  }
  void on(const ffsim::StepStatus& x) {
    archive_.insert(x);
    const bool newest = x.step() >= summary_.last_step;  // a replayed one is older
    summary_.last_step = std::max(summary_.last_step, x.step());
    world_deterministic_ = world_deterministic_ && x.deterministic();
    archive_step_events(x);
    for (const auto& d : x.dropped())
      if (d.kind() == bus::to_wire(bus::ParticipantKind::spacecraft)) dropped_ids_.insert(d.id());
    if (newest) status_live_ = x.live_ids();
    if (x.final_step()) {
      summary_.final_step_seen = true;
      final_live_ = x.live_ids();
    }
  }
  // The event table (DESIGN §6): the scenario's scripted events of step k and every member drop, archived
  // when the world's StepStatus of step k arrives (INSERT OR IGNORE keeps replays idempotent).
  void archive_step_events(const ffsim::StepStatus& st) {
    for (const auto& e : s_.events) {
      if (e.step != st.step()) continue;
      std::string detail = e.kind == scenario::EventKind::ground_command ? fmt::format("text={}", e.text)
                                                                         : fmt::format("sc={}", e.sc_id);
      if (e.value != 0.0) detail += fmt::format(" value={}", e.value);
      archive_.insert(ArchiveEvent{st.step(), st.t(), "scenario", scenario::to_string(e.kind), detail});
    }
    for (const auto& d : st.dropped()) {
      if (!drops_archived_.insert({d.kind(), d.id()}).second) continue;
      static constexpr const char* kReasons[] = {"unknown", "timeout", "participant_lost", "event", "exited"};
      const char* reason = d.reason() < std::size(kReasons) ? kReasons[d.reason()] : "unknown";
      archive_.insert(ArchiveEvent{
          d.step(), st.t(), "world", "member_dropped",
          fmt::format("{}={} reason={}",
                      d.kind() == bus::to_wire(bus::ParticipantKind::spacecraft) ? "sc" : "member", d.id(),
                      reason)});
    }
  }

  const scenario::Scenario& s_;
  Archive& archive_;
  GroundRunSummary& summary_;
  std::map<std::uint32_t, HousekeepingTm> latest_hk_;
  std::map<std::uint32_t, NavTm> latest_nav_;
  std::set<std::uint32_t> dropped_ids_;
  std::vector<std::uint32_t> status_live_;
  std::map<std::uint32_t, std::uint64_t> last_hk_, last_nav_, last_truth_;
  std::vector<std::uint32_t> final_live_;
  std::set<std::pair<std::uint32_t, std::uint32_t>> drops_archived_;  // (kind, id)
  bool world_deterministic_ = true;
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
  // The archive is committed: only the DDS teardown is left, which main bounds (base/teardown_deadline.hpp).
  if (o.on_loop_end) o.on_loop_end(summary.complete() ? 0 : 1);
  return summary;
}

}  // namespace ffsim::ground
