#pragma once
// Discrete extended Kalman filter over a state of N elements (N = Eigen::Dynamic: sized by reset()).
// Source: [Alfriend2010] Sec. 3.8: propagation (3.56)/(3.59), covariance (3.58), gain (3.60), state update
//   (3.61) with the sign corrected to x̂⁺ = x̂⁻ + K(y − h(x̂⁻)) (the book prints −K: errata table,
//   shared/research/seed-001-book-ch1-5.md §9, line 1464), Joseph covariance update (3.62).
// Measurements: the Measurement<N> interface (measurement.hpp), shared with the UKF. Each update is screened
//   (non-finite y or R rejected before any arithmetic) and, with a Chi2Gate, gated on the NIS.
// Propagation: the caller supplies Φ and Q_k (process_noise.hpp); the mean may come from a nonlinear
//   propagation (3.59) while Φ carries the covariance. Units are those of the state.
// Validity: P symmetric positive definite on entry; it is re-symmetrised after every step.
#include <Eigen/Cholesky>
#include <cmath>
#include <limits>

#include "spacecraft/nav/filters/chi2_gate.hpp"
#include "spacecraft/nav/filters/measurement.hpp"

namespace ffsim::fsw::nav {

template <int N>
class Ekf {
 public:
  Ekf() {
    if constexpr (N != Eigen::Dynamic) {
      x_.setZero();
      p_.setIdentity();
    }
  }
  Ekf(const StateVec<N>& x0, const StateMat<N>& p0) { reset(x0, p0); }

  void reset(const StateVec<N>& x0, const StateMat<N>& p0) {
    x_ = x0;
    p_ = (0.5 * (p0 + p0.transpose())).eval();  // eval: p0 may be p_ itself
  }
  const StateVec<N>& state() const { return x_; }
  const StateMat<N>& covariance() const { return p_; }

  // x̂⁻ = Φ x̂⁺, P⁻ = Φ P⁺ Φᵀ + Q. (3.56), (3.58)
  void predict(const StateMat<N>& phi, const StateMat<N>& q) { predict(StateVec<N>(phi * x_), phi, q); }
  // Mean from a nonlinear propagation (3.59), covariance through Φ (3.58).
  void predict(const StateVec<N>& x_pred, const StateMat<N>& phi, const StateMat<N>& q) {
    x_ = x_pred;
    const StateMat<N> p = phi * p_ * phi.transpose() + q;
    p_ = 0.5 * (p + p.transpose());
  }

  UpdateReport update(const Measurement<N>& m, Chi2Gate* gate = nullptr) {
    UpdateReport rep = start_report(m);
    const auto reject = [&](RejectReason r) { return rejected(rep, r, gate); };
    if (const auto why = input_problem(m)) return reject(*why);  // before any arithmetic on y or R
    const MeasVec h = m.predict(x_);
    const MeasJac<N> hj = m.jacobian(x_);
    if (!h.allFinite() || !hj.allFinite()) return reject(RejectReason::model_invalid);
    const MeasVec nu = m.value() - h;
    MeasMat s = hj * p_ * hj.transpose() + m.noise();
    s = (0.5 * (s + s.transpose())).eval();
    const Eigen::LLT<MeasMat> llt(s);
    if (llt.info() != Eigen::Success) return reject(RejectReason::singular);
    rep.nis = nu.dot(llt.solve(nu));
    if (gate) {
      gate->test(rep.nis, rep.dof, rep);
      if (!rep.accepted) return rep;
    } else {
      rep.accepted = std::isfinite(rep.nis);
      if (!rep.accepted) return reject(RejectReason::singular);
      rep.threshold = std::numeric_limits<double>::infinity();
    }
    // K = P Hᵀ S⁻¹ (3.60), computed as (S⁻¹ H P)ᵀ with the Cholesky factor of S.
    const GainMat<N> k = llt.solve(hj * p_).transpose();
    x_ += k * nu;                              // (3.61), sign corrected (errata §9, L1464)
    p_ = joseph_update(p_, k, hj, m.noise());  // (3.62)
    return rep;
  }

 private:
  StateVec<N> x_;
  StateMat<N> p_;
};

}  // namespace ffsim::fsw::nav
