#pragma once
// RelativeModel: one small interface so prediction, formation design and model comparison can swap
// relative-motion models (CW, Yamanaka–Ankersen, Schweighart–Sedwick, SS with drag, Vadali J2, Gim–Alfriend,
// nonlinear).
//
// State: every model takes and returns x = [x y z ẋ ẏ ż] of the deputy relative to the chief, in the chief's
// LVLH frame (DESIGN §3: x radial, y along-track, z orbit normal), in m and m/s. What that state *means*
// differs:
//   NativeState::osculating_lvlh  — the instantaneous (osculating) Cartesian relative state: CW, YA,
//   nonlinear. NativeState::mean_lvlh        — the relative state built from *mean* elements of both
//   spacecraft (SS, SS-drag,
//                                   Vadali's circular model is fed osculating states but referenced to a mean
//                                   chief).
// mapping.hpp holds the helpers a comparison tool needs to bring both kinds to a common footing.
//
// Times are seconds past the scenario epoch; the chief reference carries its own epoch. Linear models return
// propagate(x0, t0, t1) = stm(t0, t1)·x0 (+ a forcing term where the model has one: SS cross-track, SS-drag).
#include <string_view>

#include "astro/constants.hpp"
#include "astro/elements/orbital_elements.hpp"
#include "astro/types.hpp"
#include "base/result.hpp"

namespace ffsim::astro::relative {

enum class NativeState {
  osculating_lvlh,  // osculating Cartesian LVLH relative state
  mean_lvlh,        // Cartesian LVLH relative state referenced to mean (orbit-averaged) elements
};

// The chief's reference orbit: classical elements at epoch_s (mean elements for the J2 models, osculating =
// Keplerian for CW/YA), plus the Earth constants in force. For circular models only a_m (the radius) matters.
struct ChiefReference {
  double a_m = 0.0;               // semimajor axis (reference radius for circular models)
  double e = 0.0;                 // eccentricity
  double i_rad = 0.0;             // inclination
  double raan_rad = 0.0;          // right ascension of the ascending node
  double argp_rad = 0.0;          // argument of perigee
  double mean_anomaly_rad = 0.0;  // mean anomaly at epoch_s
  double epoch_s = 0.0;           // seconds past the scenario epoch
  EarthConstants earth = kEgm96;

  static ChiefReference from_elements(const elements::ClassicalElements& el, double epoch_s,
                                      const EarthConstants& earth);
  double mean_motion_radps() const;          // Keplerian n = sqrt(mu/a^3)
  double arg_latitude_at_epoch_rad() const;  // θ = ω + f at epoch_s
};

class RelativeModel {
 public:
  virtual ~RelativeModel() = default;
  virtual std::string_view name() const = 0;
  virtual NativeState native_state() const = 0;
  // Relative LVLH state at t1_s from the state x0_lvlh at t0_s (t1 may precede t0 where the model allows it).
  virtual Result<Vec6> propagate(const Vec6& x0_lvlh, double t0_s, double t1_s) const = 0;
  // State-transition matrix Φ(t1, t0) = ∂x(t1)/∂x(t0) of the model (about the zero relative state).
  virtual Result<Mat6> stm(double t0_s, double t1_s) const = 0;
};

}  // namespace ffsim::astro::relative
