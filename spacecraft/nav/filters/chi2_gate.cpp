#include "spacecraft/nav/filters/chi2_gate.hpp"

#include <cmath>
#include <limits>

#include "base/assert.hpp"

namespace ffsim::fsw::nav {
namespace {

constexpr double kEps = 1e-16;
constexpr int kMaxIter = 1000;

// P(a, x) by its series, x < a + 1: e^{−x} x^a / Γ(a) Σ x^n / (a (a+1) … (a+n)). [Press2007] (6.2.5)
double gamma_p_series(double a, double x) {
  double ap = a;
  double del = 1.0 / a;
  double sum = del;
  for (int n = 0; n < kMaxIter; ++n) {
    ap += 1.0;
    del *= x / ap;
    sum += del;
    if (std::fabs(del) < std::fabs(sum) * kEps) break;
  }
  return sum * std::exp(-x + a * std::log(x) - std::lgamma(a));
}

// Q(a, x) = 1 − P(a, x) by its continued fraction (modified Lentz), x ≥ a + 1. [Press2007] (6.2.7)
double gamma_q_cf(double a, double x) {
  constexpr double kTiny = 1e-300;
  double b = x + 1.0 - a;
  double c = 1.0 / kTiny;
  double d = 1.0 / b;
  double h = d;
  for (int i = 1; i < kMaxIter; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = b + an / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double del = d * c;
    h *= del;
    if (std::fabs(del - 1.0) < kEps) break;
  }
  return std::exp(-x + a * std::log(x) - std::lgamma(a)) * h;
}

}  // namespace

double regularized_gamma_p(double a, double x) {
  FFSIM_ASSERT(a > 0.0 && x >= 0.0, "regularized_gamma_p: a = {}, x = {}", a, x);
  if (x == 0.0) return 0.0;
  if (x < a + 1.0) return gamma_p_series(a, x);
  return 1.0 - gamma_q_cf(a, x);
}

double chi2_quantile(double p, int dof) {
  FFSIM_ASSERT(dof >= 1 && p > 0.0 && p < 1.0, "chi2_quantile: p = {}, dof = {}", p, dof);
  const double a = 0.5 * dof;
  auto cdf = [a](double x) { return regularized_gamma_p(a, 0.5 * x); };
  double lo = 0.0;
  double hi = dof + 10.0 * std::sqrt(2.0 * dof) + 10.0;
  while (cdf(hi) < p) hi *= 2.0;
  // Bisection: the CDF is monotone, so this converges unconditionally; 200 halvings exceed double precision.
  for (int i = 0; i < 200 && (hi - lo) > 1e-13 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (cdf(mid) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

void RejectionCounts::record(RejectReason r) {
  switch (r) {
    case RejectReason::none:
      ++accepted;
      break;
    case RejectReason::non_finite:
      ++non_finite;
      break;
    case RejectReason::model_invalid:
      ++model_invalid;
      break;
    case RejectReason::singular:
      ++singular;
      break;
    case RejectReason::gated:
      ++gated;
      break;
  }
}

Chi2Gate::Chi2Gate(const Chi2GateConfig& cfg) : cfg_(cfg) {
  FFSIM_ASSERT(cfg.probability > 0.0 && cfg.probability < 1.0 && cfg.relaxed_scale >= 1.0,
               "Chi2Gate: probability {} must be in (0, 1), relaxed_scale {} >= 1", cfg.probability,
               cfg.relaxed_scale);
  thresholds_[0] = 0.0;
  for (int m = 1; m <= kMaxDof; ++m) thresholds_[m] = chi2_quantile(cfg.probability, m);
}

bool Chi2Gate::screen(const MeasVec& y, const MeasMat& r) {
  // allFinite() only compares: no arithmetic on the measurement happens before this check.
  if (y.allFinite() && r.allFinite()) return true;
  counts_.record(RejectReason::non_finite);
  return false;
}

double Chi2Gate::threshold(int dof) const {
  FFSIM_ASSERT(dof >= 1 && dof <= kMaxDof, "Chi2Gate::threshold: dof {}", dof);
  if (!cfg_.enabled) return std::numeric_limits<double>::infinity();
  return relaxed_ ? thresholds_[dof] * cfg_.relaxed_scale : thresholds_[dof];
}

void Chi2Gate::test(double nis, int dof, UpdateReport& report) {
  report.dof = dof;
  report.nis = nis;
  report.threshold = threshold(dof);
  // A NaN NIS fails the comparison and is rejected as gated (it cannot come from finite y, R, x, P).
  report.accepted = nis <= report.threshold;
  report.reason = report.accepted ? RejectReason::none : RejectReason::gated;
  counts_.record(report.reason);
}

}  // namespace ffsim::fsw::nav
