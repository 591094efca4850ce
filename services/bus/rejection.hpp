#pragma once
// A sample a node's intake refuses (ill formed, out of range, not a member's: issue 15 item 6) is counted, and
// the first few are logged; the node reports the count at the end of its run. The one place that does it.
#include <atomic>
#include <optional>
#include <string>

#include <spdlog/spdlog.h>

namespace ffsim::bus {

inline constexpr unsigned kLoggedRejections = 10;

// True when `fault` says the sample of `topic` is refused (counted in `rejected`, logged while few).
template <class Count>
bool count_rejection(const char* topic, const std::optional<std::string>& fault,
                     std::atomic<Count>& rejected) {
  if (!fault) return false;
  if (++rejected <= kLoggedRejections) spdlog::warn("{} sample rejected: {}", topic, *fault);
  return true;
}

}  // namespace ffsim::bus
