#pragma once
// Absolute navigation: a 6-state ECI position/velocity EKF on the own GNSS fix (issue 5 item 1, DESIGN §5).
// Source: dynamics r̈ = −μr/r³ (+ J2, [Alfriend2010] (4.93), astro::relative::j2_gravity_eci), integrated
//   with fixed-step RK4 together with the variational equations Φ̇ = A Φ, A = [[0, I], [∂a/∂r, 0]] (the EKF
//   of [Alfriend2010] Sec. 3.8 with Φ from the linearisation (3.50)–(3.51) along the estimate); ∂a/∂r by
//   central differences with h = 1 m (truncation (h/r)² ≈ 2e-14 relative, rounding ≈ 1e-9 relative: far below
//   Q). Measurement: GnssAbsolute (measurements/gnss.hpp). Process noise: white acceleration
//   (process_noise.hpp).
// Noise model: the fix error is white ⊕ a Gauss–Markov common error (2 m, τ = 1800 s); this simple filter
//   treats their sum as white (sigma_pos_m = √(0.5² + 2²) by default), so over many τ its P is optimistic for
//   the absolute position. The relative filter does not depend on that: the common error cancels there.
// Frame/units: ECI (EME2000), m, m/s, s past the scenario epoch. Validity: Earth orbits; forward or backward.
#include "astro/constants.hpp"
#include "astro/types.hpp"
#include "base/result.hpp"
#include "spacecraft/nav/filters/chi2_gate.hpp"
#include "spacecraft/nav/filters/ekf.hpp"
#include "spacecraft/nav/measurements/gnss.hpp"

namespace ffsim::fsw::nav {

struct AbsoluteFilterConfig {
  astro::EarthConstants earth = astro::kEgm96;
  bool j2 = true;
  double q_accel_m2ps3 = 1e-9;  // unmodelled J3.., drag: ~3e-5 m/s² over ~30 s correlation
  double p0_pos_m = 10.0;
  double p0_vel_mps = 0.1;
  GnssNoise gnss{2.0615528128088303, 0.05, true};  // √(0.5² + 2²) m; 5 cm/s; velocity used
  double max_step_s = 10.0;                        // RK4 sub-step
  Chi2GateConfig gate;
};

class AbsoluteFilter {
 public:
  explicit AbsoluteFilter(const AbsoluteFilterConfig& cfg = {});

  bool initialized() const { return initialized_; }
  // x0 from the fix (position and velocity), P0 = diag(p0_pos², p0_vel²). False if the fix is unusable.
  bool initialize(const GnssFix& fix);
  // Propagate estimate and covariance to t_s.
  Result<void> propagate_to(double t_s);
  // Fuse a fix at the filter time (propagates to fix.t_s first if needed). Invalid fixes are not counted.
  UpdateReport fuse(const GnssFix& fix);

  // An own impulse (ECI) executed at the current time: the velocity estimate jumps by it.
  void apply_impulse(const astro::Vec3& dv_eci_mps);
  astro::StateEci state() const;
  const astro::Mat6& covariance() const { return ekf_.covariance(); }
  double time_s() const { return t_s_; }
  // Modelled acceleration at the estimate (two-body + J2): the ω_x input of the LVLH frame.
  astro::Vec3 acceleration_eci() const;
  const RejectionCounts& counts() const { return gate_.counts(); }
  // Flow of the filter's dynamics (state and Φ) over [t0, t1]; exposed for tests.
  void flow(astro::Vec6& x, astro::Mat6& phi, double dt_s) const;

 private:
  astro::Vec3 accel(const astro::Vec3& r) const;
  astro::Mat3 gradient(const astro::Vec3& r) const;

  AbsoluteFilterConfig cfg_;
  Ekf<6> ekf_;
  Chi2Gate gate_;
  double t_s_ = 0.0;
  bool initialized_ = false;
};

}  // namespace ffsim::fsw::nav
