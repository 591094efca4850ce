#include "ground/node/ground_node.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdlib>
#include <ctime>
#include <deque>
#include <limits>
#include <map>
#include <mutex>
#include <numbers>
#include <set>
#include <thread>
#include <variant>

#include <fastrtps/config.h>
#include <fmt/core.h>
#include <spdlog/spdlog.h>

#include "astro/formation/reference_orbit.hpp"
#include "ground/archive/archive.hpp"
#include "ground/policy/chief_policy.hpp"
#include "ground/policy/fuel_policy.hpp"
#include "ground/policy/health.hpp"
#include "ground/policy/keep_out.hpp"
#include "ground/policy/operator_command.hpp"
#include "ground/policy/slots.hpp"
#include "services/bus/endpoint.hpp"
#include "services/bus/readmission.hpp"
#include "services/bus/ready.hpp"
#include "services/bus/recorder.hpp"

namespace ffsim::ground {
namespace {
using Clock = std::chrono::steady_clock;
using Sample = std::variant<ffsim::Housekeeping, ffsim::NavState, ffsim::TruthFrame, ffsim::ManeuverReport,
                            ffsim::StepStatus, ffsim::CommandAck>;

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

// A command line for the decision step: an operator's OperatorRequest or a scenario's ground_command event.
struct PendingCommand {
  std::uint32_t console_id = 0;  // 0: scripted (no reply)
  std::uint32_t request_id = 0;
  std::string text;
  std::string source;  // the event's source: "console-<id>", or "ground" for a scripted one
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
  bool wait(std::chrono::milliseconds timeout, std::uint64_t& step) {
    std::unique_lock lock(mutex_);
    if (!cv_.wait_for(lock, timeout, [&] { return step_.has_value(); })) return false;
    step = *step_;
    return true;
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  std::optional<std::uint64_t> step_;
};

std::uint8_t command_kind(SpacecraftMode mode) {
  switch (mode) {
    case SpacecraftMode::safe:
      return ffsim::CMD_MODE_SAFE;
    case SpacecraftMode::standby:
      return ffsim::CMD_MODE_STANDBY;
    default:
      return ffsim::CMD_MODE_KEEP;
  }
}

Slot slot_of(const ffsim::FormationGuidance& g) {
  return {g.rho_m(), g.along_track_m(), g.alpha0_rad(), g.alpha_dot_radps(), g.ref_t()};
}
void put_slot(ffsim::FormationGuidance& g, const Slot& slot) {
  g.rho_m(slot.rho_m);
  g.rho_cross_m(slot.rho_m);
  g.along_track_m(slot.along_track_m);
  g.alpha0_rad(slot.alpha0_rad);
  g.alpha_dot_radps(slot.alpha_dot_radps);
  g.ref_t(slot.ref_t_s);
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

// The fuel-balancing method of the scenario (fuel_policy.hpp): auto → formation rotation for PCO and GCO.
FuelMethod fuel_method(const scenario::Scenario& s) {
  static_assert(static_cast<int>(FuelBalancing::automatic) ==
                static_cast<int>(scenario::FuelBalancing::automatic));
  static_assert(static_cast<int>(FormationGeometry::explicit_elements) ==
                static_cast<int>(scenario::Geometry::explicit_elements));
  const auto mode = static_cast<FuelBalancing>(s.ground.fuel_balancing);       // same enumerators
  const auto geometry = static_cast<FormationGeometry>(s.formation.geometry);  // same enumerators
  return fuel_balancing_method(mode, geometry);
}

// The common phase rate of a rotating formation: the scenario's, or the book's α̇ (10.52).
Result<double> rotation_rate_radps(const scenario::Scenario& s) {
  if (s.ground.alpha_dot_radps) return *s.ground.alpha_dot_radps;
  return formation_phase_rates({s.chief.mean.a_m, s.chief.mean.e, s.chief.mean.i_rad}, s.earth())
      .map([](const PhaseRates& r) { return r.alpha_dot_radps; });
}

ffsim::FormationGuidance initial_guidance(const scenario::Scenario& s, const scenario::SpacecraftConfig& sc,
                                          double alpha_dot_radps) {
  ffsim::FormationGuidance g;
  g.sc_id(sc.sc_id);
  g.formation_id(1);
  g.version(1);
  g.effective_step(0);
  switch (s.formation.geometry) {
    case scenario::Geometry::gco:
      g.geometry(ffsim::GEOMETRY_GCO);
      break;
    case scenario::Geometry::along_track:
      g.geometry(ffsim::GEOMETRY_ALONG_TRACK);
      break;
    case scenario::Geometry::in_track:
      g.geometry(ffsim::GEOMETRY_IN_TRACK);
      break;
    default:
      g.geometry(ffsim::GEOMETRY_PCO);
      break;
  }
  const bool slotted = !sc.slot.at_reference;
  put_slot(g, {slotted ? sc.slot.rho_m : 0.0, sc.slot.along_track_m, sc.slot.alpha0_rad,
               slotted ? alpha_dot_radps : 0.0, 0.0});
  g.virtual_chief(false);
  const auto& m = s.chief.mean;
  g.ref_a_m(m.a_m);
  g.ref_e(m.e);
  g.ref_i_rad(m.i_rad);
  g.ref_raan_rad(m.raan_rad);
  g.ref_argp_rad(m.argp_rad);
  g.ref_mean_anomaly_rad(m.mean_anomaly_rad);
  return g;
}
}  // namespace

GroundRunSummary run_ground(const scenario::Scenario& s, const GroundNodeOptions& o,
                            const std::atomic<bool>& stop) {
  Archive archive(o.archive_path);
  // A resumed ground (DESIGN §6: `ffsim run` restarts a crashed one with --resume) continues the archive it
  // finds, as the next session; a first one writes run_info.
  std::uint32_t session = 1;
  if (o.resume) {
    const auto prior = archive.run_info();
    const auto it = prior.find("ground_session");
    if (it == prior.end())
      throw RuntimeError(fmt::format("--resume: {} holds no run to resume (no run_info)", o.archive_path));
    session = static_cast<std::uint32_t>(std::stoul(it->second)) + 1;
    archive.set_run_info("ground_session", std::to_string(session));
    archive.commit();
    spdlog::warn("ground resumed: session {} on {}", session, o.archive_path);
  }
  RunInfo info;
  info.scenario = o.scenario_text;
  for (const auto& line : s.overrides) info.overrides += line + "\n";
  info.seed = s.seed;
  info.git_hash = o.git_hash;
  info.dds_versions = fmt::format("fastrtps {}", FASTRTPS_VERSION_STR);
  info.domain = o.domain_id;
  info.ground_session = 1;
  info.wall_start = utc_now();
  if (!o.resume) archive.write_run_info(info);

  bus::ParticipantOptions po;
  po.domain_id = o.domain_id;
  po.participant_id = o.participant_id;
  po.identity = {bus::ParticipantKind::ground, 0};
  po.multi_host = o.multi_host;
  po.qos_file = o.qos_file;
  bus::Participant participant(po);

  Inbox inbox;
  // The decision step the loop waits for; its telemetry wakes the loop (UINT64_MAX: no decisions).
  std::atomic<std::uint64_t> decision_due{std::numeric_limits<std::uint64_t>::max()};
  // Step-stamped receipts for the decision barrier: (sc_id, step) of Housekeeping and NavState.
  std::mutex seen_mutex;
  std::condition_variable seen_cv;
  std::set<std::pair<std::uint64_t, std::uint32_t>> hk_seen, nav_seen;
  const bus::EndpointOptions archive_qos{"", bus::QosRow::archive_reader};
  const bus::EndpointOptions nav_qos{"sc/*", bus::QosRow::archive_reader};  // every spacecraft's partition
  std::atomic<std::uint64_t> foreign{0};
  bus::Reader<ffsim::Housekeeping> hk_reader(
      participant, bus::topic::housekeeping,
      [&](const ffsim::Housekeeping& hk, const bus::SampleOrigin& origin) {
        if (!bus::spoken_by(origin, bus::ParticipantKind::spacecraft, hk.sc_id())) return void(++foreign);
        {
          std::lock_guard lock(seen_mutex);
          hk_seen.insert({hk.step(), hk.sc_id()});
        }
        seen_cv.notify_all();
        inbox.push(hk, hk.step() == decision_due.load());
      },
      archive_qos);
  bus::Reader<ffsim::NavState> nav_reader(
      participant, bus::topic::nav,
      [&](const ffsim::NavState& nav, const bus::SampleOrigin& origin) {
        if (!bus::spoken_by(origin, bus::ParticipantKind::spacecraft, nav.sc_id())) return void(++foreign);
        {
          std::lock_guard lock(seen_mutex);
          nav_seen.insert({nav.step(), nav.sc_id()});
        }
        seen_cv.notify_all();
        inbox.push(nav, nav.step() == decision_due.load());
      },
      nav_qos);
  bus::Reader<ffsim::ManeuverReport> maneuver_reader(
      participant, bus::topic::maneuver,
      [&](const ffsim::ManeuverReport& m, const bus::SampleOrigin& origin) {
        if (!bus::spoken_by(origin, bus::ParticipantKind::spacecraft, m.sc_id())) return void(++foreign);
        inbox.push(m, false);
      },
      archive_qos);
  bus::Reader<ffsim::TruthFrame> truth_reader(
      participant, bus::topic::truth,
      [&](const ffsim::TruthFrame& t, const bus::SampleOrigin& origin) {
        if (bus::spoken_by(origin, bus::ParticipantKind::world, 0)) inbox.push(t, false);
      },
      archive_qos);
  std::mutex status_mutex;
  FirstStatus first_status;
  std::vector<std::uint32_t> live;
  for (const auto& sc : s.spacecraft) live.push_back(sc.sc_id);
  bus::Reader<ffsim::StepStatus> status_reader(
      participant, bus::topic::step_status,
      [&](const ffsim::StepStatus& st, const bus::SampleOrigin& origin) {
        if (!bus::spoken_by(origin, bus::ParticipantKind::world, 0)) return;
        {
          std::lock_guard lock(status_mutex);
          live = st.live_ids();
        }
        first_status.set(st.step());
        seen_cv.notify_all();
        inbox.push(st, true);
      },
      archive_qos);
  std::set<std::uint32_t> lost;
  const bus::PeerCallbackScope on_peer(participant, [&](bus::PeerEvent event, const bus::PeerInfo& peer) {
    if (event == bus::PeerEvent::discovered || !peer.identity ||
        peer.identity->kind != bus::ParticipantKind::spacecraft)
      return;
    {
      std::lock_guard lock(seen_mutex);
      lost.insert(peer.identity->id);
    }
    seen_cv.notify_all();
  });

  // Playback (DESIGN §6): what the spacecraft and the world kept past our watermark, replayed to a resumed
  // ground; archived like the live samples (INSERT OR IGNORE: a sample both live and replayed is one row).
  bus::Reader<ffsim::Housekeeping> playback_hk(
      participant, bus::topic::playback_housekeeping,
      [&](const ffsim::Housekeeping& hk, const bus::SampleOrigin& origin) {
        if (!bus::spoken_by(origin, bus::ParticipantKind::spacecraft, hk.sc_id())) return void(++foreign);
        inbox.push(hk, false);
      },
      archive_qos);
  bus::Reader<ffsim::NavState> playback_nav(
      participant, bus::topic::playback_nav,
      [&](const ffsim::NavState& nav, const bus::SampleOrigin& origin) {
        if (!bus::spoken_by(origin, bus::ParticipantKind::spacecraft, nav.sc_id())) return void(++foreign);
        inbox.push(nav, false);
      },
      archive_qos);
  bus::Reader<ffsim::ManeuverReport> playback_maneuver(
      participant, bus::topic::playback_maneuver,
      [&](const ffsim::ManeuverReport& m, const bus::SampleOrigin& origin) {
        if (!bus::spoken_by(origin, bus::ParticipantKind::spacecraft, m.sc_id())) return void(++foreign);
        inbox.push(m, false);
      },
      archive_qos);
  bus::Reader<ffsim::TruthFrame> playback_truth(
      participant, bus::topic::playback_truth,
      [&](const ffsim::TruthFrame& t, const bus::SampleOrigin& origin) {
        if (bus::spoken_by(origin, bus::ParticipantKind::world, 0)) inbox.push(t, false);
      },
      archive_qos);
  bus::Reader<ffsim::StepStatus> playback_status(
      participant, bus::topic::playback_step_status,
      [&](const ffsim::StepStatus& st, const bus::SampleOrigin& origin) {
        if (bus::spoken_by(origin, bus::ParticipantKind::world, 0)) inbox.push(st, false);
      },
      archive_qos);
  bus::Reader<ffsim::CommandAck> ack_reader(
      participant, bus::topic::ack,
      [&](const ffsim::CommandAck& a, const bus::SampleOrigin& origin) {
        if (!bus::spoken_by(origin, bus::ParticipantKind::spacecraft, a.sc_id())) return void(++foreign);
        inbox.push(a, false);
      },
      nav_qos);
  // Operator requests wait for the next decision step (DESIGN §4 item 4); any console may ask.
  std::mutex requests_mutex;
  std::deque<PendingCommand> requests;
  bus::Reader<ffsim::OperatorRequest> request_reader(
      participant, bus::topic::console_request,
      [&](const ffsim::OperatorRequest& r, const bus::SampleOrigin& origin) {
        if (!bus::spoken_by(origin, bus::ParticipantKind::console, r.console_id())) return void(++foreign);
        std::lock_guard lock(requests_mutex);
        requests.push_back(PendingCommand{r.console_id(), r.request_id(), r.text().to_string(),
                                          fmt::format("console-{}", r.console_id())});
      });
  bus::Writer<ffsim::OperatorReply> reply_writer(participant, bus::topic::console_reply);
  std::map<std::uint32_t, std::unique_ptr<bus::Writer<ffsim::Command>>> command_writers;  // by sc_id
  for (const auto& sc : s.spacecraft) {
    command_writers[sc.sc_id] = std::make_unique<bus::Writer<ffsim::Command>>(
        participant, bus::topic::command, bus::EndpointOptions::for_spacecraft(sc.sc_id));
  }
  bus::Writer<ffsim::ChiefAssignment> chief_writer(participant, bus::topic::chief);
  bus::Writer<ffsim::FormationGuidance> guidance_writer(participant, bus::topic::guidance);
  bus::Writer<ffsim::GroundStep> ground_step_writer(participant, bus::topic::ground_step);
  bus::Writer<ffsim::ArchiveWatermark> watermark_writer(participant, bus::topic::watermark);
  bus::Writer<ffsim::Ready> ready_writer(participant, bus::topic::ready);

  // Step 0 decisions: the scenario's chief (epoch 1) and every slot (version 1), archived. A resumed ground
  // takes the ones in force from the archive and publishes them again (transient-local state: the same
  // samples, so nothing changes for the members that hold them).
  std::map<std::uint32_t, ffsim::FormationGuidance> guidance_in_force;  // by sc_id
  ffsim::ChiefAssignment chief;
  chief.formation_id(1);
  chief.epoch(1);
  chief.chief_id(s.initial_chief_id);
  chief.reason("initial");
  chief.decided_step(0);
  chief.effective_step(0);
  if (o.resume) chief = archive.last_chief_assignment(1).value_or(chief);
  chief_writer.write(chief);
  archive.insert(chief);
  // Fuel balancing by formation rotation (issue 6 item 3, book 8.8 and 10.5): every slot's phase advances at
  // the common rate from step 0, so every deputy spends equal time in the costly and the cheap phases.
  double alpha_dot_radps = 0.0;
  if (fuel_method(s) == FuelMethod::formation_rotation) {
    const auto rate = rotation_rate_radps(s);
    if (!rate) throw RuntimeError("formation rotation: " + rate.error().message);
    alpha_dot_radps = *rate;
    spdlog::info("formation rotation: α̇ = {:.6g}°/day", alpha_dot_radps * 86400.0 * 180.0 / std::numbers::pi);
  }
  for (const auto& sc : s.spacecraft) {
    auto g = initial_guidance(s, sc, alpha_dot_radps);
    if (o.resume) g = archive.last_guidance(sc.sc_id).value_or(g);
    guidance_writer.write(g);
    archive.insert(g);
    guidance_in_force[sc.sc_id] = g;
  }
  archive.commit();

  const auto ready_timeout = std::chrono::milliseconds(static_cast<int>(s.lockstep.ready_timeout_s * 1000));
  // A resumed ground joins a formation in flight: the live set of the world's StepStatus is what must match.
  std::uint64_t resume_step = 0;  // the step of the first StepStatus a resumed ground saw
  int n = static_cast<int>(s.spacecraft.size());
  if (o.resume) {
    if (status_reader.wait_for_matched(1, ready_timeout) < 1 ||
        !first_status.wait(ready_timeout, resume_step))
      throw bus::Timeout("--resume: no StepStatus from the world (is the run still going?)");
    std::lock_guard lock(status_mutex);
    n = static_cast<int>(live.size());
    spdlog::info("resuming at step {} with {} live spacecraft", resume_step, n);
  }
  std::vector<bus::MatchRequirement> req;
  req.push_back({"reader ffsim/tm/housekeeping", [&] { return hk_reader.matched(); }, n});
  req.push_back({"reader ffsim/formation/nav", [&] { return nav_reader.matched(); }, n});
  req.push_back({"reader ffsim/sim/truth", [&] { return truth_reader.matched(); }, 1});
  req.push_back({"reader ffsim/sim/step_status", [&] { return status_reader.matched(); }, 1});
  req.push_back({"writer ffsim/sim/ground_step", [&] { return ground_step_writer.matched(); }, 1});
  req.push_back({"writer ffsim/ground/chief", [&] { return chief_writer.matched(); }, n + 1});
  req.push_back({"reader ffsim/tm/playback/housekeeping", [&] { return playback_hk.matched(); }, n});
  req.push_back({"reader ffsim/tm/playback/nav", [&] { return playback_nav.matched(); }, n});
  req.push_back({"reader ffsim/tm/playback/truth", [&] { return playback_truth.matched(); }, 1});
  req.push_back({"reader ffsim/tm/ack", [&] { return ack_reader.matched(); }, n});
  req.push_back({"writer ffsim/ground/command (one per spacecraft)",
                 [&] {
                   int m = 0;
                   for (const auto& [id, w] : command_writers) m += std::min(w->matched(), 1);
                   return m;
                 },
                 n});
  ffsim::Ready ready;
  ready.kind(bus::to_wire(bus::ParticipantKind::ground));
  ready.id(0);
  ready.pid(static_cast<std::uint32_t>(::getpid()));
  ready.ground_session(session);
  bus::announce_ready(ready_writer, ready, req, ready_timeout);

  GroundRunSummary summary;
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
  if (period > 0) decision_due = next_decision;
  std::uint64_t last_commit_step = 0;
  const auto publish_watermarks = [&](const std::vector<Watermark>& moved) {
    for (const auto& w : moved) {
      ffsim::ArchiveWatermark m;
      m.sc_id(w.source);
      m.committed_step(w.committed_step);
      m.ground_session(session);
      watermark_writer.write(m);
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
  // The event table (DESIGN §6): the scenario's scripted events of step k and every member drop, archived
  // when the world's StepStatus of step k arrives (INSERT OR IGNORE keeps replays idempotent).
  std::set<std::pair<std::uint32_t, std::uint32_t>> drops_archived;  // (kind, id)
  const auto archive_step_events = [&](const ffsim::StepStatus& st) {
    for (const auto& e : s.events) {
      if (e.step != st.step()) continue;
      std::string detail = e.kind == scenario::EventKind::ground_command ? fmt::format("text={}", e.text)
                                                                         : fmt::format("sc={}", e.sc_id);
      if (e.value != 0.0) detail += fmt::format(" value={}", e.value);
      archive.insert(ArchiveEvent{st.step(), st.t(), "scenario", scenario::to_string(e.kind), detail});
    }
    for (const auto& d : st.dropped()) {
      if (!drops_archived.insert({d.kind(), d.id()}).second) continue;
      static constexpr const char* kReasons[] = {"unknown", "timeout", "participant_lost", "event", "exited"};
      const char* reason = d.reason() < std::size(kReasons) ? kReasons[d.reason()] : "unknown";
      archive.insert(ArchiveEvent{
          d.step(), st.t(), "world", "member_dropped",
          fmt::format("{}={} reason={}",
                      d.kind() == bus::to_wire(bus::ParticipantKind::spacecraft) ? "sc" : "member", d.id(),
                      reason)});
    }
  };
  // What the policies see (formation_snapshot.hpp): the latest telemetry per spacecraft, the drops.
  std::map<std::uint32_t, std::optional<HousekeepingTm>> latest_hk;
  std::map<std::uint32_t, std::optional<NavTm>> latest_nav;
  std::set<std::uint32_t> dropped_ids;
  std::vector<std::uint32_t> status_live = live;
  double status_t = 0.0;
  ffsim::ChiefAssignment chief_in_force = chief;
  std::uint32_t last_cmd_id = archive.max_cmd_id().value_or(0);
  // The scenario's ground_command events, carried out at the first decision step at or after their step.
  std::vector<const scenario::Event*> scripted;
  for (const auto& e : s.events)
    if (e.kind == scenario::EventKind::ground_command) scripted.push_back(&e);
  std::stable_sort(scripted.begin(), scripted.end(), [](auto* a, auto* b) { return a->step < b->step; });
  std::size_t scripted_done = 0;
  std::set<std::pair<std::uint32_t, std::uint32_t>> keep_out_pairs;  // pairs in alert at the last decision
  std::set<std::uint32_t> keep_out_safed;  // commanded to safe mode by keep-out (once each)
  std::string last_rotation_decline;       // the chief-rotation decline last archived (one event per change)
  const double reference_n_radps = std::sqrt(s.earth().mu_m3ps2 / std::pow(s.chief.mean.a_m, 3));
  const auto reply = [&](const PendingCommand& pc, std::uint8_t status, std::uint64_t effective,
                         const std::string& text) {
    if (pc.console_id == 0) return;
    ffsim::OperatorReply r;
    r.console_id(pc.console_id);
    r.request_id(pc.request_id);
    r.status(status);
    r.effective_step(effective);
    r.text(text.substr(0, 1024));
    reply_writer.write(r);
  };
  // Decision step k (DESIGN §4, §5): health, then the chief (chief lost → the healthiest spacecraft with the
  // most fuel, chief_policy.hpp), then the operator's and the scenario's commands in arrival order, then
  // keep-out (keep_out.hpp: the closing spacecraft of a predicted approach is commanded to safe mode).
  // Decisions are effective at k + 1 and delivered (acknowledged by every reader, the world among them)
  // before GroundStep(k) lets the world go on.
  const auto decide = [&](std::uint64_t k) {
    FormationSnapshot snap;
    snap.step = k;
    snap.t_s = static_cast<double>(k) * s.dt_s;
    snap.formation_id = chief_in_force.formation_id();
    snap.chief_id = chief_in_force.chief_id();
    snap.chief_epoch = chief_in_force.epoch();
    for (const auto& sc : s.spacecraft) {
      SpacecraftTelemetry tm;
      tm.sc_id = sc.sc_id;
      tm.in_live_set = std::find(status_live.begin(), status_live.end(), sc.sc_id) != status_live.end();
      tm.dropped = dropped_ids.contains(sc.sc_id);
      {
        std::lock_guard l(seen_mutex);
        tm.participant_present = !lost.contains(sc.sc_id);
      }
      tm.fuel_initial_kg = sc.fuel_kg;
      tm.isp_s = sc.isp_s;
      tm.hk = latest_hk[sc.sc_id];
      tm.nav = latest_nav[sc.sc_id];
      snap.spacecraft.push_back(tm);
    }
    const HealthReport health =
        assess_health(snap, HealthConfig{s.ground.housekeeping_stale_steps, s.ground.nav_healthy_sigma_m});
    bool wrote_chief = false, wrote_guidance = false;
    std::set<std::uint32_t> wrote_command;
    const auto publish_chief = [&](const ChiefDecision& d) {
      ffsim::ChiefAssignment a;
      a.formation_id(snap.formation_id);
      a.epoch(d.epoch);
      a.chief_id(d.chief_id);
      a.reason(d.reason);
      a.decided_step(k);
      a.effective_step(k + 1);
      chief_writer.write(a);
      archive.insert(a);
      archive.insert(ArchiveEvent{k, snap.t_s, "ground", "chief_assigned",
                                  fmt::format("epoch={} to={} from={} reason={} ({})", d.epoch, d.chief_id,
                                              snap.chief_id, d.reason, d.detail)});
      spdlog::info("k={} chief epoch {} → sc {} ({}: {})", k, d.epoch, d.chief_id, d.reason, d.detail);
      chief_in_force = a;
      snap.chief_id = d.chief_id;
      snap.chief_epoch = d.epoch;
      wrote_chief = true;
    };
    const auto issue_command = [&](std::uint32_t sc_id, SpacecraftMode mode, const std::string& text) {
      ffsim::Command c;
      c.sc_id(sc_id);
      c.cmd_id(++last_cmd_id);
      c.effective_step(k + 1);
      c.kind(command_kind(mode));
      c.text(text.substr(0, 128));
      command_writers.at(sc_id)->write(c);
      archive.insert_command(c, k);
      wrote_command.insert(sc_id);
      spdlog::info("k={} command {} to sc {}: {} (effective {})", k, c.cmd_id(), sc_id, text, k + 1);
      return c.cmd_id();
    };
    // New slots for every deputy from k + 1 (formation set): the phase stays continuous unless set.
    const auto set_formation = [&](const FormationSetCommand& f) -> std::pair<std::uint8_t, std::string> {
      if (s.formation.geometry != scenario::Geometry::pco && s.formation.geometry != scenario::Geometry::gco)
        return {ffsim::REPLY_REJECTED, "formation set: only PCO and GCO slots have ρ, phase and rotation"};
      std::optional<double> alpha_dot;
      if (f.rotation && !*f.rotation) alpha_dot = 0.0;
      if (f.rotation && *f.rotation) {
        const auto rate = rotation_rate_radps(s);
        if (!rate) return {ffsim::REPLY_REJECTED, "formation set --rotation: " + rate.error().message};
        alpha_dot = *rate;
      }
      for (const auto& p : f.phases) {
        const auto it = guidance_in_force.find(p.sc_id);
        if (it == guidance_in_force.end() || it->second.rho_m() == 0.0)
          return {ffsim::REPLY_REJECTED,
                  fmt::format("formation set --phase: sc {} has no slot to phase", p.sc_id)};
      }
      const double t_e = static_cast<double>(k + 1) * s.dt_s;
      int changed = 0;
      for (auto& [id, g] : guidance_in_force) {
        if (g.rho_m() == 0.0) continue;  // at the reference (the chief): no slot
        std::optional<double> phase;
        for (const auto& p : f.phases)
          if (p.sc_id == id) phase = p.alpha_deg * std::numbers::pi / 180.0;
        Slot slot = with_phase(slot_of(g), t_e, alpha_dot.value_or(g.alpha_dot_radps()), phase);
        if (f.rho_m) slot.rho_m = *f.rho_m;
        put_slot(g, slot);
        g.version(g.version() + 1);
        g.effective_step(k + 1);
        guidance_writer.write(g);
        archive.insert(g);
        ++changed;
      }
      wrote_guidance = wrote_guidance || changed > 0;
      return {ffsim::REPLY_OK,
              fmt::format("{} slot{} from step {}{}", changed, changed == 1 ? "" : "s", k + 1,
                          alpha_dot ? fmt::format(", α̇ = {:.6g}°/day",
                                                  *alpha_dot * 86400.0 * 180.0 / std::numbers::pi)
                                    : "")};
    };
    const auto execute = [&](const PendingCommand& pc) -> std::pair<std::uint8_t, std::string> {
      const auto parsed = parse_operator_command(pc.text);
      if (!parsed) return {ffsim::REPLY_ERROR, parsed.error().message};
      if (const auto* c = std::get_if<ChiefAssignCommand>(&*parsed)) {
        const ChiefDecision d = decide_chief(snap, health, {ChiefTrigger::operator_request, c->sc_id});
        if (d.outcome != ChiefOutcome::change) return {ffsim::REPLY_REJECTED, d.reason};
        publish_chief(d);
        return {ffsim::REPLY_OK,
                fmt::format("sc {} chief from step {} (epoch {})", d.chief_id, k + 1, d.epoch)};
      }
      if (const auto* c = std::get_if<ModeCommand>(&*parsed)) {
        const auto* h = health.find(c->sc_id);
        if (h == nullptr)
          return {ffsim::REPLY_REJECTED, fmt::format("sc {} is not in this formation", c->sc_id)};
        if (h->lost) return {ffsim::REPLY_REJECTED, fmt::format("sc {} is lost", c->sc_id)};
        const auto id = issue_command(c->sc_id, c->mode, to_text(*c));
        return {ffsim::REPLY_OK, fmt::format("command {}: sc {} mode {} from step {}", id, c->sc_id,
                                             mode_name(c->mode), k + 1)};
      }
      return set_formation(std::get<FormationSetCommand>(*parsed));
    };

    // A new chief: every slot is re-expressed about it (slots.hpp: slot_i − slot_new), so the formation keeps
    // its shape. The new chief sits at the reference (no chief maneuvers), the old one, if alive, takes
    // −slot_new.
    // After a chief loss this is the virtual chief (DESIGN §5): the formation reference stays where the lost
    // chief was, at −slot_new from the new chief, and the new chief keeps its own slot about it. (Keeping
    // slots about an inertial virtual chief, a propagated orbit, was tried: its absolute navigation — GNSS
    // with a 2 m common error — held the formation to 100–120 m only, at 3 × the Δv.) The guidance then
    // carries virtual_chief and, as its reference mean elements, the lost chief's from its last absolute
    // estimate.
    const auto reexpress_slots = [&](std::uint32_t new_chief, std::optional<std::uint32_t> lost_chief) {
      const auto at = guidance_in_force.find(new_chief);
      if (at == guidance_in_force.end()) return 0;
      const double t_e = static_cast<double>(k + 1) * s.dt_s;
      const Slot centre = slot_of(at->second);  // the new chief's slot about the reference
      std::optional<astro::formation::ReferenceOrbit> ref;
      if (lost_chief) {
        const auto* tm = snap.find(*lost_chief);
        if (tm && tm->nav && tm->nav->abs_valid) {
          if (auto r = astro::formation::reference_from_state(tm->nav->abs_eci, tm->nav->t_s, s.earth()))
            ref = *r;
        }
      }
      int slots = 0;
      for (auto& [id, g] : guidance_in_force) {
        if (lost_chief && id == *lost_chief) continue;
        Slot slot = slot_about(slot_of(g), centre, t_e);
        if (ref) slot = re_epoched(slot, ref->t_epoch_s);
        put_slot(g, slot);
        g.version(g.version() + 1);
        g.effective_step(k + 1);
        if (lost_chief) g.virtual_chief(true);
        if (ref) {
          g.ref_a_m(ref->mean.a_m);
          g.ref_e(ref->mean.e);
          g.ref_i_rad(ref->mean.i_rad);
          g.ref_raan_rad(ref->mean.raan_rad);
          g.ref_argp_rad(ref->mean.argp_rad);
          g.ref_mean_anomaly_rad(ref->mean.mean_anomaly_rad);
        }
        guidance_writer.write(g);
        archive.insert(g);
        ++slots;
      }
      wrote_guidance = wrote_guidance || slots > 0;
      if (lost_chief) {
        const std::string detail = fmt::format(
            "virtual chief at −slot of sc {} (ρ {:.1f} m, α {:.1f}°, along-track {:.1f} m): {} slots "
            "re-expressed "
            "about sc {} from step {}",
            new_chief, centre.rho_m, centre.alpha_at(t_e) * 180.0 / std::numbers::pi, centre.along_track_m,
            slots, new_chief, k + 1);
        spdlog::info("k={} {}", k, detail);
        archive.insert(ArchiveEvent{k, snap.t_s, "ground", "virtual_chief", detail});
      }
      return slots;
    };

    const std::uint32_t chief_before = snap.chief_id;
    const ChiefDecision d = decide_chief(snap, health, {ChiefTrigger::automatic, std::nullopt});
    if (d.outcome == ChiefOutcome::refuse) {
      spdlog::warn("k={} chief decision refused: {} ({})", k, d.reason, d.detail);
      archive.insert(ArchiveEvent{k, snap.t_s, "ground", "chief_refused", d.reason + ": " + d.detail});
    }
    if (d.outcome == ChiefOutcome::change) {
      publish_chief(d);
      if (d.reason == kReasonChiefLost) reexpress_slots(d.chief_id, chief_before);
    }

    std::vector<PendingCommand> todo;
    for (; scripted_done < scripted.size() && scripted[scripted_done]->step <= k; ++scripted_done)
      todo.push_back({0, 0, scripted[scripted_done]->text, "ground"});
    {
      std::lock_guard lock(requests_mutex);
      todo.insert(todo.end(), requests.begin(), requests.end());
      requests.clear();
    }
    for (const auto& pc : todo) {
      const auto [status, text] = execute(pc);
      static constexpr const char* kStatus[] = {"ok", "rejected", "error"};
      const std::string from = pc.console_id == 0 ? "scenario" : fmt::format("request={}", pc.request_id);
      archive.insert(ArchiveEvent{k, snap.t_s, pc.source, "operator_command",
                                  fmt::format("{} '{}' → {}: {}", from, pc.text, kStatus[status], text)});
      spdlog::log(status == ffsim::REPLY_OK ? spdlog::level::info : spdlog::level::warn,
                  "k={} {} '{}' → {}: {}", k, pc.source, pc.text, kStatus[status], text);
      reply(pc, status, status == ffsim::REPLY_OK ? k + 1 : 0, text);
    }

    // Fuel balancing by chief rotation (fuel_policy.hpp): a leader–follower formation swaps the chief in
    // place (the slots re-expressed about the new one, no Δv); a PCO/GCO's chief sits at the centre and would
    // have to move there, so such a swap is declined with its reason (an event when the outcome changes).
    if (fuel_method(s) == FuelMethod::chief_rotation) {
      const bool in_place = s.formation.geometry == scenario::Geometry::along_track ||
                            s.formation.geometry == scenario::Geometry::in_track;
      ChiefRotationConfig rc;
      rc.spread_threshold_kg = s.ground.chief_rotation_spread_kg;
      const auto r = decide_chief_rotation(
          snap, health, in_place ? SwapRelocation::re_reference : SwapRelocation::centre_chief,
          reference_n_radps, rc);
      std::string outcome;
      if (r.outcome == ChiefRotationOutcome::swap) {
        const std::uint32_t old_chief = snap.chief_id;
        const ChiefDecision swap = decide_chief(snap, health, {ChiefTrigger::fuel_balance, r.candidate_id});
        if (swap.outcome == ChiefOutcome::change) {
          publish_chief(swap);
          reexpress_slots(swap.chief_id, std::nullopt);
          archive.insert(ArchiveEvent{k, snap.t_s, "ground", "chief_rotation",
                                      fmt::format("sc {} → sc {}: {}", old_chief, swap.chief_id, r.detail)});
        } else {
          outcome = "refused: " + swap.reason;
        }
      } else if (r.outcome == ChiefRotationOutcome::decline) {
        outcome = r.reason;
      }
      if (!outcome.empty() && outcome != last_rotation_decline) {
        spdlog::warn("k={} chief rotation declined: {} ({})", k, outcome, r.detail);
        archive.insert(
            ArchiveEvent{k, snap.t_s, "ground", "chief_rotation_declined", outcome + ": " + r.detail});
      }
      last_rotation_decline = outcome;
    }

    // Keep-out: an event when a pair enters alert; its closing spacecraft is commanded to safe mode once.
    KeepOutConfig ko_cfg;
    ko_cfg.keep_out_m = s.ground.keep_out_m;
    ko_cfg.horizon_orbits = s.ground.keep_out_horizon_orbits;
    const KeepOutReport ko = monitor_keep_out(snap, health, reference_n_radps, ko_cfg);
    std::set<std::pair<std::uint32_t, std::uint32_t>> in_alert;
    for (const auto& a : ko.alerts) {
      in_alert.insert({a.sc_a, a.sc_b});
      if (!keep_out_pairs.contains({a.sc_a, a.sc_b})) {
        spdlog::warn("k={} keep-out: {}", k, a.detail);
        archive.insert(ArchiveEvent{k, snap.t_s, "ground", "keep_out", a.detail});
      }
      const auto* tm = snap.find(a.closing_id);
      const bool safe_now = tm && tm->hk && tm->hk->mode == SpacecraftMode::safe;
      if (!safe_now && keep_out_safed.insert(a.closing_id).second)
        issue_command(a.closing_id, SpacecraftMode::safe,
                      fmt::format("mode {} safe (keep-out {}-{})", a.closing_id, a.sc_a, a.sc_b));
    }
    keep_out_pairs = std::move(in_alert);

    const auto ack_wait = std::chrono::milliseconds(2000);
    if (wrote_chief && !chief_writer.wait_for_acknowledgments(ack_wait))
      spdlog::warn("k={} chief assignment not acknowledged by every reader within 2 s", k);
    if (wrote_guidance && !guidance_writer.wait_for_acknowledgments(ack_wait))
      spdlog::warn("k={} formation guidance not acknowledged by every reader within 2 s", k);
    for (const auto id : wrote_command)
      if (!command_writers.at(id)->wait_for_acknowledgments(ack_wait))
        spdlog::warn("k={} command to sc {} not acknowledged within 2 s", k, id);
  };
  // Highest step received per (table, spacecraft): the run's tail must be in before the ground leaves.
  std::map<std::uint32_t, std::uint64_t> last_hk, last_nav, last_truth;
  std::vector<std::uint32_t> final_live;
  auto note = [](std::map<std::uint32_t, std::uint64_t>& m, std::uint32_t id, std::uint64_t step) {
    auto [it, fresh] = m.try_emplace(id, step);
    if (!fresh) it->second = std::max(it->second, step);
  };
  const auto drain = [&](std::chrono::milliseconds wait) {
    for (auto& sample : inbox.take(wait)) {
      std::visit(
          [&](const auto& x) {
            using T = std::decay_t<decltype(x)>;
            if constexpr (std::is_same_v<T, ffsim::CommandAck>) {
              archive.insert_command_ack(x);
            } else {
              archive.insert(x);
            }
            if constexpr (std::is_same_v<T, ffsim::StepStatus>) {
              const bool newest = x.step() >= summary.last_step;  // a replayed one is older
              summary.last_step = std::max(summary.last_step, x.step());
              archive_step_events(x);
              for (const auto& d : x.dropped())
                if (d.kind() == bus::to_wire(bus::ParticipantKind::spacecraft)) dropped_ids.insert(d.id());
              if (newest) {
                status_live = x.live_ids();
                status_t = x.t();
              }
              if (x.final_step()) {
                summary.final_step_seen = true;
                final_live = x.live_ids();
              }
            } else if constexpr (std::is_same_v<T, ffsim::Housekeeping>) {
              note(last_hk, x.sc_id(), x.step());
              auto& tm = latest_hk[x.sc_id()];
              if (!tm || tm->step <= x.step()) {
                tm = HousekeepingTm{x.step(),
                                    static_cast<SpacecraftMode>(x.mode()),
                                    x.role() == ffsim::ROLE_CHIEF,
                                    x.fuel_kg(),
                                    x.mass_kg(),
                                    x.dv_used_mps(),
                                    x.nav_sigma_pos_m(),
                                    x.chief_id(),
                                    x.chief_epoch()};
              }
            } else if constexpr (std::is_same_v<T, ffsim::NavState>) {
              note(last_nav, x.sc_id(), x.step());
              auto& tm = latest_nav[x.sc_id()];
              if (!tm || tm->step <= x.step()) {
                const auto& p = x.rel_pos_lvlh_m();
                const auto& v = x.rel_vel_lvlh_mps();
                const auto& ap = x.abs_pos_eci_m();
                const auto& av = x.abs_vel_eci_mps();
                NavTm n;
                n.step = x.step();
                n.t_s = x.t();
                n.rel_valid = x.rel_valid();
                n.chief_id = x.chief_id();
                n.chief_epoch = x.chief_epoch();
                n.rel_pos_lvlh_m = astro::Vec3(p[0], p[1], p[2]);
                n.rel_vel_lvlh_mps = astro::Vec3(v[0], v[1], v[2]);
                n.abs_valid = x.abs_valid();
                n.abs_eci.pos_eci_m = astro::Vec3(ap[0], ap[1], ap[2]);
                n.abs_eci.vel_eci_mps = astro::Vec3(av[0], av[1], av[2]);
                tm = n;
              }
            } else if constexpr (std::is_same_v<T, ffsim::TruthFrame>) {
              for (const auto& one : x.spacecraft()) note(last_truth, one.sc_id(), x.step());
            }
          },
          sample);
    }
  };
  // Every live spacecraft's last-step telemetry and truth are in (samples of one writer arrive in order).
  const auto tail_complete = [&] {
    for (auto id : final_live) {
      for (const auto* m : {&last_hk, &last_nav, &last_truth}) {
        const auto it = m->find(id);
        if (it == m->end() || it->second < summary.last_step) return false;
      }
    }
    return true;
  };
  while (!stop && !summary.final_step_seen) {
    drain(std::chrono::milliseconds(20));
    // Decision barrier (DESIGN §4): Housekeeping and NavState of step k from every live spacecraft.
    if (period > 0) {
      std::unique_lock lock(seen_mutex);
      std::vector<std::uint32_t> expected;
      {
        std::lock_guard l2(status_mutex);
        expected = live;
      }
      auto complete = [&] {
        for (auto id : expected) {
          if (lost.contains(id)) continue;
          if (!hk_seen.contains({next_decision, id}) || !nav_seen.contains({next_decision, id})) return false;
        }
        return true;
      };
      if (complete()) {
        lock.unlock();
        drain(std::chrono::milliseconds(0));  // the step's telemetry into the snapshot
        decide(next_decision);
        ffsim::GroundStep gs;
        gs.step(next_decision);
        gs.ground_session(session);
        ground_step_writer.write(gs);
        spdlog::debug("ground step k={}", next_decision);
        next_decision += period;
        decision_due = next_decision;
        std::erase_if(hk_seen, [&](const auto& p) { return p.first < next_decision - period; });
        std::erase_if(nav_seen, [&](const auto& p) { return p.first < next_decision - period; });
      }
    }
    if (period == 0) {  // no decision steps: nothing can be carried out
      std::deque<PendingCommand> refused;
      {
        std::lock_guard lock(requests_mutex);
        refused.swap(requests);
      }
      for (const auto& pc : refused)
        reply(pc, ffsim::REPLY_REJECTED, 0,
              "this ground makes no decisions (ground.decision_period_steps is 0)");
    }
    if (summary.last_step >= last_commit_step + s.recorder.commit_period_steps) {
      publish_watermarks(archive.commit());
      last_commit_step = summary.last_step;
    }
  }
  // The final StepStatus can overtake telemetry still queued behind a lagging writer: drain until the tail of
  // every live spacecraft is in, bounded by the member timeout.
  const auto tail_deadline = Clock::now() + member_timeout;
  while (summary.final_step_seen && !tail_complete() && Clock::now() < tail_deadline) {
    drain(std::chrono::milliseconds(50));
  }
  if (summary.final_step_seen && !tail_complete())
    spdlog::warn("archive tail incomplete at the end of the run");
  {
    std::lock_guard lock(requests_mutex);
    for (const auto& pc : requests)
      reply(pc, ffsim::REPLY_ERROR, 0, "the run ended before the next decision step");
    requests.clear();
  }
  (void)reply_writer.wait_for_acknowledgments(std::chrono::milliseconds(500));
  drain(std::chrono::milliseconds(0));
  publish_watermarks(archive.commit());
  archive.set_run_info("wall_end", utc_now());
  archive.commit();
  if (foreign > 0) spdlog::warn("foreign samples rejected count={}", foreign.load());
  // The archive is committed: only the DDS teardown is left, which main bounds (base/teardown_deadline.hpp).
  if (o.on_loop_end) o.on_loop_end(summary.final_step_seen ? 0 : 1);
  return summary;
}

}  // namespace ffsim::ground
