// Tests of astro/force/shadow.hpp, srp.hpp and third_body.hpp: exact properties (sunlight, umbra, annular,
// penumbra monotone, eclipse length), the SRP magnitude P⊙ C_R A/m (AU/r)², and the third-body acceleration's
// tidal limit.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "astro/constants.hpp"
#include "astro/force/ephemeris.hpp"
#include "astro/force/force_model.hpp"
#include "astro/force/shadow.hpp"
#include "astro/force/srp.hpp"
#include "astro/force/third_body.hpp"
#include "astro/time/sun.hpp"

namespace ffsim::astro::force {
namespace {

constexpr double kAu = time::kAstronomicalUnit_m;
constexpr double kRe = 6378136.3;
const Vec3 kSun(kAu, 0.0, 0.0);

TEST(Shadow, SunlitAndUmbraBothModels) {
  for (ShadowModel m : {ShadowModel::conical, ShadowModel::cylindrical}) {
    EXPECT_EQ(shadow_function(m, Vec3(7e6, 0, 0), kSun, kRe), 1.0);   // sub-solar
    EXPECT_EQ(shadow_function(m, Vec3(0, 7e6, 0), kSun, kRe), 1.0);   // terminator
    EXPECT_EQ(shadow_function(m, Vec3(-7e6, 0, 0), kSun, kRe), 0.0);  // anti-Sun axis, inside the umbra
    EXPECT_EQ(shadow_function(m, Vec3(-7e6, 0, 5e6), kSun, kRe), 0.0);
  }
  EXPECT_EQ(shadow_function(ShadowModel::none, Vec3(-7e6, 0, 0), kSun, kRe), 1.0);
}

// Beyond the umbra's apex (R_e·|r_sun|/(R_sun − R_e) ≈ 1.38e9 m) on the axis the Earth is inside the solar disc:
// ν = 1 − b²/a² exactly (annular).
TEST(Shadow, AnnularBeyondTheUmbraApex) {
  const Vec3 r(-3e9, 0, 0);
  const double a = std::asin(kSunRadius_m / (kAu + 3e9)), b = std::asin(kRe / 3e9);
  EXPECT_NEAR(shadow_function(ShadowModel::conical, r, kSun, kRe), 1.0 - b * b / (a * a), 1e-12);
}

// Along a circular 7000 km orbit in the ecliptic, from sunlight into the umbra: ν never increases, passes
// through the penumbra (0 < ν < 1 for ≈ 2a/(n·sin-factor) ≈ 10–20 s), is ≈ 1/2 where the Sun's centre sits on the
// Earth's limb (c = b; the limb's curvature over the Sun's 0.27° disc, b = 65.7°, moves it by < 0.01), and the
// eclipse time ∫(1 − ν) dt equals the cylindrical shadow's T·asin(R_e/r)/π to second order in the Sun's
// angular radius and R_e/|r_sun| (tolerance 0.2 s of a 2117 s shadow).
TEST(Shadow, PenumbraMonotoneAndEclipseLength) {
  const double r = 7e6, mu = kEgm96.mu_m3ps2;
  const double n = std::sqrt(mu / (r * r * r)), period = 2 * std::numbers::pi / n;
  const double dt = 0.01;
  double prev = 1.0, conical_s = 0.0, cyl_s = 0.0;
  int penumbra_samples = 0;
  for (double t = 0.0; t < period; t += dt) {
    const double u = n * t;  // from the sub-solar point
    const Vec3 p(r * std::cos(u), r * std::sin(u), 0.0);
    const double nu = shadow_function(ShadowModel::conical, p, kSun, kRe);
    if (u < std::numbers::pi) {
      EXPECT_LE(nu, prev + 1e-15) << t;
      prev = nu;
    }
    if (nu > 0.0 && nu < 1.0) ++penumbra_samples;
    conical_s += (1.0 - nu) * dt;
    cyl_s += (1.0 - shadow_function(ShadowModel::cylindrical, p, kSun, kRe)) * dt;
  }
  EXPECT_NEAR(cyl_s, period * std::asin(kRe / r) / std::numbers::pi, 0.02);
  EXPECT_NEAR(conical_s, cyl_s, 0.2);
  EXPECT_GT(penumbra_samples * dt, 2 * 5.0);  // two penumbra crossings of several seconds
  EXPECT_LT(penumbra_samples * dt, 2 * 30.0);
  // ν at the limb: the satellite where the Sun's centre is on the Earth's limb, c = b.
  const double b = std::asin(kRe / r);
  const double u_limb = std::numbers::pi - b;  // Sun at infinity: c = π − u
  const double nu_limb =
      shadow_function(ShadowModel::conical, Vec3(r * std::cos(u_limb), r * std::sin(u_limb), 0.0), kSun, kRe);
  EXPECT_NEAR(nu_limb, 0.5, 0.01);
}

// |a| = P⊙ C_R (A/m) (AU/|s|)², away from the Sun (M&G Sec. 3.4), and zero in the umbra.
TEST(Srp, MagnitudeDirectionAndInverseSquare) {
  const double cram = 1.5 * 2.0 / 100.0;
  const Vec3 a1 = srp_accel(Vec3::Zero(), kSun, cram, 1.0);
  EXPECT_NEAR(a1.norm(), kSolarPressure_Npm2 * cram, 1e-22);
  EXPECT_NEAR(a1.normalized().dot(-kSun.normalized()), 1.0, 1e-15);
  const Vec3 a_half = srp_accel(Vec3::Zero(), 0.5 * kSun, cram, 1.0);
  EXPECT_NEAR(a_half.norm(), 4.0 * kSolarPressure_Npm2 * cram, 1e-21);
  EXPECT_NEAR(srp_accel(Vec3::Zero(), kSun, cram, 0.25).norm(), 0.25 * a1.norm(), 1e-22);
  EXPECT_EQ(srp_accel(Vec3::Zero(), kSun, cram, 0.0), Vec3::Zero());
}

// In the force model: scaled with the truth mass like drag (reference/current), zero in the Earth's shadow, off
// by default, and the model's total equals the sum of its terms.
TEST(Srp, ForceModelTermsAndMassScaling) {
  ForceModelConfig cfg;
  cfg.zonal_max_degree = 6;
  cfg.srp = true;
  cfg.cr_area_over_mass_m2pkg = 0.03;
  cfg.reference_mass_kg = 100.0;
  cfg.sun_gravity = cfg.moon_gravity = true;
  const auto epoch = *time::Epoch::parse_iso8601("2025-01-01T00:00:00Z");
  const ForceModel m(cfg, epoch);
  const Vec3 sun = sun_position_j2000_m(epoch);
  const Vec3 lit = 7e6 * sun.normalized(), dark = -lit;
  const Vec3 v(0, 7.5e3, 0);
  const double expected = kSolarPressure_Npm2 * 0.03 * std::pow(kAu / (sun - lit).norm(), 2);
  EXPECT_NEAR(m.srp_acceleration(0.0, lit, 100.0).norm(), expected, 1e-12 * expected);
  EXPECT_NEAR(m.srp_acceleration(0.0, lit, 50.0).norm(), 2.0 * expected, 1e-12 * expected);
  EXPECT_EQ(m.srp_acceleration(0.0, dark, 100.0), Vec3::Zero());
  const ForceTerms f = m.terms(0.0, lit, v, 100.0);
  const Vec3 sum = f.two_body + f.j2 + f.higher_zonals + f.drag + f.srp + f.sun + f.moon;
  EXPECT_LT((sum - m.acceleration(0.0, lit, v, 100.0)).norm(), 1e-15 * sum.norm());
  ForceModelConfig off;
  off.zonal_max_degree = 6;
  const ForceModel m0(off, epoch);
  EXPECT_EQ(m0.perturbing_acceleration(0.0, lit, v, 100.0),
            ForceModel(off, epoch).perturbing_acceleration(0.0, lit, v, 100.0));
  EXPECT_EQ(m0.terms(0.0, lit, v).srp, Vec3::Zero());
  EXPECT_EQ(m0.terms(0.0, lit, v).moon, Vec3::Zero());
}

// On the body's axis: a = GM [1/(s − r)² − 1/s²] exactly.
TEST(ThirdBody, OnAxisExact) {
  const Vec3 moon(384.4e6, 0, 0);
  const double r = 7e6;
  const Vec3 a = third_body_accel(Vec3(r, 0, 0), moon, kGmMoon_m3ps2);
  const double s = moon.norm();
  EXPECT_NEAR(a.x(), kGmMoon_m3ps2 * (1.0 / ((s - r) * (s - r)) - 1.0 / (s * s)), 1e-18);
  EXPECT_EQ(a.y(), 0.0);
}

// For |r| ≪ |s| the acceleration tends to the tidal term; the remainder is first order in r/s relative to it
// (the octupole term, ≤ ~(5/2)(r/s) relative): shrinking r tenfold shrinks the relative difference ~tenfold.
TEST(ThirdBody, TidalLimit) {
  const Vec3 body(300e6, 200e6, 50e6);
  const Vec3 dir = Vec3(0.3, -0.5, 0.8).normalized();
  double prev_rel = 0.0;
  for (double r : {7e6, 7e5, 7e4}) {
    const Vec3 p = r * dir;
    const Vec3 a = third_body_accel(p, body, kGmMoon_m3ps2);
    const Vec3 t = third_body_tidal_accel(p, body, kGmMoon_m3ps2);
    const double rel = (a - t).norm() / t.norm();
    EXPECT_LT(rel, 3.0 * r / body.norm()) << r;
    if (prev_rel > 0.0) {
      EXPECT_NEAR(prev_rel / rel, 10.0, 0.5) << r;
    }
    prev_rel = rel;
  }
}

// LEO magnitudes ([MontenbruckGill2000] Fig. 3.1 orders: Sun ~5e-7, Moon ~1e-6 m/s² at 7000 km): the tidal
// maximum 2 GM r/s³ on the axis. Sun: 2·1.327e20·7e6/(1.496e11)³ = 5.55e-7; Moon (384 400 km): 1.21e-6; the
// octupole adds (3/2) r/s relative (1e-4 Sun, 2.7 % Moon), so 0.1 % and 3 %.
TEST(ThirdBody, LeoMagnitudes) {
  const Vec3 sun(kAu, 0, 0), moon(384.4e6, 0, 0);
  EXPECT_NEAR(third_body_accel(Vec3(7e6, 0, 0), sun, kGmSun_m3ps2).norm() / 5.55e-7, 1.0, 1e-3);
  EXPECT_NEAR(third_body_accel(Vec3(7e6, 0, 0), moon, kGmMoon_m3ps2).norm() / 1.21e-6, 1.0, 0.03);
}

}  // namespace
}  // namespace ffsim::astro::force
