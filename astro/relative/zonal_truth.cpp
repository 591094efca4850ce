#include "astro/relative/zonal_truth.hpp"

#include <algorithm>
#include <cmath>

#include "astro/elements/brouwer.hpp"
#include "astro/force/gravity.hpp"
#include "astro/frames/lvlh.hpp"

namespace ffsim::astro::relative {

Vec6 lvlh_to_curvilinear(const StateEci& chief, const Vec6& c) {
  const double r0 = chief.pos_eci_m.norm(), r0d = chief.pos_eci_m.dot(chief.vel_eci_mps) / r0;
  const double rx = r0 + c(0), rxd = r0d + c(3);
  const double r1 = std::sqrt(rx * rx + c(1) * c(1) + c(2) * c(2));
  const double r1d = (rx * rxd + c(1) * c(4) + c(2) * c(5)) / r1;
  const double phi = std::atan2(c(1), rx), phid = (rx * c(4) - c(1) * rxd) / (rx * rx + c(1) * c(1));
  const double psi = std::asin(c(2) / r1);
  const double psid = (c(5) * r1 - c(2) * r1d) / (r1 * std::sqrt(r1 * r1 - c(2) * c(2)));
  Vec6 o;
  o << r1 - r0, r0 * phi, r0 * psi, r1d - r0d, r0d * phi + r0 * phid, r0d * psi + r0 * psid;
  return o;
}

ZonalCurvilinearTruth::ZonalCurvilinearTruth(const StateEci& chief, const StateEci& deputy,
                                             const EarthConstants& earth, int zonal_degree, double max_step_s)
    : earth_(earth), degree_(zonal_degree), max_step_s_(max_step_s) {
  s_ << chief.pos_eci_m, chief.vel_eci_mps, deputy.pos_eci_m, deputy.vel_eci_mps;
}

Vec6 ZonalCurvilinearTruth::advance_to(double t_s) {
  const int n = static_cast<int>(std::ceil((t_s - t_s_) / max_step_s_));
  if (n > 0) {
    const double h = (t_s - t_s_) / n;
    for (int k = 0; k < n; ++k) {
      const V12 k1 = rhs(s_), k2 = rhs(s_ + 0.5 * h * k1), k3 = rhs(s_ + 0.5 * h * k2), k4 = rhs(s_ + h * k3);
      s_ += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    t_s_ = t_s;
  }
  const StateEci c{s_.segment<3>(0), s_.segment<3>(3)}, d{s_.segment<3>(6), s_.segment<3>(9)};
  const Vec3 a = force::zonal_accel(c.pos_eci_m, earth_, degree_);
  return lvlh_to_curvilinear(c, frames::eci_to_lvlh(c, d, &a));
}

Vec3 ZonalCurvilinearTruth::accel(const Vec3& r) const {
  return force::two_body_accel(r, earth_.mu_m3ps2) + force::zonal_accel(r, earth_, degree_);
}

ZonalCurvilinearTruth::V12 ZonalCurvilinearTruth::rhs(const V12& x) const {
  V12 d;
  d << x.segment<3>(3), accel(x.segment<3>(0)), x.segment<3>(9), accel(x.segment<3>(6));
  return d;
}

Result<ChiefReference> mean_chief_reference(const elements::NonsingularElements& osc,
                                            const EarthConstants& earth) {
  elements::NonsingularElements mean = osc;  // J2 = 0: mean and osculating coincide
  if (earth.j2() != 0.0) {
    auto m = elements::osculating_to_mean(osc, earth);
    if (!m) return tl::unexpected(m.error());
    mean = *m;
  }
  const auto ce = elements::to_classical(mean);
  if (!ce) return tl::unexpected(ce.error());
  return ChiefReference::from_elements(*ce, 0.0, earth);
}

Result<ElementDrivenErrors> ga_elements_vs_zonal_truth(const GimAlfriendModel& ga,
                                                       const elements::NonsingularElements& c_osc,
                                                       const Vec6& dae, const EarthConstants& earth,
                                                       double duration_s, double sample_s) {
  if (!(sample_s > 0.0) || !(duration_s >= sample_s))
    return make_error(ErrorCode::invalid_argument,
                      "ga_elements_vs_zonal_truth: need 0 < sample_s <= duration_s");
  const elements::NonsingularElements d_osc{c_osc.a_m + dae(0),   c_osc.theta_rad + dae(1),
                                            c_osc.i_rad + dae(2), c_osc.q1 + dae(3),
                                            c_osc.q2 + dae(4),    c_osc.raan_rad + dae(5)};
  const auto c0 = elements::to_state(c_osc, earth.mu_m3ps2);
  if (!c0) return tl::unexpected(c0.error());
  const auto d0 = elements::to_state(d_osc, earth.mu_m3ps2);
  if (!d0) return tl::unexpected(d0.error());
  ZonalCurvilinearTruth truth(*c0, *d0, earth);
  const int samples = static_cast<int>(std::lround(duration_s / sample_s));
  ElementDrivenErrors out;
  for (int k = 1; k <= samples; ++k) {
    const double t = k == samples ? duration_s : sample_s * k;
    const auto model = ga.propagate_elements(dae, 0.0, t);
    if (!model) return tl::unexpected(model.error());
    const Vec6 err = *model - truth.advance_to(t);
    out.max_pos_m = std::max(out.max_pos_m, err.head<3>().cwiseAbs().maxCoeff());
    out.max_vel_mps = std::max(out.max_vel_mps, err.tail<3>().cwiseAbs().maxCoeff());
    if (k == samples) out.final_error = err;
  }
  return out;
}

}  // namespace ffsim::astro::relative
