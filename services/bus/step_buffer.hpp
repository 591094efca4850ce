#pragma once
// A buffer of step-stamped samples keyed by (id, step), with bounded waits for a given step (DESIGN §4).
// DDS does not order samples across writers or topics, so lockstep code never relies on arrival order: a
// reader callback puts every sample here and the step loop waits for exactly the (id, step) pairs it needs.
// Thread safety: every member may be called from any thread (listener threads put, the step loop waits); at
// most one thread waits at a time. A put wakes the waiter only when the last sample it waits for arrives, not
// once per sample (one context switch per step instead of one per peer).
#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <span>
#include <utility>
#include <vector>

namespace ffsim::bus {

template <class T>
class StepBuffer {
 public:
  using Clock = std::chrono::steady_clock;

  struct Gathered {
    std::vector<std::pair<std::uint32_t, T>> samples;  // in the order of the ids asked for
    std::vector<std::uint32_t> missing;                // ids still absent when the wait ended
  };

  // Stores a sample; a second sample for the same (id, step) replaces the first. False: the step is before
  // the floor (drop_before), and the sample is not kept.
  bool put(std::uint32_t id, std::uint64_t step, T sample) {
    bool complete = false;
    {
      std::lock_guard lock(mutex_);
      if (step < floor_) return false;
      const bool fresh = samples_.insert_or_assign(Key{step, id}, std::move(sample)).second;
      if (fresh && waiting_ && step == want_step_ && std::find(want_.begin(), want_.end(), id) != want_.end())
        complete = --want_missing_ == 0;
    }
    if (complete) changed_.notify_all();
    return true;
  }

  // Wakes waiters so that they re-evaluate their give-up predicate (e.g. after a member was dropped).
  void wake() { changed_.notify_all(); }

  std::optional<T> try_get(std::uint32_t id, std::uint64_t step) const {
    std::lock_guard lock(mutex_);
    const auto it = samples_.find(Key{step, id});
    if (it == samples_.end()) return std::nullopt;
    return it->second;
  }

  // Waits until (id, step) is present or the deadline passes.
  std::optional<T> wait_for(std::uint32_t id, std::uint64_t step, Clock::time_point deadline) {
    std::unique_lock lock(mutex_);
    const Key key{step, id};
    const std::uint32_t ids[] = {id};
    const Wanted wanted(*this, ids, step);
    changed_.wait_until(lock, deadline, [&] { return samples_.contains(key); });
    const auto it = samples_.find(key);
    if (it == samples_.end()) return std::nullopt;
    return it->second;
  }

  // Waits until every id has a sample at `step`, the deadline passes, or give_up(id) says an id need not be
  // awaited any more (it is then reported missing at once).
  Gathered wait_for_all(std::span<const std::uint32_t> ids, std::uint64_t step, Clock::time_point deadline,
                        const std::function<bool(std::uint32_t)>& give_up = {}) {
    std::unique_lock lock(mutex_);
    auto settled = [&] {
      for (auto id : ids) {
        if (!samples_.contains(Key{step, id}) && !(give_up && give_up(id))) return false;
      }
      return true;
    };
    const Wanted wanted(*this, ids, step);
    changed_.wait_until(lock, deadline, settled);
    Gathered out;
    for (auto id : ids) {
      const auto it = samples_.find(Key{step, id});
      if (it == samples_.end()) {
        out.missing.push_back(id);
      } else {
        out.samples.emplace_back(id, it->second);
      }
    }
    return out;
  }

  // Forgets every sample stamped before `step` and refuses late ones from then on.
  void drop_before(std::uint64_t step) {
    std::lock_guard lock(mutex_);
    floor_ = std::max(floor_, step);
    samples_.erase(samples_.begin(), samples_.lower_bound(Key{step, 0}));
  }

  std::size_t size() const {
    std::lock_guard lock(mutex_);
    return samples_.size();
  }

 private:
  using Key = std::pair<std::uint64_t, std::uint32_t>;  // (step, id): ordered by step for drop_before

  // What the waiting thread waits for, registered under the mutex for the span of one wait.
  class Wanted {
   public:
    Wanted(StepBuffer& b, std::span<const std::uint32_t> ids, std::uint64_t step) : b_(b) {
      b_.waiting_ = true;
      b_.want_step_ = step;
      b_.want_.assign(ids.begin(), ids.end());
      b_.want_missing_ = 0;
      for (auto id : ids) b_.want_missing_ += b_.samples_.contains(Key{step, id}) ? 0 : 1;
    }
    ~Wanted() { b_.waiting_ = false; }
    Wanted(const Wanted&) = delete;
    Wanted& operator=(const Wanted&) = delete;

   private:
    StepBuffer& b_;
  };

  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::map<Key, T> samples_;
  std::uint64_t floor_ = 0;
  bool waiting_ = false;
  std::uint64_t want_step_ = 0;
  std::vector<std::uint32_t> want_;
  std::size_t want_missing_ = 0;
};

}  // namespace ffsim::bus
