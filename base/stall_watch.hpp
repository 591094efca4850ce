#pragma once
// Whether this process stood still lately (SIGSTOP, a host stall): a thread ticks every 100 ms, and a tick that
// took over a second means the whole process was stopped. After such a gap the middleware's lease checks and a
// node's own deadlines fire before it hears from anyone again: the silence was its own, not its peers' (issue 15
// item 7, the fault suite's SIGSTOP trials). Thread-safe.
#include <chrono>
#include <mutex>
#include <optional>
#include <stop_token>
#include <thread>

namespace ffsim {

class StallWatch {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr auto kTick = std::chrono::milliseconds(100);
  static constexpr auto kGap = std::chrono::seconds(1);

  StallWatch()
      : thread_([this](std::stop_token stop) {
          while (!stop.stop_requested()) {
            std::this_thread::sleep_for(kTick);
            const auto now = Clock::now();
            std::lock_guard lock(mutex_);
            if (now - tick_ > kGap) {
              gap_ = now - tick_;
              woke_ = now;
            }
            tick_ = now;
          }
        }) {}

  // The watch has not ticked for over kGap: the process is standing still right now (seen by a thread that
  // was resumed before the watch's own).
  bool stalled_now() const {
    std::lock_guard lock(mutex_);
    return Clock::now() - tick_ > kGap;
  }
  // The last stop that ended within `window` of now: how long it lasted.
  std::optional<Clock::duration> ended_within(Clock::duration window) const {
    std::lock_guard lock(mutex_);
    if (gap_ > Clock::duration::zero() && Clock::now() - woke_ < window) return gap_;
    return std::nullopt;
  }

 private:
  mutable std::mutex mutex_;
  Clock::time_point tick_ = Clock::now();
  Clock::duration gap_{0};
  Clock::time_point woke_{};
  std::jthread thread_;  // last: it uses the members above
};

}  // namespace ffsim
