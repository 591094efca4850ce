#pragma once
// GNSS measurement models: the absolute position(/velocity) fix, and the differenced fix of a deputy and its
// chief rotated into the chief's LVLH (the relative filter's GNSS observable).
// Source: absolute: y = [r; v]_ECI + v, H = I (or [I 0] position only) — [Alfriend2010] (3.53)–(3.55) with
//   the fix as the observable. Differenced: Δr = r_fix,own − r_fix,chief at the same epoch; in the chief's
//   LVLH ρ = C Δr and ρ̇ = C Δv − ω × ρ ([Alfriend2010] (4.96)–(4.99) via astro/frames/lvlh.hpp, C and ω from
//   the chief's *estimated* absolute state). Any error common to both receivers (the Gauss–Markov common
//   error of issue 5 item 2) cancels exactly in Δr; the independent white parts add: Σ = Σ_own + Σ_chief, and
//   R = J diag(Σ_p, Σ_v) Jᵀ with J = [[C, 0], [−[ω×]C, C]] (position-only: R = C Σ_p Cᵀ). h(x) = x[0:3] (or
//   x[0:6]), H = [I 0]: the differenced fix observes the relative state directly.
// Frame/units: ECI m, m/s in; LVLH (x radial, y along-track, z normal) m, m/s out.
// Validity: both fixes of the same epoch (the caller checks the time tags); |Δr| ≪ |r| so C from the chief's
//   estimate is adequate (a 1 m chief error rotates ρ by 1e-7 rad).
#include "astro/types.hpp"
#include "spacecraft/nav/filters/measurement.hpp"

namespace ffsim::fsw::nav {

// A receiver fix as the receiver gives it (idl GnssFix).
struct GnssFix {
  bool valid = false;
  double t_s = 0.0;
  astro::Vec3 pos_eci_m = astro::Vec3::Zero();
  astro::Vec3 vel_eci_mps = astro::Vec3::Zero();
};

struct GnssNoise {
  double sigma_pos_m = 0.5;     // white, per axis per receiver (issue 5 item 2)
  double sigma_vel_mps = 0.05;  // white, per axis per receiver (used only with use_velocity)
  bool use_velocity = false;
};

// Absolute fix on a 6-state [r; v] ECI filter.
class GnssAbsolute final : public Measurement<6> {
 public:
  // sigma_pos_m here is the fix's total per-axis error (white ⊕ common) as the absolute filter sees it.
  GnssAbsolute(const GnssFix& fix, const GnssNoise& noise);
  MeasVec predict(const StateVec<6>& x) const override { return x.head(dim()); }
  MeasJac<6> jacobian(const StateVec<6>&) const override;
};

// Differenced fix in the chief's LVLH: observes x[0:3] (and x[3:6] with use_velocity). Works for any N ≥ 6.
template <int N>
class DifferencedGnss final : public Measurement<N> {
 public:
  DifferencedGnss(const MeasVec& y, const MeasMat& r) : Measurement<N>(y, r) {}
  MeasVec predict(const StateVec<N>& x) const override { return x.head(this->dim()); }
  MeasJac<N> jacobian(const StateVec<N>&) const override {
    MeasJac<N> h = MeasJac<N>::Zero(this->dim(), N);
    for (int i = 0; i < this->dim(); ++i) h(i, i) = 1.0;
    return h;
  }
};

// y and R of the differenced fix. chief_accel_eci: the chief's acceleration for ω_x (nullptr: ω_x = 0), as in
// astro::frames::eci_to_lvlh.
struct DifferencedFix {
  MeasVec y;
  MeasMat r;
};
DifferencedFix difference_fixes(const GnssFix& own, const GnssFix& chief, const astro::StateEci& chief_est,
                                const astro::Vec3* chief_accel_eci, const GnssNoise& own_noise,
                                const GnssNoise& chief_noise);

template <int N>
DifferencedGnss<N> make_differenced_gnss(const GnssFix& own, const GnssFix& chief,
                                         const astro::StateEci& chief_est, const astro::Vec3* chief_accel_eci,
                                         const GnssNoise& own_noise, const GnssNoise& chief_noise) {
  const DifferencedFix d = difference_fixes(own, chief, chief_est, chief_accel_eci, own_noise, chief_noise);
  return DifferencedGnss<N>(d.y, d.r);
}

}  // namespace ffsim::fsw::nav
