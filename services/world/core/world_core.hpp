#pragma once
// The world's pure core (DESIGN §1, §4): the truth orbit of every spacecraft (one CVODE integrator each, the
// scenario's force model with each spacecraft's C_D·A/m and, when the scenario turns SRP on, C_R·A/m at its
// truth mass; the Sun and Moon when turned on), thrust as the thruster delivers
// it, the sensors of each step, and the scripted faults. It knows nothing of DDS; world_node.cpp wires it to
// topics. Determinism: same scenario and seed → the same numbers, whatever the order of calls within a step.
#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include "astro/propagation/propagator.hpp"
#include "base/result.hpp"
#include "services/scenario/scenario.hpp"
#include "services/world/core/actuators.hpp"
#include "services/world/core/noise.hpp"
#include "services/world/core/sensors.hpp"

namespace ffsim::world {

struct LinkObservation {
  std::uint32_t to_id = 0;
  RangeObservation obs;
};

struct SensorOutput {
  std::uint32_t sc_id = 0;
  GnssFix gnss;                        // invalid while the spacecraft's GNSS is off
  std::vector<LinkObservation> links;  // one per live partner (invalid entries included), ascending to_id
};

struct TruthOutput {
  std::uint32_t sc_id = 0;
  astro::StateEci state;
  double mass_kg = 0.0;
};

// A spacecraft's command for one step, in its own LVLH frame.
struct ThrustCommand {
  enum class Kind { none, impulse, finite } kind = Kind::none;
  astro::Vec3 dv_lvlh_mps = astro::Vec3::Zero();
  astro::Vec3 thrust_lvlh_n = astro::Vec3::Zero();
  double duration_s = 0.0;
};

class WorldCore {
 public:
  static Result<std::unique_ptr<WorldCore>> create(const scenario::Scenario& scenario);
  // The core keeps a reference to the scenario: a temporary would dangle (found by ASan in a test).
  static Result<std::unique_ptr<WorldCore>> create(scenario::Scenario&&) = delete;

  double t_s() const { return t_s_; }
  std::uint64_t step() const { return step_; }
  const std::vector<std::uint32_t>& ids() const { return ids_; }

  // Applies the scenario's events stamped `step` that act on the plant or its sensors (not kills: the node
  // does those). Returns the events applied.
  std::vector<scenario::Event> apply_events(std::uint64_t step);

  // Truth and sensors at the current step for the given live spacecraft (ascending ids).
  TruthOutput truth(std::uint32_t sc_id) const;
  SensorOutput sensors(std::uint32_t sc_id, const std::vector<std::uint32_t>& live);

  // Executes each live spacecraft's command of the current step (impulse at t_k⁺ with the thruster's errors,
  // or a finite burn over [t_k, t_k + duration)) and integrates every live truth orbit to t_(k+1).
  Result<void> advance(const std::map<std::uint32_t, ThrustCommand>& commands,
                       const std::vector<std::uint32_t>& live);

 private:
  struct Body {
    const scenario::SpacecraftConfig* config = nullptr;
    std::unique_ptr<astro::force::ForceModel> model;
    std::unique_ptr<astro::propagation::Propagator> propagator;
    bool gnss_on = true;
    bool ranging_on = true;
    double range_bias_m = 0.0;
    ThrusterFault fault;
  };
  explicit WorldCore(const scenario::Scenario& scenario);

  const scenario::Scenario& scenario_;
  CounterNoise noise_;
  CommonGnssError common_gnss_;
  std::map<std::uint32_t, Body> bodies_;
  std::vector<std::uint32_t> ids_;
  std::uint64_t step_ = 0;
  double t_s_ = 0.0;
};

}  // namespace ffsim::world
