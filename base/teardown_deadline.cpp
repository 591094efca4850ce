#include "base/teardown_deadline.hpp"

#include <condition_variable>
#include <cstdlib>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include <spdlog/spdlog.h>

namespace ffsim {

struct TeardownState {
  std::mutex mutex;
  std::condition_variable changed;
  std::optional<std::chrono::steady_clock::time_point> armed_at;
  int armed_code = 0;
  bool done = false;
  int result = 0;
  std::exception_ptr error;
  TeardownDeadline deadline;
  TeardownState() { deadline.state_ = this; }
};

void TeardownDeadline::arm(int exit_code) {
  {
    std::lock_guard lock(state_->mutex);
    if (!state_->armed_at) state_->armed_at = std::chrono::steady_clock::now();
    state_->armed_code = exit_code;
  }
  state_->changed.notify_all();
}

TeardownOutcome run_with_teardown_deadline(const std::function<int(TeardownDeadline&)>& node,
                                           std::chrono::milliseconds limit) {
  // Shared with the worker: it may outlive this call when the teardown overruns.
  auto state = std::make_shared<TeardownState>();
  std::thread worker([state, node] {
    int result = 1;
    std::exception_ptr error;
    try {
      result = node(state->deadline);
    } catch (...) {
      error = std::current_exception();
    }
    {
      std::lock_guard lock(state->mutex);
      state->done = true;
      state->result = result;
      state->error = error;
    }
    state->changed.notify_all();
  });
  std::unique_lock lock(state->mutex);
  for (;;) {
    if (state->done) break;
    if (!state->armed_at) {
      state->changed.wait(lock);
      continue;
    }
    const auto until = *state->armed_at + limit;
    if (state->changed.wait_until(lock, until, [&] { return state->done; })) break;
    const int code = state->armed_code;
    lock.unlock();
    worker.detach();
    spdlog::error("DDS teardown still running after {} ms: exiting {}", limit.count(), code);
    return {code, true};
  }
  lock.unlock();
  worker.join();
  if (state->error) std::rethrow_exception(state->error);
  return {state->result, false};
}

int exit_code_after_teardown(const TeardownOutcome& outcome) {
  if (outcome.overran) {
    spdlog::shutdown();
    std::_Exit(outcome.exit_code);
  }
  return outcome.exit_code;
}

}  // namespace ffsim
