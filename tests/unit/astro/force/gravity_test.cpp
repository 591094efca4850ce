// Tests of astro/force/gravity.hpp: AC-06 of digest seed-001 (J2 acceleration = −∇V by finite differences),
// the book's (4.93) form, J3…J6 against their potential, and J2…J6 against the published EGM96 coefficients.
#include "astro/force/gravity.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ffsim::astro::force {
namespace {

Vec3 numerical_gradient(const Vec3& r, int degree) {
  // 4th-order central differences, step 1 m: truncation ~ h⁴ ∂⁵U ~ 1e-18 m/s², rounding ~ 1e-16·U/h ~ 1e-12
  // m/s².
  const double h = 1.0;
  Vec3 g;
  for (int k = 0; k < 3; ++k) {
    Vec3 e = Vec3::Zero();
    e[k] = h;
    g[k] = (-zonal_potential(r + 2 * e, kEgm96, degree) + 8 * zonal_potential(r + e, kEgm96, degree) -
            8 * zonal_potential(r - e, kEgm96, degree) + zonal_potential(r - 2 * e, kEgm96, degree)) /
           (12 * h);
  }
  return g;
}

TEST(Gravity, Ac06ZonalAccelIsGradientOfPotential) {
  // AC-06: the closed form equals ∇ of the potential (2.98) for J2 alone and for J2..J6, at several
  // latitudes. |a_J2| ~ 1e-2 m/s², rounding of the difference quotient ~1e-11 → tolerance 1e-9 relative to
  // |a_J2|.
  for (const Vec3& r :
       {Vec3(7.0e6, 0, 0), Vec3(4.0e6, 3.0e6, 4.5e6), Vec3(-1.0e6, 2.0e6, -6.6e6), Vec3(0.0, 1.0, 7.1e6)}) {
    for (int degree = 2; degree <= 6; ++degree) {
      const Vec3 a = zonal_accel(r, kEgm96, degree);
      const Vec3 g = numerical_gradient(r, degree);
      EXPECT_LT((a - g).norm(), 1e-9 * zonal_accel(r, kEgm96, 2).norm())
          << "degree " << degree << " r " << r.transpose();
    }
  }
}

TEST(Gravity, J2MatchesBookEquation4_93) {
  // [Alfriend2010] (4.93) written out; same expression → agreement to rounding (1e-15 relative).
  const Vec3 r(4.0e6, -3.5e6, 4.2e6);
  const double mu = kEgm96.mu_m3ps2, re = kEgm96.radius_m, j2 = kEgm96.j2();
  const double rn = r.norm(), z2 = r.z() * r.z() / (rn * rn), k = 1.5 * j2 * (re / rn) * (re / rn);
  const Vec3 book(-mu * r.x() / std::pow(rn, 3) * (1 - k * (5 * z2 - 1)),
                  -mu * r.y() / std::pow(rn, 3) * (1 - k * (5 * z2 - 1)),
                  -mu * r.z() / std::pow(rn, 3) * (1 - k * (5 * z2 - 3)));
  const Vec3 ours = two_body_accel(r, mu) + zonal_accel(r, kEgm96, 2);
  EXPECT_LT((ours - book).norm(), 1e-15 * book.norm());
}

TEST(Gravity, DegreeBelowTwoIsZero) {
  EXPECT_EQ(zonal_accel(Vec3(7e6, 1e5, 2e5), kEgm96, 0), Vec3::Zero());
  EXPECT_EQ(zonal_potential(Vec3(7e6, 1e5, 2e5), kEgm96, 1), 0.0);
}

TEST(Gravity, HigherZonalsAreSmall) {
  // Sanity of magnitudes at 7000 km: |a_J3..J6| / |a_J2| ~ J3/J2 ~ 2e-3 (order of magnitude, ≤ 1e-2).
  const Vec3 r(4.0e6, 3.0e6, 4.9e6);
  const double ratio =
      (zonal_accel(r, kEgm96, 6) - zonal_accel(r, kEgm96, 2)).norm() / zonal_accel(r, kEgm96, 2).norm();
  EXPECT_GT(ratio, 1e-4);
  EXPECT_LT(ratio, 1e-2);
}

// EGM96 fully normalised zonal coefficients C̄n0 as published by NGA/NASA (Lemoine et al. 1998, NASA/TP-1998-
// 206861; the coefficient file egm96_to360.ascii, rows "n 0"), printed to 12 significant digits. (EGM2008's
// C̄30…C̄60 — 9.57161207093e-7, 5.39965866638e-7, 6.86702913736e-8, −1.49953927978e-7 — differ from these by
// 3e-5…2e-3 relative, so this check tells the two models apart.)
constexpr double kEgm96Cbar[7] = {
    0, 0, -4.84165371736e-4, 9.57254173792e-7, 5.39873863789e-7, 6.85323475630e-8, -1.49957994714e-7};

double legendre(int n, double u) {  // P_n(u), n = 2..6, written out (not the library's recursion)
  const double u2 = u * u;
  switch (n) {
    case 2:
      return (3 * u2 - 1) / 2;
    case 3:
      return (5 * u2 - 3) * u / 2;
    case 4:
      return ((35 * u2 - 30) * u2 + 3) / 8;
    case 5:
      return ((63 * u2 - 70) * u2 + 15) * u / 8;
    case 6:
      return (((231 * u2 - 315) * u2 + 105) * u2 - 5) / 16;
    default:
      return 0;
  }
}

TEST(Gravity, ZonalsAreThePublishedEgm96Values) {
  // J_n = −√(2n+1)·C̄n0 (unnormalised from fully normalised, order 0). 12 printed digits → 5e-12 relative,
  // taken as 1e-11.
  for (int n = 2; n <= 6; ++n) {
    const double jn = -std::sqrt(2.0 * n + 1.0) * kEgm96Cbar[n];
    EXPECT_NEAR(kEgm96.j[static_cast<std::size_t>(n)] / jn, 1.0, 1e-11) << "J" << n;
  }
  // And the force model uses them: each degree's potential term equals −(μ/r) J_n (R_e/r)^n P_n(z/r) with J_n
  // from the published C̄n0, to rounding (1e-12 relative to the term, plus the 1e-11 of the constants).
  const Vec3 r(4.0e6, -3.0e6, 4.9e6);
  const double rn = r.norm(), u = r.z() / rn, mu = kEgm96.mu_m3ps2, re = kEgm96.radius_m;
  for (int n = 2; n <= 6; ++n) {
    const double term = zonal_potential(r, kEgm96, n) - zonal_potential(r, kEgm96, n - 1);
    const double jn = -std::sqrt(2.0 * n + 1.0) * kEgm96Cbar[n];
    const double expected = -(mu / rn) * jn * std::pow(re / rn, n) * legendre(n, u);
    EXPECT_NEAR(term / expected, 1.0, 2e-11) << "degree " << n;
  }
}

TEST(Gravity, J3AccelerationMatchesClosedForm) {
  // The J3 acceleration written out (∇ of −(μ/r) J3 (R_e/r)³ P3, e.g. [Vallado2013] Sec. 8.6.1):
  // a_x,y = −(5 J3 μ R_e³ x,y / 2r⁷)(3z − 7z³/r²), a_z = −(5 J3 μ R_e³ / 2r⁷)(6z² − 7z⁴/r² − 3r²/5), with the
  // published J3; the library's degree-3 minus degree-2 acceleration agrees to rounding (1e-11 relative).
  const double j3 = -std::sqrt(7.0) * kEgm96Cbar[3], mu = kEgm96.mu_m3ps2, re = kEgm96.radius_m;
  for (const Vec3& r : {Vec3(4.0e6, -3.0e6, 4.9e6), Vec3(6.9e6, 1.0e6, -0.5e6), Vec3(1.0e6, 0.5e6, 6.9e6)}) {
    const double rn = r.norm(), z = r.z(), k = -5 * j3 * mu * std::pow(re, 3) / (2 * std::pow(rn, 7));
    const Vec3 expected(k * r.x() * (3 * z - 7 * z * z * z / (rn * rn)),
                        k * r.y() * (3 * z - 7 * z * z * z / (rn * rn)),
                        k * (6 * z * z - 7 * std::pow(z, 4) / (rn * rn) - 0.6 * rn * rn));
    const Vec3 ours = zonal_accel(r, kEgm96, 3) - zonal_accel(r, kEgm96, 2);
    EXPECT_LT((ours - expected).norm(), 1e-11 * expected.norm()) << r.transpose();
  }
}

}  // namespace
}  // namespace ffsim::astro::force
