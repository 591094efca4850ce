#include "services/bus/topics.hpp"

#include <fmt/core.h>

namespace ffsim::bus {

std::optional<TopicRow> find_topic(std::string_view name) {
  for (const auto& row : kTopics) {
    if (row.name == name) return row;
  }
  return std::nullopt;
}

std::string spacecraft_partition(std::uint32_t sc_id) { return fmt::format("sc/{}", sc_id); }

std::vector<std::string> split_partitions(const std::string& partitions) {
  std::vector<std::string> out;
  std::size_t from = 0;
  for (;;) {
    const auto comma = partitions.find(',', from);
    auto piece = partitions.substr(from, comma == std::string::npos ? std::string::npos : comma - from);
    if (!piece.empty()) out.push_back(std::move(piece));
    if (comma == std::string::npos) return out;
    from = comma + 1;
  }
}

std::string spacecraft_partitions(const std::vector<std::uint32_t>& sc_ids) {
  std::string out;
  for (const auto id : sc_ids) {
    if (!out.empty()) out += ',';
    out += spacecraft_partition(id);
  }
  return out;
}

}  // namespace ffsim::bus
