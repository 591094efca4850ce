#pragma once
// IDL ↔ ground core conversion (STYLE §2 wire.*): the ground's decisions (ground_core.hpp) to the topics'
// types and the telemetry the policies read (formation_snapshot.hpp) from them. Every enumeration crosses
// with a checked conversion whose enumerators are static_assert-ed against the IDL constants (wire.cpp).
#include <cstdint>
#include <optional>

#include "console.h"
#include "formation.h"
#include "ground.h"
#include "ground/archive/archive.hpp"
#include "ground/core/ground_core.hpp"
#include "tm.h"

namespace ffsim::ground {

// Housekeeping.mode (MODE_*) → SpacecraftMode; nullopt for a value tm.idl does not define.
std::optional<SpacecraftMode> mode_from_wire(std::uint8_t mode);
std::uint8_t to_wire(SpacecraftMode mode);
std::uint8_t to_wire(GuidanceGeometry geometry);
std::optional<GuidanceGeometry> geometry_from_wire(std::uint8_t geometry);  // GEOMETRY_*
std::uint8_t to_wire(CommandKind kind);
std::uint8_t to_wire(ReplyStatus status);

ffsim::ChiefAssignment to_wire(const ChiefInForce& chief);
ChiefInForce from_wire(const ffsim::ChiefAssignment& chief);
ffsim::FormationGuidance to_wire(const Guidance& guidance);
// nullopt when the geometry is not one of GEOMETRY_*.
std::optional<Guidance> from_wire(const ffsim::FormationGuidance& guidance);
ffsim::Command to_wire(const GroundCommand& command);
ffsim::OperatorReply to_wire(const OperatorAnswer& answer);
ArchiveEvent to_archive(const GroundEvent& event);

// The fields the policies read; nullopt when Housekeeping.mode is not one of MODE_*.
std::optional<HousekeepingTm> from_wire(const ffsim::Housekeeping& hk);
NavTm from_wire(const ffsim::NavState& nav);

}  // namespace ffsim::ground
