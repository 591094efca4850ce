// spacecraft/core/flight_core.hpp: whose NavState(k−1) a step waits for (DESIGN §4), and FlightCore::step on
// hand-built inputs: the ground commands' lifecycle, the guidance in force and the reconfiguring mode, the chief
// in force and a chief change, the drop. Exact: ids, modes, ack texts, flags; the one time (the LQR's settle
// orbit) is checked a second either side of its computed value.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <numbers>
#include <string>
#include <vector>

#include "astro/constants.hpp"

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

// ---- FlightCore::step on hand-built inputs ----------------------------------------------------------------

constexpr double kR_m = 6878137.0;  // the demo's reference a, on the x axis at t = 0
const double kV_mps = std::sqrt(astro::kEgm96.mu_m3ps2 / kR_m);

// A raw fix of a spacecraft offset `along_m` along-track (y) from the chief's straight-line motion.
nav::GnssFix fix_at(double t_s, double along_m = 0.0, bool valid = true) {
  return {valid, t_s, astro::Vec3(kR_m, kV_mps * t_s + along_m, 0.0), astro::Vec3(0.0, kV_mps, 0.0)};
}

PeerReport report_of(std::uint32_t sc_id, double t_s, double along_m) {
  PeerReport p;
  p.sc_id = sc_id;
  p.t_s = t_s;
  p.raw_fix = fix_at(t_s, along_m);
  p.abs_valid = true;
  p.abs = {p.raw_fix.pos_eci_m, p.raw_fix.vel_eci_mps};
  p.abs_cov = astro::Mat6::Identity();
  p.chief_id = 1;
  return p;
}

StepInputs inputs(std::uint64_t k, double t_s, std::uint32_t chief_id = 1) {
  StepInputs in;
  in.k = k;
  in.t_s = t_s;
  in.own.gnss = fix_at(t_s, 500.0);
  in.chief.frame_chief_id = chief_id;
  return in;
}

GroundCommand command(std::uint32_t cmd_id, std::uint64_t effective_step, CommandKind kind,
                      std::uint32_t wire_kind = 0) {
  return {cmd_id, effective_step, kind, wire_kind, "cmd " + std::to_string(cmd_id)};
}

StepOutputs step_ok(FlightCore& core, const StepInputs& in) {
  auto out = core.step(in);
  EXPECT_TRUE(out.has_value()) << out.error().message;
  return out ? *out : StepOutputs{};
}

void expect_ack(const CommandAck& a, std::uint32_t cmd_id, std::uint64_t step, AckStatus status,
                const std::string& reason) {
  EXPECT_EQ(a.cmd_id, cmd_id);
  EXPECT_EQ(a.step, step);
  EXPECT_EQ(a.status, status) << to_string(a.status);
  EXPECT_EQ(a.reason, reason);
  EXPECT_EQ(a.text, "cmd " + std::to_string(cmd_id));
}

TEST(FlightCoreStep, ACommandIsAcceptedWhenSeenAndCompletedAtItsEffectiveStep) {
  FlightCore core(demo_part(2, {}));
  const std::vector<GroundCommand> cmds = {command(7, 2, CommandKind::mode_standby)};
  StepInputs in = inputs(0, 0.0);
  in.commands = cmds;
  auto out = step_ok(core, in);
  ASSERT_EQ(out.acks.size(), 1u);
  expect_ack(out.acks[0], 7, 0, AckStatus::accepted, "effective at step 2");
  EXPECT_EQ(out.health.mode, Mode::formation_keeping) << "not in force before its step";
  out = step_ok(core, inputs(1, 1.0));
  EXPECT_TRUE(out.acks.empty()) << "held, answered once";
  EXPECT_EQ(out.health.mode, Mode::formation_keeping);
  out = step_ok(core, inputs(2, 2.0));
  ASSERT_EQ(out.acks.size(), 1u);
  expect_ack(out.acks[0], 7, 2, AckStatus::completed, "mode standby from step 2");
  EXPECT_EQ(out.health.mode, Mode::standby);
  out = step_ok(core, inputs(3, 3.0));
  EXPECT_TRUE(out.acks.empty());
  EXPECT_EQ(out.health.mode, Mode::standby);
}

TEST(FlightCoreStep, ALateCommandIsAppliedAtOnceSayingHowLate) {
  FlightCore core(demo_part(2, {}));
  step_ok(core, inputs(0, 0.0));
  const std::vector<GroundCommand> cmds = {command(3, 1, CommandKind::mode_safe)};
  StepInputs in = inputs(4, 4.0);
  in.commands = cmds;
  const auto out = step_ok(core, in);
  ASSERT_EQ(out.acks.size(), 2u);
  expect_ack(out.acks[0], 3, 4, AckStatus::accepted, "effective at step 1");
  expect_ack(out.acks[1], 3, 4, AckStatus::completed, "mode safe from step 4 (late: effective step was 1)");
  EXPECT_EQ(out.health.mode, Mode::safe);
}

TEST(FlightCoreStep, AnUnknownKindIsRejectedOnce) {
  FlightCore core(demo_part(2, {}));
  const std::vector<GroundCommand> cmds = {command(9, 0, CommandKind::unknown, 42)};
  StepInputs in = inputs(0, 0.0);
  in.commands = cmds;
  auto out = step_ok(core, in);
  ASSERT_EQ(out.acks.size(), 1u);
  expect_ack(out.acks[0], 9, 0, AckStatus::rejected, "unknown command kind 42");
  EXPECT_EQ(out.health.mode, Mode::formation_keeping);
  out = step_ok(core, inputs(1, 1.0));
  EXPECT_TRUE(out.acks.empty());
}

TEST(FlightCoreStep, OfCommandsEffectiveTogetherTheLastOneWins) {
  FlightCore core(demo_part(2, {}));
  // Received out of order, with a second copy of cmd 4 (the first copy counts) and an unknown kind.
  const std::vector<GroundCommand> cmds = {
      command(5, 1, CommandKind::mode_safe), command(4, 1, CommandKind::mode_standby),
      command(4, 1, CommandKind::mode_safe), command(6, 1, CommandKind::unknown, 200)};
  StepInputs in = inputs(0, 0.0);
  in.commands = cmds;
  auto out = step_ok(core, in);
  ASSERT_EQ(out.acks.size(), 3u);
  expect_ack(out.acks[0], 6, 0, AckStatus::rejected, "unknown command kind 200");
  expect_ack(out.acks[1], 4, 0, AckStatus::accepted, "effective at step 1");
  expect_ack(out.acks[2], 5, 0, AckStatus::accepted, "effective at step 1");
  out = step_ok(core, inputs(1, 1.0));
  ASSERT_EQ(out.acks.size(), 2u);
  // cmd_id order: 4 (standby), then 5 (safe) wins; both report the mode in force.
  expect_ack(out.acks[0], 4, 1, AckStatus::completed, "mode safe from step 1");
  expect_ack(out.acks[1], 5, 1, AckStatus::completed, "mode safe from step 1");
  EXPECT_EQ(out.health.mode, Mode::safe);
}

TEST(FlightCoreStep, DroppedIsSafeWhateverWasCommanded) {
  FlightCore core(demo_part(2, {}));
  const std::vector<GroundCommand> cmds = {command(1, 0, CommandKind::mode_keep)};
  StepInputs in = inputs(0, 0.0);
  in.commands = cmds;
  in.dropped = true;
  const auto out = step_ok(core, in);
  EXPECT_EQ(out.health.mode, Mode::safe);
  ASSERT_EQ(out.acks.size(), 2u);
  expect_ack(out.acks[1], 1, 0, AckStatus::completed, "mode safe from step 0");
  EXPECT_FALSE(out.burn.has_value());
  EXPECT_EQ(step_ok(core, inputs(1, 1.0)).health.mode, Mode::safe) << "left only by a command";
}

TEST(FlightCoreStep, WithoutGuidanceTheDesignedSlotIsInForce) {
  FlightCore core(demo_part(2, {}));
  EXPECT_EQ(step_ok(core, inputs(0, 0.0)).guidance_version, 0u);
  StepInputs in = inputs(1, 1.0);
  in.guidance = Guidance{3, 500.0, 0.0, 0.0, 0.0, false, 0.0};
  EXPECT_EQ(step_ok(core, in).guidance_version, 3u);
}

Guidance version(std::uint32_t v) { return Guidance{v, 500.0, 0.0, 0.0, 0.0, false, 0.0}; }

TEST(FlightCoreStep, ANewGuidanceVersionReconfiguresUntilTheLqrSettleOrbitEnds) {
  FlightCore core(demo_part(2, {"control.law=lqr"}));
  StepInputs in = inputs(0, 0.0);
  in.guidance = version(1);
  EXPECT_EQ(step_ok(core, in).health.mode, Mode::formation_keeping) << "the first version is no change";
  // From then on no fixes: the absolute estimate is the step-0 fix, propagated.
  const auto later = [&](std::uint64_t k, double t_s, std::uint32_t v) {
    StepInputs i = inputs(k, t_s);
    i.own.gnss.valid = false;
    i.guidance = version(v);
    return step_ok(core, i).health.mode;
  };
  EXPECT_EQ(later(1, 10.0, 2), Mode::reconfiguring);
  // One orbit at the absolute estimate's radius when the reconfiguration began (the step-0 fix).
  const double r = fix_at(0.0, 500.0).pos_eci_m.norm();
  const double orbit_s = 2.0 * std::numbers::pi * std::sqrt(r * r * r / astro::kEgm96.mu_m3ps2);
  EXPECT_EQ(later(2, 10.0 + orbit_s - 1.0, 2), Mode::reconfiguring);
  EXPECT_EQ(later(3, 10.0 + orbit_s + 1.0, 2), Mode::formation_keeping);
}

TEST(FlightCoreStep, ANewGuidanceVersionReconfiguresTheDeputyUntilAnArcIsPlanned) {
  FlightCore core(demo_part(2, {}));
  StepInputs in = inputs(0, 0.0);
  in.guidance = version(1);
  step_ok(core, in);
  in = inputs(1, 1.0);
  in.guidance = version(2);
  EXPECT_EQ(step_ok(core, in).health.mode, Mode::reconfiguring);
  in = inputs(2, 2.0);
  in.guidance = version(2);
  EXPECT_EQ(step_ok(core, in).health.mode, Mode::reconfiguring) << "no estimate, no arc: still going";
}

TEST(FlightCoreStep, TheChiefKeepsNoSlotToReconfigure) {
  FlightCore core(demo_part(1, {}));
  StepInputs in = inputs(0, 0.0);
  in.guidance = version(1);
  step_ok(core, in);
  in = inputs(1, 1.0);
  in.guidance = version(2);
  const auto out = step_ok(core, in);
  EXPECT_TRUE(out.health.chief);
  EXPECT_EQ(out.health.mode, Mode::formation_keeping);
}

TEST(FlightCoreStep, TheChiefInForceIsTheAssignmentOfTheFrameEpoch) {
  EXPECT_EQ(resolve_chief({0, 1, 0}), 1u) << "no assignment yet: the frame's";
  EXPECT_EQ(resolve_chief({2, 1, 3}), 3u);
  FlightCore core(demo_part(2, {}));
  EXPECT_EQ(core.chief_id(), 0u) << "before the first step";
  auto out = step_ok(core, inputs(0, 0.0));
  EXPECT_EQ(out.nav.chief_id, 1u);
  EXPECT_FALSE(out.health.chief);
  EXPECT_EQ(core.chief_id(), 1u);
  StepInputs in = inputs(1, 1.0);
  in.chief = {4, 1, 2};
  out = step_ok(core, in);
  EXPECT_EQ(out.nav.chief_id, 2u);
  EXPECT_EQ(out.chief_epoch, 4u);
  EXPECT_TRUE(out.health.chief);
  EXPECT_FALSE(out.nav.rel_valid) << "the chief publishes no relative estimate";
  EXPECT_EQ(core.chief_id(), 2u);
}

TEST(FlightCoreStep, AChiefChangeWithoutTheNewChiefsReportColdStartsTheDeputyFilter) {
  FlightCore core(demo_part(2, {"nav.cooperative=off"}));
  step_ok(core, inputs(0, 0.0));
  // Step 1: the chief's step-0 report and our step-0 fix initialise the relative estimate.
  std::vector<PeerReport> peers = {report_of(1, 0.0, 0.0)};
  StepInputs in = inputs(1, 1.0);
  in.peers = peers;
  auto out = step_ok(core, in);
  ASSERT_TRUE(out.nav.rel_valid);
  EXPECT_NEAR(out.nav.rel_lvlh(1), 500.0, 5.0) << "along-track offset of the fixes; 10 m prior σ";
  // Step 2: spacecraft 3 is chief (epoch 1), but only the old chief reported: nothing to re-reference from.
  peers = {report_of(1, 1.0, 0.0)};
  in = inputs(2, 2.0);
  in.chief = {1, 1, 3};
  in.peers = peers;
  out = step_ok(core, in);
  EXPECT_EQ(out.nav.chief_id, 3u);
  EXPECT_FALSE(out.nav.rel_valid) << "restarted about the new chief, with none of its data yet";
}

TEST(FlightCoreStep, PeerDataFollowTheChiefOfTheLastStep) {
  FlightCore core(demo_part(3, {"nav.cooperative=off"}));
  const Ids live = {1, 2, 3, 4};
  step_ok(core, inputs(0, 0.0));
  EXPECT_EQ(core.peers_to_wait_for(live, 1), (Ids{1}));
  EXPECT_EQ(core.peers_to_wait_for(live, 2), (Ids{1, 2})) << "a change: the old chief's report too";
  StepInputs in = inputs(1, 1.0);
  in.chief = {1, 1, 2};
  step_ok(core, in);
  EXPECT_EQ(core.peers_to_wait_for(live, 2), (Ids{2}));
  EXPECT_EQ(core.peers_to_wait_for(live, 3), Ids{}) << "becoming the chief: nobody";
  FlightCore joint(demo_part(3, {}));
  EXPECT_EQ(joint.peers_to_wait_for(live, 1), (Ids{1, 2, 4}));
}

}  // namespace
}  // namespace ffsim::fsw
