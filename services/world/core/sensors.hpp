#pragma once
// The world's sensor models (DESIGN §5): what a spacecraft's receivers report, built from truth with
// counter-based noise (noise.hpp). Pure functions; the world node calls them once per spacecraft and step.
//  - GNSS fix: truth + white noise per receiver + an error common to all receivers (first-order
//  Gauss–Markov).
//  - Ranging: range and range-rate from one spacecraft to a partner, + bias + white noise; dropouts; max
//  range.
// Frame/units: ECI (EME2000), m, m/s.
#include <cstdint>

#include "astro/types.hpp"
#include "services/scenario/scenario.hpp"
#include "services/world/core/noise.hpp"

namespace ffsim::world {

using GnssNoise = scenario::Gnss;  // white per receiver + common Gauss–Markov, scenario keys sensors.gnss.*
using RangingNoise = scenario::Ranging;  // σ, bias, dropouts, max range, scenario keys sensors.ranging.*

struct GnssFix {
  bool valid = false;
  astro::Vec3 pos_eci_m = astro::Vec3::Zero();
  astro::Vec3 vel_eci_mps = astro::Vec3::Zero();
};

// The error common to every receiver: x_{k+1} = φ x_k + σ sqrt(1 − φ²) w_k, φ = exp(−dt/τ), started from its
// stationary distribution at step 0. Deterministic: the draws are keyed (seed, sc_id 0, step, gnss_common,
// axis).
class CommonGnssError {
 public:
  CommonGnssError(const GnssNoise& noise, double dt_s);
  // Error at `step`; steps must be asked for in increasing order (one Gauss–Markov update per step).
  const astro::Vec3& at(std::uint64_t step, const CounterNoise& noise);

 private:
  double sigma_m_;
  double phi_;
  std::uint64_t step_ = 0;
  bool started_ = false;
  astro::Vec3 error_m_ = astro::Vec3::Zero();
};

GnssFix gnss_fix(const astro::StateEci& truth, const astro::Vec3& common_error_m,
                 const GnssNoise& noise_model, const CounterNoise& noise, std::uint32_t sc_id,
                 std::uint64_t step);

struct RangeObservation {
  bool valid = false;  // false: out of range or a dropout
  double range_m = 0.0;
  double range_rate_mps = 0.0;
};

// What spacecraft `from_id` measures to `to_id` at `step` (the bias is the measuring spacecraft's own).
RangeObservation range_observation(const astro::StateEci& from, const astro::StateEci& to, double bias_m,
                                   const RangingNoise& noise_model, const CounterNoise& noise,
                                   std::uint32_t from_id, std::uint32_t to_id, std::uint64_t step);

}  // namespace ffsim::world
