#pragma once
// Inter-satellite-link range and range-rate, to the chief or to a non-chief partner, for the relative filter.
// Source: geometry of astro/range/range.hpp (R = |ρ|, Ṙ = ρ·ρ̇/R and partials; identical in ECI and LVLH),
//   digest shared/research/seed-001-book-ch11-14.md §2.8: y_R = |ρ| + b + v_R, y_Ṙ = ρ̂·ρ̇ + v_Ṙ.
// Emitter/receiver/time tag: an instantaneous two-way range at the step's epoch (light time < 2e-5 s at 5 km,
//   neglected). ρ = x_own − x_partner in the chief's LVLH; the chief is the origin (x_partner = 0).
// Bias: when bias_index ≥ 0 the range row adds the state x[bias_index] (the own instrument's range bias);
//   ranges measured by another spacecraft carry its bias instead, which the caller may add as extra variance.
// Partner j ≠ chief (issue 5 item 1): x_j is j's own relative estimate, its covariance P_j added to R through
//   the partials w.r.t. j's state: R = R_0 + J_j P_j J_jᵀ, J_j = ∂[R; Ṙ]/∂x_j at (x_j, own prior estimate).
// Units: m, m/s. Validity: R > min_range_m (astro's range_and_rate), else predict() returns NaN and the
//   filter rejects the measurement (model_invalid).
#include <cstdint>
#include <limits>

#include "astro/range/range.hpp"
#include "astro/types.hpp"
#include "spacecraft/nav/filters/measurement.hpp"

namespace ffsim::fsw::nav {

// One link's raw observation (idl RangeLink / RawRange).
struct RangeObservation {
  std::uint32_t partner_id = 0;
  bool range_valid = false;
  bool rate_valid = false;
  double range_m = 0.0;
  double range_rate_mps = 0.0;
};

struct IslNoise {
  double sigma_range_m = 0.05;      // issue 5 item 2
  double sigma_rate_mps = 0.5e-3;   // 0.5 mm/s
  double extra_range_var_m2 = 0.0;  // e.g. an unmodelled (foreign) bias, treated as white
};

// y = [range; range-rate] of the valid parts of a link, and their noise R (diagonal).
inline MeasVec link_value(const RangeObservation& obs) {
  MeasVec y((obs.range_valid ? 1 : 0) + (obs.rate_valid ? 1 : 0));
  int row = 0;
  if (obs.range_valid) y(row++) = obs.range_m;
  if (obs.rate_valid) y(row++) = obs.range_rate_mps;
  return y;
}
inline MeasMat link_noise(const RangeObservation& obs, const IslNoise& n) {
  const int m = (obs.range_valid ? 1 : 0) + (obs.rate_valid ? 1 : 0);
  MeasMat r = MeasMat::Zero(m, m);
  int row = 0;
  if (obs.range_valid) {
    r(row, row) = n.sigma_range_m * n.sigma_range_m + n.extra_range_var_m2;
    ++row;
  }
  if (obs.rate_valid) r(row, row) = n.sigma_rate_mps * n.sigma_rate_mps;
  return r;
}

template <int N>
class IslRange final : public Measurement<N> {
 public:
  // Link to the chief (the origin of the LVLH frame).
  static IslRange to_chief(const RangeObservation& obs, const IslNoise& noise, int bias_index) {
    return IslRange(obs, noise, bias_index, astro::Vec6::Zero());
  }
  // Link to partner j with relative estimate (x_j, P_j) in the same chief LVLH; J_j at x_own_prior.
  // partner_cov_scale multiplies P_j's contribution (relative_navigator.cpp counts it more than once).
  static IslRange to_partner(const RangeObservation& obs, const IslNoise& noise, int bias_index,
                             const astro::Vec6& x_j, const astro::Mat6& p_j, const StateVec<N>& x_own_prior,
                             double partner_cov_scale = 1.0) {
    IslRange m(obs, noise, bias_index, x_j);
    const auto g = astro::range::range_and_rate(x_j, astro::Vec6(x_own_prior.template head<6>()));
    if (!g) {
      m.r_.fill(std::numeric_limits<double>::quiet_NaN());  // coincident: rejected as non-finite
      return m;
    }
    Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor, 2, 6> jj(m.dim(), 6);
    int row = 0;
    if (m.use_range_) jj.row(row++) = g->d_range_d_state1;
    if (m.use_rate_) jj.row(row++) = g->d_rate_d_state1;
    m.r_ += partner_cov_scale * (jj * p_j * jj.transpose());
    return m;
  }

  // j's share of the first row's variance (range if valid, else range-rate): J_j P_j J_jᵀ; NaN when the
  // geometry cannot be evaluated.
  static double partner_share(const RangeObservation& obs, const astro::Vec6& x_j, const astro::Mat6& p_j,
                              const StateVec<N>& x_own) {
    const auto g = astro::range::range_and_rate(x_j, astro::Vec6(x_own.template head<6>()));
    if (!g) return std::numeric_limits<double>::quiet_NaN();
    const auto& row = obs.range_valid ? g->d_range_d_state1 : g->d_rate_d_state1;
    return (row * p_j * row.transpose())(0, 0);
  }

  MeasVec predict(const StateVec<N>& x) const override {
    MeasVec h(this->dim());
    const auto g = astro::range::range_and_rate(partner_, astro::Vec6(x.template head<6>()));
    if (!g) return MeasVec::Constant(this->dim(), std::numeric_limits<double>::quiet_NaN());
    int row = 0;
    if (use_range_) h(row++) = g->range_m + (bias_index_ >= 0 ? x(bias_index_) : 0.0);
    if (use_rate_) h(row++) = g->range_rate_mps;
    return h;
  }
  MeasJac<N> jacobian(const StateVec<N>& x) const override {
    MeasJac<N> hj = MeasJac<N>::Zero(this->dim(), N);
    const auto g = astro::range::range_and_rate(partner_, astro::Vec6(x.template head<6>()));
    if (!g) return MeasJac<N>::Constant(this->dim(), N, std::numeric_limits<double>::quiet_NaN());
    int row = 0;
    if (use_range_) {
      hj.row(row).template head<6>() = g->d_range_d_state2;
      if (bias_index_ >= 0) hj(row, bias_index_) = 1.0;
      ++row;
    }
    if (use_rate_) hj.row(row).template head<6>() = g->d_rate_d_state2;
    return hj;
  }
  bool uses_range() const { return use_range_; }
  bool uses_rate() const { return use_rate_; }

 private:
  IslRange(const RangeObservation& obs, const IslNoise& noise, int bias_index, const astro::Vec6& partner)
      : Measurement<N>(link_value(obs), link_noise(obs, noise)),
        partner_(partner),
        bias_index_(bias_index),
        use_range_(obs.range_valid),
        use_rate_(obs.rate_valid) {}
  astro::Vec6 partner_;
  int bias_index_;
  bool use_range_;
  bool use_rate_;
};

}  // namespace ffsim::fsw::nav
