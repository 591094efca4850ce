#pragma once
// Chi-square innovation gating of every measurement, with rejections counted by reason.
// Source: normalised innovation squared NIS = νᵀ S⁻¹ ν, χ²-distributed with m = dim(y) degrees of freedom for
//   a consistent filter; accept NIS ≤ χ²_m(p) — [BarShalom2001] Sec. 5.4.2 (validation gate) and 5.4.3 (NIS).
// Quantile: computed here by inverting the regularised lower incomplete gamma function P(m/2, x/2) (series
//   for x < a + 1, Lentz continued fraction otherwise: [Press2007] Sec. 6.2), bisection to 1e-13 relative.
//   Accuracy is that of P (≈ 1e-14 with lgamma), far better than Wilson–Hilferty (several % at m = 1, p =
//   0.999), so the gate's false-rejection rate really is 1 − p. Tested against closed forms (m = 2: −2 ln(1 −
//   p); m = 1 at p = erf(3/√2): 9) and the tabulated quantiles of [Abramowitz1964] Table 26.8.
// Order: measurements whose y or R holds NaN or ±inf are rejected before any arithmetic (screen()), then the
//   filter computes ν and S and calls test(). `relaxed` multiplies the threshold by relaxed_scale (the settle
//   period after a chief change, issue 5 item 3). The gate is a small counter-holding object, never logs.
#include <array>
#include <cstdint>

#include "spacecraft/nav/filters/types.hpp"

namespace ffsim::fsw::nav {

// Inverse CDF of χ² with `dof` ≥ 1 degrees of freedom at probability p ∈ (0, 1).
double chi2_quantile(double p, int dof);
// Regularised lower incomplete gamma P(a, x), a > 0, x ≥ 0 (the χ² CDF is P(dof/2, x/2)).
double regularized_gamma_p(double a, double x);

enum class RejectReason : std::uint8_t {
  none,           // accepted
  non_finite,     // NaN or ±inf in y or R: rejected before any arithmetic
  model_invalid,  // h(x) or its Jacobian non-finite (e.g. range at coincidence), or an empty measurement
  singular,       // innovation covariance S not positive definite
  gated,          // NIS above the χ² threshold
};

struct RejectionCounts {
  std::uint64_t accepted = 0;
  std::uint64_t non_finite = 0;
  std::uint64_t model_invalid = 0;
  std::uint64_t singular = 0;
  std::uint64_t gated = 0;
  std::uint64_t rejected() const { return non_finite + model_invalid + singular + gated; }
  void record(RejectReason r);
};

// What one update did; the filters return it, the navigator aggregates it into diagnostics.
struct UpdateReport {
  bool accepted = false;
  RejectReason reason = RejectReason::none;
  int dof = 0;
  double nis = 0.0;        // νᵀ S⁻¹ ν (NaN when not computed)
  double threshold = 0.0;  // threshold in force (inf when ungated)
};

struct Chi2GateConfig {
  double probability = 0.999;  // a consistent measurement is accepted with this probability
  double relaxed_scale = 9.0;  // threshold multiplier in relaxed mode (a 3× wider gate in σ)
  bool enabled = true;         // false: only the non-finite screen is applied
};

class Chi2Gate {
 public:
  static constexpr int kMaxDof = kMaxMeasDim;
  explicit Chi2Gate(const Chi2GateConfig& cfg = {});

  // True if y and R are all finite; otherwise counts a non_finite rejection.
  bool screen(const MeasVec& y, const MeasMat& r);
  // Threshold for `dof` (1..kMaxDof), in the current mode.
  double threshold(int dof) const;
  // Accept or reject a computed NIS; counts the outcome. Fills report.nis/threshold/reason/accepted.
  void test(double nis, int dof, UpdateReport& report);
  // Count a rejection found by the filter itself (model_invalid, singular).
  void count(RejectReason r) { counts_.record(r); }

  void set_relaxed(bool relaxed) { relaxed_ = relaxed; }
  bool relaxed() const { return relaxed_; }
  const RejectionCounts& counts() const { return counts_; }
  void reset_counts() { counts_ = {}; }
  const Chi2GateConfig& config() const { return cfg_; }

 private:
  Chi2GateConfig cfg_;
  std::array<double, kMaxDof + 1> thresholds_{};  // index = dof
  bool relaxed_ = false;
  RejectionCounts counts_;
};

}  // namespace ffsim::fsw::nav
