#include "ground/archive/watermark.hpp"

#include <algorithm>

#include "ground.h"

namespace ffsim::ground {

WatermarkTracker::WatermarkTracker(std::uint8_t spacecraft_parts) : required_(spacecraft_parts) {}

void WatermarkTracker::restore(std::uint32_t source, std::uint64_t committed_step) {
  if (source == WORLD_SOURCE_ID) {
    world_.next = std::max(world_.next, committed_step + 1);
    world_.steps.erase(world_.steps.begin(), world_.steps.lower_bound(world_.next));
    return;
  }
  auto& sc = spacecraft_[source];
  sc.next = std::max(sc.next, committed_step + 1);
  sc.parts.erase(sc.parts.begin(), sc.parts.lower_bound(sc.next));
}

void WatermarkTracker::mark_spacecraft(std::uint32_t sc_id, std::uint64_t step, std::uint8_t parts) {
  auto& sc = spacecraft_[sc_id];
  if (step < sc.next) return;
  sc.parts[step] |= parts;
}

void WatermarkTracker::mark_world_status(std::uint64_t step, const std::vector<std::uint32_t>& live_ids) {
  if (step < world_.next) return;
  auto& s = world_.steps[step];
  s.status = true;
  s.live = live_ids;
}

void WatermarkTracker::mark_world_truth(std::uint64_t step, std::uint32_t sc_id) {
  if (step < world_.next) return;
  world_.steps[step].truth.insert(sc_id);
}

std::vector<Watermark> WatermarkTracker::advance() {
  std::vector<Watermark> moved;
  for (auto& [id, sc] : spacecraft_) {
    const auto before = sc.next;
    for (auto it = sc.parts.find(sc.next); it != sc.parts.end() && it->first == sc.next;
         it = sc.parts.find(sc.next)) {
      if ((it->second & required_) != required_) break;
      sc.parts.erase(it);
      ++sc.next;
    }
    if (sc.next != before) moved.push_back({id, sc.next - 1});
  }
  const auto before = world_.next;
  for (auto it = world_.steps.find(world_.next); it != world_.steps.end();
       it = world_.steps.find(world_.next)) {
    const WorldStep& s = it->second;
    const bool complete = s.status && std::all_of(s.live.begin(), s.live.end(),
                                                  [&](std::uint32_t id) { return s.truth.count(id) != 0; });
    if (!complete) break;
    world_.steps.erase(it);
    ++world_.next;
  }
  if (world_.next != before) moved.push_back({WORLD_SOURCE_ID, world_.next - 1});
  return moved;
}

std::optional<std::uint64_t> WatermarkTracker::committed_step(std::uint32_t source) const {
  if (source == WORLD_SOURCE_ID) {
    if (world_.next == 0) return std::nullopt;
    return world_.next - 1;
  }
  const auto it = spacecraft_.find(source);
  if (it == spacecraft_.end() || it->second.next == 0) return std::nullopt;
  return it->second.next - 1;
}

std::vector<Watermark> WatermarkTracker::all() const {
  std::vector<Watermark> out;
  for (const auto& [id, sc] : spacecraft_) {
    if (sc.next > 0) out.push_back({id, sc.next - 1});
  }
  if (world_.next > 0) out.push_back({WORLD_SOURCE_ID, world_.next - 1});
  return out;
}

}  // namespace ffsim::ground
