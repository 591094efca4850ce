#pragma once
// What the world's readers do with a sample (DESIGN §4), as functions the node's callbacks call (and the fuzz
// target tests/fuzz/fuzz_world_intake.cpp the same way): who spoke, whether the sample is well formed and in
// range, then into the step loop's buffers. A rejected sample is counted and logged, never acted on.
#include <atomic>
#include <cstdint>
#include <map>
#include <mutex>
#include <set>
#include <utility>
#include <vector>

#include "formation.h"  // generated from idl/formation.idl
#include "services/bus/endpoint.hpp"
#include "services/bus/step_buffer.hpp"
#include "services/scenario/scenario.hpp"
#include "sim.h"  // generated from idl/sim.idl

namespace ffsim::world {

// What the ground has decided, as the world needs it to stamp SensorFrames (DESIGN §4).
class Decisions {
 public:
  void add_chief(const ffsim::ChiefAssignment& a) {
    std::lock_guard lock(mutex_);
    chiefs_.push_back(a);
  }
  void add_guidance(const ffsim::FormationGuidance& g) {
    std::lock_guard lock(mutex_);
    auto& v = guidance_[g.sc_id()];
    v.push_back({g.version(), g.effective_step()});
  }
  bool has_chief() const {
    std::lock_guard lock(mutex_);
    return !chiefs_.empty();
  }
  // The assignment in force at step k: the highest epoch with effective_step <= k.
  std::pair<std::uint32_t, std::uint32_t> chief_at(std::uint64_t k, std::uint32_t fallback_id) const {
    std::lock_guard lock(mutex_);
    std::uint32_t epoch = 0, id = fallback_id;
    for (const auto& a : chiefs_) {
      if (a.effective_step() <= k && a.epoch() >= epoch) {
        epoch = a.epoch();
        id = a.chief_id();
      }
    }
    return {id, epoch};
  }
  std::uint32_t guidance_version_at(std::uint32_t sc_id, std::uint64_t k) const {
    std::lock_guard lock(mutex_);
    std::uint32_t version = 0;
    if (auto it = guidance_.find(sc_id); it != guidance_.end()) {
      for (const auto& [v, eff] : it->second) {
        if (eff <= k) version = std::max(version, v);
      }
    }
    return version;
  }

 private:
  mutable std::mutex mutex_;
  std::vector<ffsim::ChiefAssignment> chiefs_;
  std::map<std::uint32_t, std::vector<std::pair<std::uint32_t, std::uint64_t>>> guidance_;
};

// What a sample may name: the scenario's spacecraft and steps; what an Actuation may ask of a thruster.
struct IntakeLimits {
  struct Thruster {
    double max_dv_mps = 0.0;  // the whole fuel load in one impulse (rocket equation)
    double max_thrust_n = 0.0;
  };
  std::set<std::uint32_t> ids;
  std::uint64_t steps = 0;
  std::map<std::uint32_t, Thruster> thrusters;  // by sc_id
  static IntakeLimits of(const scenario::Scenario& s);
};

struct IntakeCounts {
  std::atomic<std::uint64_t> foreign{0};   // not spoken by the participant entitled to it
  std::atomic<std::uint64_t> rejected{0};  // ill formed or out of range (the first few are logged)
};

// The readers' callbacks (world_node.cpp), one per topic read.
void take_actuation(const ffsim::Actuation& a, const bus::SampleOrigin& origin, const IntakeLimits& limits,
                    bus::StepBuffer<ffsim::Actuation>& actuations, IntakeCounts& counts);
void take_ground_step(const ffsim::GroundStep& g, const bus::SampleOrigin& origin, const IntakeLimits& limits,
                      bus::StepBuffer<ffsim::GroundStep>& ground_steps, IntakeCounts& counts);
void take_chief(const ffsim::ChiefAssignment& a, const bus::SampleOrigin& origin, const IntakeLimits& limits,
                Decisions& decisions, IntakeCounts& counts);
void take_guidance(const ffsim::FormationGuidance& g, const bus::SampleOrigin& origin,
                   const IntakeLimits& limits, Decisions& decisions, IntakeCounts& counts);

}  // namespace ffsim::world
