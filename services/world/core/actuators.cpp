#include "services/world/core/actuators.hpp"

#include <Eigen/Geometry>

#include "astro/frames/lvlh.hpp"

namespace ffsim::world {

astro::Vec3 executed_dv_eci(const astro::StateEci& self, const astro::Vec3& dv_lvlh_mps,
                            const ThrusterErrors& e, const ThrusterFault& fault, const CounterNoise& noise,
                            std::uint32_t sc_id, std::uint64_t step) {
  if (fault.stuck) return astro::Vec3::Zero();
  const double magnitude = dv_lvlh_mps.norm();
  if (magnitude == 0.0) return astro::Vec3::Zero();
  const astro::Vec3 dir = dv_lvlh_mps / magnitude;
  // Two unit vectors normal to the command: rotate it by small angles about them.
  const astro::Vec3 n1 = dir.unitOrthogonal();
  const astro::Vec3 n2 = dir.cross(n1);
  const double a1 = e.pointing_sigma_rad * noise.gaussian(sc_id, step, NoiseChannel::thrust_pointing, 0);
  const double a2 = e.pointing_sigma_rad * noise.gaussian(sc_id, step, NoiseChannel::thrust_pointing, 1);
  const Eigen::Matrix3d rot = (Eigen::AngleAxisd(a1, n1) * Eigen::AngleAxisd(a2, n2)).toRotationMatrix();
  const double scale =
      fault.scale * (1.0 + e.magnitude_sigma * noise.gaussian(sc_id, step, NoiseChannel::thrust_magnitude));
  const astro::Vec3 delivered_lvlh = scale * magnitude * (rot * dir);
  return astro::frames::lvlh_vector_to_eci(self, delivered_lvlh);
}

}  // namespace ffsim::world
