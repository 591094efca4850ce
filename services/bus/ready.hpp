#pragma once
// The Ready handshake of DESIGN §4: a member publishes Ready once all its endpoints are matched; the world
// starts step 0 only when Ready has come from every expected member, within a bound, naming the missing ones
// otherwise.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "services/bus/endpoint.hpp"

namespace ffsim::bus {

struct MatchRequirement {
  std::string endpoint;          // for the error message, e.g. "reader ffsim/sim/sensors"
  std::function<int()> matched;  // current matched count
  int at_least = 1;
};

// Waits until every requirement holds (bounded); throws Timeout naming the endpoints still unmatched.
void wait_matched(std::span<const MatchRequirement> requirements, std::chrono::milliseconds timeout);

// Waits until every requirement holds, then writes `ready`. Throws Timeout naming the endpoints still
// unmatched.
void announce_ready(Writer<ffsim::Ready>& writer, const ffsim::Ready& ready,
                    std::span<const MatchRequirement> requirements, std::chrono::milliseconds timeout);

// Requirements for a list of endpoints, each matched at least once.
template <class... Endpoints>
std::vector<MatchRequirement> all_matched(const Endpoints&... endpoints) {
  std::vector<MatchRequirement> out;
  (out.push_back({std::string(endpoints.row().name), [&endpoints] { return endpoints.matched(); }, 1}), ...);
  return out;
}

using MemberKey = PeerIdentity;

// The world's side: collects Ready samples.
class ReadyTracker {
 public:
  explicit ReadyTracker(Participant& participant);

  // Waits until Ready came from every expected member; returns the ones still missing at the deadline.
  std::vector<MemberKey> wait_for(std::span<const MemberKey> expected, std::chrono::milliseconds timeout);
  std::optional<ffsim::Ready> ready_of(MemberKey member) const;

 private:
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::map<MemberKey, ffsim::Ready> seen_;
  Reader<ffsim::Ready> reader_;
};

std::string describe_member(MemberKey member);  // "spacecraft 3", "ground", ...

}  // namespace ffsim::bus
