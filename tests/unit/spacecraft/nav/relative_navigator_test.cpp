// Tests of spacecraft/nav/{relative_navigator,absolute_filter}.hpp, closed-loop-free: two spacecraft
// propagated with astro's Propagator (CVODE, two-body + J2, default preset: 2–20 cm/day, far below the sensor
// noise), the sensors of issue 5 item 2 simulated from that truth with a fixed-seed generator
// (test_noise.hpp): GNSS white 0.5 m per axis per receiver + a common Gauss–Markov error (2 m, τ = 1800 s),
// range σ 0.05 m with a 0.2 m bias, range-rate σ 0.5 mm/s, 1 % dropouts. The navigator runs in the order of
// DESIGN §4. Claim: the relative estimate's error is inside its 3σ (each of the 6 components) on ≥ 95 % of
// steps over one orbit. For a consistent filter a component is outside 3σ with probability 0.27 %, all 6
// inside with ≥ 98.4 %; 95 % leaves room for the correlated (non-white) errors over N ≈ 570 steps at dt = 10
// s.
#include "spacecraft/nav/relative_navigator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <vector>

#include "astro/elements/orbital_elements.hpp"
#include "astro/force/force_model.hpp"
#include "astro/frames/lvlh.hpp"
#include "astro/propagation/propagator.hpp"
#include "astro/range/range.hpp"
#include "astro/relative/nonlinear.hpp"
#include "spacecraft/nav/absolute_filter.hpp"
#include "tests/unit/spacecraft/nav/test_noise.hpp"

namespace ffsim::fsw::nav {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kDt = 10.0;
constexpr std::uint32_t kChief = 1;

struct Step {
  double t;
  astro::StateEci chief, deputy;  // truth
  astro::Vec6 rel_truth;          // eci_to_lvlh(chief, deputy) with the chief's J2 acceleration
  GnssFix chief_fix, deputy_fix;
  RangeObservation own_range;    // measured by the deputy (its 0.2 m bias)
  RangeObservation chief_range;  // measured by the chief (its −0.1 m bias) on its link to the deputy
};

struct Scenario {
  std::vector<Step> steps;
  double orbit_s = 0.0;
};

const Scenario& scenario() {
  static const Scenario sc = [] {
    Scenario s;
    const astro::EarthConstants& e = astro::kEgm96;
    const astro::StateEci c0 = *astro::elements::to_state(
        astro::elements::ClassicalElements{6878e3, 0.001, 97.4 * kDeg, 0.3, 0.5, 0.2}, e.mu_m3ps2);
    const double n = std::sqrt(e.mu_m3ps2 / std::pow(6878e3, 3));
    s.orbit_s = 2.0 * std::numbers::pi / n;
    astro::Vec6 rel0;
    rel0 << 300.0, 0.0, 0.0, 0.0, -2.0 * n * 300.0, n * 500.0;  // CW-bounded, ~0.8 km, cross-track 500 m
    const astro::Vec3 a0 = astro::relative::j2_gravity_eci(c0.pos_eci_m, e);
    const astro::StateEci d0 = astro::frames::lvlh_to_eci(c0, rel0, &a0);
    astro::force::ForceModelConfig fc;
    fc.earth = e;
    fc.zonal_max_degree = 2;
    const astro::force::ForceModel model(fc, astro::time::Epoch{});
    auto pc = *astro::propagation::Propagator::create(model, c0, 100.0, 0.0);
    auto pd = *astro::propagation::Propagator::create(model, d0, 100.0, 0.0);
    test::Noise rng(2024);
    astro::Vec3 common = 2.0 * astro::Vec3(rng.gauss(), rng.gauss(), rng.gauss());
    const double phi = std::exp(-kDt / 1800.0);  // Gauss–Markov, stationary σ = 2 m
    const int n_steps = static_cast<int>(std::ceil(s.orbit_s / kDt)) + 1;
    auto fix = [&](const astro::StateEci& x, double t) {
      GnssFix f;
      f.valid = rng.uniform() >= 0.01;
      f.t_s = t;
      for (int i = 0; i < 3; ++i) {
        f.pos_eci_m(i) = x.pos_eci_m(i) + common(i) + 0.5 * rng.gauss();
        f.vel_eci_mps(i) = x.vel_eci_mps(i) + 0.05 * rng.gauss();
      }
      return f;
    };
    auto ranging = [&](const astro::Vec6& rel, std::uint32_t to, double bias) {
      RangeObservation r;
      r.partner_id = to;
      const double rho = rel.head<3>().norm();
      r.range_valid = rng.uniform() >= 0.01;
      r.rate_valid = r.range_valid;
      r.range_m = rho + bias + 0.05 * rng.gauss();
      r.range_rate_mps = rel.head<3>().dot(rel.tail<3>()) / rho + 0.5e-3 * rng.gauss();
      return r;
    };
    for (int k = 0; k < n_steps; ++k) {
      const double t = k * kDt;
      Step st;
      st.t = t;
      st.chief = *pc->advance_to(t);
      st.deputy = *pd->advance_to(t);
      const astro::Vec3 ac = astro::relative::j2_gravity_eci(st.chief.pos_eci_m, e);
      st.rel_truth = astro::frames::eci_to_lvlh(st.chief, st.deputy, &ac);
      st.chief_fix = fix(st.chief, t);
      st.deputy_fix = fix(st.deputy, t);
      st.own_range = ranging(st.rel_truth, kChief, 0.2);
      st.chief_range = ranging(st.rel_truth, kChief, -0.1);  // partner_id = the measuring spacecraft
      s.steps.push_back(st);
      for (int i = 0; i < 3; ++i)
        common(i) = phi * common(i) + 2.0 * std::sqrt(1.0 - phi * phi) * rng.gauss();
    }
    // Injected faults: a NaN range-rate from the chief at step 100, a 1 km-off own range at step 200, an
    // infinite chief fix at step 300 (must be rejected and counted, never fused).
    s.steps[100].chief_range.range_rate_mps = std::numeric_limits<double>::quiet_NaN();
    s.steps[100].chief_range.rate_valid = true;
    s.steps[200].own_range.range_m += 1000.0;
    s.steps[200].own_range.range_valid = true;
    s.steps[300].chief_fix.pos_eci_m.x() = std::numeric_limits<double>::infinity();
    s.steps[300].chief_fix.valid = s.steps[300].deputy_fix.valid = true;
    return s;
  }();
  return sc;
}

struct RunResult {
  int steps = 0, inside = 0;
  double rms_pos_m = 0.0, rms_vel_mps = 0.0, bias_err_m = 0.0, bias_sigma_m = 0.0;
  RelativeNavDiagnostics diag;
};

RunResult run(const RelativeNavConfig& cfg) {
  const Scenario& sc = scenario();
  AbsoluteFilter chief_abs;  // the chief's own absolute filter: its estimate is what the chief publishes
  RelativeNavigator nav(cfg, kChief);
  RunResult res;
  double s2p = 0.0, s2v = 0.0;
  std::vector<ChiefData> published(sc.steps.size());
  for (std::size_t k = 0; k < sc.steps.size(); ++k) {
    const Step& st = sc.steps[k];
    if (chief_abs.initialized()) {
      EXPECT_TRUE(chief_abs.propagate_to(st.t).has_value());
    }
    chief_abs.fuse(st.chief_fix);
    published[k] =
        ChiefData{chief_abs.initialized(), st.t, chief_abs.state(), chief_abs.covariance(), st.chief_fix};
    if (k == 0) continue;  // no peer data at k = 0 (DESIGN §4)
    const Step& prev = sc.steps[k - 1];
    PeerStepInputs in;
    in.t_s = prev.t;
    in.own_fix = prev.deputy_fix;
    in.chief = published[k - 1];
    in.ranges_to_self = std::span<const RangeObservation>(&prev.chief_range, 1);
    nav.fuse_peer_step(in);
    if (!nav.initialized()) continue;
    EXPECT_TRUE(nav.propagate_to(st.t).has_value());
    nav.fuse_own(st.t, std::span<const RangeObservation>(&st.own_range, 1));
    const RelVec x = nav.state();
    const RelMat p = nav.covariance();
    const astro::Vec6 err = x.head<6>() - st.rel_truth;
    bool in3 = true;
    for (int i = 0; i < 6; ++i) in3 = in3 && std::fabs(err(i)) <= 3.0 * std::sqrt(p(i, i));
    ++res.steps;
    res.inside += in3 ? 1 : 0;
    s2p += err.head<3>().squaredNorm();
    s2v += err.tail<3>().squaredNorm();
    res.bias_err_m = x(kBiasIndex) - 0.2;
    res.bias_sigma_m = std::sqrt(p(kBiasIndex, kBiasIndex));
  }
  res.rms_pos_m = std::sqrt(s2p / res.steps);
  res.rms_vel_mps = std::sqrt(s2v / res.steps);
  res.diag = nav.diagnostics();
  return res;
}

void check(const char* name, const RelativeNavConfig& cfg) {
  const RunResult r = run(cfg);
  const double frac = static_cast<double>(r.inside) / r.steps;
  std::printf(
      "%s: N = %d steps, inside 3σ %.1f %%, RMS pos %.3f m, RMS vel %.2f mm/s, bias err %.3f m "
      "(σ %.3f), accepted %llu, non-finite %llu, gated %llu, σ_pos %.3f m\n",
      name, r.steps, 100.0 * frac, r.rms_pos_m, 1e3 * r.rms_vel_mps, r.bias_err_m, r.bias_sigma_m,
      static_cast<unsigned long long>(r.diag.counts.accepted),
      static_cast<unsigned long long>(r.diag.counts.non_finite),
      static_cast<unsigned long long>(r.diag.counts.gated), r.diag.sigma_pos_m);
  EXPECT_GE(r.steps, 560);
  EXPECT_GE(frac, 0.95) << name;
  // The three injected faults are rejected: 2 non-finite (NaN rate, inf fix), ≥ 1 gated (the 1 km range).
  EXPECT_EQ(r.diag.counts.non_finite, 2u) << name;
  EXPECT_GE(r.diag.counts.gated, 1u) << name;
  // Bias observable from the own ranges vs the (unbiased-on-average) GNSS geometry: inside 3σ at the end.
  EXPECT_LE(std::fabs(r.bias_err_m), 3.0 * r.bias_sigma_m) << name;
}

TEST(RelativeNavigator, EkfNonlinearJ2OneOrbitInsideThreeSigma) {
  RelativeNavConfig cfg;
  cfg.filter = FilterKind::ekf;
  cfg.model = PredictionModel::nonlinear_j2;
  check("EKF nonlinear-j2", cfg);
}

TEST(RelativeNavigator, UkfNonlinearJ2OneOrbitInsideThreeSigma) {
  RelativeNavConfig cfg;
  cfg.filter = FilterKind::ukf;
  cfg.model = PredictionModel::nonlinear_j2;
  check("UKF nonlinear-j2", cfg);
}

TEST(RelativeNavigator, EkfHcwOneOrbitInsideThreeSigma) {
  // HCW ignores the differential J2 (≈ 6 J2 (Re/r)² n² ρ ≈ 4e-6 m/s² at 0.8 km): its process noise must cover
  // it.
  RelativeNavConfig cfg;
  cfg.filter = FilterKind::ekf;
  cfg.model = PredictionModel::hcw;
  cfg.q_accel_m2ps3 = 1e-8;
  check("EKF hcw", cfg);
}

TEST(RelativeNavigator, UkfSsJ2OneOrbitInsideThreeSigma) {
  RelativeNavConfig cfg;
  cfg.filter = FilterKind::ukf;
  cfg.model = PredictionModel::ss_j2;
  cfg.q_accel_m2ps3 = 1e-8;
  check("UKF ss-j2", cfg);
}

TEST(AbsoluteFilter, ChiefAbsoluteErrorBoundedByTheCommonError) {
  // The absolute fix error is dominated by the 2 m-per-axis common Gauss–Markov error, which does not average
  // out within τ = 1800 s (one orbit is ≈ 3 τ); the filter treats it as white (see absolute_filter.hpp), so
  // the bound is on the error itself: 3D RMS ≤ 2 × 2√3 m ≈ 7 m (twice the common error's 3D σ, allowing for
  // the spread of a ~3-correlation-time sample), velocity ≤ 1 cm/s (5 cm/s fixes, ~570 of them, filtered).
  const Scenario& sc = scenario();
  AbsoluteFilter f;
  double s2p = 0.0, s2v = 0.0;
  int n = 0;
  for (const Step& st : sc.steps) {
    if (f.initialized()) {
      ASSERT_TRUE(f.propagate_to(st.t).has_value());
    }
    f.fuse(st.chief_fix);
    if (st.t < 600.0) continue;  // settle
    s2p += (f.state().pos_eci_m - st.chief.pos_eci_m).squaredNorm();
    s2v += (f.state().vel_eci_mps - st.chief.vel_eci_mps).squaredNorm();
    ++n;
  }
  const double rp = std::sqrt(s2p / n), rv = std::sqrt(s2v / n);
  std::printf("absolute: RMS pos %.3f m, RMS vel %.2f mm/s over %d steps; rejected %llu\n", rp, 1e3 * rv, n,
              static_cast<unsigned long long>(f.counts().rejected()));
  EXPECT_LT(rp, 7.0);
  EXPECT_LT(rv, 0.01);
  EXPECT_EQ(f.counts().non_finite, 1u);  // the injected infinite fix at step 300
}

}  // namespace
}  // namespace ffsim::fsw::nav

namespace ffsim::fsw::nav {
namespace {
// A link to a non-chief partner j, fused again and again with the same partner estimate: it is fused only
// while our variance along the link is at least twice j's share J_j P_j J_jᵀ (relative_navigator.cpp), so it
// can never drop below that share. Fused as independent (the old code) it fell as R'/N — the feedback that
// made four deputies' NEES reach ~5e4.
TEST(RelativeNavigator, PartnerLinkCannotShrinkBelowThePartnersShare) {
  RelativeNavConfig cfg;
  cfg.model = PredictionModel::hcw;
  RelativeNavigator nav(cfg, kChief);
  const double r0 = 6878137.0, v0 = std::sqrt(astro::kEgm96.mu_m3ps2 / r0);
  const astro::StateEci chief{astro::Vec3(r0, 0, 0), astro::Vec3(0, v0 * std::cos(1.7), v0 * std::sin(1.7))};
  const astro::Vec6 own_rel = (astro::Vec6() << 250.0, 0.0, 430.0, 0.0, -0.55, 0.0).finished();
  const astro::Vec6 partner_rel = (astro::Vec6() << -125.0, 430.0, -215.0, 0.24, 0.28, -0.24).finished();
  const astro::Mat6 p_abs = astro::Mat6::Identity();
  nav.initialize_from_absolute(kChief, 0.0, astro::frames::lvlh_to_eci(chief, own_rel), p_abs, chief, p_abs);
  PartnerEstimate j{3, 0.0, partner_rel, astro::Mat6::Identity() * 0.04};  // σ 0.2 m, 0.2 m/s
  PeerStepInputs in;
  in.t_s = 0.0;
  in.chief = ChiefData{true, 0.0, chief, p_abs, {}};
  in.partners = std::span<const PartnerEstimate>(&j, 1);
  nav.fuse_peer_step(in);  // no fix pair: only the chief's frame and the partner's estimate are taken
  const auto g = astro::range::range_and_rate(partner_rel, own_rel);
  ASSERT_TRUE(g.has_value());
  RangeObservation link{3, true, false, g->range_m, 0.0};
  const double partner_share = (g->d_range_d_state1 * j.rel_cov * g->d_range_d_state1.transpose())(0, 0);
  RelVec h = RelVec::Zero();
  h.head<6>() = g->d_range_d_state2.transpose();
  h(kBiasIndex) = 1.0;
  const double before = h.dot(nav.covariance() * h);
  for (int i = 0; i < 200; ++i) nav.fuse_own(0.0, std::span<const RangeObservation>(&link, 1));
  const double after = h.dot(nav.covariance() * h);
  std::printf("variance along the link: %.4f m² → %.4f m² after 200 fusions; partner's share %.4f m²\n",
              before, after, partner_share);
  EXPECT_LT(after, before) << "the first fusions carry information";
  EXPECT_GE(after, partner_share * (1.0 - 1e-9));
}
}  // namespace
}  // namespace ffsim::fsw::nav
