#pragma once
// Linear-quadratic regulators for formation keeping: algebraic Riccati equations solved here (no external
// control library), and a sampled impulsive DLQR keeper with a deadband.
// Source: [Alfriend2010] Sec. 3.7 (LQR (3.86)–(3.91), DLQR with K = (R + BᵀSB)⁻¹ BᵀSA; digest
//   seed-001-book-ch1-5.md §3.7, AC-33); Sec. 10.1.2 LQR on the J2-modified CW model (10.15)–(10.22), with
//   K from the plain CW ARE (L5806); Sec. 10.2 DLQR with impulses: A_d = e^{AΔT} (10.23), B_d = A_d B
//   (10.24), Δv(i) = −K (x(i) − x_r(i)) (10.25). Digest AC10-5 gives the regression gains.
// Numerics: continuous ARE by the matrix sign function of the Hamiltonian [A −BR⁻¹Bᵀ; −Q −Aᵀ] with
//   determinant scaling (Roberts 1971 / Byers 1987), then Newton–Kleinman refinement (Kleinman 1968) with
//   Kronecker-form Lyapunov solves; discrete ARE by the structure-preserving doubling algorithm (Chu, Fan,
//   Lin 2005), then Hewer refinement with Kronecker-form Stein solves. Both report the residual.
// Units: whatever the caller's model uses (m, m/s, s for the relative-motion models).
// Validity: (A, B) stabilisable, (A, Q^½) detectable, R > 0; dense Kronecker solves: state size ≲ 12.
#include <Eigen/Core>
#include <initializer_list>
#include <optional>

#include "astro/types.hpp"
#include "base/result.hpp"
#include "spacecraft/control/thruster.hpp"

namespace ffsim::fsw::control {

struct RiccatiSolution {
  Eigen::MatrixXd P;               // stabilising solution
  Eigen::MatrixXd K;               // gain: u = −K x
  double residual = 0.0;           // ‖ARE(P)‖_F
  double relative_residual = 0.0;  // ‖ARE(P)‖_F / (sum of the Frobenius norms of its terms)
  int iterations = 0;              // sign-function or doubling iterations (plus refinement steps)
};

struct RiccatiOptions {
  int max_iterations = 100;
  double tolerance = 1e-14;  // relative change that stops the sign / doubling iteration
  int refinement_steps = 3;  // Newton–Kleinman / Hewer steps after it
};

// AᵀP + PA − PBR⁻¹BᵀP + Q = 0, K = R⁻¹BᵀP.
Result<RiccatiSolution> solve_care(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                   const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                                   const RiccatiOptions& opt = {});
// AᵀPA − P − AᵀPB(R + BᵀPB)⁻¹BᵀPA + Q = 0, K = (R + BᵀPB)⁻¹BᵀPA.
Result<RiccatiSolution> solve_dare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                   const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                                   const RiccatiOptions& opt = {});
double care_residual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                     const Eigen::MatrixXd& R, const Eigen::MatrixXd& P);
double dare_residual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                     const Eigen::MatrixXd& R, const Eigen::MatrixXd& P);

// Impulse-input discretisation (10.23)–(10.24): A_d = e^{AΔT}, B_d = A_d B (the Δv enters the velocities
// at the start of the interval). B selects the controlled velocity axes (6×m).
struct DiscreteModel {
  Eigen::MatrixXd Ad, Bd;
};
DiscreteModel discretize_impulsive(const astro::Mat6& A, const Eigen::MatrixXd& B, double dt_s);

// Input matrix [0; I] restricted to the LVLH axes in `axes` (0 radial, 1 along-track, 2 normal).
Eigen::MatrixXd velocity_input_matrix(std::initializer_list<int> axes);

struct DlqrConfig {
  double sample_s = 0.0;    // ΔT between impulses (book: 2π/(3n0), three per orbit)
  Eigen::MatrixXd Q;        // 6×6
  Eigen::MatrixXd R;        // m×m (m = number of axes)
  bool no_radial = true;    // axes {1, 2} (book Sec. 10.1.2/10.2) or {0, 1, 2}
  double deadband_m = 0.0;  // no burn while ‖r − r_ref‖ < deadband_m
  ThrusterConfig thruster;  // min impulse bit: a smaller Δv is not fired (it is not carried: the
                            // next sample's feedback sees the error)
};

// Sampled DLQR keeper on a linear relative model (CW (5.13) or SS-J2 (astro/relative/ss_j2.hpp)).
class DlqrKeeper {
 public:
  static Result<DlqrKeeper> create(const astro::Mat6& A_continuous, const DlqrConfig& cfg,
                                   const RiccatiOptions& opt = {});
  // Δv (LVLH: radial, along-track, normal) at a sample: −K (x − x_ref) (10.25), or nothing inside the
  // deadband or below the minimum impulse bit.
  std::optional<astro::Vec3> command(const astro::Vec6& x_lvlh, const astro::Vec6& x_ref_lvlh,
                                     double mass_kg) const;
  const Eigen::MatrixXd& gain() const { return sol_.K; }
  const RiccatiSolution& riccati() const { return sol_; }
  const DiscreteModel& model() const { return dm_; }
  // Spectral radius of A_d − B_d K (< 1: stable).
  double closed_loop_spectral_radius() const;

 private:
  DlqrKeeper(DlqrConfig cfg, DiscreteModel dm, RiccatiSolution sol)
      : cfg_(std::move(cfg)), dm_(std::move(dm)), sol_(std::move(sol)) {}
  DlqrConfig cfg_;
  DiscreteModel dm_;
  RiccatiSolution sol_;
};

}  // namespace ffsim::fsw::control
