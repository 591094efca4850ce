// Tests of astro/force/{atmosphere,drag,thrust,force_model}.hpp: digest seed-000 §5 checks 3 and 4 (density
// table, geodetic height), seed-001 AC-36 (drag direction and magnitude), Harris–Priester bounds, thrust.
#include "astro/force/drag.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "astro/force/atmosphere.hpp"
#include "astro/force/force_model.hpp"
#include "astro/force/gravity.hpp"
#include "astro/force/thrust.hpp"
#include "astro/frames/lvlh.hpp"

namespace ffsim::astro::force {
namespace {

constexpr double kReidRe = 6378137.0;  // [Reid2009] implied R_e (digest seed-000 §2.2)

TEST(ExponentialAtmosphere, MatchesReidTableC1) {
  // seed-000 check 3: ρ(300) = 2.418e-11, ρ(250) = 7.248e-11, ρ(500) = 6.967e-13, ρ(700) = 3.614e-14 (the
  // table values themselves at band bases → 1e-12 relative).
  EXPECT_NEAR(exponential_density_kgpm3(300e3) / 2.418e-11, 1.0, 1e-12);
  EXPECT_NEAR(exponential_density_kgpm3(250e3) / 7.248e-11, 1.0, 1e-12);
  EXPECT_NEAR(exponential_density_kgpm3(500e3) / 6.967e-13, 1.0, 1e-12);
  EXPECT_NEAR(exponential_density_kgpm3(700e3) / 3.614e-14, 1.0, 1e-12);
  // 3 significant figures at the Table 4-2 perigee (300.000 km): 2.42e-11.
  EXPECT_NEAR(exponential_density_kgpm3(300e3), 2.42e-11, 0.005e-11);
}

TEST(ExponentialAtmosphere, ContinuousAtBandEdges) {
  // seed-000 check 3: continuity ≤ 0.15 % at every edge needs h0 = 50 km for the 50–60 km band (the typo
  // fix).
  for (double h_km :
       {25.0,  30.0,  40.0,  50.0,  60.0,  70.0,  80.0,  90.0,  100.0, 110.0, 120.0, 130.0, 140.0, 150.0,
        180.0, 200.0, 250.0, 300.0, 350.0, 400.0, 450.0, 500.0, 600.0, 700.0, 800.0, 900.0, 1000.0}) {
    const double below = exponential_density_kgpm3(h_km * 1e3 - 1e-6);
    const double above = exponential_density_kgpm3(h_km * 1e3);
    EXPECT_LT(std::abs(below / above - 1.0), 1.5e-3) << h_km;
  }
}

TEST(GeodeticHeight, EquatorAndPole) {
  // seed-000 check 4: on the equator h_ellp = h; on the polar axis h + 21.385 km (e_e = 0.081819, R_e =
  // 6378.137 km; 3 decimals in km → ±1 m); converges in ≤ 10 iterations.
  const double h = 300e3;
  const auto eq = geodetic_height(Vec3(kReidRe + h, 0, 0), kReidRe);
  EXPECT_NEAR(eq.height_m, h, 1e-6);
  EXPECT_LE(eq.iterations, 10);
  const auto pole = geodetic_height(Vec3(0, 0, kReidRe + h), kReidRe);
  EXPECT_NEAR(pole.height_m, h + 21.385e3, 1.0);
  EXPECT_LE(pole.iterations, 10);
  const auto mid = geodetic_height(Vec3(4.0e6, 2.0e6, 5.0e6), kReidRe);
  EXPECT_LE(mid.iterations, 10);
  // Consistency: the point at height h along the ellipsoid normal at latitude φ returns (h, φ).
  const double phi = 0.7, e2 = kEarthEccentricityReid * kEarthEccentricityReid;
  const double n = kReidRe / std::sqrt(1 - e2 * std::sin(phi) * std::sin(phi));
  const Vec3 p((n + h) * std::cos(phi), 0.0, (n * (1 - e2) + h) * std::sin(phi));
  const auto g = geodetic_height(p, kReidRe);
  EXPECT_NEAR(g.height_m, h, 1e-6);
  EXPECT_NEAR(g.latitude_rad, phi, 1e-12);
}

TEST(HarrisPriester, BoundedByTableAndPeaksUnderBulge) {
  // [MontenbruckGill2000] Table 3.8 at 400 km: ρ_min = 2.249e-12, ρ_max = 7.492e-12 kg/m³. Under the bulge
  // apex (Sun RA + 30°) cos^n(ψ/2) = 1 → ρ_max; at the antipode → ρ_min (exact by construction → 1e-12
  // relative).
  const Vec3 sun(1.5e11, 0.0, 0.0);  // RA = 0, Dec = 0
  const double lag = 30.0 * std::numbers::pi / 180.0;
  const Vec3 apex(std::cos(lag), std::sin(lag), 0.0);
  EXPECT_NEAR(harris_priester_density_kgpm3(400e3, 7e6 * apex, sun, 2.0) / 7.492e-12, 1.0, 1e-12);
  EXPECT_NEAR(harris_priester_density_kgpm3(400e3, -7e6 * apex, sun, 6.0) / 2.249e-12, 1.0, 1e-12);
  // Between table heights the value lies between the neighbours', for any direction and n.
  const Vec3 dir = Vec3(0.3, -0.5, 0.8).normalized() * 7e6;
  for (double n : {2.0, 6.0}) {
    const double rho = harris_priester_density_kgpm3(410e3, dir, sun, n);
    EXPECT_GT(rho, 1.558e-12);
    EXPECT_LT(rho, 7.492e-12);
  }
  // A higher exponent narrows the bulge: off-apex density is lower with n = 6 than n = 2.
  EXPECT_LT(harris_priester_density_kgpm3(400e3, dir, sun, 6.0),
            harris_priester_density_kgpm3(400e3, dir, sun, 2.0));
  EXPECT_EQ(harris_priester_density_kgpm3(1100e3, dir, sun, 2.0), 0.0);
}

TEST(Drag, Ac36OpposesRelativeVelocityWithHalfBstarRhoV2) {
  // AC-36: |a| = ½ B* ρ v_rel², along −v_rel, with v_rel = v − ω_e ẑ × r (co-rotating atmosphere).
  const Vec3 r(6.8e6, 0.5e6, 1.0e6);
  const Vec3 v(-500.0, 6500.0, 3500.0);
  const double rho = 2.418e-11, bstar = 0.029177, w = 7.2921150e-5;  // TECSAS C_D A/m (seed-000 §2.11)
  const Vec3 vrel = atmosphere_relative_velocity(r, v, w);
  EXPECT_LT((vrel - (v - Vec3(0, 0, w).cross(r))).norm(), 1e-12);
  const Vec3 a = drag_accel(r, v, rho, bstar, w);
  EXPECT_NEAR(a.norm(), 0.5 * bstar * rho * vrel.squaredNorm(), 1e-15 * a.norm() + 1e-25);
  EXPECT_NEAR(a.normalized().dot(vrel.normalized()), -1.0, 1e-15);
}

TEST(Drag, ReidTable212TecsasAt300km) {
  // Digest seed-000 §2.12 table (the digest's evaluation of the thesis's (2.8) and Table 3-1, printed to 5
  // digits), TECSAS at 300 km, i = 78°: a_drag = ½ρ(C_D A/m)(r n σ̂)² = 2.0493e-5 m/s² with n = 1.15687366e-3
  // rad/s, c = 0.999677644, ω̂e = ωe/n = 0.063033 and σ̂ = c − ω̂e cos i = 0.986572 (the in-track component of
  // the atmosphere-relative speed over r n). drag_accel is called at the ascending node (there the height above
  // the ellipsoid is the spherical 300 km) with the inertial speed r n c along the track: the table keeps only
  // σ̂ of v_rel/(r n), dropping the cross-track wind ς̂ = ω̂e sin i (thesis (2.70)), so |a| = table·(σ̂² +
  // ς̂²)/σ̂² and its in-track component = table·√(σ̂² + ς̂²)/σ̂. 5 digits → 1e-4 relative.
  const double r = kReidRe + 300e3, n = 1.15687366e-3, c = 0.999677644, i = 78.0 * std::numbers::pi / 180.0;
  const double sigma = 0.986572, varsigma = 0.063033 * std::sin(i), table = 2.0493e-5;
  const Vec3 pos(r, 0.0, 0.0);
  const Vec3 along(0.0, std::cos(i), std::sin(i));  // flight direction at the ascending node (Ω = 0)
  const double rho = exponential_density_kgpm3(geodetic_height(pos, kReidRe).height_m);
  const Vec3 a = drag_accel(pos, r * n * c * along, rho, 2.3 * 2.22 / 175.0, 7.2921150e-5);
  const double k = sigma * sigma + varsigma * varsigma;
  EXPECT_NEAR(a.norm() / (table * k / (sigma * sigma)), 1.0, 1e-4);
  EXPECT_NEAR(-a.dot(along) / (table * std::sqrt(k) / sigma), 1.0, 1e-4);
}

TEST(ForceModel, ComposesTerms) {
  ForceModelConfig cfg;
  cfg.zonal_max_degree = 6;
  cfg.drag = DragModel::exponential;
  cfg.cd_area_over_mass_m2pkg = 0.03;
  cfg.reference_mass_kg = 100.0;
  const ForceModel model(cfg, time::Epoch{});
  const Vec3 r(6.778e6, 0.0, 0.0), v(0.0, 5000.0, 5800.0);
  const Vec3 total = model.acceleration(0.0, r, v, 100.0);
  const Vec3 parts = two_body_accel(r, kEgm96.mu_m3ps2) + zonal_accel(r, kEgm96, 6) +
                     model.drag_acceleration(0.0, r, v, 100.0);
  EXPECT_LT((total - parts).norm(), 1e-15 * total.norm());
  // Drag scales with reference/current mass (truth mass, DESIGN §5): half the mass → twice the drag.
  EXPECT_NEAR(
      model.drag_acceleration(0.0, r, v, 50.0).norm() / model.drag_acceleration(0.0, r, v, 100.0).norm(), 2.0,
      1e-12);
}

TEST(Thrust, LvlhArcAndRocketEquation) {
  StateEci self;
  self.pos_eci_m = Vec3(7e6, 0, 0);
  self.vel_eci_mps = Vec3(0, 7.5e3, 0);
  ThrustArc arc{0.0, 10.0, Vec3(0.0, 1.0, 0.0), ThrustSpec::force_n, ThrustFrame::lvlh, 220.0};
  const Vec3 a = thrust_accel_eci(arc, self, 100.0);
  EXPECT_LT((a - Vec3(0, 0.01, 0)).norm(), 1e-15);  // along-track = +y ECI here
  EXPECT_NEAR(thrust_mass_rate_kgps(arc), -1.0 / (220.0 * kStandardGravity_mps2), 1e-18);
  EXPECT_TRUE(arc.active_at(0.0));
  EXPECT_FALSE(arc.active_at(10.0));
  // m⁺ = m exp(−Δv/(Isp g0)); 10 m/s at 220 s from 100 kg → 99.5375 kg (closed form).
  EXPECT_NEAR(mass_after_impulse_kg(100.0, 10.0, 220.0), 100.0 * std::exp(-10.0 / (220.0 * 9.80665)), 1e-12);
  EXPECT_LT((impulse_dv_eci(self, Vec3(1, 0, 0), ThrustFrame::lvlh) - Vec3(1, 0, 0)).norm(), 1e-15);
}

}  // namespace
}  // namespace ffsim::astro::force
