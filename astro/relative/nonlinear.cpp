#include "astro/relative/nonlinear.hpp"

#include <cmath>
#include <numbers>

#include "astro/elements/anomaly.hpp"
#include "astro/frames/lvlh.hpp"
#include "astro/relative/detail/ode.hpp"
#include "base/assert.hpp"

namespace ffsim::astro::relative {

ChiefPolar chief_polar_kepler(const ChiefReference& c, double t) {
  const double mu = c.earth.mu_m3ps2;
  const double n = c.mean_motion_radps();
  const auto f_or = elements::true_from_mean(c.mean_anomaly_rad + n * (t - c.epoch_s), c.e);
  FFSIM_ASSERT(f_or.has_value(), "chief_polar_kepler: {}", f_or.error().message);
  const double f = *f_or;
  const double p = c.a_m * (1.0 - c.e * c.e);
  const double h = std::sqrt(mu * p);
  ChiefPolar out{};
  out.r_m = p / (1.0 + c.e * std::cos(f));
  out.rdot_mps = (mu / h) * c.e * std::sin(f);
  out.thetadot_radps = h / (out.r_m * out.r_m);
  out.thetaddot_radps2 = -2.0 * out.rdot_mps * out.thetadot_radps / out.r_m;
  out.theta_rad = c.argp_rad + f;
  return out;
}

Vec6 nonlinear_rel_rhs(const Vec6& s, const ChiefPolar& c, double mu) {
  const double x = s(0), y = s(1), z = s(2), xd = s(3), yd = s(4);
  const double w = c.thetadot_radps, wd = c.thetaddot_radps2, r0 = c.r_m;
  const double rr = std::sqrt((r0 + x) * (r0 + x) + y * y + z * z);
  const double k = mu / (rr * rr * rr);
  Vec6 d;
  d.head<3>() = s.tail<3>();
  d(3) = 2.0 * w * yd + wd * y + w * w * x - k * (r0 + x) + mu / (r0 * r0);  // (4.14)
  d(4) = -2.0 * w * xd - wd * x + w * w * y - k * y;                         // (4.15)
  d(5) = -k * z;                                                             // (4.16)
  return d;
}

Mat6 linearized_rel_matrix(const ChiefPolar& c, double mu) {
  const double w = c.thetadot_radps, wd = c.thetaddot_radps2;
  const double k = mu / (c.r_m * c.r_m * c.r_m);
  Mat6 a = Mat6::Zero();
  a.block<3, 3>(0, 3).setIdentity();
  a(3, 0) = w * w + 2.0 * k;  // (5.89)
  a(3, 1) = wd;
  a(3, 4) = 2.0 * w;
  a(4, 0) = -wd;
  a(4, 1) = w * w - k;
  a(4, 3) = -2.0 * w;
  a(5, 2) = -k;
  return a;
}

Result<Vec6> NonlinearKeplerModel::propagate(const Vec6& x0, double t0, double t1) const {
  const double mu = chief_.earth.mu_m3ps2;
  const double step = 2.0 * std::numbers::pi / chief_.mean_motion_radps() / steps_per_orbit_;
  auto rhs = [&](double t, const Vec6& s) { return nonlinear_rel_rhs(s, chief_polar_kepler(chief_, t), mu); };
  return detail::rk4(rhs, x0, t0, t1, step);
}

Result<Mat6> NonlinearKeplerModel::stm(double t0, double t1) const {
  const double mu = chief_.earth.mu_m3ps2;
  const double step = 2.0 * std::numbers::pi / chief_.mean_motion_radps() / steps_per_orbit_;
  auto rhs = [&](double t, const Mat6& p) -> Mat6 {
    return linearized_rel_matrix(chief_polar_kepler(chief_, t), mu) * p;
  };
  return detail::rk4(rhs, Mat6(Mat6::Identity()), t0, t1, step);
}

Vec3 j2_gravity_eci(const Vec3& r, const EarthConstants& e) {
  const double rn = r.norm(), r2 = rn * rn;
  const double k = e.mu_m3ps2 / (r2 * rn);
  const double q = 1.5 * e.j2() * e.radius_m * e.radius_m / r2;
  const double zz = r(2) * r(2) / r2;
  return Vec3(-k * r(0) * (1.0 - q * (5.0 * zz - 1.0)), -k * r(1) * (1.0 - q * (5.0 * zz - 1.0)),
              -k * r(2) * (1.0 - q * (5.0 * zz - 3.0)));  // (4.93)
}

Vec3 NonlinearJ2Model::accel(const Vec3& r) const {
  if (j2_on_) return j2_gravity_eci(r, earth_);
  const double rn = r.norm();
  return -earth_.mu_m3ps2 / (rn * rn * rn) * r;
}

StateEci NonlinearJ2Model::chief_at(double t) const {
  using V6 = Vec6;
  V6 s;
  s << chief_.pos_eci_m, chief_.vel_eci_mps;
  auto rhs = [&](double, const V6& x) {
    V6 d;
    d << x.tail<3>(), accel(x.head<3>());
    return d;
  };
  s = detail::rk4(rhs, s, epoch_s_, t, max_step_s_);
  return StateEci{s.head<3>(), s.tail<3>()};
}

Result<Vec6> NonlinearJ2Model::propagate(const Vec6& x0, double t0, double t1) const {
  using V12 = Eigen::Matrix<double, 12, 1>;
  const StateEci c0 = chief_at(t0);
  const Vec3 a0 = accel(c0.pos_eci_m);
  const StateEci d0 = frames::lvlh_to_eci(c0, x0, &a0);
  V12 s;
  s << c0.pos_eci_m, c0.vel_eci_mps, d0.pos_eci_m, d0.vel_eci_mps;
  auto rhs = [&](double, const V12& x) {
    V12 d;
    d << x.segment<3>(3), accel(x.segment<3>(0)), x.segment<3>(9), accel(x.segment<3>(6));
    return d;
  };
  s = detail::rk4(rhs, s, t0, t1, max_step_s_);
  const StateEci c1{s.segment<3>(0), s.segment<3>(3)};
  const StateEci d1{s.segment<3>(6), s.segment<3>(9)};
  const Vec3 a1 = accel(c1.pos_eci_m);
  return frames::eci_to_lvlh(c1, d1, &a1);
}

Result<Mat6> NonlinearJ2Model::stm(double t0, double t1) const {
  // Central differences of the flow: steps 1 m / 1 mm/s keep the second-order (ρ²/a) term below 1e-7 relative
  // and the ECI round-off (~1e-9 m on 7e6 m) below 1e-9 relative.
  Mat6 phi;
  for (int j = 0; j < 6; ++j) {
    const double h = j < 3 ? 1.0 : 1e-3;
    Vec6 dx = Vec6::Zero();
    dx(j) = h;
    auto p = propagate(dx, t0, t1);
    auto m = propagate(-dx, t0, t1);
    if (!p) return tl::unexpected(p.error());
    if (!m) return tl::unexpected(m.error());
    phi.col(j) = (*p - *m) / (2.0 * h);
  }
  return phi;
}

}  // namespace ffsim::astro::relative
