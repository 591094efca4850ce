#include "astro/force/srp.hpp"

#include <cmath>

#include "astro/time/sun.hpp"

namespace ffsim::astro::force {

Vec3 srp_accel(const Vec3& pos_eci_m, const Vec3& sun_eci_m, double cr_area_over_mass_m2pkg, double shadow_nu,
               double pressure_npm2) {
  if (shadow_nu <= 0.0 || cr_area_over_mass_m2pkg <= 0.0) return Vec3::Zero();
  const Vec3 s = sun_eci_m - pos_eci_m;
  const double d2 = s.squaredNorm();
  const double scale = time::kAstronomicalUnit_m * time::kAstronomicalUnit_m / d2;
  return (-shadow_nu * pressure_npm2 * cr_area_over_mass_m2pkg * scale / std::sqrt(d2)) * s;
}

}  // namespace ffsim::astro::force
