#include "astro/force/third_body.hpp"

#include <cmath>

namespace ffsim::astro::force {

Vec3 third_body_accel(const Vec3& pos_eci_m, const Vec3& body_eci_m, double gm_m3ps2) {
  const Vec3 d = body_eci_m - pos_eci_m;
  const double dn = d.norm(), sn = body_eci_m.norm();
  return gm_m3ps2 * (d / (dn * dn * dn) - body_eci_m / (sn * sn * sn));
}

Vec3 third_body_tidal_accel(const Vec3& pos_eci_m, const Vec3& body_eci_m, double gm_m3ps2) {
  const double sn = body_eci_m.norm();
  const Vec3 u = body_eci_m / sn;
  return gm_m3ps2 / (sn * sn * sn) * (3.0 * u.dot(pos_eci_m) * u - pos_eci_m);
}

}  // namespace ffsim::astro::force
