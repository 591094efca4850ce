#include "astro/frames/lvlh.hpp"

#include <Eigen/Geometry>

#include "base/assert.hpp"

namespace ffsim::astro::frames {

Mat3 eci_to_lvlh_dcm(const StateEci& chief) {
  const Vec3& r = chief.pos_eci_m;
  const Vec3 h = r.cross(chief.vel_eci_mps);
  const double rn = r.norm();
  const double hn = h.norm();
  FFSIM_ASSERT(rn > 0.0 && hn > 0.0, "LVLH undefined for |r| = {} m, |h| = {} m^2/s", rn, hn);
  const Vec3 x = r / rn;
  const Vec3 z = h / hn;
  const Vec3 y = z.cross(x);
  Mat3 c;
  c.row(0) = x.transpose();
  c.row(1) = y.transpose();
  c.row(2) = z.transpose();
  return c;
}

Vec3 lvlh_angular_velocity(const StateEci& chief, const Vec3* chief_accel_eci) {
  const Vec3& r = chief.pos_eci_m;
  const Vec3 h = r.cross(chief.vel_eci_mps);
  const double rn = r.norm();
  const double hn = h.norm();
  FFSIM_ASSERT(rn > 0.0 && hn > 0.0, "LVLH undefined for |r| = {} m, |h| = {} m^2/s", rn, hn);
  double wx = 0.0;
  if (chief_accel_eci != nullptr) {
    // ω_x = −(ḣ·ŷ)/h with ḣ = r × a, which reduces to r a_z / h ((4.98), ż and ẏ rows).
    wx = rn * chief_accel_eci->dot(h / hn) / hn;
  }
  return Vec3(wx, 0.0, hn / (rn * rn));
}

Vec6 eci_to_lvlh(const StateEci& chief, const StateEci& deputy, const Vec3* chief_accel_eci) {
  const Mat3 c = eci_to_lvlh_dcm(chief);
  const Vec3 w = lvlh_angular_velocity(chief, chief_accel_eci);
  const Vec3 rho = c * (deputy.pos_eci_m - chief.pos_eci_m);
  const Vec3 rho_dot = c * (deputy.vel_eci_mps - chief.vel_eci_mps) - w.cross(rho);
  Vec6 out;
  out << rho, rho_dot;
  return out;
}

StateEci lvlh_to_eci(const StateEci& chief, const Vec6& rel_lvlh, const Vec3* chief_accel_eci) {
  const Mat3 ct = eci_to_lvlh_dcm(chief).transpose();
  const Vec3 w = lvlh_angular_velocity(chief, chief_accel_eci);
  const Vec3 rho = rel_lvlh.head<3>();
  const Vec3 rho_dot = rel_lvlh.tail<3>();
  StateEci dep;
  dep.pos_eci_m = chief.pos_eci_m + ct * rho;
  dep.vel_eci_mps = chief.vel_eci_mps + ct * (rho_dot + w.cross(rho));
  return dep;
}

Vec3 lvlh_vector_to_eci(const StateEci& self, const Vec3& vec_lvlh) {
  return eci_to_lvlh_dcm(self).transpose() * vec_lvlh;
}

Vec3 eci_vector_to_lvlh(const StateEci& self, const Vec3& vec_eci) { return eci_to_lvlh_dcm(self) * vec_eci; }

}  // namespace ffsim::astro::frames
