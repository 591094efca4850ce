#include "astro/force/force_model.hpp"

#include <algorithm>

#include "astro/force/drag.hpp"
#include "astro/force/ephemeris.hpp"
#include "astro/force/gravity.hpp"
#include "astro/force/srp.hpp"
#include "astro/force/third_body.hpp"
#include "astro/time/sun.hpp"

namespace ffsim::astro::force {

ForceModel::ForceModel(const ForceModelConfig& cfg, const time::Epoch& epoch) : cfg_(cfg), epoch_(epoch) {}

double ForceModel::density_kgpm3(double t_s, const Vec3& pos_eci_m) const {
  if (cfg_.drag == DragModel::none) return 0.0;
  const double h_m =
      cfg_.spherical_height
          ? pos_eci_m.norm() - cfg_.earth.radius_m
          : geodetic_height(pos_eci_m, cfg_.earth.radius_m, cfg_.ellipsoid_eccentricity).height_m;
  if (cfg_.drag == DragModel::exponential) return exponential_density_kgpm3(h_m);
  const Vec3 sun = time::sun_position_eci_m(epoch_.plus_seconds(t_s));
  return harris_priester_density_kgpm3(h_m, pos_eci_m, sun, cfg_.harris_priester_n);
}

Vec3 ForceModel::drag_acceleration(double t_s, const Vec3& pos_eci_m, const Vec3& vel_eci_mps,
                                   double mass_kg) const {
  if (cfg_.drag == DragModel::none || cfg_.cd_area_over_mass_m2pkg <= 0.0) return Vec3::Zero();
  double bstar = cfg_.cd_area_over_mass_m2pkg;
  if (cfg_.reference_mass_kg > 0.0 && mass_kg > 0.0) bstar *= cfg_.reference_mass_kg / mass_kg;
  return drag_accel(pos_eci_m, vel_eci_mps, density_kgpm3(t_s, pos_eci_m), bstar, cfg_.earth.omega_radps);
}

Vec3 ForceModel::perturbing_acceleration(double t_s, const Vec3& pos_eci_m, const Vec3& vel_eci_mps,
                                         double mass_kg) const {
  Vec3 a = zonal_accel(pos_eci_m, cfg_.earth, cfg_.zonal_max_degree);
  if (cfg_.drag != DragModel::none) a += drag_acceleration(t_s, pos_eci_m, vel_eci_mps, mass_kg);
  if (cfg_.srp) a += srp_acceleration(t_s, pos_eci_m, mass_kg);
  if (cfg_.sun_gravity || cfg_.moon_gravity) a += third_body_acceleration(t_s, pos_eci_m);
  return a;
}

double ForceModel::shadow_nu(double t_s, const Vec3& pos_eci_m) const {
  if (!cfg_.srp) return 1.0;
  return shadow_function(cfg_.shadow, pos_eci_m, sun_position_j2000_m(epoch_.plus_seconds(t_s)),
                         cfg_.earth.radius_m);
}

Vec3 ForceModel::srp_acceleration(double t_s, const Vec3& pos_eci_m, double mass_kg) const {
  if (!cfg_.srp || cfg_.cr_area_over_mass_m2pkg <= 0.0) return Vec3::Zero();
  double cram = cfg_.cr_area_over_mass_m2pkg;
  if (cfg_.reference_mass_kg > 0.0 && mass_kg > 0.0) cram *= cfg_.reference_mass_kg / mass_kg;
  const Vec3 sun = sun_position_j2000_m(epoch_.plus_seconds(t_s));
  return srp_accel(pos_eci_m, sun, cram, shadow_function(cfg_.shadow, pos_eci_m, sun, cfg_.earth.radius_m));
}

Vec3 ForceModel::third_body_acceleration(double t_s, const Vec3& pos_eci_m) const {
  Vec3 a = Vec3::Zero();
  if (!cfg_.sun_gravity && !cfg_.moon_gravity) return a;
  const time::Epoch at = epoch_.plus_seconds(t_s);
  if (cfg_.sun_gravity) a += third_body_accel(pos_eci_m, sun_position_j2000_m(at), kGmSun_m3ps2);
  if (cfg_.moon_gravity) a += third_body_accel(pos_eci_m, moon_position_j2000_m(at), kGmMoon_m3ps2);
  return a;
}

ForceTerms ForceModel::terms(double t_s, const Vec3& pos_eci_m, const Vec3& vel_eci_mps,
                             double mass_kg) const {
  ForceTerms f;
  if (cfg_.central_gravity) f.two_body = two_body_accel(pos_eci_m, cfg_.earth.mu_m3ps2);
  f.j2 = zonal_accel(pos_eci_m, cfg_.earth, std::min(cfg_.zonal_max_degree, 2));
  if (cfg_.zonal_max_degree > 2)
    f.higher_zonals = zonal_accel(pos_eci_m, cfg_.earth, cfg_.zonal_max_degree) - f.j2;
  if (cfg_.drag != DragModel::none) f.drag = drag_acceleration(t_s, pos_eci_m, vel_eci_mps, mass_kg);
  f.srp = srp_acceleration(t_s, pos_eci_m, mass_kg);
  f.shadow_nu = shadow_nu(t_s, pos_eci_m);
  const time::Epoch at = epoch_.plus_seconds(t_s);
  if (cfg_.sun_gravity) f.sun = third_body_accel(pos_eci_m, sun_position_j2000_m(at), kGmSun_m3ps2);
  if (cfg_.moon_gravity) f.moon = third_body_accel(pos_eci_m, moon_position_j2000_m(at), kGmMoon_m3ps2);
  return f;
}

Vec3 ForceModel::acceleration(double t_s, const Vec3& pos_eci_m, const Vec3& vel_eci_mps,
                              double mass_kg) const {
  Vec3 a = perturbing_acceleration(t_s, pos_eci_m, vel_eci_mps, mass_kg);
  if (cfg_.central_gravity) a += two_body_accel(pos_eci_m, cfg_.earth.mu_m3ps2);
  return a;
}

}  // namespace ffsim::astro::force
