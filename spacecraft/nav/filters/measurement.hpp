#pragma once
// The one measurement interface both filters use (STYLE §1, Orekit habit: value + σ in, prediction + partials
// out). A measurement carries its observed value y and noise covariance R, and predicts h(x) (both filters)
// and H = ∂h/∂x at x (the EKF only; the UKF maps sigma points through h). Source: [Alfriend2010]
// (3.53)–(3.55). A model that cannot be evaluated at x (e.g. a range at coincidence) returns a non-finite h;
// the filters reject it (RejectReason::model_invalid) instead of fusing it.
#include <limits>
#include <optional>

#include "spacecraft/nav/filters/chi2_gate.hpp"
#include "spacecraft/nav/filters/types.hpp"

namespace ffsim::fsw::nav {

template <int N>
class Measurement {
 public:
  Measurement(const MeasVec& y, const MeasMat& r) : y_(y), r_(r) {}
  virtual ~Measurement() = default;

  const MeasVec& value() const { return y_; }  // y
  const MeasMat& noise() const { return r_; }  // R
  int dim() const { return static_cast<int>(y_.size()); }

  virtual MeasVec predict(const StateVec<N>& x) const = 0;      // h(x)
  virtual MeasJac<N> jacobian(const StateVec<N>& x) const = 0;  // H(x)

 protected:
  MeasVec y_;
  MeasMat r_;
};

// The opening both filters' updates share: a report for m (NIS not yet computed), rejections counted on the
// gate, and the screen applied before any arithmetic on y or R.
template <int N>
UpdateReport start_report(const Measurement<N>& m) {
  UpdateReport rep;
  rep.dof = m.dim();
  rep.nis = std::numeric_limits<double>::quiet_NaN();
  return rep;
}
inline UpdateReport rejected(UpdateReport rep, RejectReason why, Chi2Gate* gate) {
  rep.reason = why;
  if (gate) gate->count(why);
  return rep;
}
template <int N>
std::optional<RejectReason> input_problem(const Measurement<N>& m) {
  if (!m.value().allFinite() || !m.noise().allFinite()) return RejectReason::non_finite;
  if (m.dim() < 1 || m.dim() > kMaxMeasDim) return RejectReason::model_invalid;
  return std::nullopt;
}

// Joseph-form covariance update (I − KH) P (I − KH)ᵀ + K R Kᵀ ([Alfriend2010] (3.62)), symmetrised. The
// product is associated as A = P − K(HP), then A − (AHᵀ)Kᵀ: the same matrix as forming I − KH, with O(n²m)
// operations instead of O(n³) — what makes the joint formation filter (n = 22 for four spacecraft) cheap.
template <int N>
StateMat<N> joseph_update(const StateMat<N>& p, const GainMat<N>& k, const MeasJac<N>& h, const MeasMat& r) {
  const StateMat<N> a = p - k * (h * p);
  const StateMat<N> j = a - (a * h.transpose()) * k.transpose() + k * r * k.transpose();
  return 0.5 * (j + j.transpose());
}

// y = H x + v: the linear-Gaussian case (AC-34) and any direct state observation.
template <int N>
class LinearMeasurement final : public Measurement<N> {
 public:
  LinearMeasurement(const MeasVec& y, const MeasJac<N>& h, const MeasMat& r) : Measurement<N>(y, r), h_(h) {}
  MeasVec predict(const StateVec<N>& x) const override { return h_ * x; }
  MeasJac<N> jacobian(const StateVec<N>&) const override { return h_; }

 private:
  MeasJac<N> h_;
};

}  // namespace ffsim::fsw::nav
