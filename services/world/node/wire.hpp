#pragma once
// Conversion between the world core's types (services/world/core) and the IDL types of the sim topics
// (idl/sim.idl): from_wire for what the world reads, to_wire for what it writes. No DDS entity here.
#include <cstdint>
#include <vector>

#include "services/world/core/world_core.hpp"
#include "sim.h"  // generated from idl/sim.idl

namespace ffsim::world::wire {

// What stamps a SensorFrame besides its measurements and the live set: the step and the ground's decisions
// in force at that step (DESIGN §4).
struct FrameStamp {
  std::uint64_t step = 0;
  double t_s = 0.0;
  std::uint32_t chief_id = 0;
  std::uint32_t chief_epoch = 0;
  std::uint32_t guidance_version = 0;
};

// A safe-mode Actuation is no thrust, whatever else it carries.
ThrustCommand from_wire(const ffsim::Actuation& a);

// Ranging beyond MAX_LINKS partners is cut (ascending to_id, as the core orders it).
ffsim::SensorFrame to_wire(const SensorOutput& so, const FrameStamp& stamp,
                           const std::vector<std::uint32_t>& live);
// The frame a dropped spacecraft gets every step: no measurements, `dropped` set.
ffsim::SensorFrame dropped_notice(std::uint32_t sc_id, std::uint64_t step, double t_s,
                                  const std::vector<std::uint32_t>& live);
ffsim::TruthState to_wire(const TruthOutput& truth, std::uint64_t step, double t_s);

}  // namespace ffsim::world::wire
