#include "services/bus/endpoint.hpp"

#include <algorithm>

namespace ffsim::bus::detail {

const TopicRow& require_topic(std::string_view name, std::string_view type) {
  for (const auto& row : kTopics) {
    if (row.name == name) {
      if (row.type != type) {
        throw DdsError(fmt::format("topic {} carries {}, not {}", name, row.type, type));
      }
      return row;
    }
  }
  throw DdsError(fmt::format("{} is not an ffsim topic (services/bus/topics.hpp)", name));
}

void require_partition(const TopicRow& row, const std::string& partition) {
  if (row.partition != PartitionRule::per_spacecraft) return;
  const auto names = split_partitions(partition);
  const bool ok = !names.empty() && std::all_of(names.begin(), names.end(),
                                                [](const std::string& n) { return n.starts_with("sc/"); });
  if (!ok)
    throw DdsError(fmt::format("topic {} is per spacecraft: its endpoints need partition sc/<id>", row.name));
}

int wait_for_matched(const std::atomic<int>& matched, int count, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (matched.load() < count && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return matched.load();
}

}  // namespace ffsim::bus::detail
