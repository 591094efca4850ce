#include "services/bus/ready.hpp"

#include <thread>

#include <fmt/core.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

namespace ffsim::bus {

void wait_matched(std::span<const MatchRequirement> requirements, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::vector<std::string> unmatched;
  for (;;) {
    unmatched.clear();
    for (const auto& r : requirements) {
      if (r.matched() < r.at_least) unmatched.push_back(r.endpoint);
    }
    if (unmatched.empty()) return;
    if (std::chrono::steady_clock::now() >= deadline) {
      throw Timeout(
          fmt::format("endpoints not matched after {} ms: {}", timeout.count(), fmt::join(unmatched, ", ")));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

void announce_ready(Writer<ffsim::Ready>& writer, const ffsim::Ready& ready,
                    std::span<const MatchRequirement> requirements, std::chrono::milliseconds timeout) {
  std::vector<MatchRequirement> all(requirements.begin(), requirements.end());
  all.push_back({std::string(writer.row().name), [&writer] { return writer.matched(); }, 1});
  wait_matched(all, timeout);
  writer.write(ready);
  spdlog::debug("ready kind={} id={}", ready.kind(), ready.id());
}

ReadyTracker::ReadyTracker(Participant& participant)
    : reader_(participant, topic::ready, [this](const ffsim::Ready& r, const SampleOrigin&) {
        {
          const auto kind = kind_from_wire(r.kind());
          if (!kind) return;  // not a kind of the contract: nobody waits for it
          std::lock_guard lock(mutex_);
          seen_[{*kind, r.id()}] = r;
        }
        changed_.notify_all();
      }) {}

std::vector<MemberKey> ReadyTracker::wait_for(std::span<const MemberKey> expected,
                                              std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  auto missing = [&] {
    std::vector<MemberKey> out;
    for (const auto& m : expected) {
      if (!seen_.contains(m)) out.push_back(m);
    }
    return out;
  };
  changed_.wait_for(lock, timeout, [&] { return missing().empty(); });
  return missing();
}

std::optional<ffsim::Ready> ReadyTracker::ready_of(MemberKey member) const {
  std::lock_guard lock(mutex_);
  if (auto it = seen_.find(member); it != seen_.end()) return it->second;
  return std::nullopt;
}

std::string describe_member(MemberKey member) {
  switch (member.kind) {
    case ParticipantKind::world:
    case ParticipantKind::ground:
      return std::string(kind_name(member.kind));
    case ParticipantKind::spacecraft:
      return fmt::format("spacecraft {}", member.id);
    default:
      return fmt::format("{} {}", kind_name(member.kind), member.id);
  }
}

}  // namespace ffsim::bus
