#pragma once
// Gim–Alfriend J2 state-transition matrix for an elliptic chief (geometric method).
// Source: [Alfriend2010] Sec. 7.3.2: Φ_J2(t, t0) = Σ(t) D(t) φ̄(t, t0) D⁻¹(t0) Σ⁻¹(t0) (7.65) (osculating
//   relative state), mean-state form (7.66); φ̄ from the secular J2 propagation of mean nonsingular elements
//   (7.103)–(7.114) with q1, q2 rotated by Δω (signs of (7.109) per App. D, errata table
//   seed-001-book-ch6-8.md §6); D = ∂æ/∂ǣ of App. E (astro/elements/brouwer.hpp); Σ the element → LVLH map.
// Implementation (digest §2.3.2 advice): Σ(t)D(t)φ̄(t, t0) = ∂x(t)/∂δǣ(t0) is built as ONE central-difference
//   Jacobian of the exact composition "chief mean + δǣ → secular J2 propagation → mean → osculating (App. E)
//   → ECI (astro/elements) → chief LVLH with the J2 frame rate (astro/frames/lvlh.hpp)"; Φ = J(t1) J(t0)⁻¹.
//   D(t) (App. F) is the central-difference Jacobian of App. E alone. Steps 1e-7 (a: 1e-7·a): truncation
//   ~1e-14, ECI round-off ~1e-9 relative. Cartesian and curvilinear coordinates agree to first order, so
//   this is also the curvilinear form of the GA STM (compare it with a curvilinear truth, as the book does).
// Two entry points: propagate()/stm() act on a relative state (7.65); propagate_elements() is the geometric
//   method as the book evaluates it (Sec. 7.3.2 "Numerical evaluation", Table 7.2): the deputy is given by
//   its differential osculating elements δæ(t0), and x(t) = Σ(t) D(t) φ̄(t, t0) D⁻¹(t0) δæ(t0) (7.61)–(7.64).
//   The difference matters: the linear Σ⁻¹(t0) of (7.65) drops the O(ρ²/a) second-order part of δa (the
//   energy of the relative velocity and of the out-of-plane offset), and a δa error drifts along-track at
//   (3/2)n·δa per unit time. Tables 7.1–7.2 case (ρ ≈ 560 m, a = 8500 km): 4.6 cm of δā, ≈ 4 m along-track
//   after one day against < 1 m for the element-driven form (tests/unit/astro/relative/j2_models_test.cpp).
// Elements: δǣ = [δa δθ δi δq1 δq2 δΩ] mean nonsingular (book 2.4); state LVLH [x y z ẋ ẏ ż] m, m/s; native
//   state osculating (mean_state = true gives (7.66): no mean → osculating step, D = I).
// Valid: elliptic chief, i0 not near 0 (nonsingular set singular there), first order in J2 and in the
//   separation (the residual after a day is second order in it: ≈ 2 m at 9.4 km along-track, e = 0.1);
//   within ~0.2° of the critical inclination the App. E regularisation degrades it (book Fig. 7.8).
#include <string_view>

#include "astro/elements/orbital_elements.hpp"
#include "astro/relative/relative_model.hpp"

namespace ffsim::astro::relative {

class GimAlfriendModel final : public RelativeModel {
 public:
  // chief: MEAN classical elements at epoch (e.g. from astro/elements/brouwer.hpp osculating_to_mean).
  explicit GimAlfriendModel(const ChiefReference& chief_mean, bool mean_state = false, bool j2_on = true);
  std::string_view name() const override { return "gim-alfriend"; }
  NativeState native_state() const override {
    return mean_state_ ? NativeState::mean_lvlh : NativeState::osculating_lvlh;
  }
  Result<Vec6> propagate(const Vec6& x0_lvlh, double t0_s, double t1_s) const override;
  Result<Mat6> stm(double t0_s, double t1_s) const override;
  // J(t) = ∂x(t)/∂δǣ(t_ref) with δǣ applied at t_ref (7.61)–(7.64); the Σ·D·φ̄ product of (7.65).
  Result<Mat6> element_jacobian(double t_ref_s, double t_s) const;
  // D(t) = ∂æ/∂ǣ (7.63)–(7.64), App. F, at the chief's mean elements at t_s; the identity for mean_state.
  Result<Mat6> mean_to_osculating_jacobian(double t_s) const;
  // The geometric method from the deputy's differential elements at t0 (osculating, or mean if mean_state):
  // x(t1) = Σ(t1) D(t1) φ̄(t1, t0) D⁻¹(t0) δæ(t0), δæ = [δa δθ δi δq1 δq2 δΩ] in m, rad, –.
  Result<Vec6> propagate_elements(const Vec6& delta_elements_t0, double t0_s, double t1_s) const;
  // Mean nonsingular elements of the chief at t_s (secular J2 propagation from epoch).
  Result<elements::NonsingularElements> chief_mean_at(double t_s) const;

 private:
  Result<elements::NonsingularElements> propagate_mean(const elements::NonsingularElements& m,
                                                       double dt_s) const;
  Result<Vec6> relative_state(const elements::NonsingularElements& chief_mean,
                              const elements::NonsingularElements& deputy_mean) const;
  ChiefReference chief_;
  EarthConstants earth_;
  bool mean_state_;
  elements::NonsingularElements mean0_;
};

}  // namespace ffsim::astro::relative
