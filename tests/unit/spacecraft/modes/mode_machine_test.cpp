// spacecraft/modes/mode_machine.hpp: the mode transitions of DESIGN §4. Exact: modes and times are set, not
// computed.
#include <gtest/gtest.h>

#include "spacecraft/modes/mode_machine.hpp"

namespace ffsim::fsw::modes {
namespace {

ModeInputs at(double t_s, std::uint32_t version) {
  ModeInputs in;
  in.t_s = t_s;
  in.guidance_version = version;
  return in;
}

ModeInputs commanded(double t_s, std::uint32_t version, Mode m) {
  ModeInputs in = at(t_s, version);
  in.commanded = m;
  return in;
}

TEST(ModeMachine, StartsKeepingAndACommandSetsTheMode) {
  ModeMachine m;
  EXPECT_EQ(m.mode(), Mode::formation_keeping);
  EXPECT_TRUE(m.thrusting());
  EXPECT_FALSE(m.step(commanded(0.0, 0, Mode::standby)));
  EXPECT_EQ(m.mode(), Mode::standby);
  EXPECT_FALSE(m.thrusting());
  EXPECT_FALSE(m.step(at(1.0, 0)));
  EXPECT_EQ(m.mode(), Mode::standby) << "standby is left only by a command";
  m.step(commanded(2.0, 0, Mode::safe));
  EXPECT_EQ(m.mode(), Mode::safe);
  m.step(commanded(3.0, 0, Mode::formation_keeping));
  EXPECT_EQ(m.mode(), Mode::formation_keeping);
}

TEST(ModeMachine, DroppedIsSafeWhateverWasCommanded) {
  ModeMachine m;
  ModeInputs in = commanded(0.0, 0, Mode::formation_keeping);
  in.dropped = true;
  m.step(in);
  EXPECT_EQ(m.mode(), Mode::safe);
  EXPECT_FALSE(m.thrusting());
  m.step(at(1.0, 0));
  EXPECT_EQ(m.mode(), Mode::safe);
}

TEST(ModeMachine, TheFirstGuidanceVersionIsNoReconfiguration) {
  ModeMachine m;
  EXPECT_FALSE(m.step(at(0.0, 1)));
  EXPECT_EQ(m.mode(), Mode::formation_keeping);
}

TEST(ModeMachine, ANewSlotReconfiguresUntilTheFirstArcTowardItEnds) {
  ModeMachine m;
  m.step(at(0.0, 1));
  EXPECT_TRUE(m.step(at(100.0, 2)));
  EXPECT_EQ(m.mode(), Mode::reconfiguring);
  EXPECT_TRUE(m.thrusting());
  EXPECT_EQ(m.reconfiguration_end_s(), std::nullopt) << "no arc planned yet";
  m.step(at(200.0, 2));
  EXPECT_EQ(m.mode(), Mode::reconfiguring) << "no arc planned: it goes on";
  m.arc_planned(500.0);
  m.arc_planned(900.0);  // a later arc does not move the end
  EXPECT_EQ(m.reconfiguration_end_s(), 500.0);
  EXPECT_FALSE(m.step(at(499.0, 2)));
  EXPECT_EQ(m.mode(), Mode::reconfiguring);
  EXPECT_FALSE(m.step(at(500.0, 2)));
  EXPECT_EQ(m.mode(), Mode::formation_keeping);
  EXPECT_EQ(m.reconfiguration_end_s(), std::nullopt);
}

TEST(ModeMachine, AnArcOutsideAReconfigurationIsIgnored) {
  ModeMachine m;
  m.step(at(0.0, 1));
  m.arc_planned(10.0);
  EXPECT_TRUE(m.step(at(20.0, 2)));
  EXPECT_EQ(m.reconfiguration_end_s(), std::nullopt);
  m.step(at(30.0, 2));
  EXPECT_EQ(m.mode(), Mode::reconfiguring);
}

TEST(ModeMachine, ALawWithoutArcsSettlesForItsTime) {
  ModeMachine m;
  m.step(at(0.0, 1));
  ModeInputs in = at(100.0, 2);
  in.settle_s = 5400.0;
  EXPECT_TRUE(m.step(in));
  EXPECT_EQ(m.reconfiguration_end_s(), 5500.0);
  m.step(at(5499.0, 2));
  EXPECT_EQ(m.mode(), Mode::reconfiguring);
  m.step(at(5500.0, 2));
  EXPECT_EQ(m.mode(), Mode::formation_keeping);
}

TEST(ModeMachine, TheChiefLeavesAReconfigurationAtOnce) {
  ModeMachine m;
  m.step(at(0.0, 1));
  ModeInputs in = at(100.0, 2);
  in.is_chief = true;
  EXPECT_TRUE(m.step(in)) << "the slot changed: the caller replans";
  EXPECT_EQ(m.mode(), Mode::formation_keeping) << "the reference keeps no slot";
}

TEST(ModeMachine, ANewSlotInStandbyOrSafeChangesNothing) {
  ModeMachine m;
  m.step(at(0.0, 1));
  m.step(commanded(1.0, 1, Mode::standby));
  EXPECT_FALSE(m.step(at(2.0, 2)));
  EXPECT_EQ(m.mode(), Mode::standby);
  m.step(commanded(3.0, 2, Mode::formation_keeping));
  EXPECT_EQ(m.mode(), Mode::formation_keeping) << "the version was already seen: no reconfiguration";
  m.step(commanded(4.0, 2, Mode::safe));
  EXPECT_FALSE(m.step(at(5.0, 3)));
  EXPECT_EQ(m.mode(), Mode::safe);
}

TEST(ModeMachine, ACommandEndsAReconfiguration) {
  ModeMachine m;
  m.step(at(0.0, 1));
  m.step(at(1.0, 2));
  ASSERT_EQ(m.mode(), Mode::reconfiguring);
  m.step(commanded(2.0, 2, Mode::safe));
  EXPECT_EQ(m.mode(), Mode::safe);
  m.arc_planned(10.0);  // not reconfiguring any more: ignored
  m.step(commanded(3.0, 2, Mode::formation_keeping));
  EXPECT_EQ(m.mode(), Mode::formation_keeping);
}

TEST(ModeMachine, ModeWords) {
  EXPECT_EQ(to_string(Mode::standby), "standby");
  EXPECT_EQ(to_string(Mode::formation_keeping), "keep");
  EXPECT_EQ(to_string(Mode::reconfiguring), "reconfiguring");
  EXPECT_EQ(to_string(Mode::safe), "safe");
}

}  // namespace
}  // namespace ffsim::fsw::modes
