#include "astro/relative/relative_model.hpp"

#include <cmath>

#include "astro/elements/anomaly.hpp"
#include "base/assert.hpp"

namespace ffsim::astro::relative {

ChiefReference ChiefReference::from_elements(const elements::ClassicalElements& el, double epoch_s,
                                             const EarthConstants& earth) {
  return {el.a_m, el.e, el.i_rad, el.raan_rad, el.argp_rad, el.mean_anomaly_rad, epoch_s, earth};
}

double ChiefReference::mean_motion_radps() const { return std::sqrt(earth.mu_m3ps2 / (a_m * a_m * a_m)); }

double ChiefReference::arg_latitude_at_epoch_rad() const {
  const auto f = elements::true_from_mean(mean_anomaly_rad, e);
  FFSIM_ASSERT(f.has_value(), "ChiefReference: {}", f.error().message);
  return argp_rad + *f;
}

}  // namespace ffsim::astro::relative
