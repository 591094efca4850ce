#include "ground/ground_node.hpp"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <ctime>
#include <deque>
#include <limits>
#include <map>
#include <mutex>
#include <set>
#include <thread>
#include <variant>

#include <fastrtps/config.h>
#include <fmt/core.h>
#include <spdlog/spdlog.h>

#include "ground/segment/archive.hpp"
#include "ground/segment/chief_policy.hpp"
#include "ground/segment/health.hpp"
#include "services/bus/endpoint.hpp"
#include "services/bus/ready.hpp"

namespace ffsim::ground {
namespace {
using Clock = std::chrono::steady_clock;
using Sample = std::variant<ffsim::Housekeeping, ffsim::NavState, ffsim::TruthFrame, ffsim::ManeuverReport,
                            ffsim::StepStatus>;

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

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

ffsim::FormationGuidance initial_guidance(const scenario::Scenario& s, const scenario::SpacecraftConfig& sc) {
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
  g.rho_m(sc.slot.at_reference ? 0.0 : sc.slot.rho_m);
  g.rho_cross_m(sc.slot.at_reference ? 0.0 : sc.slot.rho_m);
  g.along_track_m(sc.slot.along_track_m);
  g.alpha0_rad(sc.slot.alpha0_rad);
  g.alpha_dot_radps(0.0);
  g.virtual_chief(false);
  g.ref_t(0.0);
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
  RunInfo info;
  info.scenario = o.scenario_text;
  for (const auto& line : s.overrides) info.overrides += line + "\n";
  info.seed = s.seed;
  info.git_hash = o.git_hash;
  info.dds_versions = fmt::format("fastrtps {}", FASTRTPS_VERSION_STR);
  info.domain = o.domain_id;
  info.ground_session = 1;
  info.wall_start = utc_now();
  archive.write_run_info(info);

  bus::ParticipantOptions po;
  po.domain_id = o.domain_id;
  po.participant_id = 1;
  po.identity = {"ground", 0};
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
        if (!bus::spoken_by(origin, "sc", hk.sc_id())) return void(++foreign);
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
        if (!bus::spoken_by(origin, "sc", nav.sc_id())) return void(++foreign);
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
        if (!bus::spoken_by(origin, "sc", m.sc_id())) return void(++foreign);
        inbox.push(m, false);
      },
      archive_qos);
  bus::Reader<ffsim::TruthFrame> truth_reader(
      participant, bus::topic::truth,
      [&](const ffsim::TruthFrame& t, const bus::SampleOrigin& origin) {
        if (bus::spoken_by(origin, "world", 0)) inbox.push(t, false);
      },
      archive_qos);
  std::mutex status_mutex;
  std::vector<std::uint32_t> live;
  for (const auto& sc : s.spacecraft) live.push_back(sc.sc_id);
  bus::Reader<ffsim::StepStatus> status_reader(
      participant, bus::topic::step_status,
      [&](const ffsim::StepStatus& st, const bus::SampleOrigin& origin) {
        if (!bus::spoken_by(origin, "world", 0)) return;
        {
          std::lock_guard lock(status_mutex);
          live = st.live_ids();
        }
        seen_cv.notify_all();
        inbox.push(st, true);
      },
      archive_qos);
  std::set<std::uint32_t> lost;
  const bus::PeerCallbackScope on_peer(participant, [&](bus::PeerEvent event, const bus::PeerInfo& peer) {
    if (event == bus::PeerEvent::discovered || !peer.identity || peer.identity->kind != "sc") return;
    {
      std::lock_guard lock(seen_mutex);
      lost.insert(peer.identity->id);
    }
    seen_cv.notify_all();
  });

  bus::Writer<ffsim::ChiefAssignment> chief_writer(participant, bus::topic::chief);
  bus::Writer<ffsim::FormationGuidance> guidance_writer(participant, bus::topic::guidance);
  bus::Writer<ffsim::GroundStep> ground_step_writer(participant, bus::topic::ground_step);
  bus::Writer<ffsim::ArchiveWatermark> watermark_writer(participant, bus::topic::watermark);
  bus::Writer<ffsim::Ready> ready_writer(participant, bus::topic::ready);

  // Step 0 decisions: the scenario's chief (epoch 1) and every slot (version 1), archived.
  ffsim::ChiefAssignment chief;
  chief.formation_id(1);
  chief.epoch(1);
  chief.chief_id(s.initial_chief_id);
  chief.reason("initial");
  chief.decided_step(0);
  chief.effective_step(0);
  chief_writer.write(chief);
  archive.insert(chief);
  for (const auto& sc : s.spacecraft) {
    const auto g = initial_guidance(s, sc);
    guidance_writer.write(g);
    archive.insert(g);
  }
  archive.commit();

  const int n = static_cast<int>(s.spacecraft.size());
  const auto ready_timeout = std::chrono::milliseconds(static_cast<int>(s.lockstep.ready_timeout_s * 1000));
  std::vector<bus::MatchRequirement> req;
  req.push_back({"reader ffsim/tm/housekeeping", [&] { return hk_reader.matched(); }, n});
  req.push_back({"reader ffsim/formation/nav", [&] { return nav_reader.matched(); }, n});
  req.push_back({"reader ffsim/sim/truth", [&] { return truth_reader.matched(); }, 1});
  req.push_back({"reader ffsim/sim/step_status", [&] { return status_reader.matched(); }, 1});
  req.push_back({"writer ffsim/sim/ground_step", [&] { return ground_step_writer.matched(); }, 1});
  req.push_back({"writer ffsim/ground/chief", [&] { return chief_writer.matched(); }, n + 1});
  ffsim::Ready ready;
  ready.kind(ffsim::KIND_GROUND);
  ready.id(0);
  ready.pid(static_cast<std::uint32_t>(::getpid()));
  ready.ground_session(1);
  bus::announce_ready(ready_writer, ready, req, ready_timeout);

  GroundRunSummary summary;
  const auto member_timeout =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s.lockstep.member_timeout_s));
  const std::uint64_t period = s.ground.decision_period_steps;
  std::uint64_t next_decision = 0;
  if (period > 0) decision_due = next_decision;
  std::uint64_t last_commit_step = 0;
  const auto publish_watermarks = [&](const std::vector<Watermark>& moved) {
    for (const auto& w : moved) {
      ffsim::ArchiveWatermark m;
      m.sc_id(w.source);
      m.committed_step(w.committed_step);
      m.ground_session(1);
      watermark_writer.write(m);
    }
  };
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
      archive.insert(
          ArchiveEvent{d.step(), st.t(), "world", "member_dropped",
                       fmt::format("{}={} reason={}", d.kind() == ffsim::KIND_SPACECRAFT ? "sc" : "member",
                                   d.id(), reason)});
    }
  };
  // What the policies see (formation_snapshot.hpp): the latest telemetry per spacecraft, the drops.
  std::map<std::uint32_t, std::optional<HousekeepingTm>> latest_hk;
  std::map<std::uint32_t, std::optional<NavTm>> latest_nav;
  std::set<std::uint32_t> dropped_ids;
  std::vector<std::uint32_t> status_live = live;
  double status_t = 0.0;
  ffsim::ChiefAssignment chief_in_force = chief;
  // Decision step k (DESIGN §4, §5): health, then the chief (chief lost → the healthiest spacecraft with the
  // most fuel, chief_policy.hpp); a decision is effective at k + 1 and is delivered (acknowledged by every
  // reader, the world among them) before GroundStep(k) lets the world go on.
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
    const HealthReport health = assess_health(snap, HealthConfig{});
    const ChiefDecision d = decide_chief(snap, health, {ChiefTrigger::automatic, std::nullopt});
    if (d.outcome == ChiefOutcome::refuse) {
      spdlog::warn("k={} chief decision refused: {} ({})", k, d.reason, d.detail);
      archive.insert(ArchiveEvent{k, snap.t_s, "ground", "chief_refused", d.reason + ": " + d.detail});
    }
    if (d.outcome != ChiefOutcome::change) return;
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
    if (!chief_writer.wait_for_acknowledgments(std::chrono::milliseconds(2000)))
      spdlog::warn("k={} chief assignment not acknowledged by every reader within 2 s", k);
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
            archive.insert(x);
            using T = std::decay_t<decltype(x)>;
            if constexpr (std::is_same_v<T, ffsim::StepStatus>) {
              summary.last_step = std::max(summary.last_step, x.step());
              archive_step_events(x);
              for (const auto& d : x.dropped())
                if (d.kind() == ffsim::KIND_SPACECRAFT) dropped_ids.insert(d.id());
              status_live = x.live_ids();
              status_t = x.t();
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
                tm = NavTm{x.step(),
                           x.t(),
                           x.rel_valid(),
                           x.chief_id(),
                           x.chief_epoch(),
                           astro::Vec3(p[0], p[1], p[2]),
                           astro::Vec3(v[0], v[1], v[2])};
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
        gs.ground_session(1);
        ground_step_writer.write(gs);
        spdlog::debug("ground step k={}", next_decision);
        next_decision += period;
        decision_due = next_decision;
        std::erase_if(hk_seen, [&](const auto& p) { return p.first < next_decision - period; });
        std::erase_if(nav_seen, [&](const auto& p) { return p.first < next_decision - period; });
      }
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
  drain(std::chrono::milliseconds(0));
  publish_watermarks(archive.commit());
  archive.set_run_info("wall_end", utc_now());
  archive.commit();
  if (foreign > 0) spdlog::warn("foreign samples rejected count={}", foreign.load());
  return summary;
}

}  // namespace ffsim::ground
