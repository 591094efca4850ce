#pragma once
// The book's numerical truth for the J2 relative-motion models, in curvilinear coordinates, and the
// element-driven Gim–Alfriend check against it. Shared by tests/unit/astro/relative/j2_models_test.cpp and
// `ffsim validate ch7-ga` (app/validate/astro_book_cases.cpp), so both compute the same numbers.
// Source: [Alfriend2010] Sec. 7.3.2 "Numerical evaluation", stages (i)–(iv): chief and deputy integrated in
//   ECI with a zonal (J2–J5) field (astro/force/gravity.hpp), differenced in the chief's LVLH frame with the
//   frame rate from the chief's zonal acceleration ((4.96)–(4.99), astro/frames/lvlh.hpp), then mapped to the
//   curvilinear state of Fig. 7.1: x = r1 − r0 (difference of radii), y = r0·φ (arc along the chief's circle
//   in its orbit plane, φ = atan2(y, r0 + x)), z = r0·ψ (arc normal to it, ψ = asin(z/r1)), and their time
//   derivatives in the chief's LVLH frame.
// Integration: fixed-step RK4 on the joint 12-state (chief and deputy errors correlated, so they cancel in
//   the difference), equal steps of at most max_step_s between calls (default 2 s ≈ 3900 per orbit at a =
//   8500 km: halving it changes the 1-day relative state of the Tables 7.1–7.2 case by < 1 mm).
// Units: m, m/s, s (seconds past the truth's epoch, t = 0 at construction). Valid: outside the Earth; zonal
//   terms only, no drag.
#include "astro/constants.hpp"
#include "astro/elements/orbital_elements.hpp"
#include "astro/relative/gim_alfriend.hpp"
#include "astro/relative/relative_model.hpp"
#include "astro/types.hpp"
#include "base/result.hpp"

namespace ffsim::astro::relative {

// LVLH Cartesian relative state [x y z ẋ ẏ ż] → the book's curvilinear one (Sec. 7.3.2, Fig. 7.1).
Vec6 lvlh_to_curvilinear(const StateEci& chief_eci, const Vec6& x_lvlh);

class ZonalCurvilinearTruth {
 public:
  // zonal_degree: 2..6 (J2…Jn) or < 2 for two-body; the book's truth is 5.
  ZonalCurvilinearTruth(const StateEci& chief_eci, const StateEci& deputy_eci, const EarthConstants& earth,
                        int zonal_degree = 5, double max_step_s = 2.0);
  // Integrates forward to t_s (≥ the last time reached) and returns the curvilinear relative state there.
  Vec6 advance_to(double t_s);

 private:
  using V12 = Eigen::Matrix<double, 12, 1>;
  Vec3 accel(const Vec3& r) const;
  V12 rhs(const V12& x) const;
  EarthConstants earth_;
  int degree_;
  double max_step_s_;
  V12 s_;
  double t_s_ = 0.0;
};

// The chief's Brouwer-mean reference (App. E, astro/elements/brouwer.hpp) from its osculating nonsingular
// elements at epoch, as GimAlfriendModel takes it.
Result<ChiefReference> mean_chief_reference(const elements::NonsingularElements& chief_osc,
                                            const EarthConstants& earth);

struct ElementDrivenErrors {
  Vec6 final_error = Vec6::Zero();  // GA − truth at duration_s, curvilinear [m m m m/s m/s m/s]
  double max_pos_m = 0.0;           // largest |position component error| over the samples
  double max_vel_mps = 0.0;         // largest |velocity component error| over the samples
};

// Gim–Alfriend driven by the deputy's differential osculating elements, as the book evaluates it (Sec. 7.3.2,
// Table 7.2: propagate_elements, (7.61)–(7.65) without Σ⁻¹(t0)), minus the J2–J5 curvilinear truth of the
// chief (osculating chief_osc) and the deputy (chief_osc + δæ, δæ = [δa δθ δi δq1 δq2 δΩ] m, rad, –), sampled
// every sample_s after t = 0 up to duration_s (a whole number of samples).
Result<ElementDrivenErrors> ga_elements_vs_zonal_truth(const GimAlfriendModel& ga,
                                                       const elements::NonsingularElements& chief_osc,
                                                       const Vec6& delta_elements,
                                                       const EarthConstants& earth, double duration_s,
                                                       double sample_s);

}  // namespace ffsim::astro::relative
