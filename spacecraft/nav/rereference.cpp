#include "spacecraft/nav/rereference.hpp"

#include "astro/frames/lvlh.hpp"
#include "base/assert.hpp"

namespace ffsim::fsw::nav {

using astro::Mat3;
using astro::Mat6;
using astro::Vec3;

namespace {
Mat3 skew(const Vec3& w) {
  Mat3 s;
  s << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return s;
}
}  // namespace

Mat6 rereference_transform(const astro::StateEci& old_chief, const astro::StateEci& new_chief,
                           const Vec3* old_accel, const Vec3* new_accel) {
  const Mat3 c_o = astro::frames::eci_to_lvlh_dcm(old_chief);
  const Mat3 c_n = astro::frames::eci_to_lvlh_dcm(new_chief);
  const Vec3 w_o = astro::frames::lvlh_angular_velocity(old_chief, old_accel);
  const Vec3 w_n = astro::frames::lvlh_angular_velocity(new_chief, new_accel);
  const Mat3 r = c_n * c_o.transpose();
  Mat6 t = Mat6::Zero();
  t.topLeftCorner<3, 3>() = r;
  t.bottomLeftCorner<3, 3>() = r * skew(w_o) - skew(w_n) * r;
  t.bottomRightCorner<3, 3>() = r;
  return t;
}

RelativeEstimate rereference(const RelativeEstimate& self_wrt_old, const RelativeEstimate& new_wrt_old,
                             const astro::StateEci& old_chief, const astro::StateEci& new_chief,
                             double inflation, const Vec3* old_accel, const Vec3* new_accel) {
  FFSIM_ASSERT(inflation >= 1.0, "rereference: inflation {} < 1", inflation);
  const Mat6 t = rereference_transform(old_chief, new_chief, old_accel, new_accel);
  RelativeEstimate out;
  out.x_lvlh = t * (self_wrt_old.x_lvlh - new_wrt_old.x_lvlh);
  const Mat6 p = inflation * (t * (self_wrt_old.p + new_wrt_old.p) * t.transpose());
  out.p = 0.5 * (p + p.transpose());
  return out;
}

Mat6 eci_difference_to_lvlh_jacobian(const astro::StateEci& chief, const Vec3* chief_accel) {
  const Mat3 c = astro::frames::eci_to_lvlh_dcm(chief);
  const Vec3 w = astro::frames::lvlh_angular_velocity(chief, chief_accel);
  Mat6 j = Mat6::Zero();
  j.topLeftCorner<3, 3>() = c;
  j.bottomLeftCorner<3, 3>() = -skew(w) * c;
  j.bottomRightCorner<3, 3>() = c;
  return j;
}

RelativeEstimate relative_from_absolute(const astro::StateEci& new_chief, const Mat6& p_new_chief,
                                        const astro::StateEci& self, const Mat6& p_self, double inflation,
                                        const Vec3* new_accel) {
  FFSIM_ASSERT(inflation >= 1.0, "relative_from_absolute: inflation {} < 1", inflation);
  RelativeEstimate out;
  out.x_lvlh = astro::frames::eci_to_lvlh(new_chief, self, new_accel);
  const Mat6 j = eci_difference_to_lvlh_jacobian(new_chief, new_accel);
  const Mat6 p = inflation * (j * (p_self + p_new_chief) * j.transpose());
  out.p = 0.5 * (p + p.transpose());
  return out;
}

}  // namespace ffsim::fsw::nav
