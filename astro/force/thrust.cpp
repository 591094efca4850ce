#include "astro/force/thrust.hpp"

#include <cmath>

#include "astro/frames/lvlh.hpp"
#include "base/assert.hpp"

namespace ffsim::astro::force {

Vec3 thrust_accel_eci(const ThrustArc& arc, const StateEci& self, double mass_kg) {
  Vec3 a = arc.value;
  if (arc.spec == ThrustSpec::force_n) {
    FFSIM_ASSERT(mass_kg > 0.0, "force-specified thrust needs a positive mass, got {} kg", mass_kg);
    a /= mass_kg;
  }
  return arc.frame == ThrustFrame::lvlh ? frames::lvlh_vector_to_eci(self, a) : a;
}

double thrust_mass_rate_kgps(const ThrustArc& arc) {
  if (arc.spec != ThrustSpec::force_n || arc.isp_s <= 0.0) return 0.0;
  return -arc.value.norm() / (arc.isp_s * kStandardGravity_mps2);
}

Vec3 impulse_dv_eci(const StateEci& self, const Vec3& dv, ThrustFrame frame) {
  return frame == ThrustFrame::lvlh ? frames::lvlh_vector_to_eci(self, dv) : dv;
}

double mass_after_impulse_kg(double mass_kg, double dv_mps, double isp_s) {
  if (isp_s <= 0.0) return mass_kg;
  return mass_kg * std::exp(-std::abs(dv_mps) / (isp_s * kStandardGravity_mps2));
}

}  // namespace ffsim::astro::force
