#pragma once
// ECI ↔ ECEF by a rotation about the pole through the Earth angle θ(t) = GMST(epoch) + ω_e t.
// Source: DESIGN §3 (ECI = EME2000 without precession/nutation over a run; ω_e = 7.2921150e-5 rad/s), GMST
//   from astro/time/epoch.hpp (IAU-82). r_ecef = R3(θ) r_eci, v_ecef = R3(θ) v_eci − ω_e ẑ × r_ecef
//   ([Vallado2013] Sec. 3.7, with polar motion, precession and nutation omitted).
// Frame/units: ECI and ECEF Cartesian, m, m/s; angles rad; t in s past the scenario epoch.
// Validity: an Earth-fixed frame good to ~1e-4 rad over a run (no polar motion, no nutation in the Earth
// angle).
#include "astro/time/epoch.hpp"
#include "astro/types.hpp"

namespace ffsim::astro::frames {

class EarthRotation {
 public:
  // gmst0 taken at the scenario epoch (UT1 ≈ UTC); omega from the constant set in force.
  EarthRotation(const time::Epoch& epoch, double omega_radps);
  EarthRotation(double gmst0_rad, double omega_radps) : gmst0_rad_(gmst0_rad), omega_radps_(omega_radps) {}

  double earth_angle_rad(double t_s) const { return gmst0_rad_ + omega_radps_ * t_s; }
  double omega_radps() const { return omega_radps_; }
  Mat3 eci_to_ecef_dcm(double t_s) const;  // R3(θ)

  Vec3 eci_to_ecef_pos(double t_s, const Vec3& pos_eci_m) const;
  Vec3 ecef_to_eci_pos(double t_s, const Vec3& pos_ecef_m) const;
  StateEci ecef_to_eci(double t_s, const Vec3& pos_ecef_m, const Vec3& vel_ecef_mps) const;
  // ECEF state as a pair (position, velocity relative to the rotating Earth).
  void eci_to_ecef(double t_s, const StateEci& s, Vec3& pos_ecef_m, Vec3& vel_ecef_mps) const;

 private:
  double gmst0_rad_;
  double omega_radps_;
};

}  // namespace ffsim::astro::frames
