// services/scenario: the flight-software part of one spacecraft (issue 4 item 3: "each spacecraft process
// receives only its flight-software part") and its YAML file round trip.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "astro/constants.hpp"
#include "services/scenario/scenario.hpp"

namespace ffsim::scenario {
namespace {

Scenario demo() {
  const char* d = std::getenv("FFSIM_SOURCE_DIR");
  auto r = load_scenario(
      std::string(d != nullptr ? d : ".") + "/scenarios/demo.yaml",
      {"spacecraft_defaults.thruster_magnitude_sigma=0.01",
       "spacecraft_defaults.thruster_pointing_sigma_deg=0.5", "nav.ukf_kappa=-3", "nav.partner_links=true"});
  EXPECT_TRUE(r.has_value()) << r.error().message;
  return *r;
}

TEST(FlightSoftwarePart, OwnPartOnly) {
  const Scenario s = demo();
  const auto c = flight_software_part(s, 3);
  ASSERT_TRUE(c.has_value()) << c.error().message;
  EXPECT_EQ(c->sc_id, 3u);
  EXPECT_EQ(c->name, "deputy-2");
  EXPECT_EQ(c->steps, s.steps());
  EXPECT_EQ(c->initial_chief_id, 1u);
  EXPECT_EQ(c->member_ids, (std::vector<std::uint32_t>{1, 2, 3, 4}));
  EXPECT_EQ(c->slot.alpha0_rad, s.find(3)->slot.alpha0_rad);
  EXPECT_EQ(c->slot.delta_mean.da_m, s.find(3)->slot.delta_mean.da_m);
  EXPECT_EQ(c->member_timeout_s, 10.0);
  // No truth: no ECI or osculating state, no mean state of its own, no thruster execution errors, no events.
  const std::string text = to_yaml(*c);
  for (const char* word : {"eci", "osculating", "initial_mean", "thruster", "sigma_rad", "events", "truth"}) {
    EXPECT_EQ(text.find(word), std::string::npos) << word << " in\n" << text;
  }
  EXPECT_FALSE(flight_software_part(s, 9).has_value());
}

// The spacecraft bounds its Ready handshake by lockstep.ready_timeout_s, as the world and the ground do.
TEST(FlightSoftwarePart, CarriesTheReadyTimeout) {
  const char* d = std::getenv("FFSIM_SOURCE_DIR");
  const auto s = load_scenario(std::string(d != nullptr ? d : ".") + "/scenarios/demo.yaml",
                               {"lockstep.ready_timeout_s=7.5"});
  ASSERT_TRUE(s.has_value()) << s.error().message;
  const auto c = flight_software_part(*s, 2);
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->ready_timeout_s, 7.5);
  const auto back = from_yaml(to_yaml(*c), "fsw_2.yaml");
  ASSERT_TRUE(back.has_value()) << back.error().message;
  EXPECT_EQ(back->ready_timeout_s, 7.5);
}

TEST(FlightSoftwarePart, YamlRoundTripIsExact) {
  const Scenario s = demo();
  const auto c = flight_software_part(s, 2);
  ASSERT_TRUE(c.has_value());
  const std::string path = ::testing::TempDir() + "/fsw_2.yaml";
  ASSERT_TRUE(write_flight_software_file(path, *c).has_value());
  const auto back = read_flight_software_file(path);
  ASSERT_TRUE(back.has_value()) << back.error().message;
  std::remove(path.c_str());
  EXPECT_EQ(to_yaml(*back), to_yaml(*c));
  EXPECT_EQ(back->epoch, c->epoch);
  EXPECT_EQ(back->reference.mean.i_rad, c->reference.mean.i_rad);  // 17 digits: bit-exact
  EXPECT_EQ(back->slot.delta_mean.dq1, c->slot.delta_mean.dq1);
  EXPECT_EQ(back->slot.delta_mean.di_rad, c->slot.delta_mean.di_rad);
  EXPECT_EQ(back->nav.filter, c->nav.filter);
  ASSERT_TRUE(back->nav.ukf_kappa.has_value());
  EXPECT_EQ(*back->nav.ukf_kappa, -3.0);
  EXPECT_EQ(back->sensors.ranging.range_rate_sigma_mps, 5e-4);
  EXPECT_EQ(back->member_ids, c->member_ids);
  EXPECT_TRUE(back->nav.partner_links);
}

// Which filter runs and whose NavState a spacecraft reads (DESIGN §4, §5): the joint filter up to
// cooperative_max_deputies under auto; every peer's NavState with it or with partner_links, else the chief's.
TEST(FlightSoftwarePart, JointFilterAndPeerDataFollowTheNavKeys) {
  Nav n;
  EXPECT_TRUE(joint_filter_runs(n, 4));
  EXPECT_FALSE(joint_filter_runs(n, 5));
  EXPECT_TRUE(reads_every_peer(n, 4));
  EXPECT_FALSE(reads_every_peer(n, 5));
  n.partner_links = true;
  EXPECT_FALSE(joint_filter_runs(n, 5));
  EXPECT_TRUE(reads_every_peer(n, 5));
  n.partner_links = false;
  n.cooperative = Cooperative::on;
  EXPECT_TRUE(joint_filter_runs(n, 15));
  EXPECT_TRUE(reads_every_peer(n, 15));
  n.cooperative = Cooperative::off;
  EXPECT_FALSE(joint_filter_runs(n, 1));
  EXPECT_FALSE(reads_every_peer(n, 1));
  n.cooperative = Cooperative::automatic;
  n.cooperative_max_deputies = 7;
  EXPECT_TRUE(joint_filter_runs(n, 7));
}

TEST(FlightSoftwarePart, FromYamlRejectsUnknownKeys) {
  const Scenario s = demo();
  const std::string text = to_yaml(*flight_software_part(s, 2)) + "truth_eci: 1\n";
  const auto back = from_yaml(text, "fsw.yaml");
  ASSERT_FALSE(back.has_value());
  EXPECT_NE(back.error().message.find("fsw.yaml:"), std::string::npos) << back.error().message;
  EXPECT_NE(back.error().message.find("truth_eci: unknown key"), std::string::npos) << back.error().message;
}

TEST(FlightSoftwarePart, FromYamlRejectsAnUnknownConstantsSet) {
  // A typo in `constants` flew EGM96 silently; now it names the value, the allowed sets and the line.
  const Scenario s = demo();
  std::string text = to_yaml(*flight_software_part(s, 2));
  const std::string good = "constants: \"egm96\"";
  const auto at = text.find(good);
  ASSERT_NE(at, std::string::npos) << text;
  text.replace(at, good.size(), "constants: \"egm69\"");
  const auto back = from_yaml(text, "fsw.yaml");
  ASSERT_FALSE(back.has_value());
  const std::string& m = back.error().message;
  const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n');
  EXPECT_NE(m.find("fsw.yaml:" + std::to_string(line) + ": constants: bad value 'egm69'"), std::string::npos)
      << m;
  EXPECT_NE(m.find("(expected egm96|"), std::string::npos) << m;
  // Every known set is accepted.
  for (const auto* c : astro::kAllEarthConstants) {
    std::string ok = to_yaml(*flight_software_part(s, 2));
    ok.replace(ok.find(good), good.size(), "constants: \"" + std::string(c->name) + "\"");
    const auto r = from_yaml(ok, "fsw.yaml");
    ASSERT_TRUE(r.has_value()) << r.error().message;
    EXPECT_EQ(r->constants, c->name);
  }
}

}  // namespace
}  // namespace ffsim::scenario
