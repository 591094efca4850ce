// spacecraft/nav/relative_estimator.hpp: one interface over the joint and the per-deputy relative filters.
// Hand-built reports: a chief on the x axis moving along +y, members offset along-track (LVLH y); fixes without
// noise, on straight lines rather than orbits, so a 1 s step moves an estimate by < 1 m (the LVLH rate ω × ρ of
// 500 m at n ≈ 1.1e-3 rad/s is 0.55 m/s): positions are checked to 5 m against the 10 m prior σ.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "astro/constants.hpp"
#include "spacecraft/nav/relative_estimator.hpp"

namespace ffsim::fsw::nav {
namespace {

constexpr double kR_m = 6878137.0;
const double kV_mps = std::sqrt(astro::kEgm96.mu_m3ps2 / kR_m);

GnssFix fix_at(double t_s, double along_m) {
  return {true, t_s, astro::Vec3(kR_m, kV_mps * t_s + along_m, 0.0), astro::Vec3(0.0, kV_mps, 0.0)};
}

PeerReport report_of(std::uint32_t sc_id, double t_s, double along_m) {
  PeerReport p;
  p.sc_id = sc_id;
  p.t_s = t_s;
  p.raw_fix = fix_at(t_s, along_m);
  p.abs_valid = true;
  p.abs = {p.raw_fix.pos_eci_m, p.raw_fix.vel_eci_mps};
  p.abs_cov = astro::Mat6::Identity();
  return p;
}

RelativeNavConfig config() {
  RelativeNavConfig c;
  c.model = PredictionModel::nonlinear_j2;
  return c;
}

// Steps 0 and 1 of spacecraft 2 (500 m ahead of chief 1): the chief's step-0 report starts the estimate.
RelativeStepResult start(RelativeEstimator& e, const std::vector<PeerReport>& peers_at_0) {
  EXPECT_TRUE(e.step({0.0, 1, 0, {}, std::nullopt, std::nullopt, {}}).has_value());
  EXPECT_FALSE(e.initialized());
  const auto r = e.step({1.0, 1, 1, peers_at_0, fix_at(0.0, 500.0), std::nullopt, {}});
  EXPECT_TRUE(r.has_value());
  return r ? *r : RelativeStepResult{};
}

TEST(RelativeEstimator, BothFiltersStartFromTheDifferencedFixes) {
  for (const bool joint : {false, true}) {
    const auto e = make_relative_estimator(config(), joint, 2, 1, false);
    const std::vector<PeerReport> peers = {report_of(1, 0.0, 0.0)};
    const RelativeStepResult r = start(*e, peers);
    ASSERT_TRUE(e->initialized()) << "joint " << joint;
    EXPECT_TRUE(r.max_nis.has_value());
    ASSERT_TRUE(r.rel_at_chief_t.has_value()) << "the controller's state at the chief's report time";
    EXPECT_NEAR((*r.rel_at_chief_t)(1), 500.0, 5.0);
    EXPECT_NEAR(e->state()(1), 500.0, 5.0);
    EXPECT_NEAR(e->state()(0), 0.0, 5.0);
  }
}

TEST(RelativeEstimator, TheChiefRunsNoPerDeputyFilter) {
  const auto e = make_relative_estimator(config(), false, 1, 1, false);
  const std::vector<PeerReport> peers = {report_of(2, 0.0, 500.0)};
  ASSERT_TRUE(e->step({0.0, 1, 0, {}, std::nullopt, std::nullopt, {}}).has_value());
  const auto r = e->step({1.0, 1, 1, peers, fix_at(0.0, 0.0), std::nullopt, {}});
  ASSERT_TRUE(r.has_value());
  EXPECT_FALSE(r->max_nis.has_value());
  EXPECT_FALSE(e->initialized());
}

TEST(RelativeEstimator, AChiefChangeReReferencesAboutTheNewChief) {
  // Spacecraft 3 is 1000 m behind chief 1 and reports its estimate about it; from step 2 it is the chief.
  for (const bool joint : {false, true}) {
    const auto e = make_relative_estimator(config(), joint, 2, 1, false);
    std::vector<PeerReport> peers = {report_of(1, 0.0, 0.0), report_of(3, 0.0, -1000.0)};
    peers[1].rel_valid = true;
    peers[1].chief_id = 1;
    peers[1].rel_lvlh << 0.0, -1000.0, 0.0, 0.0, 0.0, 0.0;
    peers[1].rel_cov = astro::Mat6::Identity() * 1e-2;
    start(*e, peers);
    ASSERT_TRUE(e->initialized()) << "joint " << joint;
    for (auto& p : peers) {
      p = report_of(p.sc_id, 1.0, p.sc_id == 1 ? 0.0 : -1000.0);
      p.chief_id = 1;
    }
    peers[1].rel_valid = true;
    peers[1].rel_lvlh << 0.0, -1000.0, 0.0, 0.0, 0.0, 0.0;
    peers[1].rel_cov = astro::Mat6::Identity() * 1e-2;
    const OwnAbsolute own{
        1.0, {fix_at(1.0, 500.0).pos_eci_m, fix_at(1.0, 500.0).vel_eci_mps}, astro::Mat6::Identity()};
    const auto r = e->step({2.0, 3, 1, peers, fix_at(1.0, 500.0), own, {}});
    ASSERT_TRUE(r.has_value());
    ASSERT_TRUE(e->initialized()) << "joint " << joint;
    EXPECT_NEAR(e->state()(1), 1500.0, 5.0) << "joint " << joint << ": 500 m ahead of 1, 1000 m behind it";
  }
}

}  // namespace
}  // namespace ffsim::fsw::nav
