#include "astro/formation/reference_orbit.hpp"

#include <cmath>
#include <numbers>

#include "astro/elements/brouwer.hpp"
#include "astro/elements/secular.hpp"

namespace ffsim::astro::formation {

elements::ClassicalElements reference_mean_at(const ReferenceOrbit& ref, double t_s,
                                              const EarthConstants& earth) {
  const auto rates = elements::j2_secular_rates(ref.mean.a_m, ref.mean.e, ref.mean.i_rad, earth);
  const double dt = t_s - ref.t_epoch_s;
  auto m = ref.mean;
  m.raan_rad = std::remainder(m.raan_rad + rates.raan_dot_radps * dt, 2.0 * std::numbers::pi);
  m.argp_rad = std::remainder(m.argp_rad + rates.argp_dot_radps * dt, 2.0 * std::numbers::pi);
  m.mean_anomaly_rad = std::remainder(
      m.mean_anomaly_rad + (rates.mean_motion_radps + rates.m0_dot_radps) * dt, 2.0 * std::numbers::pi);
  return m;
}

Result<StateEci> reference_state_at(const ReferenceOrbit& ref, double t_s, const EarthConstants& earth) {
  return elements::to_nonsingular(reference_mean_at(ref, t_s, earth))
      .and_then([&](const elements::NonsingularElements& mean) {
        return elements::to_state(elements::mean_to_osculating(mean, earth), earth.mu_m3ps2);
      });
}

Result<ReferenceOrbit> reference_from_state(const StateEci& eci, double t_s, const EarthConstants& earth) {
  return elements::to_nonsingular(eci, earth.mu_m3ps2)
      .and_then(
          [&](const elements::NonsingularElements& osc) { return elements::osculating_to_mean(osc, earth); })
      .and_then([](const elements::NonsingularElements& mean) { return elements::to_classical(mean); })
      .map([&](const elements::ClassicalElements& mean) {
        return ReferenceOrbit{mean, t_s};
      });
}

}  // namespace ffsim::astro::formation
