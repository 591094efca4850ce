#pragma once
// What a source keeps for a ground that restarts (DESIGN §6, issue 6 item 4): every sample it wrote past the
// ground's ArchiveWatermark, at most `max_steps` steps of them (scenario recorder.max_steps), and, once a
// ground of a new session announces its watermark, a replay of them in bounded chunks on ffsim/tm/playback/*.
// No DDS here: the node writes what replay_some() hands it. Not thread-safe: the lockstep thread owns it.
//
// Chunks: playback writers are KEEP_LAST 256 per instance (services/bus/qos_table.hpp), and a reliable
// KEEP_LAST writer drops its oldest sample once its history is full, acknowledged or not; so the node writes
// a chunk only once the previous one is acknowledged, and a chunk is far below 256.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <limits>
#include <utility>

namespace ffsim::bus {

// ArchiveWatermark.committed_step of a source with nothing committed yet (a resumed ground announcing its
// session before the first commit of that source).
inline constexpr std::uint64_t kNothingCommitted = std::numeric_limits<std::uint64_t>::max();

template <class T>
class Recorder {
 public:
  explicit Recorder(std::uint64_t max_steps) : max_steps_(max_steps) {}

  // A sample of `step` (steps never decrease); the oldest beyond max_steps are forgotten.
  void keep(const T& sample, std::uint64_t step) {
    kept_.emplace_back(step, sample);
    while (!kept_.empty() && kept_.front().first + max_steps_ <= step) pop_front();
  }
  // Everything up to and including `step` is in the archive.
  void committed(std::uint64_t step) {
    while (!kept_.empty() && kept_.front().first <= step) pop_front();
  }
  // Replays everything kept from the beginning (a ground with a new session).
  void start_replay() {
    cursor_ = 0;
    replaying_ = true;
  }
  bool replaying() const { return replaying_ && cursor_ < kept_.size(); }
  // Hands the next at most `max` samples to write(const T&); returns how many.
  template <class Write>
  std::size_t replay_some(std::size_t max, Write&& write) {
    std::size_t n = 0;
    for (; replaying_ && cursor_ < kept_.size() && n < max; ++cursor_, ++n) write(kept_[cursor_].second);
    if (cursor_ >= kept_.size()) replaying_ = false;
    return n;
  }
  std::size_t size() const { return kept_.size(); }

 private:
  void pop_front() {
    kept_.pop_front();
    if (cursor_ > 0) --cursor_;
  }
  std::uint64_t max_steps_;
  std::deque<std::pair<std::uint64_t, T>> kept_;
  std::size_t cursor_ = 0;
  bool replaying_ = false;
};

}  // namespace ffsim::bus
