// services/bus/identity: user_data "ffsim:<kind>=<id>" (DESIGN §3).
#include "services/bus/identity.hpp"

#include <gtest/gtest.h>

using ffsim::bus::format_identity;
using ffsim::bus::parse_identity;
using ffsim::bus::ParticipantKind;
using ffsim::bus::PeerIdentity;

TEST(Identity, RoundTrips) {
  for (const PeerIdentity& who :
       {PeerIdentity{ParticipantKind::spacecraft, 3}, PeerIdentity{ParticipantKind::world, 0},
        PeerIdentity{ParticipantKind::ground, 0}, PeerIdentity{ParticipantKind::console, 4294967295u},
        PeerIdentity{ParticipantKind::tool, 101}, PeerIdentity{ParticipantKind::probe, 7}}) {
    const auto text = format_identity(who);
    const auto back = parse_identity(text);
    ASSERT_TRUE(back.has_value()) << text;
    EXPECT_EQ(*back, who);
  }
  EXPECT_EQ(format_identity({ParticipantKind::spacecraft, 12}), "ffsim:sc=12");
}

TEST(Identity, RejectsMalformedText) {
  for (const char* bad : {"", "ffsim:", "ffsim:sc", "ffsim:sc=", "ffsim:=3", "ffsim:sc=3x", "ffsim:SC=3",
                          "other:sc=3", "ffsim:sc=-1", "ffsim:sc=99999999999", "ffsim:rover=3"}) {
    EXPECT_FALSE(parse_identity(bad).has_value()) << bad;
  }
}

// The wire values are idl/common.idl's KIND_* (1..5); anything else is no kind of the contract.
TEST(Identity, KindsFromTheWire) {
  using ffsim::bus::kind_from_wire;
  using ffsim::bus::to_wire;
  for (auto k : {ParticipantKind::world, ParticipantKind::spacecraft, ParticipantKind::ground,
                 ParticipantKind::console, ParticipantKind::tool}) {
    EXPECT_EQ(kind_from_wire(to_wire(k)), k);
  }
  EXPECT_FALSE(kind_from_wire(0).has_value());
  EXPECT_FALSE(kind_from_wire(to_wire(ParticipantKind::probe)).has_value())
      << "the probe is not on the contract";
  EXPECT_FALSE(kind_from_wire(258).has_value()) << "would wrap to 2 in a uint8 cast";
}
