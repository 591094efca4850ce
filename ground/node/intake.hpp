#pragma once
// What the ground's readers do with a sample and what the archive thread does with it (DESIGN §4, §6), moved
// out of ground_node.cpp so the fuzz target tests/fuzz/fuzz_ground_intake.cpp drives the same code: the
// callbacks (who spoke, whether the sample is well formed and in range) fill Receipts; the Ledger archives
// what the loop takes from the Inbox and keeps the decision snapshot. A rejected sample is counted and logged.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <iterator>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <fmt/core.h>
#include <spdlog/spdlog.h>

#include "ground/archive/archive.hpp"
#include "ground/core/ground_core.hpp"
#include "ground/node/ground_node.hpp"
#include "ground/node/wire.hpp"
#include "services/bus/endpoint.hpp"
#include "services/bus/identity.hpp"
#include "services/bus/reflect/well_formed.hpp"
#include "services/bus/rejection.hpp"

namespace ffsim::ground {

// What a sample may name: the scenario's spacecraft and steps.
struct IntakeLimits {
  std::set<std::uint32_t> ids;
  std::uint64_t steps = 0;
  static IntakeLimits of(const scenario::Scenario& s) {
    IntakeLimits limits;
    for (const auto& sc : s.spacecraft) limits.ids.insert(sc.sc_id);
    limits.steps = s.steps();
    return limits;
  }
  std::optional<std::string> no_spacecraft(const char* what, std::uint32_t id) const {
    if (ids.contains(id)) return std::nullopt;
    return std::string(what) + " " + std::to_string(id) + " is no spacecraft of the scenario";
  }
  std::optional<std::string> past_the_run(std::uint64_t step) const {
    if (step < steps) return std::nullopt;
    return "step " + std::to_string(step) + " past the run's " + std::to_string(steps) + " steps";
  }
  // Why a sample is not acted on: ill formed (reflect::ill_formed), or naming a spacecraft or step the run
  // does not have; nothing when it may be.
  template <class T>
  std::optional<std::string> fault(const T& x) const {
    auto f = reflect::ill_formed(x);
    if constexpr (requires { x.sc_id(); })
      if (!f) f = no_spacecraft("sc_id", x.sc_id());
    if constexpr (requires { x.step(); })
      if (!f) f = past_the_run(x.step());
    if constexpr (std::is_same_v<T, ffsim::TruthFrame>)
      for (const auto& one : x.spacecraft())
        if (!f) f = no_spacecraft("truth sc_id", one.sc_id());
    if constexpr (std::is_same_v<T, ffsim::StepStatus>) {
      for (const auto id : x.live_ids())
        if (!f) f = no_spacecraft("live id", id);
      for (const auto& d : x.dropped())
        if (!f && d.kind() == bus::to_wire(bus::ParticipantKind::spacecraft))
          f = no_spacecraft("dropped id", d.id());
    }
    return f;
  }
};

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
  // Wakes the loop for what is queued (a push that must first be counted elsewhere: Receipts).
  void wake() { cv_.notify_one(); }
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
    const auto until = std::chrono::steady_clock::now() + timeout;
    std::unique_lock lock(mutex_);
    while (!step_ && !stop && std::chrono::steady_clock::now() < until)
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
  std::atomic<std::uint64_t> rejected{0};  // ill formed or out of range (the first few are logged)
  IntakeLimits limits;                     // set before the readers exist
  FirstStatus first_status;
  // The world has begun step `reached` (its StepStatus of reached − 1 is in): a decision step is never
  // decided before the world reaches it, whatever telemetry is (not) there.
  std::atomic<std::uint64_t> reached{0};
  std::atomic<std::chrono::steady_clock::rep> last_status_at{0};  // steady_clock time of the last StepStatus
  std::atomic<bool> world_lost{false};                            // the world's participant left
  std::atomic<bool> peer_returned{false};  // a source's participant came back: watermarks go out again
  mutable std::mutex mutex;                // guards everything below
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
  // Counts and logs (the first few) a sample the limits reject; true when it is one.
  template <class T>
  bool reject(const char* topic, const T& x) {
    return bus::count_rejection(topic, limits.fault(x), rejected);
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

// The readers' callbacks: a sample counts only from the participant entitled to it (bus::spoken_by).
template <class T>
auto from_spacecraft(Receipts& rx) {
  return [&rx](const T& x, const bus::SampleOrigin& origin) {
    if (!bus::spoken_by(origin, bus::ParticipantKind::spacecraft, x.sc_id())) return void(++rx.foreign);
    if (rx.reject(reflect::type_traits<T>::name.data(), x)) return;
    rx.inbox.push(x, false);
  };
}
template <class T>
auto from_world(Receipts& rx) {
  return [&rx](const T& x, const bus::SampleOrigin& origin) {
    if (!bus::spoken_by(origin, bus::ParticipantKind::world, 0) ||
        rx.reject(reflect::type_traits<T>::name.data(), x))
      return;
    rx.inbox.push(x, false);
  };
}
template <class T>
auto on_telemetry(Receipts& rx, std::set<std::pair<std::uint64_t, std::uint32_t>> Receipts::*seen) {
  return [&rx, seen](const T& x, const bus::SampleOrigin& origin) {
    if (!bus::spoken_by(origin, bus::ParticipantKind::spacecraft, x.sc_id())) return void(++rx.foreign);
    if (rx.reject(reflect::type_traits<T>::name.data(), x)) return;
    // In the inbox before it counts for the barrier: the loop, seeing the step complete, drains the inbox into
    // the snapshot, and must find this sample there.
    rx.inbox.push(x, false);
    rx.seen(rx.*seen, x.step(), x.sc_id());
    if (x.step() == rx.decision_due.load()) rx.inbox.wake();
  };
}
inline auto on_status(Receipts& rx) {
  return [&rx](const ffsim::StepStatus& st, const bus::SampleOrigin& origin) {
    if (!bus::spoken_by(origin, bus::ParticipantKind::world, 0) || rx.reject("ffsim::StepStatus", st)) return;
    // In the inbox before `reached` moves (as for telemetry above): the snapshot of a decision step takes
    // the live set and the drops of the StepStatus just before it.
    rx.inbox.push(st, false);
    {
      std::lock_guard lock(rx.mutex);
      rx.live = st.live_ids();
    }
    if (st.step() + 1 > rx.reached.load()) rx.reached = st.step() + 1;
    rx.last_status_at = std::chrono::steady_clock::now().time_since_epoch().count();
    rx.first_status.set(st.step());
    rx.inbox.wake();
  };
}
inline auto on_request(Receipts& rx) {
  return [&rx](const ffsim::OperatorRequest& r, const bus::SampleOrigin& origin) {
    if (!bus::spoken_by(origin, bus::ParticipantKind::console, r.console_id())) return void(++rx.foreign);
    if (rx.reject("ffsim::OperatorRequest", r)) return;
    std::lock_guard lock(rx.mutex);
    rx.requests.push_back({r.console_id(), r.request_id(), r.text().to_string()});
  };
}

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

}  // namespace ffsim::ground
