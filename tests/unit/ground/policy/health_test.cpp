// Tests of ground/policy/health.hpp: the step-based lost / stale / navigation-healthy rules (DESIGN §4
// drops, §5 ground health). Exact: the rules are integer comparisons on steps and one threshold on σ.
#include "ground/policy/health.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ffsim::ground {
namespace {

SpacecraftTelemetry healthy_sc(std::uint32_t id, std::uint64_t hk_step, double sigma_m = 1.0) {
  SpacecraftTelemetry sc;
  sc.sc_id = id;
  HousekeepingTm hk;
  hk.step = hk_step;
  hk.nav_sigma_pos_m = sigma_m;
  hk.fuel_kg = 5.0;
  sc.hk = hk;
  return sc;
}

FormationSnapshot snapshot_at(std::uint64_t k) {
  FormationSnapshot s;
  s.step = k;
  s.t_s = 10.0 * static_cast<double>(k);
  s.chief_id = 2;
  s.chief_epoch = 1;
  return s;
}

TEST(Health, LostWhenDroppedByWorldOrParticipantRemoved) {
  // DESIGN §4: a member the world drops (StepStatus) or whose participant disappears is lost.
  FormationSnapshot s = snapshot_at(120);
  s.spacecraft = {healthy_sc(4, 120), healthy_sc(2, 120), healthy_sc(3, 120), healthy_sc(5, 120)};
  s.spacecraft[1].in_live_set = false;          // sc 2: not in live_ids
  s.spacecraft[2].participant_present = false;  // sc 3: participant removed
  s.spacecraft[3].dropped = true;               // sc 5: listed in dropped[]
  s.spacecraft[3].participant_present = false;  //        and gone: the world's word wins
  const HealthReport h = assess_health(s, {});
  ASSERT_EQ(h.spacecraft.size(), 4u);
  EXPECT_EQ(h.spacecraft[0].sc_id, 2u);  // sorted by sc_id
  EXPECT_TRUE(h.find(2)->lost);
  EXPECT_EQ(h.find(2)->lost_cause, LostCause::dropped_by_world);
  EXPECT_TRUE(h.find(3)->lost);
  EXPECT_EQ(h.find(3)->lost_cause, LostCause::participant_removed);
  EXPECT_EQ(h.find(5)->lost_cause, LostCause::dropped_by_world);
  EXPECT_FALSE(h.find(4)->lost);
  EXPECT_TRUE(h.find(4)->nav_healthy);
  for (std::uint32_t id : {2u, 3u, 5u}) {
    EXPECT_FALSE(h.find(id)->nav_healthy) << id;
    EXPECT_FALSE(h.find(id)->stale) << id;  // lost, not stale
  }
}

TEST(Health, HousekeepingDeadlineMarksStaleNotLost) {
  // stale ⇔ k − hk.step ≥ stale_after_steps: with 5, a sample at k − 4 is current, one at k − 5 is stale.
  const HealthConfig cfg{5, 10.0};
  FormationSnapshot s = snapshot_at(100);
  s.spacecraft = {healthy_sc(2, 96), healthy_sc(3, 95), healthy_sc(4, 40)};
  const HealthReport h = assess_health(s, cfg);
  EXPECT_FALSE(h.find(2)->stale);
  EXPECT_EQ(h.find(2)->steps_since_housekeeping, 4u);
  EXPECT_TRUE(h.find(3)->stale);
  EXPECT_EQ(h.find(3)->steps_since_housekeeping, 5u);
  EXPECT_TRUE(h.find(4)->stale);
  for (std::uint32_t id : {3u, 4u}) {
    EXPECT_FALSE(h.find(id)->lost) << id;
    EXPECT_TRUE(h.find(id)->alive()) << id;
    EXPECT_FALSE(h.find(id)->nav_healthy) << id;  // navigation healthy needs fresh housekeeping
  }
  EXPECT_NE(h.find(3)->detail.find("no housekeeping for 5 steps"), std::string::npos) << h.find(3)->detail;
}

TEST(Health, NoHousekeepingYetCountsStepsFromZero) {
  // Steps 0…k all missing: k + 1 steps without housekeeping.
  FormationSnapshot s = snapshot_at(3);
  SpacecraftTelemetry sc;
  sc.sc_id = 7;
  s.spacecraft = {sc};
  EXPECT_FALSE(assess_health(s, {5, 10.0}).find(7)->stale);  // 4 steps < 5
  s.step = 4;
  const HealthReport h = assess_health(s, {5, 10.0});
  EXPECT_TRUE(h.find(7)->stale);  // 5 steps
  EXPECT_EQ(h.find(7)->steps_since_housekeeping, 5u);
  EXPECT_FALSE(h.find(7)->nav_healthy);
}

TEST(Health, NavigationHealthyBelowSigmaThreshold) {
  // σ < limit is healthy; σ = limit, NaN and ∞ are not.
  FormationSnapshot s = snapshot_at(10);
  s.spacecraft = {healthy_sc(2, 10, 9.999), healthy_sc(3, 10, 10.0), healthy_sc(4, 10, NAN),
                  healthy_sc(5, 10, INFINITY)};
  const HealthReport h = assess_health(s, {5, 10.0});
  EXPECT_TRUE(h.find(2)->nav_healthy);
  EXPECT_FALSE(h.find(3)->nav_healthy);
  EXPECT_FALSE(h.find(4)->nav_healthy);
  EXPECT_FALSE(h.find(5)->nav_healthy);
  EXPECT_FALSE(h.find(3)->stale);
  EXPECT_NE(h.find(3)->detail.find("navigation not healthy"), std::string::npos);
}

TEST(Health, PureSameInputsSameReport) {
  FormationSnapshot s = snapshot_at(50);
  s.spacecraft = {healthy_sc(3, 50, 2.0), healthy_sc(2, 44, 1.0)};
  const HealthReport a = assess_health(s, {});
  const HealthReport b = assess_health(s, {});
  ASSERT_EQ(a.spacecraft.size(), b.spacecraft.size());
  for (std::size_t i = 0; i < a.spacecraft.size(); ++i) {
    EXPECT_EQ(a.spacecraft[i].sc_id, b.spacecraft[i].sc_id);
    EXPECT_EQ(a.spacecraft[i].stale, b.spacecraft[i].stale);
    EXPECT_EQ(a.spacecraft[i].detail, b.spacecraft[i].detail);
  }
  EXPECT_EQ(a.find(99), nullptr);
}

}  // namespace
}  // namespace ffsim::ground
