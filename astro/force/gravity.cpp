#include "astro/force/gravity.hpp"

#include <cmath>

#include "base/assert.hpp"

namespace ffsim::astro::force {
namespace {

// Legendre polynomials P_n(u) and derivatives P_n'(u), n = 2..6, written out ([Alfriend2010] (2.101),
// Rodrigues).
struct Legendre {
  double p[7];
  double dp[7];
};

Legendre legendre(double u) {
  const double u2 = u * u;
  const double u3 = u2 * u;
  const double u4 = u2 * u2;
  const double u5 = u4 * u;
  const double u6 = u3 * u3;
  Legendre l{};
  l.p[2] = 0.5 * (3.0 * u2 - 1.0);
  l.p[3] = 0.5 * (5.0 * u3 - 3.0 * u);
  l.p[4] = 0.125 * (35.0 * u4 - 30.0 * u2 + 3.0);
  l.p[5] = 0.125 * (63.0 * u5 - 70.0 * u3 + 15.0 * u);
  l.p[6] = 0.0625 * (231.0 * u6 - 315.0 * u4 + 105.0 * u2 - 5.0);
  l.dp[2] = 3.0 * u;
  l.dp[3] = 0.5 * (15.0 * u2 - 3.0);
  l.dp[4] = 0.125 * (140.0 * u3 - 60.0 * u);
  l.dp[5] = 0.125 * (315.0 * u4 - 210.0 * u2 + 15.0);
  l.dp[6] = 0.0625 * (1386.0 * u5 - 1260.0 * u3 + 210.0 * u);
  return l;
}

}  // namespace

Vec3 two_body_accel(const Vec3& pos_eci_m, double mu_m3ps2) {
  const double r2 = pos_eci_m.squaredNorm();
  return -mu_m3ps2 / (r2 * std::sqrt(r2)) * pos_eci_m;
}

Vec3 zonal_accel(const Vec3& pos_eci_m, const EarthConstants& earth, int max_degree) {
  FFSIM_ASSERT(max_degree <= 6, "zonal degree {} > 6 not implemented", max_degree);
  if (max_degree < 2) return Vec3::Zero();
  const double r = pos_eci_m.norm();
  const Vec3 rhat = pos_eci_m / r;
  const double u = rhat.z();
  const Legendre l = legendre(u);
  const double q = earth.radius_m / r;
  double qn = q;  // (R_e/r)^n, built up
  double radial = 0.0;
  double polar = 0.0;
  for (int n = 2; n <= max_degree; ++n) {
    qn *= q;
    const double k = earth.j[n] * qn;
    radial += k * ((n + 1) * l.p[n] + u * l.dp[n]);
    polar += k * l.dp[n];
  }
  const double g = earth.mu_m3ps2 / (r * r);  // μ/r²: a_n = (μ/r²) J_n (R/r)^n [...]
  Vec3 a = (g * radial) * rhat;
  a.z() -= g * polar;
  return a;
}

double zonal_potential(const Vec3& pos_eci_m, const EarthConstants& earth, int max_degree) {
  if (max_degree < 2) return 0.0;
  const double r = pos_eci_m.norm();
  const Legendre l = legendre(pos_eci_m.z() / r);
  const double q = earth.radius_m / r;
  double qn = q;
  double sum = 0.0;
  for (int n = 2; n <= max_degree; ++n) {
    qn *= q;
    sum += earth.j[n] * qn * l.p[n];
  }
  return -earth.mu_m3ps2 / r * sum;
}

}  // namespace ffsim::astro::force
