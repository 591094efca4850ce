// Tests of ground/policy/keep_out.hpp: predicted minimum separation under CW ([Alfriend2010] Sec. 5.1,
// (5.16)) against exact CW solutions and a brute-force search, and the closing-spacecraft rule.
#include "ground/policy/keep_out.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>

#include "astro/relative/cw.hpp"

namespace ffsim::ground {
namespace {

using astro::Vec6;

constexpr double kPi = std::numbers::pi;
constexpr double kA = 7000e3;
const double kN = std::sqrt(3.986004418e14 / (kA * kA * kA));
const double kPeriod = 2.0 * kPi / kN;

Vec6 state(double x, double y, double z, double vx, double vy, double vz) {
  Vec6 s;
  s << x, y, z, vx, vy, vz;
  return s;
}

// A deputy at constant radial offset x0 drifting along-track: ẏ = −(3/2) n x0 keeps x ≡ x0 and gives
// y(t) = y0 − (3/2) n x0 t exactly under CW ((5.17)–(5.18) with ẋ0 = 0, ẏ0 = −1.5 n x0).
Vec6 drifting(double x0, double y0) { return state(x0, y0, 0.0, 0.0, -1.5 * kN * x0, 0.0); }

TEST(KeepOut, DriftingDeputyPassingAParkedOneIsExact) {
  // Parked deputy b at y = 150 m (an equilibrium); a drifts from y = 300 m at x = 20 m: the separation is
  // √(20² + (y_a − 150)²), minimum exactly 20 m at t = 150/(1.5 n·20).
  const Vec6 a = drifting(20.0, 300.0), b = state(0.0, 150.0, 0.0, 0.0, 0.0, 0.0);
  const ClosestApproach ca = closest_approach(a, b, kN, kPeriod);
  const double tca = 150.0 / (1.5 * kN * 20.0);
  ASSERT_LT(tca, kPeriod);
  // Bisection stops at 1e-3 s: |Δt| ≤ 5e-4 s, and the separation is quadratic about the TCA (v·Δt)²/(2d).
  EXPECT_NEAR(ca.time_to_ca_s, tca, 1e-3);
  EXPECT_NEAR(ca.min_separation_m, 20.0, 1e-9);
  EXPECT_NEAR(ca.separation_now_m, std::hypot(20.0, 150.0), 1e-9);
  // b is at rest: it closed nothing. a closed the whole gap; trapezoid on 720 samples/orbit (h ≈ 8.1 s):
  // error ≤ t_ca·h²/12·max|f''| with f = v·cos(angle), max|f''| ≈ v³/d² → ≈ 4e-3 m; 1e-2 m allows that.
  EXPECT_NEAR(ca.closure_b_m, 0.0, 1e-12);
  EXPECT_NEAR(ca.closure_a_m, std::hypot(20.0, 150.0) - 20.0, 1e-2);
  EXPECT_EQ(closing_spacecraft(3, 4, ca, 2, 1e-3), 3u);
  EXPECT_EQ(closing_spacecraft(4, 3, ClosestApproach{0, 0, 0, ca.closure_b_m, ca.closure_a_m}, 2, 1e-3), 3u);
  // Why the approach is integrated: at the TCA itself the mover's velocity is normal to the line of sight and
  // the parked one is at rest, so both instantaneous "speeds toward the other" are zero.
  const Vec6 a_tca = astro::relative::cw_stm(kN, ca.time_to_ca_s) * a;
  const astro::Vec3 los = (b.head<3>() - a_tca.head<3>()).normalized();
  EXPECT_NEAR(a_tca.tail<3>().dot(los), 0.0, 1e-6);
}

TEST(KeepOut, TwoSlotsOfOnePcoAreExact) {
  // Two deputies on one PCO of radius ρ, phases α1 and α2 (5.24)–(5.31): their difference is a PCO of radius
  // ρ' = 2ρ sin(Δα/2), whose separation ρ'√(1 + ¼ sin²ψ) has minimum ρ' where the radial difference is 0.
  const double rho = 100.0, a1 = 0.4, a2 = 0.4 + 20.0 * kPi / 180.0;
  const auto pco = [&](double al) {
    return state(0.5 * rho * std::sin(al), rho * std::cos(al), rho * std::sin(al),
                 0.5 * rho * kN * std::cos(al), -rho * kN * std::sin(al), rho * kN * std::cos(al));
  };
  const ClosestApproach ca = closest_approach(pco(a1), pco(a2), kN, kPeriod);
  EXPECT_NEAR(ca.min_separation_m, 2.0 * rho * std::sin(0.5 * (a2 - a1)), 1e-9);
  const Vec6 d = astro::relative::cw_stm(kN, ca.time_to_ca_s) * (pco(a2) - pco(a1));
  EXPECT_NEAR(d(0), 0.0, 1e-4);  // |ẋ| ≤ nρ'/2 ≈ 2e-2 m/s times the 5e-4 s bracket
  // The closures add up to the gap closed (trapezoid error, as above, well below 1 mm here).
  EXPECT_NEAR(ca.closure_a_m + ca.closure_b_m, ca.separation_now_m - ca.min_separation_m, 1e-3);
}

// Deterministic pseudo-random pairs: SplitMix64 [Steele2014] mapped to [−1, 1).
class PairSource {
 public:
  double uniform() {
    std::uint64_t z = (seed_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) * 0x1.0p-52 - 1.0;
  }
  // Positions ±800 m; velocities ±0.8 m/s for every third pair (km of drift per orbit), ±0.05 m/s otherwise.
  std::pair<Vec6, Vec6> next(int trial) {
    Vec6 a, b;
    for (int i = 0; i < 3; ++i) {
      a(i) = 800.0 * uniform();
      b(i) = 800.0 * uniform();
      a(i + 3) = (trial % 3 == 0 ? 0.8 : 0.05) * uniform();
      b(i + 3) = (trial % 3 == 0 ? 0.8 : 0.05) * uniform();
    }
    return {a, b};
  }

 private:
  std::uint64_t seed_ = 0x9e3779b97f4a7c15ULL;
};

// Brute force: the smallest separation on 10⁵ samples per orbit (δt ≈ 0.058 s), and how much such a scan can
// over-estimate the true minimum d found at t*: ½ d̈ (δt/2)², d̈ = (|ṙ|² + r·r̈)/d (r̈ from (5.13)), doubled.
struct Scan {
  double min_m;
  double excess_m;
};
Scan brute_force(const Vec6& d0, const ClosestApproach& ca) {
  constexpr int kBrute = 100000;
  const double dt = kPeriod / kBrute;
  double brute = d0.head<3>().norm();
  for (int k = 1; k <= kBrute; ++k) {
    brute = std::min(brute, astro::relative::cw_closed_form(d0, kN, dt * k).head<3>().norm());
  }
  const Vec6 x = astro::relative::cw_stm(kN, ca.time_to_ca_s) * d0;
  const double r_dot_a = x.head<3>().dot((astro::relative::cw_system_matrix(kN) * x).tail<3>());
  const double d_ddot = std::abs(x.tail<3>().squaredNorm() + r_dot_a) / ca.min_separation_m;
  return {brute, 2.0 * 0.5 * d_ddot * std::pow(0.5 * dt, 2) + 1e-9};
}

TEST(KeepOut, MatchesBruteForceOnVariedStates) {
  // 150 pairs with the default grid: a missed minimum would show as refined > scan; refined < scan − excess
  // would be a wrong minimum.
  PairSource src;
  for (int trial = 0; trial < 150; ++trial) {
    const auto [a, b] = src.next(trial);
    const ClosestApproach ca = closest_approach(a, b, kN, kPeriod);
    const Scan scan = brute_force(b - a, ca);
    EXPECT_LE(ca.min_separation_m, scan.min_m + 1e-9) << trial;
    EXPECT_GE(ca.min_separation_m, scan.min_m - scan.excess_m) << trial;
  }
}

TEST(KeepOut, CoarseGridStillFindsEveryMinimum) {
  // The default 720 samples per orbit are conservative: on these pairs a 16-per-orbit grid (8 per period of
  // the 2n harmonic) with its certification also finds every minimum, whether keep_out_m lies above every
  // separation (every interval rescanned) or is 0 (only intervals whose bound M h²/4 exceeds |r|² rescanned).
  KeepOutConfig coarse;
  coarse.samples_per_orbit = 16;
  PairSource src;
  for (int trial = 0; trial < 60; ++trial) {
    const auto [a, b] = src.next(trial);
    for (double keep_out : {1e5, 0.0}) {
      coarse.keep_out_m = keep_out;
      const ClosestApproach ca = closest_approach(a, b, kN, kPeriod, coarse);
      const Scan scan = brute_force(b - a, ca);
      EXPECT_LE(ca.min_separation_m, scan.min_m + 1e-9) << trial << " keep_out " << keep_out;
      EXPECT_GE(ca.min_separation_m, scan.min_m - scan.excess_m) << trial << " keep_out " << keep_out;
    }
  }
}

TEST(KeepOut, CertificationFindsAHiddenDip) {
  // A constructed miss: the relative motion nearly stalls along-track half an orbit ahead (ẏ = 9.27e-5 m/s at
  // x = 9.9 m, ẋ = 0: (5.21) gives a brief reversal), so |r| has a shallow minimum–maximum pair inside one
  // interval of a 16-per-orbit grid, and r·ṙ has the same sign at both ends of that interval: a bare
  // sign-change search would miss this minimum (by ≈ 2 cm). The interval is uncertified against
  // keep_out_m = 50 m, rescanned, and the minimum agrees with the brute-force scan.
  Vec6 stall;
  stall << 9.897441551449198, 1.2711783405767267, -18.465220167451186, 0.0, 9.266991839408579e-05, 0.0;
  const Vec6 d0 = astro::relative::cw_stm(kN, -0.5 * kPeriod) * stall;
  KeepOutConfig coarse;
  coarse.samples_per_orbit = 16;
  const ClosestApproach found = closest_approach(Vec6::Zero(), d0, kN, kPeriod, coarse);
  const Scan scan = brute_force(d0, found);
  EXPECT_LE(found.min_separation_m, scan.min_m + 1e-9);
  EXPECT_GE(found.min_separation_m, scan.min_m - scan.excess_m);
  // The TCA's grid interval shows no sign change of r·ṙ.
  const double h = kPeriod / 16.0;
  const double k = std::floor(found.time_to_ca_s / h);
  const auto g = [&](double t) {
    const Vec6 x = astro::relative::cw_stm(kN, t) * d0;
    return x.head<3>().dot(x.tail<3>());
  };
  EXPECT_GT(found.time_to_ca_s, k * h);
  EXPECT_EQ(g(k * h) < 0.0, g((k + 1) * h) < 0.0) << "t_ca " << found.time_to_ca_s;
}

TEST(KeepOut, ClosingRuleTiesAndChief) {
  // Ties (within closure_tie_m) go to the higher sc_id; the chief is never chosen against a deputy.
  ClosestApproach ca;
  ca.closure_a_m = 5.0;
  ca.closure_b_m = 5.0005;
  EXPECT_EQ(closing_spacecraft(3, 7, ca, 2, 1e-3), 7u);
  EXPECT_EQ(closing_spacecraft(7, 3, ca, 2, 1e-3), 7u);
  ca.closure_b_m = 4.0;
  EXPECT_EQ(closing_spacecraft(3, 7, ca, 2, 1e-3), 3u);
  ca.closure_a_m = 0.0;
  ca.closure_b_m = 0.0;
  EXPECT_EQ(closing_spacecraft(2, 1, ca, 2, 1e-3), 1u);  // the higher id would be the chief
  EXPECT_EQ(closing_spacecraft(1, 2, ca, 2, 1e-3), 1u);
}

SpacecraftTelemetry deputy(std::uint32_t id, const Vec6& x, double t_s, std::uint32_t chief = 2) {
  SpacecraftTelemetry sc;
  sc.sc_id = id;
  HousekeepingTm hk;
  hk.step = 100;
  hk.nav_sigma_pos_m = 1.0;
  sc.hk = hk;
  NavTm nav;
  nav.step = static_cast<std::uint64_t>(t_s / 10.0);
  nav.t_s = t_s;
  nav.rel_valid = true;
  nav.chief_id = chief;
  nav.rel_pos_lvlh_m = x.head<3>();
  nav.rel_vel_lvlh_mps = x.tail<3>();
  sc.nav = nav;
  return sc;
}

TEST(KeepOut, MonitorNamesPairsAndClosingDeputy) {
  // Chief 2 at the origin; 3 drifts past the parked 4 (20 m, as above); 5 drifts past the chief at 30 m
  // (x0 = −30 m, from y = −100 m: t = 100/(1.5 n·30)); 6 is far away; 7 refers to another chief; 8 is lost.
  FormationSnapshot s;
  s.step = 100;
  s.t_s = 1000.0;
  s.chief_id = 2;
  SpacecraftTelemetry chief;
  chief.sc_id = 2;
  chief.hk = HousekeepingTm{};
  chief.hk->step = 100;
  chief.hk->nav_sigma_pos_m = 1.0;
  s.spacecraft = {
      deputy(5, drifting(-30.0, -100.0), 1000.0),     chief,
      deputy(3, drifting(20.0, 1300.0), 1000.0),      deputy(4, state(0, 1150, 0, 0, 0, 0), 1000.0),
      deputy(6, state(0, -3000, 0, 0, 0, 0), 1000.0), deputy(7, state(0, 150, 0, 0, 0, 0), 1000.0, 9),
      deputy(8, state(0, -100, 0, 0, 0, 0), 1000.0)};
  s.spacecraft[6].in_live_set = false;
  const HealthReport h = assess_health(s, {});
  const KeepOutReport r = monitor_keep_out(s, h, kN);
  EXPECT_EQ(r.monitored, (std::vector<std::uint32_t>{2, 3, 4, 5, 6}));
  EXPECT_EQ(r.unmonitored, (std::vector<std::uint32_t>{7}));
  ASSERT_EQ(r.alerts.size(), 2u);
  // Ordered by TCA: 5 passes the chief at 1000 + 100/(45 n) s, then 3 passes 4 at 1000 + 150/(30 n) s.
  const KeepOutAlert& first = r.alerts[0];
  EXPECT_EQ(first.sc_a, 2u);
  EXPECT_EQ(first.sc_b, 5u);
  EXPECT_EQ(first.closing_id, 5u);
  EXPECT_NEAR(first.min_separation_m, 30.0, 1e-9);
  EXPECT_NEAR(first.tca_t_s, 1000.0 + 100.0 / (45.0 * kN), 1e-3);
  const KeepOutAlert& second = r.alerts[1];
  EXPECT_EQ(second.sc_a, 3u);
  EXPECT_EQ(second.sc_b, 4u);
  EXPECT_EQ(second.closing_id, 3u);
  EXPECT_NEAR(second.min_separation_m, 20.0, 1e-9);
  EXPECT_NEAR(second.tca_t_s, 1000.0 + 150.0 / (30.0 * kN), 1e-3);
  EXPECT_NE(second.detail.find("sc 3 closing"), std::string::npos) << second.detail;
}

TEST(KeepOut, OlderNavStatesArePropagatedToTheDecisionTime) {
  // The same deputy reported 60 s earlier (one NavState older): CW-propagated to t_k, the same prediction.
  FormationSnapshot s;
  s.step = 100;
  s.t_s = 1000.0;
  s.chief_id = 2;
  const Vec6 now = drifting(20.0, 300.0);
  const Vec6 before = astro::relative::cw_stm(kN, -60.0) * now;
  s.spacecraft = {deputy(3, before, 940.0), deputy(4, state(0, 150, 0, 0, 0, 0), 1000.0)};
  const KeepOutReport r = monitor_keep_out(s, assess_health(s, {}), kN);
  ASSERT_EQ(r.alerts.size(), 1u);
  EXPECT_NEAR(r.alerts[0].min_separation_m, 20.0, 1e-6);
  EXPECT_NEAR(r.alerts[0].tca_t_s, 1000.0 + 150.0 / (30.0 * kN), 1e-3);
  EXPECT_EQ(r.alerts[0].closing_id, 3u);
}

TEST(KeepOut, NoAlertOutsideTheHorizonOrAboveTheLimit) {
  const Vec6 a = drifting(20.0, 300.0), b = state(0.0, 150.0, 0.0, 0.0, 0.0, 0.0);
  // TCA at ≈ 4.6e3 s: beyond a quarter-orbit horizon the minimum is the horizon's end.
  const ClosestApproach q = closest_approach(a, b, kN, 0.25 * kPeriod);
  EXPECT_NEAR(q.time_to_ca_s, 0.25 * kPeriod, 1e-9);
  EXPECT_GT(q.min_separation_m, 50.0);
  FormationSnapshot s;
  s.step = 1;
  s.t_s = 10.0;
  s.chief_id = 2;
  s.spacecraft = {deputy(3, drifting(60.0, 300.0), 10.0), deputy(4, state(0, 150, 0, 0, 0, 0), 10.0)};
  EXPECT_TRUE(monitor_keep_out(s, assess_health(s, {}), kN).alerts.empty());  // 60 m ≥ 50 m
}

}  // namespace
}  // namespace ffsim::ground
