#pragma once
// The spacecraft's wire conversions (STYLE §2): the IDL types of idl/{common,sim,formation,tm,ground}.idl ↔
// FlightCore's types (spacecraft/core/flight_core.hpp), field by field, nothing decided here. Enumerations
// whose values cross the wire (Mode, AckStatus, the command kinds, roles) are mapped with a static_assert on
// every enumerator against the IDL constants (wire.cpp).
#include <cstdint>
#include <optional>

#include "common.h"
#include "formation.h"
#include "ground.h"
#include "sim.h"
#include "spacecraft/core/flight_core.hpp"
#include "tm.h"

namespace ffsim::fsw::wire {

// The stamps every sample of a step carries.
struct Stamp {
  std::uint32_t sc_id = 0;
  std::uint64_t step = 0;
  double t = 0.0;
};

nav::GnssFix from_wire(const ffsim::GnssFix& g);
ffsim::GnssFix to_wire(const nav::GnssFix& g);
// A peer's NavState of step k−1.
PeerReport from_wire(const ffsim::NavState& n);
// The own GNSS fix and partner ranging of a SensorFrame.
OwnSensors from_wire(const ffsim::SensorFrame& f);
// The frame's chief and, when its epoch is not 0, the ground's assignment of that epoch.
ChiefInForce from_wire(const ffsim::SensorFrame& f, const std::optional<ffsim::ChiefAssignment>& assignment);
// A slot of zero size (ρ = 0, no along-track offset) is the reference itself.
Guidance from_wire(const ffsim::FormationGuidance& g);
GroundCommand from_wire(const ffsim::Command& c);

std::uint8_t to_wire(Mode m);                                         // MODE_*
std::uint8_t to_wire(AckStatus s);                                    // ACK_*
ffsim::CommandAck to_wire(const CommandAck& a, std::uint32_t sc_id);  // reason cut to the IDL's 128
ffsim::NavState to_wire(const StepOutputs& out, const Stamp& s);
ffsim::Housekeeping housekeeping(const StepOutputs& out, const Stamp& s, std::uint32_t foreign_rejected);
ffsim::ManeuverReport to_wire(const Burn& b, const Stamp& s);
// Zero when idle; the impulse of the step's burn; flags safe mode.
ffsim::Actuation actuation(const StepOutputs& out, const Stamp& s);

}  // namespace ffsim::fsw::wire
