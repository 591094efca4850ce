#pragma once
// When a ground that came back (a new session's Ready, DESIGN §6) takes part in the decision barrier again.
// The world takes it back at the second decision step after the step at which it saw the new Ready, and the
// resumed ground decides from the same step counted from its first StepStatus, which is not later: so both
// sides agree that the ground's first barrier step has all its readers matched. One rule for both.
#include <cstdint>

namespace ffsim::bus {

// The decision step from which a ground seen (or resumed) at step `seen_step` is in the barrier; period > 0.
constexpr std::uint64_t ground_readmission_step(std::uint64_t seen_step, std::uint64_t period) {
  return (seen_step / period + 2) * period;
}

}  // namespace ffsim::bus
