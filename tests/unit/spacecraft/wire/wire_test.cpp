// spacecraft/wire/wire.hpp: the IDL ↔ FlightCore conversions. Exact: every value is copied, none computed
// (the covariance's 21 packed values come back as the same doubles).
#include <gtest/gtest.h>

#include <string>

#include "spacecraft/wire/wire.hpp"

namespace ffsim::fsw::wire {
namespace {

TEST(SpacecraftWire, ModesAndAcksAreTheIdlConstants) {
  EXPECT_EQ(to_wire(Mode::standby), ffsim::MODE_STANDBY);
  EXPECT_EQ(to_wire(Mode::formation_keeping), ffsim::MODE_FORMATION_KEEPING);
  EXPECT_EQ(to_wire(Mode::reconfiguring), ffsim::MODE_RECONFIGURING);
  EXPECT_EQ(to_wire(Mode::safe), ffsim::MODE_SAFE);
  EXPECT_EQ(to_wire(AckStatus::accepted), ffsim::ACK_ACCEPTED);
  EXPECT_EQ(to_wire(AckStatus::rejected), ffsim::ACK_REJECTED);
  EXPECT_EQ(to_wire(AckStatus::completed), ffsim::ACK_COMPLETED);
}

TEST(SpacecraftWire, CommandKinds) {
  ffsim::Command c;
  c.cmd_id(12);
  c.effective_step(60);
  c.text("mode safe 2");
  const std::pair<std::uint8_t, CommandKind> kinds[] = {{ffsim::CMD_MODE_SAFE, CommandKind::mode_safe},
                                                        {ffsim::CMD_MODE_KEEP, CommandKind::mode_keep},
                                                        {ffsim::CMD_MODE_STANDBY, CommandKind::mode_standby},
                                                        {0, CommandKind::unknown},
                                                        {77, CommandKind::unknown}};
  for (const auto& [wire_kind, kind] : kinds) {
    c.kind(wire_kind);
    const GroundCommand g = from_wire(c);
    EXPECT_EQ(g.kind, kind) << int(wire_kind);
    EXPECT_EQ(g.wire_kind, wire_kind);
    EXPECT_EQ(g.cmd_id, 12u);
    EXPECT_EQ(g.effective_step, 60u);
    EXPECT_EQ(g.text, "mode safe 2");
  }
}

TEST(SpacecraftWire, AckReasonIsCutToTheIdlBound) {
  const CommandAck a{5, 9, AckStatus::completed, std::string(200, 'x'), "t"};
  const ffsim::CommandAck w = to_wire(a, 3);
  EXPECT_EQ(w.sc_id(), 3u);
  EXPECT_EQ(w.cmd_id(), 5u);
  EXPECT_EQ(w.step(), 9u);
  EXPECT_EQ(w.status(), ffsim::ACK_COMPLETED);
  EXPECT_EQ(w.reason(), std::string(128, 'x'));
}

TEST(SpacecraftWire, AZeroSlotIsTheReference) {
  ffsim::FormationGuidance g;
  g.version(4);
  g.alpha0_rad(0.5);
  g.alpha_dot_radps(1e-6);
  g.ref_t(30.0);
  EXPECT_TRUE(from_wire(g).at_reference);
  g.along_track_m(-200.0);
  EXPECT_FALSE(from_wire(g).at_reference);
  g.along_track_m(0.0);
  g.rho_m(500.0);
  const Guidance out = from_wire(g);
  EXPECT_FALSE(out.at_reference);
  EXPECT_EQ(out.version, 4u);
  EXPECT_EQ(out.rho_m, 500.0);
  EXPECT_EQ(out.alpha0_rad, 0.5);
  EXPECT_EQ(out.alpha_dot_radps, 1e-6);
  EXPECT_EQ(out.ref_t_s, 30.0);
}

TEST(SpacecraftWire, TheChiefOfTheFrameOrOfItsAssignment) {
  ffsim::SensorFrame f;
  f.chief_id(1);
  f.chief_epoch(0);
  EXPECT_EQ(resolve_chief(from_wire(f, std::nullopt)), 1u);
  ffsim::ChiefAssignment a;
  a.epoch(2);
  a.chief_id(3);
  f.chief_epoch(2);
  EXPECT_EQ(resolve_chief(from_wire(f, a)), 3u);
}

// What we publish as NavState is what a peer reads back (PeerReport), field for field.
TEST(SpacecraftWire, NavStateRoundTrip) {
  StepOutputs out;
  out.nav.raw_fix = {true, 12.0, astro::Vec3(1.0, 2.0, 3.0), astro::Vec3(4.0, 5.0, 6.0)};
  out.nav.abs_valid = true;
  out.nav.abs = {astro::Vec3(7e6, 1.0, -2.0), astro::Vec3(0.5, 7.6e3, 0.25)};
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) out.nav.abs_cov(i, j) = out.nav.abs_cov(j, i) = 1.0 + i * 6 + j + (i == j);
  out.nav.rel_valid = true;
  out.nav.chief_id = 1;
  out.nav.rel_lvlh << 10.0, -500.0, 3.0, 0.01, -0.02, 0.03;
  out.nav.rel_cov = out.nav.abs_cov * 1e-3;
  out.nav.range_bias_m = 0.2;
  out.nav.burn_dv_lvlh_mps = astro::Vec3(0.0, 1e-3, 0.0);
  out.chief_epoch = 2;
  out.ranges = {{3, true, true, 1000.0, -0.5}, {4, false, false, 0.0, 0.0}};
  const ffsim::NavState ns = to_wire(out, {2, 12, 12.0});
  EXPECT_EQ(ns.sc_id(), 2u);
  EXPECT_EQ(ns.step(), 12u);
  EXPECT_EQ(ns.chief_epoch(), 2u);
  const PeerReport p = from_wire(ns);
  EXPECT_EQ(p.sc_id, 2u);
  EXPECT_EQ(p.t_s, 12.0);
  EXPECT_EQ(p.raw_fix.valid, true);
  EXPECT_EQ(p.raw_fix.t_s, 12.0);
  EXPECT_EQ(p.raw_fix.pos_eci_m, out.nav.raw_fix.pos_eci_m);
  EXPECT_EQ(p.raw_fix.vel_eci_mps, out.nav.raw_fix.vel_eci_mps);
  EXPECT_TRUE(p.abs_valid);
  EXPECT_EQ(p.abs.pos_eci_m, out.nav.abs.pos_eci_m);
  EXPECT_EQ(p.abs.vel_eci_mps, out.nav.abs.vel_eci_mps);
  EXPECT_EQ(p.abs_cov, out.nav.abs_cov);
  EXPECT_TRUE(p.rel_valid);
  EXPECT_EQ(p.chief_id, 1u);
  EXPECT_EQ(p.rel_lvlh, out.nav.rel_lvlh);
  EXPECT_EQ(p.rel_cov, out.nav.rel_cov);
  EXPECT_EQ(p.range_bias_m, 0.2);
  EXPECT_EQ(p.burn_dv_lvlh_mps, out.nav.burn_dv_lvlh_mps);
  ASSERT_EQ(p.links.size(), 2u);
  EXPECT_EQ(p.links[0].partner_id, 3u);
  EXPECT_TRUE(p.links[0].range_valid);
  EXPECT_TRUE(p.links[0].rate_valid);
  EXPECT_EQ(p.links[0].range_m, 1000.0);
  EXPECT_EQ(p.links[0].range_rate_mps, -0.5);
  EXPECT_FALSE(p.links[1].range_valid);
}

TEST(SpacecraftWire, HousekeepingManeuverAndActuation) {
  StepOutputs out;
  out.health = {Mode::safe, true, 4.5, 99.5, 0.25, 0.3, 1.5, 0.01, 2.5, 7};
  out.nav.chief_id = 2;
  out.chief_epoch = 3;
  out.guidance_version = 4;
  const wire::Stamp s{2, 100, 100.0};
  const ffsim::Housekeeping hk = housekeeping(out, s, 5);
  EXPECT_EQ(hk.mode(), ffsim::MODE_SAFE);
  EXPECT_EQ(hk.role(), ffsim::ROLE_CHIEF);
  EXPECT_EQ(hk.fuel_kg(), 4.5);
  EXPECT_EQ(hk.mass_kg(), 99.5);
  EXPECT_EQ(hk.dv_used_mps(), 0.25);
  EXPECT_EQ(hk.dv_used_l1_mps(), 0.3);
  EXPECT_EQ(hk.nav_sigma_pos_m(), 1.5);
  EXPECT_EQ(hk.nav_sigma_vel_mps(), 0.01);
  EXPECT_EQ(hk.nis(), 2.5);
  EXPECT_EQ(hk.rejected_count(), 7u);
  EXPECT_EQ(hk.foreign_rejected_count(), 5u);
  EXPECT_EQ(hk.chief_id(), 2u);
  EXPECT_EQ(hk.chief_epoch(), 3u);
  EXPECT_EQ(hk.guidance_version(), 4u);
  ffsim::Actuation act = actuation(out, s);
  EXPECT_EQ(act.kind(), ffsim::ACTUATION_NONE);
  EXPECT_TRUE(act.safe_mode());
  EXPECT_EQ(act.dv_lvlh_mps()[1], 0.0);
  out.health.mode = Mode::formation_keeping;
  out.burn = Burn{8, astro::Vec3(0.0, 2e-3, -1e-4), 0.01, 4.49};
  act = actuation(out, s);
  EXPECT_EQ(act.kind(), ffsim::ACTUATION_IMPULSE);
  EXPECT_FALSE(act.safe_mode());
  EXPECT_EQ(act.dv_lvlh_mps()[1], 2e-3);
  EXPECT_EQ(act.dv_lvlh_mps()[2], -1e-4);
  const ffsim::ManeuverReport m = to_wire(*out.burn, s);
  EXPECT_EQ(m.maneuver_id(), 8u);
  EXPECT_EQ(m.dv_lvlh_mps()[1], 2e-3);
  EXPECT_EQ(m.duration_s(), 0.0);
  EXPECT_EQ(m.fuel_used_kg(), 0.01);
  EXPECT_EQ(m.fuel_left_kg(), 4.49);
}

}  // namespace
}  // namespace ffsim::fsw::wire
