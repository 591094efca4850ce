#include "astro/formation/lvlh_formations.hpp"

#include <fmt/core.h>

#include <cmath>

namespace ffsim::astro::formation {

Vec6 pco_lvlh(double rho, double alpha, double n) {
  const double s = std::sin(alpha), c = std::cos(alpha);
  Vec6 x;  // ρx = ρ/2, ρz = ρ, α_x = α_z = α (5.36)
  x << 0.5 * rho * s, rho * c, rho * s, 0.5 * rho * n * c, -rho * n * s, rho * n * c;
  return x;
}

Vec6 gco_lvlh(double r, double alpha, double n) {
  const double s = std::sin(alpha), c = std::cos(alpha), k = 0.5 * std::sqrt(3.0);
  Vec6 x;  // ρx = R/2, ρz = √3 R/2 (5.33)
  x << 0.5 * r * s, r * c, k * r * s, 0.5 * r * n * c, -r * n * s, k * r * n * c;
  return x;
}

Vec6 circular_xz_lvlh(double rho, double alpha, double n) {
  const double s = std::sin(alpha), c = std::cos(alpha);
  Vec6 x;  // ρx = ρz = ρ, α_z = α + π/2 (5.35); ρy = 0
  x << rho * s, 2.0 * rho * c, rho * c, rho * n * c, -2.0 * rho * n * s, -rho * n * s;
  return x;
}

namespace {
Vec3 inertial_velocity_lvlh(const Vec6& x, const relative::ChiefPolar& c) {
  return Vec3(x(3) - c.thetadot_radps * x(1) + c.rdot_mps, x(4) + c.thetadot_radps * (x(0) + c.r_m),
              x(5));  // (4.31)
}
double deputy_radius(const Vec6& x, const relative::ChiefPolar& c) {
  return std::sqrt((c.r_m + x(0)) * (c.r_m + x(0)) + x(1) * x(1) + x(2) * x(2));
}
}  // namespace

double energy_mismatch(const Vec6& x, const relative::ChiefPolar& c, double mu, double a0) {
  return 0.5 * inertial_velocity_lvlh(x, c).squaredNorm() - mu / deputy_radius(x, c) +
         mu / (2.0 * a0);  // (4.37)
}

Result<Vec6> energy_match(const Vec6& x0, int comp, const relative::ChiefPolar& c, double mu, double a0) {
  if (comp < 0 || comp > 5) {
    return make_error(ErrorCode::invalid_argument,
                      fmt::format("lvlh_formations.cpp: component {} not in 0..5", comp));
  }
  Vec6 x = x0;
  const double scale = std::abs(mu / (2.0 * a0));
  for (int it = 0; it < 50; ++it) {
    const double f = energy_mismatch(x, c, mu, a0);
    if (std::abs(f) < 1e-15 * scale) return x;
    const double h = 1e-7 * (comp < 3 ? c.r_m : c.r_m * c.thetadot_radps);
    Vec6 xp = x, xm = x;
    xp(comp) += h;
    xm(comp) -= h;
    const double df = (energy_mismatch(xp, c, mu, a0) - energy_mismatch(xm, c, mu, a0)) / (2.0 * h);
    if (df == 0.0) break;
    x(comp) -= f / df;
  }
  if (std::abs(energy_mismatch(x, c, mu, a0)) < 1e-12 * scale) return x;
  return make_error(
      ErrorCode::not_converged,
      fmt::format("lvlh_formations.cpp: energy matching in component {} did not converge", comp));
}

Result<Vec3> energy_matching_impulse(const Vec6& x, const relative::ChiefPolar& c, double mu, double a0) {
  const double r1 = deputy_radius(x, c);
  if (r1 > 2.0 * a0) {
    return make_error(
        ErrorCode::infeasible,
        fmt::format("lvlh_formations.cpp: deputy radius {} m exceeds 2 a0 = {} m (4.56)", r1, 2 * a0));
  }
  const Vec3 v = inertial_velocity_lvlh(x, c);
  const double vn = v.norm();
  const double ratio = -1.0 + std::sqrt(mu * (2.0 * a0 - r1) / (a0 * r1)) / vn;  // (4.55)
  return Vec3(ratio * v);
}

}  // namespace ffsim::astro::formation
