// Tests of ground/policy/fuel_policy.hpp: the common phase rate of formation rotation against [Alfriend2010]
// (8.118), (10.52) and the digests' recomputations (seed-001-book-ch6-8.md AC8-7, AC8-8;
// seed-001-book-ch9-10.md AC10-2), and the chief-rotation cost model against the exact CW two-impulse
// solution.
#include "ground/policy/fuel_policy.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "astro/force/thrust.hpp"

namespace ffsim::ground {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
constexpr double kDegPerDay = 180.0 / kPi * 86400.0;
constexpr double kYear_s = 365.25 * 86400.0;

// The digests' constants: μ = 398600.4418 km³/s², Re = 6378.137 km, J2 = 1.08263e-3.
constexpr astro::EarthConstants kDigest{
    "digest", 3.986004418e14, 6378137.0, {0.0, 0.0, 1.08263e-3, 0.0, 0.0, 0.0, 0.0}, 7.2921150e-5};

PhaseRates rates_at(double a_m, double i_deg, double e = 0.0) {
  const auto r = formation_phase_rates({a_m, e, i_deg * kDeg}, kDigest);
  EXPECT_TRUE(r.has_value()) << r.error().message;
  return *r;
}

TEST(FormationRotation, OptimalRateMatchesAc87) {
  // AC8-7, (8.118) at ā = 7100 km, printed to 4 decimals (±5e-5 °/day; 6e-5 allows the digest's own rounding
  // of −4.182350 to −4.1824).
  EXPECT_NEAR(rates_at(7100e3, 49.11).alpha_dot_ch8_radps * kDegPerDay, 1.8399, 6e-5);
  EXPECT_NEAR(rates_at(7100e3, 70.0).alpha_dot_ch8_radps * kDegPerDay, -4.1824, 6e-5);
  EXPECT_NEAR(rates_at(7100e3, 42.3).alpha_dot_ch8_radps * kDegPerDay, 4.1314, 6e-5);
  // 0 at 54.7356° (3 sin²i = 2: ω̇0 = −(α̇z)_ave exactly); the printed inclination is rounded to 1e-4°, which
  // moves α̇ by ≈ 3e-6 °/day.
  EXPECT_NEAR(rates_at(7100e3, 54.7356).alpha_dot_ch8_radps * kDegPerDay, 0.0, 1e-5);
  EXPECT_NEAR(rates_at(7100e3, std::asin(std::sqrt(2.0 / 3.0)) / kDeg).alpha_dot_ch8_radps * kDegPerDay, 0.0,
              1e-12);
  // The book's printed values (Ch. 10 simulations, L5810–5819): 1.84 (2 decimals, ±0.005) and −4.1827, which
  // no standard constant set reproduces to the last digit (−4.18235 here): ±5e-4 °/day (1.2e-4 relative).
  EXPECT_NEAR(rates_at(7100e3, 49.11).alpha_dot_ch8_radps * kDegPerDay, 1.84, 5e-3);
  EXPECT_NEAR(rates_at(7100e3, 70.0).alpha_dot_ch8_radps * kDegPerDay, -4.1827, 5e-4);
}

TEST(FormationRotation, IntermediateRatesMatchDigest) {
  // Digest ch6-8 §3.8 table at 7100 km: k = −1.38300e-6 rad/s (6 digits → 5e-12), ω̇0 = 3.9112 and −1.4210,
  // (α̇z)ave = −1.9563 and −3.0227 °/day (4 decimals → 5e-5).
  const PhaseRates a = rates_at(7100e3, 49.11), b = rates_at(7100e3, 70.0);
  EXPECT_NEAR(a.k_radps, -1.38300e-6, 5e-12);
  EXPECT_NEAR(a.argp_dot_radps * kDegPerDay, 3.9112, 5e-5);
  EXPECT_NEAR(b.argp_dot_radps * kDegPerDay, -1.4210, 5e-5);
  EXPECT_NEAR(a.alpha_dot_z_ave_radps * kDegPerDay, -1.9563, 5e-5);
  EXPECT_NEAR(b.alpha_dot_z_ave_radps * kDegPerDay, -3.0227, 5e-5);
  // (8.92) and astro's secular rate (2.115) are the same expression: round-off only.
  for (const PhaseRates& r : {a, b}) {
    EXPECT_NEAR(r.argp_dot_radps, -r.k_radps * (2.0 - 2.5 * r.sin2_i), 1e-15 * std::abs(r.k_radps));
  }
}

TEST(FormationRotation, SectionTenConventionAndTheSevenSatelliteCase) {
  // The Ch. 10 seven-satellite case (10.48): ā = 7092 km (printed "7.092 km", digest ch9-10 §9), ī = 70°,
  // ē = 0, ρ = 1 km. Digest AC10-2 recomputes (10.52) = −2.7723 °/day (4 decimals → 5e-5 + rounding: 1e-4).
  const PhaseRates r = rates_at(7092e3, 70.0);
  EXPECT_NEAR(r.alpha_dot_radps * kDegPerDay, -2.7723, 1e-4);
  EXPECT_NEAR(r.alpha_dot_ch8_radps * kDegPerDay, -4.1989, 1e-4);    // (8.118) at 7092 km, digest §7.1
  EXPECT_NEAR(r.argp_dot_radps * kDegPerDay, -1.4266, 1e-4);         // digest §6.3 table
  EXPECT_NEAR(r.alpha_dot_z_ave_radps * kDegPerDay, -3.0347, 1e-4);  // (10.50) = −¾ J n sin²i = ½ k sin²i
  // The book prints −2.723 °/day for (10.52) (L6098) and flies that value; (10.52) with any standard
  // constants gives −2.772 (digest ch9-10 §6.3 ⚠): the printed figure is not reproducible. Pin the
  // disagreement.
  EXPECT_GT(std::abs(r.alpha_dot_radps * kDegPerDay - (-2.723)), 0.04);
  // (10.52) written out: −(16/17)(¾ J n sin²i) − ω̇/17, J = J2 (Re/a)², equals (8.118) − ω̇0 (round-off).
  const double j = kDigest.j2() * std::pow(kDigest.radius_m / 7092e3, 2);
  const double printed_form = -16.0 / 17.0 * (0.75 * j * r.n_radps * r.sin2_i) - r.argp_dot_radps / 17.0;
  EXPECT_NEAR(r.alpha_dot_radps, printed_form, 1e-20);
  // At 7100 km, digest §7.1: −2.7613 (70°) and −2.0713 (49.11°).
  EXPECT_NEAR(rates_at(7100e3, 70.0).alpha_dot_radps * kDegPerDay, -2.7613, 1e-4);
  EXPECT_NEAR(rates_at(7100e3, 49.11).alpha_dot_radps * kDegPerDay, -2.0713, 1e-4);
}

TEST(FormationRotation, PerSatelliteRates) {
  // (8.119) at 7100 km, 70°: α(0) = 0 gives −7.0273, 90° gives −1.3374 °/day (digest ch9-10 §7.1; book
  // −7.03).
  const PhaseRates r = rates_at(7100e3, 70.0);
  EXPECT_NEAR(satellite_phase_rate_ch8_radps(r, 0.0) * kDegPerDay, -7.0273, 1e-4);
  EXPECT_NEAR(satellite_phase_rate_ch8_radps(r, 90.0 * kDeg) * kDegPerDay, -1.3374, 1e-4);
}

TEST(FormationRotation, CostsMatchAc88) {
  // AC8-8: Σ over α(0) = 0°, 15°, …, 90° of (8.115) × 1 year (365.25 d), ρ = 1 km, 7100 km, in m²/s³/yr,
  // printed to 4 significant digits → 4e-4 relative.
  const auto total = [](double i_deg, bool optimal) {
    const PhaseRates r = rates_at(7100e3, i_deg);
    const double ad = optimal ? r.alpha_dot_ch8_radps : 0.0;
    double sum = 0.0;
    for (int j = 0; j <= 6; ++j)
      sum += pco_cost_per_satellite_m2ps4(r, 1000.0, 15.0 * j * kDeg, ad) * kYear_s;
    return sum;
  };
  EXPECT_NEAR(total(49.11, false), 1.536e-4, 4e-4 * 1.536e-4);
  EXPECT_NEAR(total(49.11, true), 8.135e-5, 4e-4 * 8.135e-5);
  EXPECT_NEAR(total(70.0, false), 5.799e-4, 4e-4 * 5.799e-4);
  EXPECT_NEAR(total(70.0, true), 2.068e-4, 4e-4 * 2.068e-4);
  EXPECT_NEAR(total(54.7356, false), 1.046e-4, 4e-4 * 1.046e-4);
}

TEST(FormationRotation, RateMinimisesTheFormationCost) {
  // (8.118) is the stationary point of (8.117); (8.117) is (8.115) averaged over α(0) (cos² → ½: four equally
  // spaced phases average it exactly). Central difference of a quadratic is exact up to round-off.
  for (double i_deg : {42.3, 49.11, 63.0, 70.0, 97.8}) {
    const PhaseRates r = rates_at(7000e3, i_deg);
    const double a = r.alpha_dot_ch8_radps, h = 1e-8;
    const double j0 = pco_cost_formation_m2ps4(r, 500.0, a);
    EXPECT_LT(j0, pco_cost_formation_m2ps4(r, 500.0, a + h));
    EXPECT_LT(j0, pco_cost_formation_m2ps4(r, 500.0, a - h));
    const double slope =
        (pco_cost_formation_m2ps4(r, 500.0, a + h) - pco_cost_formation_m2ps4(r, 500.0, a - h)) / (2 * h);
    const double scale = j0 / std::max(std::abs(a), 1e-9);
    EXPECT_LT(std::abs(slope), 1e-6 * scale) << i_deg;
    double avg = 0.0;
    for (int q = 0; q < 4; ++q) avg += pco_cost_per_satellite_m2ps4(r, 500.0, q * 45.0 * kDeg, 1e-7) / 4.0;
    EXPECT_NEAR(avg, pco_cost_formation_m2ps4(r, 500.0, 1e-7), 1e-12 * avg) << i_deg;
  }
}

TEST(FormationRotation, EccentricityEntersThroughSemiLatusRectum) {
  // For ē > 0 every term scales as (Re/p̄)², p̄ = ā(1 − ē²): α̇(ē)/α̇(0) = (1 − ē²)⁻² exactly.
  const double e = 0.02;
  const double ratio = rates_at(7100e3, 70.0, e).alpha_dot_radps / rates_at(7100e3, 70.0).alpha_dot_radps;
  EXPECT_NEAR(ratio, 1.0 / std::pow(1.0 - e * e, 2), 1e-13);
  EXPECT_FALSE(formation_phase_rates({7100e3, 0.2, 70.0 * kDeg}, kDigest).has_value());
  EXPECT_FALSE(formation_phase_rates({-1.0, 0.0, 70.0 * kDeg}, kDigest).has_value());
  EXPECT_FALSE(formation_phase_rates({7100e3, 0.0, 4.0}, kDigest).has_value());
}

TEST(FormationRotation, DecisionPublishesOnlyAChangedRate) {
  const MeanOrbit ref{7092e3, 0.0, 70.0 * kDeg};
  const double expected = rates_at(7092e3, 70.0).alpha_dot_radps;
  FormationRotationDecision d = decide_formation_rotation(ref, kDigest, 0.0);
  EXPECT_TRUE(d.update);
  EXPECT_EQ(d.alpha_dot_radps, expected);
  EXPECT_EQ(d.reason, "fuel balance");
  d = decide_formation_rotation(ref, kDigest, expected);
  EXPECT_FALSE(d.update);
  EXPECT_EQ(d.alpha_dot_radps, expected);
  FormationRotationConfig cfg;
  cfg.alpha_dot_override_radps = -2.723 * kDeg / 86400.0;  // the book's flown value, from a scenario
  d = decide_formation_rotation(ref, kDigest, expected, cfg);
  EXPECT_TRUE(d.update);
  EXPECT_EQ(d.alpha_dot_radps, *cfg.alpha_dot_override_radps);
  d = decide_formation_rotation({7092e3, 0.3, 70.0 * kDeg}, kDigest, 0.0);
  EXPECT_FALSE(d.update);
}

TEST(FuelBalancing, MethodByGeometry) {
  EXPECT_EQ(fuel_balancing_method(FuelBalancing::automatic, FormationGeometry::pco),
            FuelMethod::formation_rotation);
  EXPECT_EQ(fuel_balancing_method(FuelBalancing::automatic, FormationGeometry::gco),
            FuelMethod::formation_rotation);
  EXPECT_EQ(fuel_balancing_method(FuelBalancing::automatic, FormationGeometry::along_track),
            FuelMethod::chief_rotation);
  EXPECT_EQ(fuel_balancing_method(FuelBalancing::automatic, FormationGeometry::in_track),
            FuelMethod::chief_rotation);
  EXPECT_EQ(fuel_balancing_method(FuelBalancing::automatic, FormationGeometry::explicit_elements),
            FuelMethod::none);
  EXPECT_EQ(fuel_balancing_method(FuelBalancing::none, FormationGeometry::pco), FuelMethod::none);
  EXPECT_EQ(fuel_balancing_method(FuelBalancing::chief_rotation, FormationGeometry::pco),
            FuelMethod::chief_rotation);
}

// ---- chief rotation ---------------------------------------------------------------------------------------

constexpr double kA = 7100e3;
const double kN = std::sqrt(kDigest.mu_m3ps2 / (kA * kA * kA));

TEST(RelocationCost, AlongTrackQuarterOrbitIsExact) {
  // From (0, Δy, 0) at rest to the origin in n·t_f = π/2, (5.38)–(5.41) by hand with D = −8 + 3π/2:
  // Δv_I = (ẋ⁺, ẏ⁺) = nΔy/D·(−2, 1); then (5.20)–(5.21) give v(t_f) = nΔy/D·(2, 1) and Δv_II = −v(t_f), so
  // |Δv_I| + |Δv_II| = 2√5 nΔy/|D|. Round-off only.
  astro::Vec6 x = astro::Vec6::Zero();
  x(1) = 800.0;
  const auto c = relocation_cost(x, kN, 0.25, 0.25);
  ASSERT_TRUE(c.has_value()) << c.error().message;
  const double expected = 2.0 * std::sqrt(5.0) * kN * 800.0 / (8.0 - 1.5 * kPi);
  EXPECT_NEAR(c->dv_mps, expected, 1e-12 * expected);
  EXPECT_NEAR(c->transfer_s, 0.25 * 2.0 * kPi / kN, 1e-9);
}

TEST(RelocationCost, LinearAndSymmetricAndNearThePhasingLimit) {
  // CW is linear: cost(2x) = 2 cost(x) and cost(−x) = cost(x) (so the old chief's transfer costs the new
  // chief's). Along-track, the cheapest two-impulse transfer within 1.5 orbits is the one nearest one orbit,
  // whose limit is the phasing manoeuvre 2·nΔy/(6π) = nΔy/(3π) (one tangential impulse each way); the 0.05-
  // orbit grid lands within 5 % above it.
  astro::Vec6 x;
  x << 120.0, -700.0, 300.0, 0.05, -0.1, 0.2;
  const double c1 = relocation_cost(x, kN, 0.05, 1.5)->dv_mps;
  EXPECT_NEAR(relocation_cost(2.0 * x, kN, 0.05, 1.5)->dv_mps, 2.0 * c1, 1e-12 * c1);
  EXPECT_NEAR(relocation_cost(-x, kN, 0.05, 1.5)->dv_mps, c1, 1e-12 * c1);
  astro::Vec6 along = astro::Vec6::Zero();
  along(1) = 1000.0;
  const double phasing = kN * 1000.0 / (3.0 * kPi);
  const double grid = relocation_cost(along, kN, 0.05, 1.5)->dv_mps;
  EXPECT_GT(grid, phasing);
  EXPECT_LT(grid, 1.05 * phasing);
  // A grid of singular transfer times only (n·t_f = π: sin = 0) is an error, not a number.
  EXPECT_FALSE(relocation_cost(x, kN, 0.5, 0.5).has_value());
}

SpacecraftTelemetry member(std::uint32_t id, double fuel_used_kg, const astro::Vec6& rel,
                           bool rel_valid = true) {
  SpacecraftTelemetry sc;
  sc.sc_id = id;
  sc.fuel_initial_kg = 5.0;
  sc.isp_s = 60.0;
  HousekeepingTm hk;
  hk.step = 3000;
  hk.fuel_kg = 5.0 - fuel_used_kg;
  hk.mass_kg = 95.0 + hk.fuel_kg;
  hk.nav_sigma_pos_m = 1.0;
  hk.mode = SpacecraftMode::formation_keeping;
  sc.hk = hk;
  NavTm nav;
  nav.step = 3000;
  nav.t_s = 30000.0;
  nav.rel_valid = rel_valid;
  nav.chief_id = 2;
  nav.rel_pos_lvlh_m = rel.head<3>();
  nav.rel_vel_lvlh_mps = rel.tail<3>();
  sc.nav = nav;
  return sc;
}

// A PCO slot of radius ρ at phase φ (5.24)–(5.31): x = ρ/2 sin φ, y = ρ cos φ, z = ρ sin φ.
astro::Vec6 pco_state(double rho_m, double phi_rad) {
  astro::Vec6 x;
  x << 0.5 * rho_m * std::sin(phi_rad), rho_m * std::cos(phi_rad), rho_m * std::sin(phi_rad),
      0.5 * rho_m * kN * std::cos(phi_rad), -rho_m * kN * std::sin(phi_rad), rho_m * kN * std::cos(phi_rad);
  return x;
}

FormationSnapshot four_spacecraft(double used2, double used3, double used4, double used5,
                                  const astro::Vec6& x3, const astro::Vec6& x4, const astro::Vec6& x5) {
  FormationSnapshot s;
  s.step = 3000;
  s.t_s = 30000.0;
  s.chief_id = 2;
  s.chief_epoch = 1;
  s.spacecraft = {member(2, used2, astro::Vec6::Zero(), false), member(3, used3, x3), member(4, used4, x4),
                  member(5, used5, x5)};
  return s;
}

TEST(ChiefRotation, LeaderFollowerSwapsToTheHeaviestUser) {
  // Along-track chain: re-referencing costs nothing; spread 0.19 kg > 0.05 kg → the chief role goes to the
  // deputy that has used the most (sc 3, 0.20 kg), saving 0.20 − 0.01 kg.
  astro::Vec6 y = astro::Vec6::Zero();
  y(1) = -100.0;
  const FormationSnapshot s = four_spacecraft(0.01, 0.20, 0.15, 0.05, y, 2 * y, 3 * y);
  const HealthReport h = assess_health(s, {});
  const ChiefRotationDecision d = decide_chief_rotation(s, h, SwapRelocation::re_reference, kN);
  ASSERT_EQ(d.outcome, ChiefRotationOutcome::swap) << d.reason << ": " << d.detail;
  EXPECT_EQ(d.candidate_id, 3u);
  EXPECT_EQ(d.reason, "fuel balance");
  EXPECT_NEAR(d.spread_kg, 0.19, 1e-12);
  EXPECT_NEAR(d.estimate.saving_kg, 0.19, 1e-12);
  EXPECT_EQ(d.estimate.cost_kg, 0.0);
}

TEST(ChiefRotation, NoActionWithinThresholdOrWhenTheChiefUsedMost) {
  astro::Vec6 y = astro::Vec6::Zero();
  y(1) = -100.0;
  FormationSnapshot s = four_spacecraft(0.01, 0.05, 0.04, 0.03, y, 2 * y, 3 * y);
  EXPECT_EQ(decide_chief_rotation(s, assess_health(s, {}), SwapRelocation::re_reference, kN).outcome,
            ChiefRotationOutcome::none);  // spread 0.04 kg ≤ 0.05 kg
  s = four_spacecraft(0.30, 0.05, 0.04, 0.20, y, 2 * y, 3 * y);
  const ChiefRotationDecision d =
      decide_chief_rotation(s, assess_health(s, {}), SwapRelocation::re_reference, kN);
  EXPECT_EQ(d.outcome, ChiefRotationOutcome::none);
  EXPECT_EQ(d.reason, "chief is the heaviest user");
}

TEST(ChiefRotation, CandidateMustBeHealthy) {
  // The heaviest user (sc 3) is stale: the next heaviest healthy one (sc 4) is proposed.
  astro::Vec6 y = astro::Vec6::Zero();
  y(1) = -100.0;
  FormationSnapshot s = four_spacecraft(0.0, 0.30, 0.20, 0.10, y, 2 * y, 3 * y);
  s.spacecraft[1].hk->step = 2000;
  const ChiefRotationDecision d =
      decide_chief_rotation(s, assess_health(s, {}), SwapRelocation::re_reference, kN);
  ASSERT_EQ(d.outcome, ChiefRotationOutcome::swap);
  EXPECT_EQ(d.candidate_id, 4u);
  EXPECT_NEAR(d.spread_kg, 0.20, 1e-12);  // the stale spacecraft's old figure is not counted
}

TEST(ChiefRotation, CentreChiefSwapDeclinedWhenCostExceedsSaving) {
  // PCO ρ = 1 km about a centre chief at 7100 km: the candidate flies ≈ 1.2 nρ ≈ 1.2 m/s to the centre and
  // the old chief as much out to the slot, ≈ 0.2 kg each at I_sp = 60 s, against a 0.10 kg saving → declined
  // with the exact reason; with a budget of 10× the saving the same swap goes ahead.
  const FormationSnapshot s =
      four_spacecraft(0.0, 0.10, 0.06, 0.03, pco_state(1000.0, 0.3), pco_state(1000.0, 0.3 + 2 * kPi / 3),
                      pco_state(1000.0, 0.3 + 4 * kPi / 3));
  const HealthReport h = assess_health(s, {});
  const ChiefRotationDecision d = decide_chief_rotation(s, h, SwapRelocation::centre_chief, kN);
  ASSERT_EQ(d.outcome, ChiefRotationOutcome::decline) << d.detail;
  EXPECT_EQ(d.reason, "swap cost exceeds budget");
  EXPECT_EQ(d.candidate_id, 3u);
  EXPECT_NEAR(d.estimate.saving_kg, 0.10, 1e-12);
  // The cost is the model's: relocation_cost of the candidate's state, in kg by the rocket equation.
  const double dv = relocation_cost(pco_state(1000.0, 0.3), kN, 0.05, 1.5)->dv_mps;
  EXPECT_NEAR(d.estimate.dv_new_chief_mps, dv, 1e-12);
  EXPECT_NEAR(d.estimate.dv_old_chief_mps, dv, 1e-12);
  EXPECT_GT(dv, 1.0 * kN * 1000.0);
  EXPECT_LT(dv, 1.4 * kN * 1000.0);
  const double m3 = s.spacecraft[1].hk->mass_kg, m2 = s.spacecraft[0].hk->mass_kg;
  const double expected_kg = (m3 - astro::force::mass_after_impulse_kg(m3, dv, 60.0)) +
                             (m2 - astro::force::mass_after_impulse_kg(m2, dv, 60.0));
  EXPECT_NEAR(d.estimate.cost_kg, expected_kg, 1e-12);
  ChiefRotationConfig generous;
  generous.budget_fraction = 10.0;
  const ChiefRotationDecision g = decide_chief_rotation(s, h, SwapRelocation::centre_chief, kN, generous);
  EXPECT_EQ(g.outcome, ChiefRotationOutcome::swap);
  EXPECT_EQ(g.reason, "fuel balance");
}

}  // namespace
}  // namespace ffsim::ground
