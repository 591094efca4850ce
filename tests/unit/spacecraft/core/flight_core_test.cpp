// spacecraft/core/flight_core.hpp: whose NavState(k−1) a step waits for (DESIGN §4). Exact: sets of ids.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "services/scenario/scenario.hpp"
#include "spacecraft/core/flight_core.hpp"

namespace ffsim::fsw {
namespace {

using Ids = std::vector<std::uint32_t>;

scenario::FlightSoftwareConfig demo_part(std::uint32_t sc_id, const std::vector<std::string>& sets) {
  const char* d = std::getenv("FFSIM_SOURCE_DIR");
  auto s = scenario::load_scenario(std::string(d != nullptr ? d : ".") + "/scenarios/demo.yaml", sets);
  EXPECT_TRUE(s.has_value()) << s.error().message;
  auto c = scenario::flight_software_part(*s, sc_id);
  EXPECT_TRUE(c.has_value()) << c.error().message;
  return *c;
}

TEST(FlightCore, PeerDataFollowsTheFilterInUse) {
  // The demo's three deputies: the joint filter, which fuses everyone's data.
  EXPECT_EQ(FlightCore(demo_part(2, {})).peer_data(), PeerData::every_peer);
  EXPECT_EQ(FlightCore(demo_part(1, {})).peer_data(), PeerData::every_peer);
  // One filter per deputy: the chief's data only, unless it fuses the partners' links too.
  EXPECT_EQ(FlightCore(demo_part(2, {"nav.cooperative=off"})).peer_data(), PeerData::chief_only);
  EXPECT_EQ(FlightCore(demo_part(2, {"nav.cooperative_max_deputies=2"})).peer_data(), PeerData::chief_only);
  EXPECT_EQ(FlightCore(demo_part(2, {"nav.cooperative=off", "nav.partner_links=true"})).peer_data(),
            PeerData::every_peer);
}

TEST(FlightCore, EveryPeerWaitsForEveryLivePeer) {
  const Ids live = {1, 2, 4, 5};
  EXPECT_EQ(peers_to_wait_for(PeerData::every_peer, 2, live, 1, 1), (Ids{1, 4, 5}));
  EXPECT_EQ(peers_to_wait_for(PeerData::every_peer, 1, live, 1, 1), (Ids{2, 4, 5}));
  EXPECT_EQ(peers_to_wait_for(PeerData::every_peer, 3, live, 1, 1), (Ids{1, 2, 4, 5}))
      << "a member not in the live set still waits for the live ones";
}

TEST(FlightCore, ChiefOnlyDeputyWaitsForTheChiefAndAtAChangeTheOldOne) {
  const Ids live = {1, 2, 3, 4};
  EXPECT_EQ(peers_to_wait_for(PeerData::chief_only, 3, live, 1, 1), (Ids{1}));
  EXPECT_EQ(peers_to_wait_for(PeerData::chief_only, 1, live, 1, 1), Ids{}) << "the chief needs no peer";
  // Chief change 1 → 2 at this step: a deputy re-references from both (FlightCore::change_chief).
  EXPECT_EQ(peers_to_wait_for(PeerData::chief_only, 3, live, 2, 1), (Ids{1, 2}));
  EXPECT_EQ(peers_to_wait_for(PeerData::chief_only, 1, live, 2, 1), (Ids{2})) << "the old chief";
  EXPECT_EQ(peers_to_wait_for(PeerData::chief_only, 2, live, 2, 1), Ids{}) << "the new chief";
  // The old chief is gone (not live): only the new one (the virtual chief is rebuilt from its report).
  EXPECT_EQ(peers_to_wait_for(PeerData::chief_only, 3, Ids{2, 3, 4}, 2, 1), (Ids{2}));
  // No live chief: nobody to wait for.
  EXPECT_EQ(peers_to_wait_for(PeerData::chief_only, 3, Ids{2, 3, 4}, 1, 1), Ids{});
}

}  // namespace
}  // namespace ffsim::fsw
