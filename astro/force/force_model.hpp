#pragma once
// The truth force model of one spacecraft, composed from a config: two-body + zonal J2…J6 + drag (exponential
// table or Harris–Priester with the Sun) + optionally cannonball solar radiation pressure with the Earth's
// shadow and the Sun's and Moon's point masses (srp.hpp, shadow.hpp, third_body.hpp, ephemeris.hpp; all off by
// default), in ECI. Thrust is not here: the propagator holds thrust arcs,
// because they start and stop (see astro/propagation/propagator.hpp). Sources: gravity.hpp, atmosphere.hpp,
// drag.hpp (each cites its equations); DESIGN §5 "Truth". Frame/units: ECI (EME2000 without precession over a
// run), m, m/s, m/s², kg; t in s past the epoch. Validity: LEO/MEO Earth orbits above ~100 km; the density
// models are static.
#include "astro/constants.hpp"
#include "astro/force/atmosphere.hpp"
#include "astro/force/shadow.hpp"
#include "astro/time/epoch.hpp"
#include "astro/types.hpp"

namespace ffsim::astro::force {

enum class DragModel { none, exponential, harris_priester };

struct ForceModelConfig {
  EarthConstants earth = kEgm96;  // μ, R_e, J_n, ω_e in force
  bool central_gravity = true;    // −μ r/r³
  int zonal_max_degree = 0;       // 0 or 1: none; 2..6: J2..J_max
  DragModel drag = DragModel::none;
  double cd_area_over_mass_m2pkg = 0.0;  // C_D A/m at reference_mass_kg
  double reference_mass_kg = 0.0;  // > 0: drag scales as reference/current mass (truth mass, DESIGN §5)
  double harris_priester_n = 2.0;  // 2 low-inclination … 6 polar
  double ellipsoid_eccentricity = kEarthEccentricityReid;  // for the height above the ellipsoid
  bool spherical_height = false;  // true: h = r − R_e (as [Reid2009]'s linear-model studies)
  // Solar radiation pressure (cannonball) and the third bodies, off by default; the Sun and the Moon of these
  // come from ephemeris.hpp (EME2000), the Harris–Priester bulge keeps astro/time/sun.hpp.
  bool srp = false;
  double cr_area_over_mass_m2pkg = 0.0;  // C_R A/m at reference_mass_kg (scales like drag)
  ShadowModel shadow = ShadowModel::conical;
  bool sun_gravity = false;
  bool moon_gravity = false;
};

// Every term of the acceleration apart (ECI, m/s²), for `ffsim astro forces`; a term that is off is zero.
struct ForceTerms {
  Vec3 two_body = Vec3::Zero();
  Vec3 j2 = Vec3::Zero();
  Vec3 higher_zonals = Vec3::Zero();  // J3 … J_max
  Vec3 drag = Vec3::Zero();
  Vec3 srp = Vec3::Zero();
  Vec3 sun = Vec3::Zero();
  Vec3 moon = Vec3::Zero();
  double shadow_nu = 1.0;
};

class ForceModel {
 public:
  ForceModel(const ForceModelConfig& cfg, const time::Epoch& epoch);

  // Total acceleration (ECI, m/s²). mass_kg is only used for the drag and SRP mass scaling (≤ 0: none).
  Vec3 acceleration(double t_s, const Vec3& pos_eci_m, const Vec3& vel_eci_mps, double mass_kg = 0.0) const;
  // Everything except the central term (what the LVLH ω_x needs, and what a "perturbation" plot shows).
  Vec3 perturbing_acceleration(double t_s, const Vec3& pos_eci_m, const Vec3& vel_eci_mps,
                               double mass_kg = 0.0) const;
  Vec3 drag_acceleration(double t_s, const Vec3& pos_eci_m, const Vec3& vel_eci_mps,
                         double mass_kg = 0.0) const;
  double density_kgpm3(double t_s, const Vec3& pos_eci_m) const;
  // ν of the configured shadow model at the ephemeris Sun (1 when SRP is off).
  double shadow_nu(double t_s, const Vec3& pos_eci_m) const;
  Vec3 srp_acceleration(double t_s, const Vec3& pos_eci_m, double mass_kg = 0.0) const;
  Vec3 third_body_acceleration(double t_s, const Vec3& pos_eci_m) const;  // Sun + Moon as configured
  ForceTerms terms(double t_s, const Vec3& pos_eci_m, const Vec3& vel_eci_mps, double mass_kg = 0.0) const;

  const ForceModelConfig& config() const { return cfg_; }
  const time::Epoch& epoch() const { return epoch_; }

 private:
  ForceModelConfig cfg_;
  time::Epoch epoch_;
};

}  // namespace ffsim::astro::force
