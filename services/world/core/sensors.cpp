#include "services/world/core/sensors.hpp"

#include <cmath>

namespace ffsim::world {

CommonGnssError::CommonGnssError(const GnssNoise& noise, double dt_s)
    : sigma_m_(noise.common_sigma_m),
      phi_(noise.common_tau_s > 0 ? std::exp(-dt_s / noise.common_tau_s) : 0.0) {}

const astro::Vec3& CommonGnssError::at(std::uint64_t step, const CounterNoise& noise) {
  auto draw = [&](std::uint64_t k) {
    return astro::Vec3(noise.gaussian(0, k, NoiseChannel::gnss_common, 0),
                       noise.gaussian(0, k, NoiseChannel::gnss_common, 1),
                       noise.gaussian(0, k, NoiseChannel::gnss_common, 2));
  };
  if (!started_) {
    error_m_ = sigma_m_ * draw(0);  // stationary start
    step_ = 0;
    started_ = true;
  }
  const double gain = sigma_m_ * std::sqrt(1.0 - phi_ * phi_);
  while (step_ < step) {
    ++step_;
    error_m_ = phi_ * error_m_ + gain * draw(step_);
  }
  return error_m_;
}

GnssFix gnss_fix(const astro::StateEci& truth, const astro::Vec3& common_error_m, const GnssNoise& m,
                 const CounterNoise& noise, std::uint32_t sc_id, std::uint64_t step) {
  GnssFix fix;
  fix.valid = true;
  for (int axis = 0; axis < 3; ++axis) {
    const auto a = static_cast<std::uint32_t>(axis);
    fix.pos_eci_m[axis] = truth.pos_eci_m[axis] + common_error_m[axis] +
                          m.white_sigma_m * noise.gaussian(sc_id, step, NoiseChannel::gnss_pos, a);
    fix.vel_eci_mps[axis] = truth.vel_eci_mps[axis] +
                            m.white_sigma_vel_mps * noise.gaussian(sc_id, step, NoiseChannel::gnss_vel, a);
  }
  return fix;
}

RangeObservation range_observation(const astro::StateEci& from, const astro::StateEci& to, double bias_m,
                                   const RangingNoise& m, const CounterNoise& noise, std::uint32_t from_id,
                                   std::uint32_t to_id, std::uint64_t step) {
  RangeObservation obs;
  const astro::Vec3 d = to.pos_eci_m - from.pos_eci_m;
  const double range = d.norm();
  if (range > m.max_range_m || range <= 0.0) return obs;
  if (noise.uniform(from_id, step, NoiseChannel::dropout, to_id) < m.dropout_probability) return obs;
  const double rate = d.dot(to.vel_eci_mps - from.vel_eci_mps) / range;
  obs.valid = true;
  obs.range_m = range + bias_m + m.range_sigma_m * noise.gaussian(from_id, step, NoiseChannel::range, to_id);
  obs.range_rate_mps =
      rate + m.range_rate_sigma_mps * noise.gaussian(from_id, step, NoiseChannel::range_rate, to_id);
  return obs;
}

}  // namespace ffsim::world
