// services/world/node/wire: the world's conversions between IDL samples and core types.
#include "services/world/node/wire.hpp"

#include <gtest/gtest.h>

namespace {
using namespace ffsim;
using world::ThrustCommand;

TEST(WorldWire, ActuationBecomesTheCommandOfItsKind) {
  ffsim::Actuation a;
  a.kind(ffsim::ACTUATION_IMPULSE);
  a.dv_lvlh_mps({0.1, -0.2, 0.3});
  a.thrust_lvlh_n({1.0, 2.0, 3.0});
  a.duration_s(5.0);
  auto c = world::wire::from_wire(a);
  EXPECT_EQ(c.kind, ThrustCommand::Kind::impulse);
  EXPECT_EQ(c.dv_lvlh_mps, astro::Vec3(0.1, -0.2, 0.3));
  EXPECT_EQ(c.thrust_lvlh_n, astro::Vec3::Zero());  // not an impulse's business
  a.kind(ffsim::ACTUATION_FINITE);
  c = world::wire::from_wire(a);
  EXPECT_EQ(c.kind, ThrustCommand::Kind::finite);
  EXPECT_EQ(c.thrust_lvlh_n, astro::Vec3(1.0, 2.0, 3.0));
  EXPECT_EQ(c.duration_s, 5.0);
  EXPECT_EQ(c.dv_lvlh_mps, astro::Vec3::Zero());
  a.safe_mode(true);  // safe mode: no thrust whatever else the sample says
  EXPECT_EQ(world::wire::from_wire(a).kind, ThrustCommand::Kind::none);
}

TEST(WorldWire, SensorFrameCarriesTheStampAndAtMostMaxLinks) {
  world::SensorOutput so;
  so.sc_id = 4;
  so.gnss.valid = true;
  so.gnss.pos_eci_m = astro::Vec3(7e6, 1.0, 2.0);
  for (std::uint32_t id = 10; id < 10 + ffsim::MAX_LINKS + 3; ++id)
    so.links.push_back({id, {true, 100.0 + id, 0.01}});
  const std::vector<std::uint32_t> live{4, 10, 11};
  const auto f = world::wire::to_wire(so, {12, 120.0, 10, 3, 2}, live);
  EXPECT_EQ(f.sc_id(), 4u);
  EXPECT_EQ(f.step(), 12u);
  EXPECT_EQ(f.t(), 120.0);
  EXPECT_EQ(f.gnss().t(), 120.0);
  EXPECT_TRUE(f.gnss().valid());
  EXPECT_EQ(f.gnss().pos_eci_m()[0], 7e6);
  ASSERT_EQ(f.ranging().size(), ffsim::MAX_LINKS);
  EXPECT_EQ(f.ranging()[0].to_id(), 10u);
  EXPECT_EQ(f.ranging()[0].range_m(), 110.0);
  EXPECT_EQ(f.live_ids(), live);
  EXPECT_EQ(f.chief_id(), 10u);
  EXPECT_EQ(f.chief_epoch(), 3u);
  EXPECT_EQ(f.guidance_version(), 2u);
  EXPECT_FALSE(f.dropped());
  const auto notice = world::wire::dropped_notice(5, 12, 120.0, live);
  EXPECT_TRUE(notice.dropped());
  EXPECT_EQ(notice.sc_id(), 5u);
  EXPECT_TRUE(notice.ranging().empty());
  EXPECT_FALSE(notice.gnss().valid());
}

TEST(WorldWire, TruthStateIsTheCoreTruth) {
  world::TruthOutput t{3, {astro::Vec3(1.0, 2.0, 3.0), astro::Vec3(4.0, 5.0, 6.0)}, 99.5};
  const auto s = world::wire::to_wire(t, 7, 70.0);
  EXPECT_EQ(s.sc_id(), 3u);
  EXPECT_EQ(s.step(), 7u);
  EXPECT_EQ(s.t(), 70.0);
  EXPECT_EQ(s.pos_eci_m()[2], 3.0);
  EXPECT_EQ(s.vel_eci_mps()[0], 4.0);
  EXPECT_EQ(s.mass_kg(), 99.5);
}

}  // namespace
