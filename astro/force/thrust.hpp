#pragma once
// Impulsive and finite thrust.
// Source: impulse = instantaneous Δv (the book's impulsive use of the GVE, [Alfriend2010] Sec. 2.5.4); mass
//   by the rocket equation m⁺ = m⁻ exp(−|Δv|/(I_sp g0)); finite thrust: constant force or acceleration held
//   over [t_start, t_end), mass flow ṁ = −|F|/(I_sp g0) (DESIGN §5).
// Frame/units: ECI, or the spacecraft's OWN LVLH (astro/frames/lvlh.hpp built on its current state: x radial,
//   y along-track, z orbit normal), re-resolved continuously during a finite burn; N, kg, m/s, m/s², s.
// Validity: no pointing or magnitude errors here (those are applied by the caller, which knows the seeds).
#include "astro/types.hpp"

namespace ffsim::astro::force {

inline constexpr double kStandardGravity_mps2 = 9.80665;

enum class ThrustFrame { eci, lvlh };
enum class ThrustSpec { acceleration_mps2, force_n };

struct ThrustArc {
  double t_start_s = 0.0;
  double t_end_s = 0.0;       // thrust is on for t in [t_start_s, t_end_s)
  Vec3 value = Vec3::Zero();  // acceleration in m/s² or force in N, per `spec`
  ThrustSpec spec = ThrustSpec::acceleration_mps2;
  ThrustFrame frame = ThrustFrame::lvlh;
  double isp_s = 0.0;  // > 0: mass flows (force spec only; an acceleration spec keeps the mass)
  bool active_at(double t_s) const { return t_s >= t_start_s && t_s < t_end_s; }
};

// Thrust acceleration in ECI for a spacecraft in state `self` with mass `mass_kg` (force spec needs mass >
// 0).
Vec3 thrust_accel_eci(const ThrustArc& arc, const StateEci& self, double mass_kg);

// Mass flow (kg/s, ≤ 0) of a finite arc while active.
double thrust_mass_rate_kgps(const ThrustArc& arc);

// Δv of an impulse resolved in ECI (an LVLH Δv is taken in `self`'s LVLH at the impulse instant).
Vec3 impulse_dv_eci(const StateEci& self, const Vec3& dv, ThrustFrame frame);

// Mass after an impulse of magnitude |dv| (rocket equation); isp_s ≤ 0 keeps the mass.
double mass_after_impulse_kg(double mass_kg, double dv_mps, double isp_s);

}  // namespace ffsim::astro::force
