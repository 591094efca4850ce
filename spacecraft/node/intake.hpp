#pragma once
// What the spacecraft's readers do with a sample (DESIGN §4), as functions the node's callbacks call (and the
// fuzz target tests/fuzz/fuzz_spacecraft_intake.cpp the same way): who spoke, whether the sample is well formed
// and in range, then into the Inbox the step loop takes from. A rejected sample is counted and logged.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <thread>
#include <utility>
#include <vector>

#include "services/bus/endpoint.hpp"
#include "services/bus/step_buffer.hpp"
#include "services/scenario/scenario.hpp"
#include "spacecraft/core/flight_core.hpp"
#include "spacecraft/wire/wire.hpp"

namespace ffsim::fsw {

// The chief assignment and guidance a SensorFrame says are in force (none at epoch / version 0).
struct Decided {
  std::optional<ffsim::ChiefAssignment> chief;
  std::optional<ffsim::FormationGuidance> guidance;
};

// What the readers hand over, from the middleware's threads; the step loop takes it (DESIGN §4).
struct Inbox {
  using Clock = std::chrono::steady_clock;
  std::atomic<bool> dropped{false};  // a frame flagged `dropped` came from the world
  std::atomic<std::uint32_t> foreign{0};
  std::atomic<std::uint32_t> rejected{0};  // ill formed or out of range (the first few are logged)
  bus::StepBuffer<ffsim::SensorFrame> frames;
  static constexpr std::uint64_t kNoStep = ~std::uint64_t{0};
  std::atomic<std::uint64_t> frame_again{kNoStep};  // a SensorFrame came again for a step already stepped
  bus::StepBuffer<ffsim::NavState> navs;
  std::mutex mutex;
  std::map<std::uint32_t, ffsim::ChiefAssignment> chiefs;      // by epoch
  std::map<std::uint32_t, ffsim::FormationGuidance> guidance;  // own, by version
  std::vector<GroundCommand> commands;                         // received since the last step

  std::vector<GroundCommand> take_commands() {
    std::lock_guard lock(mutex);
    return std::exchange(commands, {});
  }
  // The chief epoch and guidance version in force must be held (DESIGN §4): waits for them until `until`.
  std::optional<Decided> wait_for_decisions(const ffsim::SensorFrame& f, Clock::time_point until) {
    for (;;) {
      {
        std::lock_guard lock(mutex);
        const bool have_chief = f.chief_epoch() == 0 || chiefs.contains(f.chief_epoch());
        const bool have_guidance = f.guidance_version() == 0 || guidance.contains(f.guidance_version());
        if (have_chief && have_guidance) {
          Decided d;
          if (f.chief_epoch() != 0) d.chief = chiefs.at(f.chief_epoch());
          if (f.guidance_version() != 0) d.guidance = guidance.at(f.guidance_version());
          return d;
        }
      }
      if (Clock::now() > until) return std::nullopt;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }
};

// What a sample may name: this spacecraft, the formation's members and the run's steps.
struct IntakeLimits {
  std::uint32_t self = 0;
  std::set<std::uint32_t> members;
  std::uint64_t steps = 0;
  double dt_s = 1.0;
  static IntakeLimits of(const scenario::FlightSoftwareConfig& cfg);
};

// The readers' callbacks (spacecraft_node.cpp), one per topic read.
void take_sensor_frame(const ffsim::SensorFrame& f, const bus::SampleOrigin& origin,
                       const IntakeLimits& limits, Inbox& in);
void take_chief(const ffsim::ChiefAssignment& a, const bus::SampleOrigin& origin, const IntakeLimits& limits,
                Inbox& in);
void take_guidance(const ffsim::FormationGuidance& g, const bus::SampleOrigin& origin,
                   const IntakeLimits& limits, Inbox& in);
void take_command(const ffsim::Command& c, const bus::SampleOrigin& origin, const IntakeLimits& limits,
                  Inbox& in);
// A peer's NavState (ours back from sc/chief is dropped).
void take_nav(const ffsim::NavState& n, const bus::SampleOrigin& origin, const IntakeLimits& limits,
              Inbox& in);

}  // namespace ffsim::fsw
