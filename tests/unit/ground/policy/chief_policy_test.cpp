// Tests of ground/policy/chief_policy.hpp: chief reassignment on loss, operator request and fuel balance,
// and monotonic epochs (DESIGN §5 "Ground"). The rules are discrete, so every expectation is exact.
#include "ground/policy/chief_policy.hpp"

#include <gtest/gtest.h>

#include <array>
#include <limits>

namespace ffsim::ground {
namespace {

SpacecraftTelemetry sc_with(std::uint32_t id, double fuel_kg, double dist_m, std::uint64_t hk_step = 600,
                            double sigma_m = 1.0) {
  SpacecraftTelemetry sc;
  sc.sc_id = id;
  sc.fuel_initial_kg = 5.0;
  sc.isp_s = 60.0;
  HousekeepingTm hk;
  hk.step = hk_step;
  hk.mode = SpacecraftMode::formation_keeping;
  hk.fuel_kg = fuel_kg;
  hk.mass_kg = 95.0 + fuel_kg;
  hk.nav_sigma_pos_m = sigma_m;
  hk.chief_id = 2;
  hk.chief_epoch = 1;
  sc.hk = hk;
  NavTm nav;
  nav.step = hk_step;
  nav.t_s = 10.0 * static_cast<double>(hk_step);
  nav.rel_valid = true;
  nav.chief_id = 2;
  nav.chief_epoch = 1;
  nav.rel_pos_lvlh_m = astro::Vec3(0.0, dist_m, 0.0);
  sc.nav = nav;
  return sc;
}

// Chief 2 plus deputies 3…8 at step 600; 6 has a poor filter, 7 stale housekeeping, 8 is in safe mode.
FormationSnapshot formation() {
  FormationSnapshot s;
  s.step = 600;
  s.t_s = 6000.0;
  s.chief_id = 2;
  s.chief_epoch = 1;
  s.spacecraft = {sc_with(2, 4.9, 0.0),      sc_with(3, 4.0, 100.0),           sc_with(4, 4.5, 300.0),
                  sc_with(5, 4.5005, 200.0), sc_with(6, 5.0, 50.0, 600, 25.0), sc_with(7, 5.0, 50.0, 500),
                  sc_with(8, 5.0, 50.0)};
  s.spacecraft[6].hk->mode = SpacecraftMode::safe;
  s.spacecraft[0].nav->rel_valid = false;  // the chief has no relative estimate
  return s;
}

HealthReport health_of(const FormationSnapshot& s) { return assess_health(s, {5, 10.0}); }

TEST(ChiefPolicy, KeepsAHealthyChief) {
  const FormationSnapshot s = formation();
  const ChiefDecision d = decide_chief(s, health_of(s), {});
  EXPECT_EQ(d.outcome, ChiefOutcome::keep);
  EXPECT_EQ(d.chief_id, 2u);
  EXPECT_EQ(d.epoch, 1u);
  EXPECT_FALSE(d.changed());
}

TEST(ChiefPolicy, AStaleChiefIsNotReplaced) {
  // A Housekeeping deadline marks the chief stale, not lost: no reassignment (spec item 1).
  FormationSnapshot s = formation();
  s.spacecraft[0].hk->step = 550;
  const HealthReport h = health_of(s);
  ASSERT_TRUE(h.find(2)->stale);
  const ChiefDecision d = decide_chief(s, h, {});
  EXPECT_EQ(d.outcome, ChiefOutcome::keep);
  EXPECT_EQ(d.reason, "chief alive");
}

TEST(ChiefPolicy, ChiefLostPicksMostFuelThenClosestToCentre) {
  // Candidates 3, 4, 5 (6: σ 25 m > 10 m, 7: stale, 8: safe mode). Most fuel: 4 (4.5 kg) and 5 (4.5005 kg)
  // tie within 1 g; 5 is closer to the (virtual) chief: 200 m vs 300 m.
  FormationSnapshot s = formation();
  s.spacecraft[0].in_live_set = false;
  const ChiefDecision d = decide_chief(s, health_of(s), {ChiefTrigger::automatic, std::nullopt});
  ASSERT_EQ(d.outcome, ChiefOutcome::change) << d.reason << ": " << d.detail;
  EXPECT_EQ(d.chief_id, 5u);
  EXPECT_EQ(d.reason, "chief lost");
  EXPECT_EQ(d.epoch, 2u);
  EXPECT_EQ(d.decided_step, 600u);
  EXPECT_EQ(d.effective_step, 601u);  // DESIGN §4 item 4
  EXPECT_NE(d.detail.find("closest to the centre"), std::string::npos) << d.detail;
}

TEST(ChiefPolicy, FuelDecidesBeforeGeometry) {
  FormationSnapshot s = formation();
  s.spacecraft[0].participant_present = false;
  s.spacecraft[2].hk->fuel_kg = 4.6;  // sc 4 now has clearly the most fuel, though farther out
  const ChiefDecision d = decide_chief(s, health_of(s), {});
  ASSERT_TRUE(d.changed());
  EXPECT_EQ(d.chief_id, 4u);
  EXPECT_EQ(d.reason, "chief lost");
}

TEST(ChiefPolicy, FullTieGoesToLowestId) {
  FormationSnapshot s = formation();
  s.spacecraft[0].dropped = true;
  s.spacecraft[2] = sc_with(4, 4.5, 200.0);
  s.spacecraft[3] = sc_with(5, 4.5, 200.5);  // within distance_tie_m = 1 m
  const ChiefDecision d = decide_chief(s, health_of(s), {});
  ASSERT_TRUE(d.changed());
  EXPECT_EQ(d.chief_id, 4u);
  EXPECT_NE(d.detail.find("lowest sc_id"), std::string::npos) << d.detail;
}

TEST(ChiefPolicy, RefusesWithoutHealthyCandidate) {
  FormationSnapshot s = formation();
  s.spacecraft[0].in_live_set = false;
  for (auto& sc : s.spacecraft) {
    if (sc.sc_id != 6 && sc.sc_id != 7 && sc.sc_id != 8) sc.in_live_set = false;
  }
  const ChiefDecision d = decide_chief(s, health_of(s), {});
  EXPECT_EQ(d.outcome, ChiefOutcome::refuse);
  EXPECT_EQ(d.reason, kReasonNoCandidate);
  EXPECT_EQ(d.chief_id, 2u);  // the chief in force stays on record
  EXPECT_EQ(d.epoch, 1u);
}

TEST(ChiefPolicy, OperatorRequest) {
  FormationSnapshot s = formation();
  s.spacecraft[1].in_live_set = false;  // sc 3 lost
  const HealthReport h = health_of(s);
  // Named, healthy.
  ChiefDecision d = decide_chief(s, h, {ChiefTrigger::operator_request, 4u});
  ASSERT_TRUE(d.changed());
  EXPECT_EQ(d.chief_id, 4u);
  EXPECT_EQ(d.reason, "operator request");
  EXPECT_EQ(d.epoch, 2u);
  // Named, lost / stale / poor navigation / safe mode / unknown / already chief: refused, saying why.
  d = decide_chief(s, h, {ChiefTrigger::operator_request, 3u});
  EXPECT_EQ(d.outcome, ChiefOutcome::refuse);
  EXPECT_EQ(d.reason, "sc 3 is lost");
  EXPECT_EQ(decide_chief(s, h, {ChiefTrigger::operator_request, 7u}).reason, "sc 7 is stale");
  EXPECT_EQ(decide_chief(s, h, {ChiefTrigger::operator_request, 6u}).reason, "sc 6 navigation not healthy");
  EXPECT_EQ(decide_chief(s, h, {ChiefTrigger::operator_request, 8u}).reason, "sc 8 is in safe mode");
  EXPECT_EQ(decide_chief(s, h, {ChiefTrigger::operator_request, 42u}).reason, "sc 42 is unknown");
  EXPECT_EQ(decide_chief(s, h, {ChiefTrigger::operator_request, 2u}).reason, "sc 2 is already chief");
  // Not named: the ranked choice among the others (5: 4.5005 kg ties 4 on fuel, closer).
  d = decide_chief(s, h, {ChiefTrigger::operator_request, std::nullopt});
  ASSERT_TRUE(d.changed());
  EXPECT_EQ(d.chief_id, 5u);
  EXPECT_EQ(d.reason, "operator request");
}

TEST(ChiefPolicy, OperatorCannotNameTheLostChief) {
  FormationSnapshot s = formation();
  s.spacecraft[0].in_live_set = false;
  const ChiefDecision d = decide_chief(s, health_of(s), {ChiefTrigger::operator_request, 2u});
  EXPECT_EQ(d.outcome, ChiefOutcome::refuse);
  EXPECT_EQ(d.reason, "sc 2 is lost");
}

TEST(ChiefPolicy, FuelBalanceTakesTheProposedCandidate) {
  const FormationSnapshot s = formation();
  const ChiefDecision d = decide_chief(s, health_of(s), {ChiefTrigger::fuel_balance, 3u});
  ASSERT_TRUE(d.changed());
  EXPECT_EQ(d.chief_id, 3u);
  EXPECT_EQ(d.reason, "fuel balance");
  EXPECT_EQ(decide_chief(s, health_of(s), {ChiefTrigger::fuel_balance, std::nullopt}).outcome,
            ChiefOutcome::refuse);
}

TEST(ChiefEpoch, NextIsOnePastTheLargestKnown) {
  EXPECT_EQ(*next_chief_epoch({}), 1u);  // nothing known: the initial assignment
  const std::array<std::uint32_t, 3> known{3, 7, 5};
  EXPECT_EQ(*next_chief_epoch(known), 8u);
  const std::array<std::uint32_t, 1> full{std::numeric_limits<std::uint32_t>::max()};
  EXPECT_FALSE(next_chief_epoch(full).has_value());
}

TEST(ChiefEpoch, MonotonicAcrossGroundRestart) {
  // A restarted ground knows epoch 9 from its archive, but a spacecraft already follows epoch 10 (the last
  // ChiefAssignment was published before the crash, its archive row was not committed): next is 11.
  FormationSnapshot s = formation();
  s.chief_epoch = 9;
  s.archive_max_epoch = 9;
  s.spacecraft[2].hk->chief_epoch = 10;
  EXPECT_EQ(max_known_epoch(s), 10u);
  s.spacecraft[0].in_live_set = false;
  const ChiefDecision d = decide_chief(s, health_of(s), {});
  ASSERT_TRUE(d.changed());
  EXPECT_EQ(d.epoch, 11u);
  // And two successive changes keep increasing.
  FormationSnapshot after = s;
  after.chief_id = d.chief_id;
  after.chief_epoch = d.epoch;
  const ChiefDecision d2 = decide_chief(after, health_of(after), {ChiefTrigger::operator_request, 4u});
  ASSERT_TRUE(d2.changed());
  EXPECT_EQ(d2.epoch, 12u);
}

}  // namespace
}  // namespace ffsim::ground
