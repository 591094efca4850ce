// Tests of astro/relative/vadali_j2.hpp and gim_alfriend.hpp against [Alfriend2010] Ch. 7 (digest
// seed-001-book-ch6-8.md AC7-6, AC7-7, AC7-9) with a J2 numerical truth (nonlinear.hpp, book Sec. 4.7) and,
// for the GA Tables 7.1–7.2 case, the book's J2–J5 curvilinear truth (Sec. 7.3.2,
// astro/relative/zonal_truth.hpp).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>
#include <numbers>

#include "astro/elements/orbital_elements.hpp"
#include "astro/force/gravity.hpp"
#include "astro/frames/lvlh.hpp"
#include "astro/relative/gim_alfriend.hpp"
#include "astro/relative/nonlinear.hpp"
#include "astro/relative/vadali_j2.hpp"
#include "astro/relative/ya.hpp"
#include "astro/relative/zonal_truth.hpp"

namespace ffsim::astro::relative {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
// Ex 7.3/7.4 constants (digest [V]): μ = 398600.4415 km³/s², J2 = 1.0826267e-3, Re = 6378.137 km.
constexpr EarthConstants kEx73{
    "ex73", 3.986004415e14, 6378137.0, {0, 0, 1.0826267e-3, 0, 0, 0, 0}, 7.292115e-5};

TEST(VadaliJ2, GravityGradientMatchesFiniteDifferences) {
  // AC7-6: (7.147) equals the central-difference Jacobian of the J2 acceleration in LVLH (1 m steps:
  // truncation ~(1/r)² ≈ 2e-14, round-off ~1e-9 of Υ) to 1e-5 relative, and is traceless.
  for (auto [i, th] : {std::pair{70 * kDeg, 0.3}, {50 * kDeg, 2.0}, {98 * kDeg, 4.0}}) {
    const double r = 7100e3;
    const Vec3 xh(std::cos(th), std::sin(th) * std::cos(i), std::sin(th) * std::sin(i));
    const Vec3 zh(0.0, -std::sin(i), std::cos(i));
    const Vec3 yh = zh.cross(xh);
    Mat3 c;
    c << xh, yh, zh;  // columns: LVLH axes in ECI
    auto aj2 = [&](const Vec3& p) {
      return Vec3(j2_gravity_eci(p, kEx73) + kEx73.mu_m3ps2 / std::pow(p.norm(), 3) * p);
    };
    Mat3 g;
    for (int k = 0; k < 3; ++k) {
      const Vec3 d = c.col(k);
      g.col(k) = c.transpose() * (aj2(r * xh + d) - aj2(r * xh - d)) / 2.0;
    }
    const Mat3 m = j2_gravity_gradient_lvlh(r, i, th, kEx73);
    const double ups = 6.0 * kEx73.j2() * kEx73.mu_m3ps2 * std::pow(kEx73.radius_m, 2) / std::pow(r, 5);
    EXPECT_LT((m - g).cwiseAbs().maxCoeff(), 1e-5 * ups);
    EXPECT_LT(std::abs(m.trace()), 1e-12 * ups);
  }
}

struct Ex7Case {
  Vec3 r1_km, v1_kmps;
  double book_drift_m, book_tol_m;  // book's figure reading, truth − model, sign flipped
  double digest_m;                  // digest [V], model − truth
};

TEST(VadaliJ2, Examples73And74VersusJ2Truth) {
  // AC7-7: from the book's ECI ICs, (model − J2 truth) along-track after 15 chief orbits. The book (Sec. 7.5
  // L4384, L4394) prints its reading of Figs 7.9/7.10 as truth − model: −11 m (Ex 7.3, printed to the unit:
  // ±0.5 m) and −3.5 m (Ex 7.4; ±0.25 m, the book's own spread between that reading and its (5.64) estimate
  // −3.73 m). The digest's independent re-implementation [V] gives +11.34 / +3.29 m (model − truth, printed to
  // 1 cm: ±0.005 m), asserted too. Radial and cross-track errors stay below 5 cm.
  const StateEci c0{Vec3(5023.558528005, 5023.558528005, 0) * 1e3,
                    Vec3(-1.810956397226, 1.810956397226, 7.041120373157) * 1e3};
  const Ex7Case cases[] = {{Vec3(5023.437579954, 5023.679067423, 0.469973680),
                            Vec3(-1.810792589537, 1.810419297938, 7.041300610075), 11.0, 0.5, 11.34},
                           {Vec3(5024.067715322, 5023.402914470, 0.171195964),
                            Vec3(-1.810892863426, 1.810892391776, 7.040872374521), 3.5, 0.25, 3.29}};
  ChiefReference mean;
  mean.a_m = 7100e3;
  mean.i_rad = 70 * kDeg;
  mean.raan_rad = 45 * kDeg;
  mean.earth = kEx73;
  const VadaliJ2Model model(mean);
  const NonlinearJ2Model truth(c0, 0.0, kEx73, 2.0);
  const double t15 = 15 * 2 * kPi / std::sqrt(kEx73.mu_m3ps2 / std::pow(7100e3, 3));
  for (const auto& k : cases) {
    const StateEci d0{k.r1_km * 1e3, k.v1_kmps * 1e3};
    const Vec3 acc = j2_gravity_eci(c0.pos_eci_m, kEx73);
    const Vec6 x0 = frames::eci_to_lvlh(c0, d0, &acc);
    const Vec6 err = *model.propagate(x0, 0.0, t15) - *truth.propagate(x0, 0.0, t15);
    EXPECT_NEAR(err(1), k.book_drift_m, k.book_tol_m);
    EXPECT_NEAR(err(1), k.digest_m, 0.005);
    EXPECT_LT(std::abs(err(0)), 0.05);
    EXPECT_LT(std::abs(err(2)), 0.05);
  }
}

// Table 7.1 chief (osculating nonsingular elements [a θ i q1 q2 Ω]) and Table 7.2 differential osculating
// elements [δa δθ δi δq1 δq2 δΩ] (m, rad, –), as printed (`ffsim validate ch7-ga` uses the same values).
const elements::NonsingularElements kTable71Chief{8500e3,   170 * kDeg, 70 * kDeg,
                                                  9.397e-2, 3.420e-2,   45 * kDeg};
Vec6 table72_elements() {
  Vec6 d;
  d << -103.624, -1.104e-3 * kDeg, 7.076e-4 * kDeg, 4.262e-5, -9.708e-6, 3.227e-3 * kDeg;
  return d;
}

ChiefReference ga_chief(bool j2) {
  // Table 7.1 chief, osculating → mean with App. E (zonal_truth.hpp mean_chief_reference; J2 = 0: mean =
  // osc).
  EarthConstants e = kEgm96;
  if (!j2) e.j[2] = 0.0;
  return *mean_chief_reference(kTable71Chief, e);
}

TEST(GimAlfriend, ReducesToYaWithoutJ2AndComposes) {
  // AC7-9a: with J2 = 0 the GA STM is the Keplerian linear STM (YA) — finite-difference Jacobians, 1e-6
  // relative to the largest entry; Φ(t2,t1)Φ(t1,t0) = Φ(t2,t0) (exact in exact arithmetic; with
  // finite-difference Jacobians ~1e-9 relative each and cond(J) ~1e2, 1e-7) and Φ(t0,t0) = I.
  const ChiefReference c = ga_chief(false);
  const GimAlfriendModel ga(c, false, false);
  const YaModel ya(c);
  const Mat6 p = *ga.stm(100.0, 9000.0), q = *ya.stm(100.0, 9000.0);
  EXPECT_LT((p - q).cwiseAbs().maxCoeff(), 1e-6 * q.cwiseAbs().maxCoeff());
  const GimAlfriendModel gj(ga_chief(true));
  const Mat6 a = *gj.stm(0.0, 4000.0), b = *gj.stm(4000.0, 9000.0), ab = *gj.stm(0.0, 9000.0);
  EXPECT_LT((b * a - ab).cwiseAbs().maxCoeff(), 1e-7 * ab.cwiseAbs().maxCoeff());
  EXPECT_LT((*gj.stm(500.0, 500.0) - Mat6::Identity()).cwiseAbs().maxCoeff(), 1e-8);
}

// The Table 7.1 chief and a deputy at chief + scale·δæ (Table 7.2), one day (5-min samples) against the
// book's J2–J5 curvilinear truth, GA driven by δæ (astro/relative/zonal_truth.hpp, shared with `ffsim
// validate ch7-ga`).
ElementDrivenErrors run_table72(const GimAlfriendModel& ga, const Vec6& dae, double scale) {
  return *ga_elements_vs_zonal_truth(ga, kTable71Chief, scale * dae, kEgm96, 86400.0, 300.0);
}

TEST(GimAlfriend, Table72OneDayVersusJ2J5Truth) {
  // AC7-9b, [Alfriend2010] Sec. 7.3.2 "Numerical evaluation", Tables 7.1–7.2, Figs 7.4–7.5: with the book's
  // truth (J2–J5, curvilinear) and the book's initial conditions (deputy = chief + δæ of Table 7.2), the GA
  // osculating position error "after one day" is < 2 m and the velocity error < 2 mm/s. Measured at t = 1
  // day: (0.70, 0.47, 0.22) m and (0.18, 0.97, 0.28) mm/s (norms 0.87 m, 1.03 mm/s), so the book's bounds
  // are asserted on the norms as printed.
  const ChiefReference c = ga_chief(true);
  const GimAlfriendModel ga(c);
  const ElementDrivenErrors run = run_table72(ga, table72_elements(), 1.0);
  EXPECT_LT(run.final_error.head<3>().norm(), 2.0);
  EXPECT_LT(run.final_error.tail<3>().norm(), 2e-3);
  // During the day the error oscillates at the orbital rate with a growing envelope; its largest component
  // is 2.02 m and 2.12 mm/s (near 22–23 h). This residual is second order in the separation (the
  // deputy drifts 9.4 km along-track; with e = 0.1, θ(λ) and r(θ) are curved on that scale): halving δæ
  // divides it by 4.2 (J2 modelling errors, first order in δæ, would halve). Bounds: the book's "less than
  // 2 m / 2 mm/s" about the plotted day (Figs 7.4–7.5), printed to one digit → < 2.5 (as `ffsim validate
  // ch7-ga`), and the half-size run below 0.3 of it.
  EXPECT_LT(run.max_pos_m, 2.5);
  EXPECT_LT(run.max_vel_mps, 2.5e-3);
  const ElementDrivenErrors half = run_table72(ga, table72_elements(), 0.5);
  EXPECT_LT(half.max_pos_m, 0.3 * run.max_pos_m);
  EXPECT_LT(half.max_vel_mps, 0.3 * run.max_vel_mps);
}

TEST(GimAlfriend, Table72RelativeStateStmLosesSecondOrderDeltaA) {
  // The same case through the relative-state STM (7.65): x0 = the exact curvilinear state of the Table 7.2
  // deputy (it reproduces the table's second row, (250, 0, 500) m and ẏ = −0.403 m/s, to 6 cm and 0.3 mm/s),
  // mapped by the linear Σ⁻¹(t0). That drops the second-order part of δa (the energy of the 560 m offset and
  // of its velocity), of size ρ²/a0 = 3.7 cm: measured Δδā = 4.6 cm, asserted < 2ρ²/a0. A δā error drifts
  // along-track by (3/2)·n·t·Δδā ≈ 4.8 m per day, so the 1-day bound is the book's 2 m plus that drift
  // (measured: 3.9 m, mostly along-track).
  const ChiefReference c = ga_chief(true);
  const GimAlfriendModel ga(c);
  const EarthConstants& e = c.earth;
  const elements::NonsingularElements& c_osc = kTable71Chief;
  const Vec6 dae = table72_elements();
  const elements::NonsingularElements d_osc{c_osc.a_m + dae(0),   c_osc.theta_rad + dae(1),
                                            c_osc.i_rad + dae(2), c_osc.q1 + dae(3),
                                            c_osc.q2 + dae(4),    c_osc.raan_rad + dae(5)};
  const StateEci c0 = *elements::to_state(c_osc, e.mu_m3ps2), d0 = *elements::to_state(d_osc, e.mu_m3ps2);
  const Vec3 a0 = force::zonal_accel(c0.pos_eci_m, e, 5);
  const Vec6 x0 = lvlh_to_curvilinear(c0, frames::eci_to_lvlh(c0, d0, &a0));
  EXPECT_LT((x0.head<3>() - Vec3(250, 0, 500)).norm(), 0.1);
  EXPECT_NEAR(x0(4), -0.403, 5e-4);
  const double rho = x0.head<3>().norm(), a0_m = c.a_m, n = c.mean_motion_radps();
  const Vec6 dm_state = ga.element_jacobian(0.0, 0.0)->fullPivLu().solve(x0);
  const Vec6 dm_elems = ga.mean_to_osculating_jacobian(0.0)->fullPivLu().solve(dae);
  const double dda = std::abs(dm_state(0) - dm_elems(0));
  EXPECT_LT(dda, 2.0 * rho * rho / a0_m);
  ZonalCurvilinearTruth truth(c0, d0, e);
  const Vec6 err = *ga.propagate(x0, 0.0, 86400.0) - truth.advance_to(86400.0);
  EXPECT_LT(err.head<3>().norm(), 2.0 + 1.5 * n * 86400.0 * dda);
  EXPECT_LT(err.tail<3>().norm(), 2e-3);
}

}  // namespace
}  // namespace ffsim::astro::relative
