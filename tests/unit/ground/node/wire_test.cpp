// Tests of ground/node/wire.hpp: the checked enumerations (an unknown wire value is refused, not cast) and
// the guidance as FormationGuidance carries it, GCO cross-track amplitude included.
#include "ground/node/wire.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ffsim::ground {
namespace {

TEST(GroundWire, ModesConvertByValueAndAnUnknownOneIsRefused) {
  EXPECT_EQ(mode_from_wire(ffsim::MODE_STANDBY), SpacecraftMode::standby);
  EXPECT_EQ(mode_from_wire(ffsim::MODE_FORMATION_KEEPING), SpacecraftMode::formation_keeping);
  EXPECT_EQ(mode_from_wire(ffsim::MODE_RECONFIGURING), SpacecraftMode::reconfiguring);
  EXPECT_EQ(mode_from_wire(ffsim::MODE_SAFE), SpacecraftMode::safe);
  EXPECT_FALSE(mode_from_wire(4).has_value());
  EXPECT_FALSE(mode_from_wire(255).has_value());
  EXPECT_EQ(to_wire(SpacecraftMode::safe), ffsim::MODE_SAFE);
  ffsim::Housekeeping hk;
  hk.sc_id(3);
  hk.step(12);
  hk.mode(ffsim::MODE_SAFE);
  hk.role(ffsim::ROLE_CHIEF);
  hk.fuel_kg(4.5);
  const auto tm = from_wire(hk);
  ASSERT_TRUE(tm);
  EXPECT_EQ(tm->step, 12u);
  EXPECT_EQ(tm->mode, SpacecraftMode::safe);
  EXPECT_TRUE(tm->is_chief);
  EXPECT_EQ(tm->fuel_kg, 4.5);
  hk.mode(9);
  EXPECT_FALSE(from_wire(hk).has_value()) << "mode 9 is no MODE_*";
}

TEST(GroundWire, CommandKindsAndRepliesCarryTheIdlValues) {
  GroundCommand c;
  c.sc_id = 2;
  c.cmd_id = 17;
  c.effective_step = 61;
  c.kind = CommandKind::mode_standby;
  c.text = std::string(200, 'x');
  const auto w = to_wire(c);
  EXPECT_EQ(w.kind(), ffsim::CMD_MODE_STANDBY);
  EXPECT_EQ(w.cmd_id(), 17u);
  EXPECT_EQ(w.effective_step(), 61u);
  EXPECT_EQ(w.text().size(), 128u);
  EXPECT_EQ(to_wire(OperatorAnswer{4, 5, ReplyStatus::rejected, 0, "no"}).status(), ffsim::REPLY_REJECTED);
}

TEST(GroundWire, GuidanceRoundTripsAndAGcoCarriesItsCrossTrackAmplitude) {
  Guidance g;
  g.sc_id = 3;
  g.version = 4;
  g.effective_step = 121;
  g.geometry = GuidanceGeometry::gco;
  g.slot = {500.0, 0.0, 2.0, 1e-7, 60.0};
  g.rho_cross_m = cross_track_amplitude_m(g.geometry, 500.0);
  g.virtual_chief = true;
  g.ref_mean.a_m = 6878137.0;
  g.ref_mean.i_rad = 1.7;
  const auto w = to_wire(g);
  EXPECT_EQ(w.geometry(), ffsim::GEOMETRY_GCO);
  EXPECT_EQ(w.rho_m(), 500.0);
  EXPECT_EQ(w.rho_cross_m(), std::sqrt(3.0) / 2.0 * 500.0);
  EXPECT_EQ(w.ref_t(), 60.0);
  const auto back = from_wire(w);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->version, 4u);
  EXPECT_EQ(back->geometry, GuidanceGeometry::gco);
  EXPECT_EQ(back->slot.alpha_dot_radps, 1e-7);
  EXPECT_EQ(back->slot.ref_t_s, 60.0);
  EXPECT_EQ(back->rho_cross_m, w.rho_cross_m());
  EXPECT_TRUE(back->virtual_chief);
  EXPECT_EQ(back->ref_mean.i_rad, 1.7);
  auto bad = w;
  bad.geometry(7);
  EXPECT_FALSE(from_wire(bad).has_value()) << "geometry 7 is no GEOMETRY_*";
}

}  // namespace
}  // namespace ffsim::ground
