#pragma once
// Schweighart–Sedwick (2002) linearised J2 relative motion about a circular reference orbit, as used by
// [Reid2009]. Source: [Reid2009] (2.4)–(2.7), App. B (B.4)–(B.17) (digest
// shared/research/seed-000-reid-drag.md §2.3):
//   ẍ − 2(nc)ẏ − (5c² − 2)n² x = 0,  ÿ + 2(nc)ẋ = 0   (relative: the J2 forcing of (2.4)–(2.5) cancels),
//   (2.78)–(2.79) z = (m + l t) sin(q t + φ) cross-track (SS 2002 closed form; q, l from (B.8)–(B.15)) n =
//   √(μ/r³), s = (3J2Re²/(8r²))(1 + 3cos 2i), c = √(1 + s), k = nc + (3/2)nJ2(Re/r)²cos² i (B.4)–(B.7);
//   drift-free ICs (B.16)–(B.17) with P = (3/4)(n²/k) J2 (Re²/r) sin² i (printed without /k: dimension error,
//   errata table of the digest). (B.8)–(B.9) assume the chief at its ascending node; here δi, δΩ are
//   recovered from (z0, ż0) at the chief's argument of latitude θ0 = k (t0 − epoch) + θ_epoch (the same at θ0
//   = 0).
// Frame: LVLH about the SS reference (x radial, y along-track, z normal); state [x y z ẋ ẏ ż] in m, m/s;
//   native state mean (the SS reference is a mean circular orbit, not the osculating chief).
// Valid: near-circular chief, |ρ| ≪ r, J2 only; the cross-track solution is not linear in the state (q, l
//   depend on the direction of (δi, δΩ)), so stm() returns the in-plane SS block and the l = 0, q = k
//   cross-track oscillator; propagate() uses the full q, l.
#include <string_view>

#include "astro/relative/relative_model.hpp"

namespace ffsim::astro::relative {

struct SsConstants {
  double n_radps, s, c, k_radps;  // (B.4)–(B.7)
  double raan_dot_radps;          // Ω̇ of the reference, (B.12)
  double p_mps;                   // P of (B.17), corrected
  double r_ref_m, i_ref_rad;
};
SsConstants ss_constants(double r_ref_m, double i_ref_rad, const EarthConstants& earth);
// Cross-track frequency and secular amplitude (q, l) of a deputy displaced by (δi, δΩ) from the reference,
// (B.10)–(B.15); δΩ = Ω_deputy − Ω_reference (the sign of (B.9)'s ΔΩ0 is the opposite, see the .cpp).
struct SsCrossTrack {
  double q_radps, l_mps;
};
SsCrossTrack ss_cross_track(const SsConstants& k, double di_rad, double draan_rad,
                            const EarthConstants& earth);
// J2 forcing of ONE spacecraft relative to the SS reference (B.1)–(B.2) at the reference's argument of
// latitude θ = k t: [f_x, f_y, 0] in m/s² (cancels in the relative equations; a spacecraft started on the
// reference needs ẏ0 = P of (B.17) to stay bounded, digest §5 check 10).
Vec3 ss_reference_forcing(const SsConstants& k, const EarthConstants& earth, double theta_rad);
// In-plane system matrix (relative) and the full 6×6 with the q = k cross-track oscillator.
Mat6 ss_system_matrix(const SsConstants& k);
// Drift-free relative ICs (B.16)–(B.17): ẋ0 = y0 n (1 − s)/(2c), ẏ0 = −2ncx0 (+P for a single spacecraft
// w.r.t. the reference: relative_to_reference = true).
Vec6 ss_drift_free(const Vec6& x_lvlh, const SsConstants& k, bool relative_to_reference = false);

// SS's reference for a chief given by Brouwer-mean elements (ā, ī): the same elements with a_m = r̄, the
// orbit-averaged radius r̄ = ā [1 + (3/4) J (1 − 3 cos² ī)], J = J2 (Re/ā)² ([Alfriend2010] (7.148a) averaged
// over θ̄). r_ref in (B.4)–(B.7) is the radius of the reference circle, not a semimajor axis: with r_ref = r̄,
// k (B.7) equals the mean argument-of-latitude rate θ̄̇ = n̄ [1 − (3/2) J (1 − 4 cos² ī)] (7.149) to first
// order in J2; with r_ref = ā it is off by (9/8) n̄ J (1 − 3 cos² ī) (6.7e-7 rad/s at ā = 7100 km, ī = 70°),
// and the relative in-plane and cross-track phases slip against the truth at that rate.
ChiefReference ss_reference_from_mean(const ChiefReference& chief_mean);

// SS start from Brouwer-mean differential elements (issue 19 item 1): x_mean = Σ̄ δǣ, the two-body LVLH image
// of δǣ about the mean chief, gives the positions and ẋ0, ż0; ẏ0 follows SS's own in-plane kinematics,
// ẏ0 = C − 2nc x0 with C = −(3/2) n δā / (1 − 4c²/(2 − c²)): a zero-mean radial ellipse has no drift
// ((B.17), relative form) and the mean along-track rate is −(3/2) n δā, mean x = δā (two-body values).
// The two-body ẏ0 = −2 n x0 − (3/2) n δā instead leaves 2n(c − 1)x0 and, with r_ref = r̄, an O(J2 x0) drift.
// SS has no δi → along-track coupling: a J2-matched δā (7.140) is seen as a drift of −(3/2) n δā.
Vec6 ss_start_from_mean_lvlh(const Vec6& x_mean, double da_m, const SsConstants& k);

class SsJ2Model final : public RelativeModel {
 public:
  // chief.a_m is the reference radius, chief.i_rad its inclination; θ at epoch from
  // chief.arg_latitude_at_epoch_rad().
  explicit SsJ2Model(const ChiefReference& chief);
  std::string_view name() const override { return "schweighart-sedwick"; }
  NativeState native_state() const override { return NativeState::mean_lvlh; }
  Result<Vec6> propagate(const Vec6& x0_lvlh, double t0_s, double t1_s) const override;
  Result<Mat6> stm(double t0_s, double t1_s) const override;
  const SsConstants& constants() const { return k_; }
  double theta_at(double t_s) const;  // reference argument of latitude θ = θ_epoch + k (t − epoch)

 private:
  ChiefReference chief_;
  SsConstants k_;
};

}  // namespace ffsim::astro::relative
