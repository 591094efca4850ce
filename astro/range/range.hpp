#pragma once
// Inter-satellite range and range-rate between two Cartesian states, with partials for navigation filters.
// Source: geometry only. ρ = r2 − r1, ν = v2 − v1, R = |ρ|, Ṙ = ρ·ν/R;
//   ∂R/∂r2 = ρ̂ᵀ, ∂R/∂v2 = 0, ∂Ṙ/∂r2 = (ν − Ṙρ̂)ᵀ/R, ∂Ṙ/∂v2 = ρ̂ᵀ, and the negatives w.r.t. state 1.
// Frame: both states in the same frame, ECI or the chief's LVLH ([x y z ẋ ẏ ż], velocities being the
// derivatives seen in that frame). R and Ṙ are the same in both: ρ·(ω × ρ) = 0, so the rotating-frame term
// drops out. Units: m, m/s; partials per m and per m/s. Time tags are the caller's (instantaneous, no light
// time). Valid: R > 0; Result error below min_range_m (Ṙ and its partials are undefined at coincidence).
#include <Eigen/Core>

#include "astro/types.hpp"
#include "base/result.hpp"

namespace ffsim::astro::range {

using Row6 = Eigen::Matrix<double, 1, 6>;

struct RangeMeasurementModel {
  double range_m = 0.0;
  double range_rate_mps = 0.0;
  Row6 d_range_d_state1 = Row6::Zero();  // ∂R/∂[r1 v1]
  Row6 d_range_d_state2 = Row6::Zero();  // ∂R/∂[r2 v2]
  Row6 d_rate_d_state1 = Row6::Zero();   // ∂Ṙ/∂[r1 v1]
  Row6 d_rate_d_state2 = Row6::Zero();   // ∂Ṙ/∂[r2 v2]
  // [R; Ṙ] w.r.t. the stacked [state1; state2] (2 × 12), for filters that carry both states.
  Eigen::Matrix<double, 2, 12> jacobian() const;
};

// state = [pos; vel] of each spacecraft in one frame.
Result<RangeMeasurementModel> range_and_rate(const Vec6& state1, const Vec6& state2,
                                             double min_range_m = 1e-6);
Result<RangeMeasurementModel> range_and_rate(const StateEci& sc1, const StateEci& sc2,
                                             double min_range_m = 1e-6);

// Relative LVLH state of the deputy w.r.t. the chief (the chief at the origin): R = |ρ|, Ṙ = ρ·ρ̇/R.
Result<RangeMeasurementModel> range_and_rate_from_relative(const Vec6& rel_lvlh, double min_range_m = 1e-6);

}  // namespace ffsim::astro::range
