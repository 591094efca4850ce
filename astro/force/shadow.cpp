#include "astro/force/shadow.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ffsim::astro::force {

double shadow_function(ShadowModel model, const Vec3& r, const Vec3& sun, double earth_radius_m,
                       double sun_radius_m) {
  switch (model) {
    case ShadowModel::none:
      return 1.0;
    case ShadowModel::cylindrical: {
      const Vec3 u = sun.normalized();
      const double along = r.dot(u);
      return along < 0.0 && (r - along * u).norm() < earth_radius_m ? 0.0 : 1.0;
    }
    case ShadowModel::conical:
      break;
  }
  const Vec3 s = sun - r;
  const double rn = r.norm(), sn = s.norm();
  const double a = std::asin(std::min(1.0, sun_radius_m / sn));
  const double b = std::asin(std::min(1.0, earth_radius_m / rn));
  const double c = std::acos(std::clamp(-r.dot(s) / (rn * sn), -1.0, 1.0));
  if (a + b <= c) return 1.0;
  if (c < b - a) return 0.0;
  if (c < a - b) return 1.0 - (b * b) / (a * a);
  const double x = (c * c + a * a - b * b) / (2.0 * c);
  const double y = std::sqrt(std::max(0.0, a * a - x * x));
  const double area = a * a * std::acos(std::clamp(x / a, -1.0, 1.0)) +
                      b * b * std::acos(std::clamp((c - x) / b, -1.0, 1.0)) - c * y;
  return std::clamp(1.0 - area / (std::numbers::pi * a * a), 0.0, 1.0);
}

}  // namespace ffsim::astro::force
