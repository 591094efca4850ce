#include "astro/relative/ss_drag.hpp"

#include <cmath>

#include "astro/elements/anomaly.hpp"
#include "astro/relative/detail/ode.hpp"
#include "base/assert.hpp"

namespace ffsim::astro::relative {

SsDragCircularMatrices ss_drag_circular_matrices(const SsConstants& ss, double ib, double we, double th) {
  const double n0 = ss.n_radps, nh = 1.0;  // n̂ = n/n0 = 1 for a fixed reference
  const double weh = we / n0, ci = std::cos(ss.i_ref_rad), si = std::sin(ss.i_ref_rad);
  const double sig = nh * ss.c - weh * ci, vs = weh * si, ct = std::cos(th), st = std::sin(th);
  SsDragCircularMatrices m;
  m.k << -(5.0 * ss.c * ss.c - 2.0) * nh * nh, -0.5 * ib * sig * sig, -0.5 * ib * sig * vs * ct,  // (2.85)
      ib * sig * sig, 0.0, ib * sig * vs * st,                                                    //
      0.5 * ib * sig * vs * ct, -0.5 * ib * sig * vs * st, 0.0;  // q̂² added by the caller
  m.c << 0.5 * ib * sig, -2.0 * nh * ss.c, 0.0,                  // (2.86)
      2.0 * nh * ss.c, ib * sig, 0.0,                            //
      0.0, 0.0, 0.5 * ib * sig;
  return m;
}

SsDragCircularModel::SsDragCircularModel(const ChiefReference& chief, double inv_beta, double max_step_s)
    : chief_(chief), ss_(chief), inv_beta_(inv_beta), max_step_s_(max_step_s) {}

Mat6 SsDragCircularModel::system_matrix(double t) const {
  const SsConstants& k = ss_.constants();
  auto m = ss_drag_circular_matrices(k, inv_beta_, chief_.earth.omega_radps, ss_.theta_at(t));
  const double n0 = k.n_radps;
  m.k(2, 2) = (k.k_radps / n0) * (k.k_radps / n0);  // q̂² with q = k (l = 0 block)
  Mat6 a = Mat6::Zero();
  a.block<3, 3>(0, 3).setIdentity();
  a.block<3, 3>(3, 0) = -n0 * n0 * m.k;  // ẍ = −n0² K x − n0 C ẋ
  a.block<3, 3>(3, 3) = -n0 * m.c;
  return a;
}

Result<Mat6> SsDragCircularModel::stm(double t0, double t1) const {
  auto rhs = [&](double t, const Mat6& p) -> Mat6 { return system_matrix(t) * p; };
  return detail::rk4(rhs, Mat6(Mat6::Identity()), t0, t1, max_step_s_);
}

Result<Vec6> SsDragCircularModel::propagate(const Vec6& x0, double t0, double t1) const {
  // Cross-track forcing 2lq cos(qτ + φ) − (q² − k²)z of SS, from the deputy's (δi, δΩ) as in SsJ2Model.
  const SsConstants& k = ss_.constants();
  const double th = ss_.theta_at(t0), r = k.r_ref_m, kk = k.k_radps;
  const double di = (x0(2) * std::sin(th) + x0(5) / kk * std::cos(th)) / r;
  const double draan = (-x0(2) * std::cos(th) + x0(5) / kk * std::sin(th)) / (r * std::sin(k.i_ref_rad));
  const SsCrossTrack ct = ss_cross_track(k, di, draan, chief_.earth);
  const double q = ct.q_radps, l = ct.l_mps;
  double phi = std::atan2(q * x0(2), x0(5));
  for (int it = 0; it < 20; ++it) phi = std::atan2(q * x0(2), x0(5) - l * std::sin(phi));
  auto rhs = [&](double t, const Vec6& x) -> Vec6 {
    Vec6 d = system_matrix(t) * x;
    d(5) += 2.0 * l * q * std::cos(q * (t - t0) + phi) - (q * q - kk * kk) * x(2);  // (2.80)
    return d;
  };
  return detail::rk4(rhs, x0, t0, t1, max_step_s_);
}

Vec6 ss_drag_secular_rates(double a, double e, double i, double ib, const EarthConstants& earth) {
  const double n = std::sqrt(earth.mu_m3ps2 / (a * a * a)), weh = earth.omega_radps / n;
  const double j = earth.j2() * (earth.radius_m / a) * (earth.radius_m / a), ci = std::cos(i);
  Vec6 r;
  r(0) = -ib * a * n * (1.0 - 2.0 * weh * ci);      // ȧ (4.38)
  r(1) = -0.5 * ib * e * n;                         // ė
  r(2) = -0.25 * ib * n * weh * std::sin(i);        // i̇
  r(3) = -1.5 * j * n * ci;                         // Ω̇
  r(4) = 0.75 * j * n * (5.0 * ci * ci - 1.0);      // ω̇
  r(5) = n + 0.75 * j * n * (3.0 * ci * ci - 1.0);  // Ṁ = n(1 + s)
  return r;
}

SsDragEccentricModel::SsDragEccentricModel(const ChiefReference& chief, const SsDragEccentricParams& p,
                                           double max_step_s)
    : chief_(chief), p_(p), max_step_s_(max_step_s) {}

Vec6 SsDragEccentricModel::chief_mean_at(double t) const {
  Vec6 el;
  el << chief_.a_m, chief_.e, chief_.i_rad, chief_.raan_rad, chief_.argp_rad, chief_.mean_anomaly_rad;
  auto rhs = [&](double, const Vec6& x) {
    return ss_drag_secular_rates(x(0), x(1), x(2), p_.inv_beta_chief, chief_.earth);
  };
  return detail::rk4(rhs, el, chief_.epoch_s, t, 60.0);
}

void SsDragEccentricModel::system(const Vec6& el, Mat6& a_out, Vec6& w_out) const {
  const EarthConstants& earth = chief_.earth;
  const double a = el(0), e = el(1), i = el(2), w = el(4);
  const double n = std::sqrt(earth.mu_m3ps2 / (a * a * a)), weh = earth.omega_radps / n;
  const double j = earth.j2() * (earth.radius_m / a) * (earth.radius_m / a), ci = std::cos(i);
  const auto f_or = elements::true_from_mean(el(5), e);  // ė ∝ e (4.38): e stays in [0, 1)
  FFSIM_ASSERT(f_or.has_value(), "SsDragEccentricModel: {}", f_or.error().message);
  const double f = *f_or, ecf = e * std::cos(f), esf = e * std::sin(f);
  const double s = 0.375 * j * (1.0 + 3.0 * std::cos(2.0 * i));  // (4.46)
  const double st = 3.75 * j * std::sin(2.0 * i);                // (4.49)
  const double c = 1.0 + 0.5 * s;                                // (4.105)
  const double ibc = p_.inv_beta_chief, ibd = p_.inv_beta_deputy;
  const double sig1 = 1.0 + (2.0 / 3.0) * ecf - weh * ci;        // (4.101)
  const double sig2 = 1.0 + (4.0 / 3.0) * ecf - 2.0 * weh * ci;  // (4.102)
  const double thdd_n2 =
      1.5 * ibc * (1.0 + (4.0 / 3.0) * ecf - 2.0 * weh * ci) - 2.0 * esf * (1.0 + 2.0 * ecf - 0.5 * s);
  Mat3 cm, km;
  cm << 0.5 * ibd * sig1, -2.0 * (c + 2.0 * ecf), 0.0,  // (4.107)
      2.0 * (c + 2.0 * ecf), ibd * sig1, 0.0,           //
      0.0, 0.0, 0.5 * ibd * sig1;
  km << -(5.0 * c * c - 2.0 + 10.0 * ecf), -thdd_n2 - 0.5 * ibd * sig2,
      -4.0 * e * st * std::sin(w),                       // (4.108)
      thdd_n2 + ibd * sig2, -ecf, e * st * std::cos(w),  // +θ̈/n² (errata: thesis prints −)
      -4.0 * e * st * std::sin(w), e * st * std::cos(w), 3.0 * c * c - 2.0 + 3.0 * ecf;
  a_out.setZero();
  a_out.block<3, 3>(0, 3).setIdentity();
  a_out.block<3, 3>(3, 0) = -n * n * km;
  a_out.block<3, 3>(3, 3) = -n * cm;
  w_out.setZero();
  w_out(4) = -0.5 * (ibd - ibc) * a * n * n * sig2;  // (4.109)
}

Result<Mat6> SsDragEccentricModel::stm(double t0, double t1) const {
  using S = Eigen::Matrix<double, 6, 7>;  // [Φ | chief mean elements]
  S s;
  s.leftCols<6>().setIdentity();
  s.col(6) = chief_mean_at(t0);
  auto rhs = [&](double, const S& x) -> S {
    Mat6 a;
    Vec6 w;
    system(x.col(6), a, w);
    S d;
    d.leftCols<6>() = a * x.leftCols<6>();
    d.col(6) = ss_drag_secular_rates(x(0, 6), x(1, 6), x(2, 6), p_.inv_beta_chief, chief_.earth);
    return d;
  };
  s = detail::rk4(rhs, s, t0, t1, max_step_s_);
  return Mat6(s.leftCols<6>());
}

Result<Vec6> SsDragEccentricModel::propagate(const Vec6& x0, double t0, double t1) const {
  using S = Eigen::Matrix<double, 12, 1>;
  S s;
  s << x0, chief_mean_at(t0);
  auto rhs = [&](double, const S& x) -> S {
    Mat6 a;
    Vec6 w;
    system(x.tail<6>(), a, w);
    S d;
    d.head<6>() = a * x.head<6>() + w;
    d.tail<6>() = ss_drag_secular_rates(x(6), x(7), x(8), p_.inv_beta_chief, chief_.earth);
    return d;
  };
  return Vec6(detail::rk4(rhs, s, t0, t1, max_step_s_).head<6>());
}

}  // namespace ffsim::astro::relative
