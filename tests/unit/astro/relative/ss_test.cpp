// Tests of astro/relative/ss_j2.hpp and ss_drag.hpp against [Reid2009] (digest seed-000-reid-drag.md §5
// checks 5, 6, 8, 10, 11, 12, 13, 30; D = derived by the digest author from the thesis equations).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "astro/relative/cw.hpp"
#include "astro/relative/ss_drag.hpp"
#include "astro/relative/ss_j2.hpp"

namespace ffsim::astro::relative {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
// Thesis constants (digest §2.2): μ = 3.986005e14 (printed 1e-14, typo), J2 = 1.08263e-3, Re = 6378.137 km.
constexpr EarthConstants kReid{"reid", 3.986005e14, 6378137.0, {0, 0, 1.08263e-3, 0, 0, 0, 0}, 7.2921150e-5};

ChiefReference reid_chief(double alt_km, double i_deg = 78.0) {
  ChiefReference c;
  c.a_m = kReid.radius_m + alt_km * 1e3;
  c.i_rad = i_deg * kDeg;
  c.raan_rad = 320 * kDeg;
  c.earth = kReid;
  return c;
}

TEST(SchweighartSedwick, ConstantsAt300km) {
  // Check 5 (D): 300 km, 78°. Relative 1e-6 where 9 digits are given; Ω̇ and P are printed to 5–6 digits.
  const SsConstants k = ss_constants(kReid.radius_m + 300e3, 78 * kDeg, kReid);
  EXPECT_NEAR(k.n_radps, 1.15687366e-3, 1e-6 * 1.15687366e-3);
  EXPECT_NEAR(k.s, -6.446091e-4, 1e-6 * 6.446091e-4);
  EXPECT_NEAR(k.c, 0.999677644, 1e-9);
  EXPECT_NEAR(k.k_radps / k.n_radps, 0.999741677, 1e-9);
  EXPECT_NEAR(k.raan_dot_radps * 86400 / kDeg, -1.76380, 5e-6);
  EXPECT_NEAR(k.p_mps, 5.4762, 5e-5);
}

TEST(SchweighartSedwick, InPlaneEigenvaluesAndCwLimit) {
  // Check 6: in-plane eigenvalues ±j n √(2 − c²) and a double zero; with J2 = 0 the STM is CW's.
  const SsConstants k = ss_constants(6678137.0, 78 * kDeg, kReid);
  Eigen::Matrix4d a;
  const Mat6 a6 = ss_system_matrix(k);
  const int idx[] = {0, 1, 3, 4};
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) a(r, c) = a6(idx[r], idx[c]);
  const Eigen::Vector4cd ev = a.eigenvalues();
  double max_im = 0, min_abs = 1;
  for (int j = 0; j < 4; ++j) {
    max_im = std::max(max_im, std::abs(ev(j).imag()));
    min_abs = std::min(min_abs, std::abs(ev(j)));
  }
  EXPECT_NEAR(max_im, k.n_radps * std::sqrt(2 - k.c * k.c), 1e-12);
  EXPECT_LT(min_abs, 1e-9);
  ChiefReference c0 = reid_chief(300);
  c0.earth.j[2] = 0.0;
  const SsJ2Model m0(c0);
  const Mat6 p = *m0.stm(0, 4000), q = cw_stm(m0.constants().n_radps, 4000);
  EXPECT_LT((p - q).cwiseAbs().maxCoeff(), 1e-9 * q.cwiseAbs().maxCoeff());
}

struct Pco24h {
  double dy_mean_change, x_amp_first, x_amp_last, r_min_last, r_max_last;
};

// PCO of Check 11 (100 m: x0 = 50, z0 = 100, ẋ0 = 0, ẏ0 = −2nc·50) run 24 h with a 10 s grid.
template <class Model>
Pco24h run_pco(const Model& m, double n, double c) {
  Vec6 x0;
  x0 << 50, 0, 100, 0, -2 * n * c * 50, 0;
  // Averaging window: the SS in-plane period 2π/(n√(2 − c²)), so the one-orbit mean of y has no beat residue.
  const double period = 2 * kPi / (n * std::sqrt(2 - c * c)), dt = 10.0, tend = 86400.0;
  Pco24h out{0, 0, 0, 1e9, 0};
  double y1 = 0, y2 = 0, xmax1 = -1e9, xmin1 = 1e9, xmax2 = -1e9, xmin2 = 1e9;
  int n1 = 0, n2 = 0;
  Vec6 x = x0;
  for (double t = 0; t <= tend + 1e-9; t += dt) {
    if (t > 0) x = *m.propagate(x, t - dt, t);
    if (t < period) {
      y1 += x(1), ++n1, xmax1 = std::max(xmax1, x(0)), xmin1 = std::min(xmin1, x(0));
    }
    if (t > tend - period) {
      y2 += x(1), ++n2, xmax2 = std::max(xmax2, x(0)), xmin2 = std::min(xmin2, x(0));
      const double r = std::hypot(x(1), x(2));
      out.r_min_last = std::min(out.r_min_last, r);
      out.r_max_last = std::max(out.r_max_last, r);
    }
  }
  out.dy_mean_change = y2 / n2 - y1 / n1;
  out.x_amp_first = 0.5 * (xmax1 - xmin1);
  out.x_amp_last = 0.5 * (xmax2 - xmin2);
  return out;
}

TEST(SchweighartSedwick, PcoJ2Only24h) {
  // Check 12 (D): no in-plane change (|Δ mean y| < 0.05 m, x amplitude 50.00 ± 0.01 m); y–z radius in the
  // last orbit 97.03–102.78 m at 300 km (±0.1 m: 10 s sampling of the extremes); phase slip (√(2−c²)n − k)t
  // = 3.33° (printed to 2 decimals; the value 3.3249° sits on the rounding edge, so ±0.01°).
  const SsJ2Model m(reid_chief(300));
  const auto& k = m.constants();
  EXPECT_NEAR((k.n_radps * std::sqrt(2 - k.c * k.c) - k.k_radps) * 86400 / kDeg, 3.33, 1e-2);
  const Pco24h r = run_pco(m, k.n_radps, k.c);
  EXPECT_LT(std::abs(r.dy_mean_change), 0.05);
  EXPECT_NEAR(r.x_amp_last, 50.0, 0.01);
  EXPECT_NEAR(r.r_min_last, 97.03, 0.1);
  EXPECT_NEAR(r.r_max_last, 102.78, 0.1);
  // Check 11: relative ẏ0 = −2nc·50 = −0.115650 m/s; drift-free helper agrees (P cancels in the difference).
  Vec6 x0;
  x0 << 50, 0, 100, 0, 0, 0;
  EXPECT_NEAR(ss_drift_free(x0, k)(4), -0.115650, 5e-7);
}

TEST(SchweighartSedwick, ChiefOnTheReferenceStaysBoundedWithP) {
  // Check 10 (D, digest §2.3): one spacecraft relative to the 300 km, 78° reference, (B.1)–(B.2) forcing,
  // RK4 10 s as the digest. Started with ẏ0 = P (B.17 with the /k fix): over 3 days y in −3.47…+3.65 km and x
  // in −2.03…+3.16 km (printed to 10 m: ±10 m). With ẏ0 = 0 it drifts ≈ 1.42e3 km in 1 day (3 digits: ±10
  // km). A missing /k in P (P·k ≈ 6e-3 m/s here) leaves a drift of ≈ 3P·t, 1.4e3 km/day: caught by both.
  const SsConstants k = ss_constants(kReid.radius_m + 300e3, 78 * kDeg, kReid);
  const Mat6 a = ss_system_matrix(k);
  auto rhs = [&](double t, const Vec6& x) {
    Vec6 d = a * x;
    d.segment<3>(3) += ss_reference_forcing(k, kReid, k.k_radps * t);
    return d;
  };
  auto run = [&](double ydot0, double tend, double& xmin, double& xmax, double& ymin, double& ymax) {
    Vec6 x = Vec6::Zero();
    x(4) = ydot0;
    xmin = ymin = 1e30;
    xmax = ymax = -1e30;
    const double h = 10.0;
    for (double t = 0; t < tend - 1e-9; t += h) {
      const Vec6 k1 = rhs(t, x), k2 = rhs(t + h / 2, x + h / 2 * k1), k3 = rhs(t + h / 2, x + h / 2 * k2),
                 k4 = rhs(t + h, x + h * k3);
      x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      xmin = std::min(xmin, x(0)), xmax = std::max(xmax, x(0));
      ymin = std::min(ymin, x(1)), ymax = std::max(ymax, x(1));
    }
    return x;
  };
  double xmin, xmax, ymin, ymax;
  run(k.p_mps, 3 * 86400.0, xmin, xmax, ymin, ymax);
  EXPECT_NEAR(ymin, -3.47e3, 10.0);
  EXPECT_NEAR(ymax, 3.65e3, 10.0);
  EXPECT_NEAR(xmin, -2.03e3, 10.0);
  EXPECT_NEAR(xmax, 3.16e3, 10.0);
  const Vec6 x1 = run(0.0, 86400.0, xmin, xmax, ymin, ymax);
  EXPECT_NEAR(std::abs(x1(1)), 1.42e6, 1e4);
}

// y–z phase slip (deg) between the one-period windows starting at 0 and at t: y and z fitted with the
// basis (cos n t, sin n t); the model is propagated sequentially on a 10 s grid.
double yz_phase_slip_deg(const RelativeModel& m, const Vec6& x0, double n, double t) {
  const double period = 2 * kPi / n, dt = 10.0;
  auto phases = [&](double t0, const std::vector<std::pair<double, Vec6>>& traj) {
    Eigen::Matrix2d aa = Eigen::Matrix2d::Zero();
    Eigen::Vector2d by = Eigen::Vector2d::Zero(), bz = Eigen::Vector2d::Zero();
    for (const auto& [tk, x] : traj) {
      if (tk < t0 - 1e-9 || tk >= t0 + period - 1e-9) continue;
      const Eigen::Vector2d b(std::cos(n * tk), std::sin(n * tk));
      aa += b * b.transpose();
      by += b * x(1);
      bz += b * x(2);
    }
    const Eigen::Vector2d cy = aa.ldlt().solve(by), cz = aa.ldlt().solve(bz);
    return std::atan2(cy(1), cy(0)) - std::atan2(cz(1), cz(0));
  };
  std::vector<std::pair<double, Vec6>> traj{{0.0, x0}};
  Vec6 x = x0;
  for (double tk = dt; tk < t + period + dt; tk += dt) {
    x = *m.propagate(x, tk - dt, tk);
    traj.emplace_back(tk, x);
  }
  return std::remainder(phases(t, traj) - phases(0.0, traj), 2 * kPi) / kDeg;
}

TEST(SchweighartSedwick, PcoPhaseSlipAgainstTheChapter4Model) {
  // Checks 12–13 (D), measured on the propagated PCO of check 11 (not from the formula): the y–z phase slip
  // after 24 h is 3.33° for SS and 7.39° for the Ch. 4 model (printed to 0.01°; ±0.02° for the one-period
  // fit, whose window is centred half a period after 0 and after 24 h alike), ratio ≈ 2.2 (±0.05) from the
  // Ch. 4 cross-track frequency n√(1 + 3s) against SS's k.
  const ChiefReference c = reid_chief(300);
  const SsJ2Model ss(c);
  const SsDragEccentricModel ch4(c, {});
  const auto& k = ss.constants();
  Vec6 x0;
  x0 << 50, 0, 100, 0, -2 * k.n_radps * k.c * 50, 0;
  const double slip_ss = yz_phase_slip_deg(ss, x0, k.n_radps, 86400.0);
  const double slip_ch4 = yz_phase_slip_deg(ch4, x0, k.n_radps, 86400.0);
  EXPECT_NEAR(std::abs(slip_ss), 3.33, 0.02);
  EXPECT_NEAR(std::abs(slip_ch4), 7.39, 0.02);
  EXPECT_NEAR(slip_ch4 / slip_ss, 2.2, 0.05);
}

TEST(SchweighartSedwick, ReferenceRadiusFromMeanElements) {
  // ss_reference_from_mean: with r_ref = r̄ = ā[1 + ¾J(1 − 3cos² ī)], SS's k (B.7) is the Brouwer mean
  // argument-of-latitude rate θ̄̇ = n̄[1 − (3/2)J(1 − 4cos² ī)] ([Alfriend2010] (7.149)) and its in-plane
  // frequency n√(2 − c²) the mean anomalistic rate n̄[1 + ¾J(3cos² ī − 1)], both to first order in J2
  // (residual O(J²) n̄, products of first-order coefficients up to 4.5: bound 20 J² n̄, 5e-5 of the J2
  // terms). With r_ref = ā, k is off by (9/8) n̄ J (1 − 3cos² ī): 6.7e-7 rad/s at
  // 7100 km, 70° (the Ex 7.3 cross-track slip of issue 19).
  for (double i_deg : {20.0, 70.0, 98.6}) {
    ChiefReference m;
    m.a_m = 7100e3;
    m.i_rad = i_deg * kDeg;
    m.earth = kEgm96;
    const double j = kEgm96.j2() * std::pow(kEgm96.radius_m / m.a_m, 2), ci2 = std::pow(std::cos(m.i_rad), 2);
    const double n = m.mean_motion_radps();
    const ChiefReference r = ss_reference_from_mean(m);
    const SsConstants k = ss_constants(r.a_m, r.i_rad, r.earth);
    EXPECT_NEAR(k.k_radps, n * (1 - 1.5 * j * (1 - 4 * ci2)), 20 * j * j * n) << i_deg;
    EXPECT_NEAR(k.n_radps * std::sqrt(2 - k.c * k.c), n * (1 + 0.75 * j * (3 * ci2 - 1)), 20 * j * j * n)
        << i_deg;
    const SsConstants k_bad = ss_constants(m.a_m, m.i_rad, m.earth);
    EXPECT_NEAR(k_bad.k_radps - k.k_radps, 9.0 / 8.0 * n * j * (1 - 3 * ci2), 20 * j * j * n) << i_deg;
  }
}

TEST(SsDragCircular, EigenvaluesTecsas300km) {
  // Check 30 (D): TECSAS at 300 km (1/β = 4.7114e-6), in-plane eigenvalues per unit τ: −3.574e-6 ± 1.000322j
  // and +8.83e-8 ± 3.24e-6j (4 significant digits → 1e-3 relative).
  const SsConstants k = ss_constants(kReid.radius_m + 300e3, 78 * kDeg, kReid);
  const auto m = ss_drag_circular_matrices(k, 4.7114e-6, kReid.omega_radps, 0.0);
  Eigen::Matrix4d a = Eigen::Matrix4d::Zero();
  a.block<2, 2>(0, 2).setIdentity();
  a.block<2, 2>(2, 0) = -m.k.block<2, 2>(0, 0);
  a.block<2, 2>(2, 2) = -m.c.block<2, 2>(0, 0);
  const Eigen::Vector4cd ev = a.eigenvalues();
  int fast = 0, slow = 0;
  for (int j = 0; j < 4; ++j) {
    if (std::abs(ev(j).imag()) > 0.5) {
      ++fast;
      EXPECT_NEAR(ev(j).real(), -3.574e-6, 3.574e-9);
      EXPECT_NEAR(std::abs(ev(j).imag()), 1.000322, 1e-6);
    } else {
      ++slow;
      EXPECT_NEAR(ev(j).real(), 8.83e-8, 1e-10);
      EXPECT_NEAR(std::abs(ev(j).imag()), 3.24e-6, 3e-9);
    }
  }
  EXPECT_EQ(fast, 2);
  EXPECT_EQ(slow, 2);
}

TEST(SsDragCircular, NoDragEqualsSs) {
  // Check 6: with 1/β = 0 the circular drag model reduces to SS (RK4 at 10 s vs expm: ~1e-10 relative).
  const ChiefReference c = reid_chief(300);
  const SsDragCircularModel d(c, 0.0);
  const SsJ2Model s(c);
  const Mat6 p = *d.stm(0, 5400), q = *s.stm(0, 5400);
  EXPECT_LT((p - q).cwiseAbs().maxCoeff(), 1e-8 * q.cwiseAbs().maxCoeff());
}

TEST(SsDragEccentric, SecularRatesTable42) {
  // Check 8 (D): Table 4-2 orbit with constant ρ = 2.42e-11 and TECSAS (C_D A/m = 2.3·2.22/175). The digest's
  // own evaluation (recomputed; the thesis prints none of these), each to half a unit in its last printed
  // digit (as `ffsim validate reid-ss`).
  const double a = 6814.426e3, e = 0.02, i = 97.13523 * kDeg;
  const double ib = ss_inv_beta(2.42e-11, 2.3 * 2.22 / 175.0, a);
  EXPECT_NEAR(ib, 4.8116e-6, 5e-11);
  const Vec6 r = ss_drag_secular_rates(a, e, i, ib, kReid);
  const double n = std::sqrt(kReid.mu_m3ps2 / (a * a * a)), day = 86400.0;
  EXPECT_NEAR(n, 1.12234144e-3, 5e-12);
  EXPECT_NEAR(r(0), -3.7393e-2, 5e-7);
  EXPECT_NEAR(r(1) * day, -4.666e-6, 5e-10);
  EXPECT_NEAR(r(2) * day / kDeg, -4.309e-4, 5e-8);
  EXPECT_NEAR(r(3) * day / kDeg, 0.98180, 5e-6);
  EXPECT_NEAR(r(4) * day / kDeg, -3.64726, 5e-6);
  EXPECT_NEAR((r(5) - n) * day / kDeg, -3.76921, 5e-6);
}

TEST(SsDragEccentric, ReducesToCwAndShowsCrossTrackOverestimate) {
  // Check 6: e = 0, 1/β = 0, J2 = 0 → CW (RK4 at 10 s: 1e-9 relative). Check 13 (D): J2 only at 300 km the
  // PCO y–z radius in the last orbit spans 93.33–106.09 m (±0.15 m, 10 s sampling), wider than
  // SS's 97.0–102.8 m.
  ChiefReference c0 = reid_chief(300);
  c0.earth.j[2] = 0.0;
  const SsDragEccentricModel cw_like(c0, {});
  const double n = c0.mean_motion_radps();
  EXPECT_LT((*cw_like.stm(0, 4000) - cw_stm(n, 4000)).cwiseAbs().maxCoeff(), 1e-9 * 4000);
  const ChiefReference c = reid_chief(300);
  const SsDragEccentricModel m(c, {});
  const SsConstants k = ss_constants(c.a_m, c.i_rad, c.earth);
  const Pco24h r = run_pco(m, k.n_radps, k.c);
  EXPECT_NEAR(r.r_min_last, 93.33, 0.15);
  EXPECT_NEAR(r.r_max_last, 106.09, 0.15);
}

}  // namespace
}  // namespace ffsim::astro::relative
