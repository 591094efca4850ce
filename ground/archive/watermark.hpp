#pragma once
// Archive watermarks (DESIGN §6, issue 6 item 4): per source, the highest step S such that every step <= S of
// that source is committed. The ground publishes S as ArchiveWatermark; the source keeps and replays what
// lies past it after a ground restart. Pure bookkeeping, no SQLite: the archive feeds it the parts it
// committed.
//
// A spacecraft step is complete when every required part (Housekeeping, and NavState with its range links,
// whatever their number) is committed. A world step (source WORLD_SOURCE_ID) is complete when
// its StepStatus is committed and a TruthState for every spacecraft live in it. Steps count from 0; a
// restored watermark resumes at S + 1. Parts of steps at or below the watermark are ignored.
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <vector>

namespace ffsim::ground {

struct Watermark {
  std::uint32_t source;  // sc_id, or WORLD_SOURCE_ID
  std::uint64_t committed_step;
  bool operator==(const Watermark&) const = default;
};

namespace part {
inline constexpr std::uint8_t housekeeping = 1;
inline constexpr std::uint8_t nav = 2;
inline constexpr std::uint8_t all_spacecraft = housekeeping | nav;
}  // namespace part

class WatermarkTracker {
 public:
  explicit WatermarkTracker(std::uint8_t spacecraft_parts = part::all_spacecraft);

  // A watermark read back from the archive (restarted ground).
  void restore(std::uint32_t source, std::uint64_t committed_step);

  void mark_spacecraft(std::uint32_t sc_id, std::uint64_t step, std::uint8_t parts);
  void mark_world_status(std::uint64_t step, const std::vector<std::uint32_t>& live_ids);
  void mark_world_truth(std::uint64_t step, std::uint32_t sc_id);

  // Moves every source's watermark as far as its complete steps go; returns the ones that moved.
  std::vector<Watermark> advance();

  std::optional<std::uint64_t> committed_step(std::uint32_t source) const;
  std::vector<Watermark> all() const;  // sources with a watermark, by source

 private:
  struct SpacecraftSource {
    std::uint64_t next = 0;  // first step not yet complete
    std::map<std::uint64_t, std::uint8_t> parts;
  };
  struct WorldStep {
    bool status = false;
    std::vector<std::uint32_t> live;
    std::set<std::uint32_t> truth;
  };
  struct WorldSource {
    std::uint64_t next = 0;
    std::map<std::uint64_t, WorldStep> steps;
  };

  std::uint8_t required_;
  std::map<std::uint32_t, SpacecraftSource> spacecraft_;
  WorldSource world_;
};

}  // namespace ffsim::ground
