#include "ground/policy/slots.hpp"

#include <complex>

namespace ffsim::ground {

Slot slot_about(const Slot& slot, const Slot& centre, double t_s) {
  const std::complex<double> z =
      std::polar(slot.rho_m, slot.alpha_at(t_s)) - std::polar(centre.rho_m, centre.alpha_at(t_s));
  Slot out = slot;
  out.rho_m = std::abs(z);
  out.along_track_m = slot.along_track_m - centre.along_track_m;
  const double alpha_t = out.rho_m > 0.0 ? std::arg(z) : 0.0;
  out.alpha0_rad = alpha_t - out.alpha_dot_radps * (t_s - out.ref_t_s);
  return out;
}

Slot with_phase(const Slot& slot, double t_s, double alpha_dot_radps, std::optional<double> phase_at_t_rad) {
  Slot out = slot;
  const double alpha_t = phase_at_t_rad.value_or(slot.alpha_at(t_s));
  out.alpha_dot_radps = alpha_dot_radps;
  out.alpha0_rad = alpha_t - alpha_dot_radps * (t_s - slot.ref_t_s);
  return out;
}

Slot re_epoched(const Slot& slot, double ref_t_s) {
  Slot out = slot;
  out.alpha0_rad = slot.alpha_at(ref_t_s);
  out.ref_t_s = ref_t_s;
  return out;
}

}  // namespace ffsim::ground
