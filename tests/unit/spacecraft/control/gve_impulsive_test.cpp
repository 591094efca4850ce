// Tests of spacecraft/control/gve_impulsive.hpp: the two-impulse-per-orbit keeper of [Alfriend2010]
// Sec. 10.5.
#include "spacecraft/control/gve_impulsive.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "astro/constants.hpp"
#include "tests/unit/spacecraft/control/mean_element_sim.hpp"

namespace ffsim::fsw::control {
namespace {

using astro::Vec3;
using testing::MeanSat;
constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
constexpr double kYear_s = 365.25 * 86400.0;
const astro::EarthConstants& kEarth = astro::kBook;

// Reference orbit (10.48): a0 = 7092 km (printed "7.092 km", errata), θ0 = 0, i0 = 70°, q = 0, Ω0 = 45°.
MeanSat reference_chief() { return {7092e3, 0.0, 70.0 * kDeg, 0.0, 0.0, 45.0 * kDeg}; }

// Pure δi error ε, no drift terms (δi(t0) = 0): (10.45) gives |Δv_z1| + |Δv_z2| = ε/γ exactly, at θ1 = 0
// ((10.44) with D_Ω = 0); likewise a pure δΩ error ε gives sin i0 ε/γ at θ1 = 90°. Exact algebra → rel 1e-12.
TEST(GveImpulsive, OutOfPlaneDvForKnownElementErrorIsAnalytic) {
  const MeanSat c = reference_chief();
  const auto p = secular_partials(c.a, c.i, kEarth);
  const double eps = 1e-5;
  DifferentialElements d0{}, target{};
  target.di_rad = eps;
  auto plan = plan_two_impulse(testing::chief_of(c, 0.0), d0, target, 2 * kPi / p.lambda_dot_radps, kEarth);
  ASSERT_TRUE(plan) << plan.error().message;
  const double dvz = std::abs(plan->impulse[0].dv_lvlh_mps(2)) + std::abs(plan->impulse[1].dv_lvlh_mps(2));
  EXPECT_NEAR(dvz, eps / p.gamma_spm, 1e-12 * dvz);
  EXPECT_NEAR(plan->impulse[0].theta_rad, 0.0, 1e-12);
  EXPECT_NEAR(plan->impulse[0].dv_lvlh_mps(2), eps / (2 * p.gamma_spm), 1e-12 * dvz);  // + at θ = 0

  DifferentialElements t2{};
  t2.draan_rad = eps;
  plan = plan_two_impulse(testing::chief_of(c, 0.0), d0, t2, 2 * kPi / p.lambda_dot_radps, kEarth);
  ASSERT_TRUE(plan);
  const double dvz2 = std::abs(plan->impulse[0].dv_lvlh_mps(2)) + std::abs(plan->impulse[1].dv_lvlh_mps(2));
  EXPECT_NEAR(dvz2, std::sin(c.i) * eps / p.gamma_spm, 1e-12 * dvz2);
  EXPECT_NEAR(plan->impulse[0].theta_rad, kPi / 2, 1e-12);
}

// In-plane: a δa error only needs Σ Δv_y = n0 Δδa / 2 ((10.43a), (10.37a)); executed in the mean-element
// model the plan reaches every target element at t_f. Residual budget: the model's own J2 coupling dropped in
// (10.45) plus first-order GVE → |error| ≤ 1 mm in δa, 1e-9 rad in δi, δq; in δΩ and δλ the dropped
// (∂Ω̇/∂i) cos θ_j Δt_fj Δδi term of (10.43e) bounds the miss by 2π (3/2) J sin i0 |Δδi| ≈ 2.3e-8 rad.
TEST(GveImpulsive, PlanReachesTargetInMeanElementModel) {
  const MeanSat c0 = reference_chief();
  const auto p = secular_partials(c0.a, c0.i, kEarth);
  const double T = 2 * kPi / p.lambda_dot_radps;
  DifferentialElements d0{}, target{};
  target.da_m = 1.0;
  target.dlambda_rad = 2e-6;
  target.dq1 = 1e-6;
  target.dq2 = -2e-6;
  target.di_rad = 3e-6;
  target.draan_rad = -1e-6;
  auto plan = plan_two_impulse(testing::chief_of(c0, 0.0), d0, target, T, kEarth);
  ASSERT_TRUE(plan) << plan.error().message;
  EXPECT_LT(plan->condition, 1e3);
  EXPECT_NEAR(plan->impulse[0].dv_lvlh_mps(1) + plan->impulse[1].dv_lvlh_mps(1), p.n0_radps * 1.0 / 2.0,
              1e-15);
  // Execute in time order in the mean model.
  MeanSat c = c0, d = c0;
  double t = 0;
  const int first = plan->impulse[0].t_s <= plan->impulse[1].t_s ? 0 : 1;
  for (int j : {first, 1 - first}) {
    testing::propagate(c, plan->impulse[j].t_s - t, kEarth);
    testing::propagate(d, plan->impulse[j].t_s - t, kEarth);
    t = plan->impulse[j].t_s;
    testing::apply_impulse(d, plan->impulse[j].dv_lvlh_mps, kEarth);
  }
  testing::propagate(c, plan->tf_s - t, kEarth);
  testing::propagate(d, plan->tf_s - t, kEarth);
  const auto got = testing::diff(c, d);
  EXPECT_NEAR(got.da_m, target.da_m, 1e-3);
  EXPECT_NEAR(got.di_rad, target.di_rad, 1e-9);
  const double J = kEarth.j2() * std::pow(kEarth.radius_m / c0.a, 2);
  const double dropped = 2 * kPi * 1.5 * J * std::sin(c0.i) * std::abs(target.di_rad);
  EXPECT_NEAR(got.draan_rad, target.draan_rad, dropped);
  EXPECT_NEAR(got.dq1, target.dq1, 1e-9);
  EXPECT_NEAR(got.dq2, target.dq2, 1e-9);
  EXPECT_NEAR(got.dlambda_rad, target.dlambda_rad, dropped);
}

struct YearRun {
  double dv_l2_per_year = 0, dv_l1_per_year = 0, dvz_first_orbit = 0;
  TwoImpulsePlan first_plan;
};

// The keeper in closed loop on the mean-element model (digest §6.5 re-implementation) for `days`.
YearRun run_keeper(double alpha0, double alpha_dot, double days) {
  MeanSat c = reference_chief();
  PcoSlot slot{1000.0, alpha0, alpha_dot, 0.0};
  auto d0 = pco_reference(slot, 0.0, c.a, c.i, kEarth);
  MeanSat d = testing::add(c, *d0);
  KeeperConfig cfg;
  cfg.dt_s = 1.0;
  cfg.thruster.min_impulse_bit_ns = 0.0;
  cfg.earth = kEarth;
  TwoImpulseKeeper keeper(cfg);
  DeltaVLedger ledger(100.0, 220.0);
  YearRun out;
  const double t_end = days * 86400.0;
  double t = 0;
  bool first = true;
  while (true) {
    if (auto dv = keeper.burn_at(t, ledger.mass_kg())) {
      testing::apply_impulse(d, *dv, kEarth);
      ledger.book(*dv);
    }
    if (keeper.replan_due(t)) {
      auto plan = keeper.replan(testing::chief_of(c, t), testing::diff(c, d), slot);
      EXPECT_TRUE(plan) << plan.error().message;
      if (first) {
        out.first_plan = *plan;
        out.dvz_first_orbit =
            std::abs(plan->impulse[0].dv_lvlh_mps(2)) + std::abs(plan->impulse[1].dv_lvlh_mps(2));
        first = false;
      }
    }
    const double t_next = std::min(keeper.next_burn_step_s().value_or(INFINITY), keeper.next_replan_s());
    if (t_next > t_end) break;
    testing::propagate(c, t_next - t, kEarth);
    testing::propagate(d, t_next - t, kEarth);
    t = t_next;
  }
  out.dv_l2_per_year = ledger.total_dv_l2_mps() * kYear_s / t_end;
  out.dv_l1_per_year = ledger.total_dv_l1_mps() * kYear_s / t_end;
  return out;
}

// Out-of-plane Δv per orbit vs (10.47) with α̇ = 0: Δv_z = 3π ρ J n0 sin²i0 |cos α(0)| (7.70 mm/s, i.e.
// 3.852 mm/s per impulse for α(0) = 0 at 7092 km, digest AC10-10/11). The keeper's pair (10.45) drops only
// the (∂Ω̇/∂i)cosθΔt term, which vanishes at θ = 90°/270°, so 1 % (Done-when allows 25 %). Also AC10-11: θ1 =
// 90°, radial pair opposite, ≈ 0.46 mm/s (digest value to 2 digits → ±0.02 mm/s).
TEST(GveImpulsive, OutOfPlaneDvPerOrbitMatches1047) {
  const MeanSat c = reference_chief();
  const auto p = secular_partials(c.a, c.i, kEarth);
  const double J = kEarth.j2() * std::pow(kEarth.radius_m / c.a, 2);
  for (double a0deg : {0.0, 30.0, 60.0}) {
    const auto r = run_keeper(a0deg * kDeg, 0.0, 1.0);
    const double expect =
        3 * kPi * 1000.0 * J * p.n0_radps * std::pow(std::sin(c.i), 2) * std::abs(std::cos(a0deg * kDeg));
    EXPECT_NEAR(r.dvz_first_orbit, expect, 0.01 * expect) << "alpha0 " << a0deg;
    if (a0deg == 0.0) {
      EXPECT_NEAR(expect / 2, 3.852e-3, 1e-6);  // AC10-10/11: 3.852 mm/s per impulse, two per orbit
      EXPECT_NEAR(r.first_plan.impulse[0].theta_rad, kPi / 2, 0.5 * kDeg);
      EXPECT_NEAR(std::abs(r.first_plan.impulse[0].dv_lvlh_mps(0)), 0.46e-3, 0.02e-3);
      EXPECT_NEAR(r.first_plan.impulse[0].dv_lvlh_mps(0), -r.first_plan.impulse[1].dv_lvlh_mps(0), 0.02e-3);
    }
  }
}

// AC10-12/13 on the mean-element model over one year: 41 (α(0) = 0), 6 (90°), 185 total (book; digest's
// mean-element re-implementation 41.08, 6.14, 185.3) within 3 %; α̇ = −2.723°/day: 25.8 ± 0.5 each, 181
// total within 3 %. The component 1-norm must NOT match (AC10-13: 219 / 271).
TEST(GveImpulsive, SevenSatelliteYearOnMeanElements) {
  double total0 = 0, total1 = 0, total0_l1 = 0;
  for (int k = 0; k <= 6; ++k) {
    const auto r0 = run_keeper(15.0 * k * kDeg, 0.0, 365.25);
    const auto r1 = run_keeper(15.0 * k * kDeg, -2.723 * kDeg / 86400.0, 365.25);
    if (k == 0) {
      EXPECT_NEAR(r0.dv_l2_per_year, 41.0, 0.03 * 41.0);
    }
    if (k == 6) {
      EXPECT_NEAR(r0.dv_l2_per_year, 6.0, 0.5);
    }
    EXPECT_NEAR(r1.dv_l2_per_year, 25.8, 0.5) << "alpha0 " << 15 * k;
    total0 += r0.dv_l2_per_year;
    total1 += r1.dv_l2_per_year;
    total0_l1 += r0.dv_l1_per_year;
  }
  EXPECT_NEAR(total0, 185.0, 0.03 * 185.0);
  EXPECT_NEAR(total1, 181.0, 0.03 * 181.0);
  EXPECT_GT(total0_l1, 200.0);
}

// Minimum impulse bit: an impulse below it is not fired and is added to the next burn; the thrust limit
// splits a burn over consecutive steps; a residue left at a replan is dropped (the new plan contains it).
TEST(GveImpulsive, MinimumImpulseBitCarryOver) {
  const MeanSat c = reference_chief();
  const double mass = 100.0;
  DifferentialElements d0{};
  PcoSlot slot{0.0, 0.0, 0.0, 0.0};  // ρ = 0: the target is the chief itself
  d0.da_m = -0.01;                   // 1 cm error → μm/s impulses
  KeeperConfig cfg;
  cfg.dt_s = 1.0;
  cfg.earth = kEarth;
  TwoImpulseKeeper probe(cfg);
  auto plan = probe.replan(testing::chief_of(c, 0.0), d0, slot);
  ASSERT_TRUE(plan);
  const int f = plan->impulse[0].t_s <= plan->impulse[1].t_s ? 0 : 1;
  const Vec3 first = plan->impulse[f].dv_lvlh_mps, second = plan->impulse[1 - f].dv_lvlh_mps;
  ASSERT_GT((first + second).norm(), first.norm());
  cfg.thruster.min_impulse_bit_ns = mass * 0.5 * (first.norm() + (first + second).norm());
  TwoImpulseKeeper keeper(cfg);
  ASSERT_TRUE(keeper.replan(testing::chief_of(c, 0.0), d0, slot));
  const double t1 = *keeper.next_burn_step_s();
  EXPECT_EQ(t1, std::round(plan->impulse[f].t_s));  // nearest step of dt = 1 s
  EXPECT_FALSE(keeper.burn_at(t1, mass).has_value());
  EXPECT_NEAR((keeper.carried_mps() - first).norm(), 0.0, 1e-18);
  const double t2 = *keeper.next_burn_step_s();
  auto dv = keeper.burn_at(t2, mass);
  ASSERT_TRUE(dv.has_value());
  EXPECT_NEAR((*dv - (first + second)).norm(), 0.0, 1e-18);
  EXPECT_EQ(keeper.carried_mps().norm(), 0.0);

  // Thrust limit: cap = F dt / m = ‖first‖ / 2.5 → three steps, summing to the impulse.
  KeeperConfig capped = cfg;
  capped.thruster.min_impulse_bit_ns = 0.0;
  capped.thruster.max_thrust_n = mass * first.norm() / 2.5;
  TwoImpulseKeeper k2(capped);
  ASSERT_TRUE(k2.replan(testing::chief_of(c, 0.0), d0, slot));
  Vec3 sum = Vec3::Zero();
  int burns = 0;
  for (int s = 0; s < 3; ++s) {
    const double t = *k2.next_burn_step_s();
    if (auto b = k2.burn_at(t, mass)) sum += *b, ++burns;
    if (s == 0) {
      EXPECT_EQ(t, std::round(plan->impulse[f].t_s));
    }
  }
  EXPECT_EQ(burns, 3);
  EXPECT_NEAR((sum - first).norm(), 0.0, 1e-18);

  // A residue waiting at the end of the arc is dropped at the replan and reported.
  cfg.thruster.min_impulse_bit_ns = 1.0;  // nothing executes
  TwoImpulseKeeper k3(cfg);
  ASSERT_TRUE(k3.replan(testing::chief_of(c, 0.0), d0, slot));
  for (int s = 0; s < 2; ++s) EXPECT_FALSE(k3.burn_at(*k3.next_burn_step_s(), mass).has_value());
  const double residue = k3.carried_mps().norm();
  EXPECT_GT(residue, 0.0);
  ASSERT_TRUE(k3.replan_due(k3.next_replan_s()));
  ASSERT_TRUE(k3.replan(testing::chief_of(c, k3.next_replan_s()), d0, slot));
  EXPECT_EQ(k3.carried_mps().norm(), 0.0);
  EXPECT_NEAR(k3.dropped_on_replan_mps(), residue, 1e-18);
}

}  // namespace
}  // namespace ffsim::fsw::control

namespace ffsim::fsw::control {
namespace {
// A leader–follower slot (ρ = 0, along-track offset y): the target is the chief's own orbit shifted in the
// mean argument of latitude by y / a0 (same a, i, q, Ω: no differential J2 drift, (8.15) gives δa = 0 at δi =
// 0). Exact: a division.
TEST(GveImpulsive, AlongTrackSlotTargetsAShiftInLambdaOnly) {
  const double a0 = 6878137.0, i0 = 97.4 * std::numbers::pi / 180.0;
  PcoSlot slot{0.0, 0.0, 0.0, 0.0, -400.0};
  const auto d = pco_reference(slot, 1234.0, a0, i0, astro::kEgm96);
  ASSERT_TRUE(d) << d.error().message;
  EXPECT_EQ(d->dlambda_rad, -400.0 / a0);
  EXPECT_EQ(d->da_m, 0.0);
  EXPECT_EQ(d->di_rad, 0.0);
  EXPECT_EQ(d->draan_rad, 0.0);
  EXPECT_EQ(d->dq1, 0.0);
  EXPECT_EQ(d->dq2, 0.0);
}
}  // namespace
}  // namespace ffsim::fsw::control
