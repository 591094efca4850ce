#pragma once
// What a source keeps for a ground that restarts (DESIGN §6, issue 6 item 4, issue 15 item 1): every sample it
// wrote past the ground's ArchiveWatermark, and, once a ground of a new session announces its watermark, a
// replay of them in bounded chunks on ffsim/tm/playback/*. It never forgets an unarchived sample on its own:
// full() says the bound (`max_steps`, scenario recorder.max_steps) is reached, and the lockstep waits for the
// watermark (the world holds the next step: services/bus/backpressure.hpp). Only forget_unarchived() drops,
// and it counts what it dropped (lost()).
// No DDS here: the node writes what replay_some() hands it. Not thread-safe: the lockstep thread owns it.
//
// Chunks: playback writers are KEEP_LAST 256 per instance (services/bus/qos_table.hpp), and a reliable
// KEEP_LAST writer drops its oldest sample once its history is full, acknowledged or not; so the node writes
// a chunk only once the previous one is acknowledged, and a chunk is far below 256.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <limits>
#include <utility>

namespace ffsim::bus {

// ArchiveWatermark.committed_step of a source with nothing committed yet (a resumed ground announcing its
// session before the first commit of that source).
inline constexpr std::uint64_t kNothingCommitted = std::numeric_limits<std::uint64_t>::max();

// Samples a recorder dropped although they were not archived: how many, and the steps they span.
struct LostSamples {
  std::size_t count = 0;
  std::uint64_t first_step = 0;
  std::uint64_t last_step = 0;
  void add(const LostSamples& o) {
    if (o.count == 0) return;
    first_step = count == 0 ? o.first_step : std::min(first_step, o.first_step);
    last_step = count == 0 ? o.last_step : std::max(last_step, o.last_step);
    count += o.count;
  }
};

template <class T>
class Recorder {
 public:
  explicit Recorder(std::uint64_t max_steps) : max_steps_(max_steps) {}

  // A sample of `step` (steps never decrease). Never drops anything: see full().
  void keep(const T& sample, std::uint64_t step) { kept_.emplace_back(step, sample); }
  // Steps from the oldest sample kept up to `next_step` (excluded); 0 when nothing is kept.
  std::uint64_t backlog_steps(std::uint64_t next_step) const {
    return kept_.empty() || next_step < kept_.front().first ? 0 : next_step - kept_.front().first;
  }
  // What is kept spans max_steps steps before `next_step`: keeping a sample of it would exceed the bound.
  bool full(std::uint64_t next_step) const { return backlog_steps(next_step) >= max_steps_; }
  // Everything up to and including `step` is in the archive.
  void committed(std::uint64_t step) {
    while (!kept_.empty() && kept_.front().first <= step) pop_front();
  }
  // Drops everything kept (the archive will never have it) and counts it in lost().
  LostSamples forget_unarchived() {
    const LostSamples now = unarchived();
    lost_.add(now);
    kept_.clear();
    cursor_ = 0;
    replaying_ = false;
    return now;
  }
  // What is kept now, as a loss if it were dropped.
  LostSamples unarchived() const {
    if (kept_.empty()) return {};
    return {kept_.size(), kept_.front().first, kept_.back().first};
  }
  const LostSamples& lost() const { return lost_; }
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
  std::uint64_t max_steps() const { return max_steps_; }

 private:
  void pop_front() {
    kept_.pop_front();
    if (cursor_ > 0) --cursor_;
  }
  std::uint64_t max_steps_;
  std::deque<std::pair<std::uint64_t, T>> kept_;
  std::size_t cursor_ = 0;
  bool replaying_ = false;
  LostSamples lost_;
};

}  // namespace ffsim::bus
