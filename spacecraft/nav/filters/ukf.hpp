#pragma once
// Unscented Kalman filter, additive-noise form (UKF-A), over a state of N elements (N = Eigen::Dynamic: sized
// by reset(), the weights following the size).
// Source: [Alfriend2010] Sec. 3.9, Table 3.1 (3.67)–(3.80), weights (3.63)–(3.66):
//   λ = α²(N + κ) − N, γ = √(N + λ), W0m = λ/(N + λ), W0c = W0m + 1 − α² + β, Wi = 1/(2(N + λ)); defaults
//   α = 1, β = 2, κ = 3 − N (issue 5 item 1). Step 4 redraws the sigma points from x̂⁻, P⁻ (the book prints
//   ŷ⁻: errata table, shared/research/seed-001-book-ch1-5.md §9, line 1540).
// Square root: Cholesky of the symmetrised P (the book's note L1512 on spurious imaginary parts of √P); if
//   that fails, a diagonal jitter ε·max(diag P)·I is added, ε = jitter_rel × 10^j,
//   j = 0 … max_jitter_tries − 1 (counted in jitter_events()).
// Covariance update: Table 3.1 gives P = P⁻ − K P_yy Kᵀ (3.80). We write the identical quantity in Joseph
//   form (issue 5: Joseph-form updates everywhere) via the statistical linearisation of h about the sigma
//   points ([Lefebvre2002], weighted statistical linear regression): H̃ = P_xyᵀ P⁻⁻¹ and the regression
//   residual R̃ = R + Σ Wc (𝒴 − ŷ − H̃(𝒳 − x̂⁻))(·)ᵀ, so P_yy = H̃ P⁻ H̃ᵀ + R̃ and
//   P⁺ = (I − K H̃) P⁻ (I − K H̃)ᵀ + K R̃ Kᵀ = P⁻ − K P_yy Kᵀ exactly (a sum of PSD terms when Wc ≥ 0). For a
//   linear h, H̃ = H and R̃ = R to rounding, hence AC-34.
// Gating: NIS = νᵀ P_yy⁻¹ ν, Chi2Gate as in the EKF; non-finite y or R rejected before any arithmetic.
#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "base/assert.hpp"
#include "spacecraft/nav/filters/chi2_gate.hpp"
#include "spacecraft/nav/filters/measurement.hpp"

namespace ffsim::fsw::nav {

struct UkfParams {
  double alpha = 1.0;
  double beta = 2.0;
  std::optional<double> kappa;  // unset: 3 − N
  double jitter_rel = 1e-12;    // first jitter, relative to max(diag P)
  int max_jitter_tries = 10;    // up to jitter_rel × 1e9
};

template <int N>
class Ukf {
 public:
  static constexpr int kSigma = N == Eigen::Dynamic ? Eigen::Dynamic : 2 * N + 1;
  using SigmaMat = Eigen::Matrix<double, N, kSigma>;
  using MeasSigma = Eigen::Matrix<double, Eigen::Dynamic, kSigma, Eigen::ColMajor, kMaxMeasDim, kSigma>;

  explicit Ukf(const UkfParams& params = {}) {
    if constexpr (N != Eigen::Dynamic) {
      x_.setZero();
      p_.setIdentity();
    }
    set_params(params);
  }
  Ukf(const StateVec<N>& x0, const StateMat<N>& p0, const UkfParams& params = {}) {
    set_params(params);
    reset(x0, p0);
  }

  void set_params(const UkfParams& params) {
    params_ = params;
    if (N == Eigen::Dynamic && x_.size() == 0) return;  // the weights follow the size: reset() sets them
    const double n = static_cast<double>(x_.size());
    const double kappa = params.kappa.value_or(3.0 - n);
    lambda_ = params.alpha * params.alpha * (n + kappa) - n;  // (3.63)
    FFSIM_ASSERT(n + lambda_ > 0.0, "Ukf: N + λ = {} must be > 0 (α = {}, κ = {})", n + lambda_, params.alpha,
                 kappa);
    gamma_ = std::sqrt(n + lambda_);
    wm0_ = lambda_ / (n + lambda_);                                 // (3.64)
    wc0_ = wm0_ + 1.0 - params.alpha * params.alpha + params.beta;  // (3.65)
    wi_ = 1.0 / (2.0 * (n + lambda_));                              // (3.66)
  }
  void reset(const StateVec<N>& x0, const StateMat<N>& p0) {
    const bool resized = x0.size() != x_.size();
    x_ = x0;
    p_ = (0.5 * (p0 + p0.transpose())).eval();  // eval: p0 may be p_ itself
    if (resized) set_params(params_);
  }
  const StateVec<N>& state() const { return x_; }
  const StateMat<N>& covariance() const { return p_; }
  double gamma() const { return gamma_; }
  double weight_mean(Eigen::Index i) const { return i == 0 ? wm0_ : wi_; }
  double weight_cov(Eigen::Index i) const { return i == 0 ? wc0_ : wi_; }
  int jitter_events() const { return jitter_events_; }

  // Sigma points [x, x + γ√P, x − γ√P] (3.69); false if P cannot be factored even with the jitter.
  bool sigma_points(const StateVec<N>& x, const StateMat<N>& p, SigmaMat& out,
                    StateMat<N>* p_used = nullptr) {
    StateMat<N> ps = 0.5 * (p + p.transpose());
    Eigen::LLT<StateMat<N>> llt(ps);
    if (llt.info() != Eigen::Success) {
      const double scale = std::max(ps.diagonal().cwiseAbs().maxCoeff(), std::numeric_limits<double>::min());
      const auto n = ps.rows();
      double eps = params_.jitter_rel;
      bool ok = false;
      for (int j = 0; j < params_.max_jitter_tries && !ok; ++j, eps *= 10.0) {
        const StateMat<N> pj = ps + eps * scale * StateMat<N>::Identity(n, n);
        llt.compute(pj);
        if (llt.info() == Eigen::Success) {
          ps = pj;
          ok = true;
        }
      }
      ++jitter_events_;
      if (!ok) return false;
    }
    const StateMat<N> l = llt.matrixL();
    const auto n = x.size();
    out.resize(n, 2 * n + 1);
    out.col(0) = x;
    for (Eigen::Index i = 0; i < n; ++i) {
      out.col(1 + i) = x + gamma_ * l.col(i);
      out.col(1 + n + i) = x - gamma_ * l.col(i);
    }
    if (p_used) *p_used = ps;
    return true;
  }

  // Table 3.1 steps 2–3: 𝒳* = f(𝒳), x̂⁻ = Σ Wm 𝒳*, P⁻ = Σ Wc (𝒳* − x̂⁻)(·)ᵀ + Q. f: StateVec<N> → StateVec<N>.
  // Returns false (state unchanged) if P cannot be factored or f returns a non-finite point.
  template <class F>
  bool predict(F&& f, const StateMat<N>& q) {
    SigmaMat xs;
    if (!sigma_points(x_, p_, xs)) return false;
    const auto ns = xs.cols();
    for (Eigen::Index i = 0; i < ns; ++i) {
      xs.col(i) = f(StateVec<N>(xs.col(i)));
      if (!xs.col(i).allFinite()) return false;
    }
    // Σ Wm 𝒳 written as 𝒳0 + Σ_{i≥1} Wi (𝒳i − 𝒳0) (ΣWm = 1): no cancellation of large weights at small α.
    StateVec<N> xm = StateVec<N>::Zero(x_.size());
    for (Eigen::Index i = 1; i < ns; ++i) xm += wi_ * (xs.col(i) - xs.col(0));
    xm += xs.col(0);
    StateMat<N> p = q;
    for (Eigen::Index i = 0; i < ns; ++i) {
      const StateVec<N> d = xs.col(i) - xm;
      p += weight_cov(i) * d * d.transpose();
    }
    x_ = xm;
    p_ = 0.5 * (p + p.transpose());
    return true;
  }

  // Table 3.1 steps 4–5 with the Joseph form above.
  UpdateReport update(const Measurement<N>& m, Chi2Gate* gate = nullptr) {
    UpdateReport rep = start_report(m);
    const auto reject = [&](RejectReason r) { return rejected(rep, r, gate); };
    if (const auto why = input_problem(m)) return reject(*why);  // before any arithmetic on y or R
    const int md = rep.dof;
    SigmaMat xs;
    StateMat<N> p_used;
    if (!sigma_points(x_, p_, xs, &p_used)) return reject(RejectReason::singular);
    const auto ns = xs.cols();
    MeasSigma ys(md, ns);
    for (Eigen::Index i = 0; i < ns; ++i) {
      const MeasVec yi = m.predict(StateVec<N>(xs.col(i)));
      if (yi.size() != md || !yi.allFinite()) return reject(RejectReason::model_invalid);
      ys.col(i) = yi;
    }
    MeasVec ym = MeasVec::Zero(md);  // (3.75), in the same deviation form as the predicted mean
    for (Eigen::Index i = 1; i < ns; ++i) ym += wi_ * (ys.col(i) - ys.col(0));
    ym += ys.col(0);
    MeasMat pyy = m.noise();                           // (3.76)
    GainMat<N> pxy = GainMat<N>::Zero(x_.size(), md);  // (3.77)
    for (Eigen::Index i = 0; i < ns; ++i) {
      const MeasVec dy = ys.col(i) - ym;
      const StateVec<N> dx = xs.col(i) - x_;
      pyy += weight_cov(i) * dy * dy.transpose();
      pxy += weight_cov(i) * dx * dy.transpose();
    }
    pyy = (0.5 * (pyy + pyy.transpose())).eval();
    const Eigen::LLT<MeasMat> lyy(pyy);
    if (lyy.info() != Eigen::Success) return reject(RejectReason::singular);
    const MeasVec nu = m.value() - ym;
    rep.nis = nu.dot(lyy.solve(nu));
    if (gate) {
      gate->test(rep.nis, rep.dof, rep);
      if (!rep.accepted) return rep;
    } else {
      rep.accepted = std::isfinite(rep.nis);
      if (!rep.accepted) return reject(RejectReason::singular);
      rep.threshold = std::numeric_limits<double>::infinity();
    }
    const GainMat<N> k = lyy.solve(pxy.transpose()).transpose();  // K = P_xy P_yy⁻¹ (3.78)
    // Statistical linearisation H̃ = P_xyᵀ P⁻⁻¹ and residual R̃ (see the header).
    const Eigen::LLT<StateMat<N>> lp(p_used);
    const MeasJac<N> ht = lp.solve(pxy).transpose();
    MeasMat rt = m.noise();
    for (Eigen::Index i = 0; i < ns; ++i) {
      const MeasVec e = ys.col(i) - ym - ht * (xs.col(i) - x_);
      rt += weight_cov(i) * e * e.transpose();
    }
    x_ += k * nu;                           // (3.79)
    p_ = joseph_update(p_used, k, ht, rt);  // = P⁻ − K P_yy Kᵀ (3.80)
    return rep;
  }

 private:
  UkfParams params_;
  StateVec<N> x_;
  StateMat<N> p_;
  double lambda_ = 0.0, gamma_ = 1.0, wm0_ = 0.0, wc0_ = 0.0, wi_ = 0.0;
  int jitter_events_ = 0;
};

}  // namespace ffsim::fsw::nav
