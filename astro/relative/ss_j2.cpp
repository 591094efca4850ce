#include "astro/relative/ss_j2.hpp"

#include <algorithm>
#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

namespace ffsim::astro::relative {

SsConstants ss_constants(double r, double i, const EarthConstants& e) {
  SsConstants k{};
  const double re_r2 = (e.radius_m / r) * (e.radius_m / r);
  k.r_ref_m = r;
  k.i_ref_rad = i;
  k.n_radps = std::sqrt(e.mu_m3ps2 / (r * r * r));
  k.s = 3.0 * e.j2() * re_r2 / 8.0 * (1.0 + 3.0 * std::cos(2.0 * i));                          // (B.5)
  k.c = std::sqrt(1.0 + k.s);                                                                  // (B.6)
  k.k_radps = k.n_radps * k.c + 1.5 * k.n_radps * e.j2() * re_r2 * std::cos(i) * std::cos(i);  // (B.7)
  k.raan_dot_radps = -1.5 * k.n_radps * e.j2() * re_r2 * std::cos(i);                          // (B.12)
  k.p_mps = 0.75 * k.n_radps * k.n_radps / k.k_radps * e.j2() * e.radius_m * e.radius_m / r * std::sin(i) *
            std::sin(i);  // (B.17) corrected: /k
  return k;
}

SsCrossTrack ss_cross_track(const SsConstants& k, double di, double draan, const EarthConstants& e) {
  const double i2 = k.i_ref_rad, i1 = i2 + di;  // (B.8)
  const double re_r2 = (e.radius_m / k.r_ref_m) * (e.radius_m / k.r_ref_m);
  const double od1 = -1.5 * k.n_radps * e.j2() * re_r2 * std::cos(i1),
               od2 = k.raan_dot_radps;  // (B.12)–(B.13)
  // γ0 = cot⁻¹(A / sin ΔΩ0), A = cot i2 sin i1 − cos i1 cos ΔΩ0 (B.10); Φ0 (B.11).
  const double a = std::cos(i2) / std::sin(i2) * std::sin(i1) - std::cos(i1) * std::cos(draan);
  const double rr = std::hypot(a, std::sin(draan));
  const double cos_g = rr > 0 ? a / rr : 1.0;
  // cos γ sin γ cot ΔΩ0 = cos γ cos ΔΩ0 / √(A² + sin² ΔΩ0): finite as ΔΩ0 → 0.
  const double cgsg_cot = rr > 0 ? cos_g * std::cos(draan) / rr : 0.0;
  const double sin2_g = rr > 0 ? std::pow(std::sin(draan) / rr, 2) : 0.0;
  const double cos_phi =
      std::clamp(std::cos(i1) * std::cos(i2) + std::sin(i1) * std::sin(i2) * std::cos(draan), -1.0, 1.0);
  const double sin_phi = std::sqrt(1.0 - cos_phi * cos_phi);
  SsCrossTrack out{};
  out.q_radps =
      k.n_radps * k.c - (cgsg_cot - sin2_g * std::cos(i1)) * (od1 - od2) - od1 * std::cos(i1);  // (B.14)
  // (B.15) with ΔΩ0 = −draan: (B.9) ΔΩ0 = Δz0/(r sin i) at θ = 0 is Ω_chief − Ω_deputy for z along h (z0 =
  // −r sin i δΩ there). With δΩ = Ω_deputy − Ω_chief, l = dρz/dt = r sin² i δΩ δΩ̇ / Φ0 > 0 when the planes
  // part (issue 19: the printed sign made the cross-track amplitude shrink where the truth's grows).
  out.l_mps =
      sin_phi > 0 ? k.r_ref_m * (std::sin(i1) * std::sin(i2) * std::sin(draan) / sin_phi) * (od1 - od2) : 0.0;
  return out;
}

Vec3 ss_reference_forcing(const SsConstants& k, const EarthConstants& e, double th) {
  const double f = -3.0 * k.n_radps * k.n_radps * e.j2() * e.radius_m * e.radius_m / k.r_ref_m;
  const double si2 = std::sin(k.i_ref_rad) * std::sin(k.i_ref_rad), st = std::sin(th);
  return {f * (0.5 - 1.5 * si2 * st * st - (1.0 + 3.0 * std::cos(2.0 * k.i_ref_rad)) / 8.0),  // (B.1)
          f * si2 * st * std::cos(th),                                                        // (B.2)
          0.0};
}

Mat6 ss_system_matrix(const SsConstants& k) {
  const double n = k.n_radps, nc = n * k.c;
  Mat6 a = Mat6::Zero();
  a.block<3, 3>(0, 3).setIdentity();
  a(3, 0) = (5.0 * k.c * k.c - 2.0) * n * n;  // (2.78)
  a(3, 4) = 2.0 * nc;
  a(4, 3) = -2.0 * nc;               // (2.79)
  a(5, 2) = -k.k_radps * k.k_radps;  // q = k when δi = 0 (l = 0)
  return a;
}

Vec6 ss_drift_free(const Vec6& x0, const SsConstants& k, bool to_ref) {
  Vec6 x = x0;
  x(3) = x0(1) * k.n_radps * (1.0 - k.s) / (2.0 * k.c);              // (B.16)
  x(4) = -2.0 * x0(0) * k.n_radps * k.c + (to_ref ? k.p_mps : 0.0);  // (B.17)
  return x;
}

ChiefReference ss_reference_from_mean(const ChiefReference& m) {
  ChiefReference r = m;
  const double j = m.earth.j2() * (m.earth.radius_m / m.a_m) * (m.earth.radius_m / m.a_m);
  const double ci = std::cos(m.i_rad);
  r.a_m = m.a_m * (1.0 + 0.75 * j * (1.0 - 3.0 * ci * ci));
  return r;
}

Vec6 ss_start_from_mean_lvlh(const Vec6& x_mean, double da_m, const SsConstants& k) {
  const double n = k.n_radps, c = k.c, c2 = c * c;
  const double drift_c = -1.5 * n * da_m / (1.0 - 4.0 * c2 / (2.0 - c2));
  Vec6 x = x_mean;
  x(4) = drift_c - 2.0 * n * c * x_mean(0);
  return x;
}

SsJ2Model::SsJ2Model(const ChiefReference& chief)
    : chief_(chief), k_(ss_constants(chief.a_m, chief.i_rad, chief.earth)) {}

double SsJ2Model::theta_at(double t) const {
  return chief_.arg_latitude_at_epoch_rad() + k_.k_radps * (t - chief_.epoch_s);
}

Result<Mat6> SsJ2Model::stm(double t0, double t1) const {
  return Mat6((ss_system_matrix(k_) * (t1 - t0)).exp());
}

Result<Vec6> SsJ2Model::propagate(const Vec6& x0, double t0, double t1) const {
  const double dt = t1 - t0;
  Vec6 x = (ss_system_matrix(k_) * dt).exp() * x0;
  // Cross-track: recover (δi, δΩ) at θ0, then z = (m + l τ) sin(qτ + φ), τ = t − t0.
  const double th = theta_at(t0), r = k_.r_ref_m, kk = k_.k_radps;
  const double di = (x0(2) * std::sin(th) + x0(5) / kk * std::cos(th)) / r;
  const double draan = (-x0(2) * std::cos(th) + x0(5) / kk * std::sin(th)) / (r * std::sin(k_.i_ref_rad));
  const SsCrossTrack ct = ss_cross_track(k_, di, draan, chief_.earth);
  const double q = ct.q_radps, l = ct.l_mps;
  // m sin φ = z0, l sin φ + m q cos φ = ż0: fixed point in φ (l = O(J2) small).
  double phi = std::atan2(q * x0(2), x0(5)), m = std::hypot(x0(2), x0(5) / q);
  for (int it = 0; it < 20; ++it) {
    phi = std::atan2(q * x0(2), x0(5) - l * std::sin(phi));
    m = std::abs(std::sin(phi)) > 0.5 ? x0(2) / std::sin(phi)
                                      : (x0(5) - l * std::sin(phi)) / (q * std::cos(phi));
  }
  x(2) = (m + l * dt) * std::sin(q * dt + phi);
  x(5) = l * std::sin(q * dt + phi) + (m + l * dt) * q * std::cos(q * dt + phi);
  return x;
}

}  // namespace ffsim::astro::relative
