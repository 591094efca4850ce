#pragma once
// Back-pressure of the lossless archive (DESIGN §4, §6; issue 15 item 1): a source never drops a sample the
// ground has not archived, so the lockstep must not outrun the archive by more than what a source keeps
// (recorder.max_steps). The world is the clock: before step k it reads every source's ArchiveWatermark (its
// own, WORLD_SOURCE_ID, and each live spacecraft's; all on ffsim/ground/watermark) and holds step k while a
// source has max_steps steps or more past its watermark. A source writes one sample of each kept topic per
// step, steps 0..k−1 before step k, so the world knows every backlog without asking the spacecraft.
// Pure and thread-safe: the node feeds it the watermarks from the middleware thread.
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <span>

#include "services/bus/recorder.hpp"

namespace ffsim::bus {

// Steps 0..written−1 written, everything up to `committed` archived (kNothingCommitted: nothing yet).
inline std::uint64_t backlog_steps(std::uint64_t written, std::uint64_t committed) {
  if (committed == kNothingCommitted) return written;
  return written > committed + 1 ? written - committed - 1 : 0;
}

struct FullSource {
  std::uint32_t source = 0;          // sc_id, or WORLD_SOURCE_ID
  std::uint64_t backlog_steps = 0;   // steps written past its watermark
  std::uint64_t committed_step = 0;  // its watermark (kNothingCommitted: none)
};

class WatermarkBoard {
 public:
  void put(std::uint32_t source, std::uint64_t committed_step) {
    std::lock_guard lock(mutex_);
    committed_[source] = committed_step;
  }
  std::uint64_t committed(std::uint32_t source) const {
    std::lock_guard lock(mutex_);
    const auto it = committed_.find(source);
    return it == committed_.end() ? kNothingCommitted : it->second;
  }
  // The first of `sources` whose backlog, with steps 0..written−1 written, has reached max_steps.
  std::optional<FullSource> first_full(std::span<const std::uint32_t> sources, std::uint64_t written,
                                       std::uint64_t max_steps) const {
    for (const auto s : sources) {
      const auto c = committed(s);
      if (const auto b = backlog_steps(written, c); b >= max_steps) return FullSource{s, b, c};
    }
    return std::nullopt;
  }

 private:
  mutable std::mutex mutex_;
  std::map<std::uint32_t, std::uint64_t> committed_;
};

}  // namespace ffsim::bus
