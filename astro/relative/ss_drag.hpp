#pragma once
// Drag-augmented Schweighart–Sedwick relative motion of [Reid2009]: circular reference (Ch. 2) and small-
// eccentricity reference (Ch. 4).
// Source (digest shared/research/seed-000-reid-drag.md): circular M ẍ + C ẋ + K x = f, K (2.85), C (2.86), σ̂
// = n̂c −
//   ω̂e cos i (2.69), ς̂ = ω̂e sin i (2.70), with the (2.71) prefactor corrected (the printed extra d/r
//   double-counts; (2.74), (2.85)–(2.86) agree with the fix); dimensional form ẍ + n0 C ẋ + n0² K x = n0² d
//   f. Small-e model (4.103)–(4.115): C_e (4.107), K_e (4.108) with K_e(2,1) = +θ̈/n² + σ̃2/β_D (the thesis
//   prints −θ̈/n²: sign error of (4.1), errata), σ̃1, σ̃2 (4.101)–(4.102), θ̈ (4.100), f_e (4.109); chief mean
//   elements propagated with the J2 + drag secular rates (4.38) (Ω̇, ω̇, Ṁ with (Re/a)² as the thesis writes
//   them), s (4.46), s̃ (4.49).
// Parameters: dimensionless ballistic terms 1/β = ρ (C_D A/m) r_ref (2.47) (r_ref → a in Ch. 4), held
//   constant over a prediction (the thesis re-evaluates ρ per spacecraft; callers refresh the model as the
//   density changes).
// Frame: LVLH of the mean reference; state [x y z ẋ ẏ ż] in m, m/s; native state mean.
// Valid: |ρ| ≪ r, e ≲ 5e-3 for the small-e model, 1/β ≪ 1; the circular model assumes equal β and density for
//   both spacecraft (no differential-drag forcing; use the small-e model with e = 0 for β_D ≠ β_C). The
//   cross-track J2 forcing 2lq cos(qt + φ) of SS is included in the circular model's propagate() (not in
//   stm()). The Ch. 4 z stiffness (3c² − 2) gives a cross-track frequency n√(1 + 3s) instead of SS's k
//   (digest §2.9 note).
#include <string_view>

#include "astro/relative/relative_model.hpp"
#include "astro/relative/ss_j2.hpp"

namespace ffsim::astro::relative {

// 1/β = ρ (C_D A/m) r (2.47).
inline double ss_inv_beta(double density_kgpm3, double cd_area_over_mass_m2pkg, double r_m) {
  return density_kgpm3 * cd_area_over_mass_m2pkg * r_m;
}

// Circular (Ch. 2): dimensionless K(θ), C (2.85)–(2.86), per unit τ = n0 t.
struct SsDragCircularMatrices {
  Mat3 k, c;
};
SsDragCircularMatrices ss_drag_circular_matrices(const SsConstants& ss, double inv_beta,
                                                 double omega_earth_radps, double theta_rad);

class SsDragCircularModel final : public RelativeModel {
 public:
  SsDragCircularModel(const ChiefReference& chief, double inv_beta, double max_step_s = 10.0);
  std::string_view name() const override { return "ss-drag-circular"; }
  NativeState native_state() const override { return NativeState::mean_lvlh; }
  Result<Vec6> propagate(const Vec6& x0_lvlh, double t0_s, double t1_s) const override;
  Result<Mat6> stm(double t0_s, double t1_s) const override;
  Mat6 system_matrix(double t_s) const;  // dimensional A(t)

 private:
  ChiefReference chief_;
  SsJ2Model ss_;
  double inv_beta_, max_step_s_;
};

// Small-e (Ch. 4) parameters: chief and deputy ballistic terms 1/β_C, 1/β_D (with r → a).
struct SsDragEccentricParams {
  double inv_beta_chief = 0.0;
  double inv_beta_deputy = 0.0;
};
// Mean-element secular rates of the reference (4.38): [ȧ ė i̇ Ω̇ ω̇ Ṁ] in m/s, 1/s, rad/s.
Vec6 ss_drag_secular_rates(double a_m, double e, double i_rad, double inv_beta_chief,
                           const EarthConstants& earth);

class SsDragEccentricModel final : public RelativeModel {
 public:
  SsDragEccentricModel(const ChiefReference& chief, const SsDragEccentricParams& p, double max_step_s = 10.0);
  std::string_view name() const override { return "ss-drag-eccentric"; }
  NativeState native_state() const override { return NativeState::mean_lvlh; }
  Result<Vec6> propagate(const Vec6& x0_lvlh, double t0_s, double t1_s) const override;
  Result<Mat6> stm(double t0_s, double t1_s) const override;
  // A(t) and W(t) of Ẋ = A X + W (4.112)–(4.115) for the mean reference elements [a e i Ω ω M].
  void system(const Vec6& chief_mean, Mat6& a, Vec6& w) const;
  Vec6 chief_mean_at(double t_s) const;  // [a e i Ω ω M] propagated from epoch with (4.38)

 private:
  ChiefReference chief_;
  SsDragEccentricParams p_;
  double max_step_s_;
};

}  // namespace ffsim::astro::relative
