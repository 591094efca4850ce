#include "astro/relative/gim_alfriend.hpp"

#include <fmt/core.h>

#include <Eigen/LU>
#include <cmath>

#include "astro/elements/brouwer.hpp"
#include "astro/elements/secular.hpp"
#include "astro/frames/lvlh.hpp"
#include "astro/relative/nonlinear.hpp"
#include "base/assert.hpp"

namespace ffsim::astro::relative {

using elements::NonsingularElements;

GimAlfriendModel::GimAlfriendModel(const ChiefReference& c, bool mean_state, bool j2_on)
    : chief_(c), earth_(c.earth), mean_state_(mean_state) {
  if (!j2_on) earth_.j[2] = 0.0;
  elements::ClassicalElements ce{c.a_m, c.e, c.i_rad, c.raan_rad, c.argp_rad, c.mean_anomaly_rad};
  auto ns = elements::to_nonsingular(ce);
  FFSIM_ASSERT(ns.has_value(), "gim_alfriend.cpp: chief elements invalid: {}", ns ? "" : ns.error().message);
  mean0_ = *ns;
}

Result<NonsingularElements> GimAlfriendModel::propagate_mean(const NonsingularElements& m, double dt) const {
  const double e = std::hypot(m.q1, m.q2);
  const auto r = elements::j2_secular_rates(m.a_m, e, m.i_rad, earth_);
  const double dw = r.argp_dot_radps * dt;
  NonsingularElements o = m;
  o.raan_rad += r.raan_dot_radps * dt;
  o.q1 = m.q1 * std::cos(dw) - m.q2 * std::sin(dw);  // (7.109) with App. D signs (errata)
  o.q2 = m.q1 * std::sin(dw) + m.q2 * std::cos(dw);
  const double lam = elements::mean_argument_of_latitude(m) + r.arglat_dot_radps * dt;
  auto th = elements::true_argument_of_latitude(lam, o.q1, o.q2);
  if (!th) return tl::unexpected(th.error());
  o.theta_rad = *th;
  return o;
}

Result<NonsingularElements> GimAlfriendModel::chief_mean_at(double t) const {
  return propagate_mean(mean0_, t - chief_.epoch_s);
}

Result<Vec6> GimAlfriendModel::relative_state(const NonsingularElements& cm,
                                              const NonsingularElements& dm) const {
  const double mu = earth_.mu_m3ps2;
  const NonsingularElements co = mean_state_ ? cm : elements::mean_to_osculating(cm, earth_);
  const NonsingularElements dd = mean_state_ ? dm : elements::mean_to_osculating(dm, earth_);
  auto c = elements::to_state(co, mu);
  if (!c) return tl::unexpected(c.error());
  auto d = elements::to_state(dd, mu);
  if (!d) return tl::unexpected(d.error());
  const Vec3 acc = j2_gravity_eci(c->pos_eci_m, earth_);
  return frames::eci_to_lvlh(*c, *d, &acc);
}

Result<Mat6> GimAlfriendModel::element_jacobian(double t_ref, double t) const {
  auto cref = chief_mean_at(t_ref);
  if (!cref) return tl::unexpected(cref.error());
  auto ct = propagate_mean(*cref, t - t_ref);
  if (!ct) return tl::unexpected(ct.error());
  Mat6 j;
  for (int k = 0; k < 6; ++k) {
    const double h = k == 0 ? 1e-7 * cref->a_m : 1e-7;
    Vec6 plus = Vec6::Zero(), minus = Vec6::Zero();  // the relative state at +h and at −h
    for (int sgn : {1, -1}) {
      NonsingularElements d = *cref;
      double* fld[6] = {&d.a_m, &d.theta_rad, &d.i_rad, &d.q1, &d.q2, &d.raan_rad};
      if (k == 1) {
        // δθ at t_ref: perturb θ, keep q; the mean propagation works in λ so the perturbation maps
        // consistently.
        *fld[1] += sgn * h;
      } else {
        *fld[k] += sgn * h;
      }
      auto dt = propagate_mean(d, t - t_ref);
      if (!dt) return tl::unexpected(dt.error());
      auto x = relative_state(*ct, *dt);
      if (!x) return tl::unexpected(x.error());
      (sgn > 0 ? plus : minus) = *x;
    }
    j.col(k) = (plus - minus) / (2.0 * h);
  }
  return j;
}

Result<Mat6> GimAlfriendModel::mean_to_osculating_jacobian(double t) const {
  if (mean_state_) return Mat6(Mat6::Identity());
  auto m = chief_mean_at(t);
  if (!m) return tl::unexpected(m.error());
  auto as_vec = [](const NonsingularElements& e) {
    Vec6 v;
    v << e.a_m, e.theta_rad, e.i_rad, e.q1, e.q2, e.raan_rad;
    return v;
  };
  Mat6 d;  // D = I − J2 Re² (D^(lp) + D^(sp1) + D^(sp2)) (7.126), App. F, as ∂(App. E)/∂ǣ
  for (int k = 0; k < 6; ++k) {
    const double h = k == 0 ? 1e-7 * m->a_m : 1e-7;
    NonsingularElements p = *m, q = *m;
    double* fp[6] = {&p.a_m, &p.theta_rad, &p.i_rad, &p.q1, &p.q2, &p.raan_rad};
    double* fq[6] = {&q.a_m, &q.theta_rad, &q.i_rad, &q.q1, &q.q2, &q.raan_rad};
    *fp[k] += h;
    *fq[k] -= h;
    d.col(k) =
        (as_vec(elements::mean_to_osculating(p, earth_)) - as_vec(elements::mean_to_osculating(q, earth_))) /
        (2.0 * h);
  }
  return d;
}

Result<Vec6> GimAlfriendModel::propagate_elements(const Vec6& de0, double t0, double t1) const {
  // (7.63)–(7.64): δǣ(t0) = D⁻¹(t0) δæ(t0); then x(t1) = Σ(t1) D(t1) φ̄(t1, t0) δǣ(t0) (7.61), (7.65).
  auto d0 = mean_to_osculating_jacobian(t0);
  if (!d0) return tl::unexpected(d0.error());
  auto j1 = element_jacobian(t0, t1);
  if (!j1) return tl::unexpected(j1.error());
  const Eigen::FullPivLU<Mat6> lu(*d0);
  if (!lu.isInvertible()) {
    return make_error(ErrorCode::invalid_argument, "gim_alfriend.cpp: D(t0) singular");
  }
  return Vec6(*j1 * lu.solve(de0));
}

Result<Mat6> GimAlfriendModel::stm(double t0, double t1) const {
  auto j0 = element_jacobian(t0, t0);
  if (!j0) return tl::unexpected(j0.error());
  auto j1 = element_jacobian(t0, t1);
  if (!j1) return tl::unexpected(j1.error());
  const Eigen::FullPivLU<Mat6> lu(*j0);
  if (!lu.isInvertible()) {
    return make_error(ErrorCode::invalid_argument, "gim_alfriend.cpp: Σ(t0) singular (equatorial chief?)");
  }
  return Mat6(*j1 * lu.inverse());
}

Result<Vec6> GimAlfriendModel::propagate(const Vec6& x0, double t0, double t1) const {
  return stm(t0, t1).map([&](const Mat6& p) { return Vec6(p * x0); });
}

}  // namespace ffsim::astro::relative
