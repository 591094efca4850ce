#pragma once
// Truth orbit propagator of one spacecraft: SUNDIALS CVODE (6.x) on the state [r v m] in ECI.
// Source: CVODE variable-order, variable-step Adams–Moulton (non-stiff; fixed-point nonlinear solver) or BDF
//   (Newton with a dense difference-quotient Jacobian) — Hindmarsh et al., "SUNDIALS", ACM TOMS 31 (2005);
//   CVODE User Guide v6.4. Dynamics: ṙ = v, v̇ = a_force(t, r, v, m) + a_thrust, ṁ = −|F|/(I_sp g0)
//   (astro/force/force_model.hpp, astro/force/thrust.hpp).
// Impulses and the start/end of thrust arcs are discontinuities: the integrator stops exactly there (tstop)
//   and is re-initialised (CVodeReInit), so no step straddles one (DESIGN §4: impulse at t_k⁺, thrust over
//   [t_k, t_k+1)).
// Formulation: Encke by default (see Formulation). Measured with CVODE 6.4 Adams, 1 day, 7000 km, i = 50°
//   (tests/unit/astro/propagation/propagator_test.cpp): Cowell cannot reach 1 mm/day in double — its order
//   stalls at 5–7 and the two-body error is 5.6 m at rtol 1e-12, 6 mm with the precise preset — while Encke's
//   is set by atol alone (two-body: exact up to the Kepler reference, 4e-7 m).
// Presets (why these numbers):
//   `default_preset`: rtol 1e-11, atol 1e-5 m / 1e-8 m/s / 1e-6 kg. J2–J6 over one day: 2–20 cm vs a
//     converged reference (≈ 2900 steps); rtol 1e-10 / 1e-4 m would give ≈ 1 m, with no margin on the world's
//     1 m budget.
//   `precise`: rtol 1e-13, atol 1e-8 m / 1e-11 m/s / 1e-9 kg. J2–J6 over one day: ≈ 3e-5 m (≈ 4700 steps);
//     two-body ≤ 1e-6 m vs Kepler. For validation runs.
// Frame/units: ECI (EME2000 w/o precession), m, m/s, kg, s past the scenario epoch.
// Validity: forward in time only (advance_to(t) with t ≥ current time).
#include <memory>
#include <optional>
#include <vector>

#include "astro/elements/kepler_arc.hpp"
#include "astro/force/force_model.hpp"
#include "astro/force/thrust.hpp"
#include "astro/types.hpp"
#include "base/result.hpp"

namespace ffsim::astro::propagation {

enum class Method { adams, bdf };

// What CVODE integrates. cowell: [r v m] directly. encke: the deviation [δr δv m] from an osculating Kepler
// orbit (astro/elements/kepler_arc.hpp) rectified every `rectify_orbits` periods and at every impulse or
// thrust boundary ([Battin1999] Sec. 10.2, Encke's method): the central term no longer limits accuracy, so
// the absolute tolerances bound the local error directly. Encke needs central gravity; without it cowell is
// used.
enum class Formulation { cowell, encke };

struct Tolerances {
  double rtol = 1e-11;
  double atol_pos_m = 1e-5;
  double atol_vel_mps = 1e-8;
  double atol_mass_kg = 1e-6;
};

Tolerances default_tolerances();  // rtol 1e-11; 1e-5 m, 1e-8 m/s, 1e-6 kg
Tolerances precise_tolerances();  // rtol 1e-13; 1e-8 m, 1e-11 m/s, 1e-9 kg

struct PropagatorConfig {
  Method method = Method::adams;  // Adams for coasting; BDF selectable
  Formulation formulation = Formulation::encke;
  double rectify_orbits = 2.0;  // Encke rectification interval in reference periods (0: only at events)
  Tolerances tol = default_tolerances();
  double max_step_s = 0.0;  // 0: no limit
  long max_steps_per_call = 1000000;
  int max_order = 0;  // 0: CVODE's default (12 Adams, 5 BDF)
  double nonlin_conv_coef =
      0.0;                   // 0: CVODE's default (0.1); the corrector is solved to this × the error test
  int max_nonlin_iters = 0;  // 0: CVODE's default (3)
};

// Counters summed over every CVODE (re)initialisation of this integrator.
struct IntegratorStats {
  long steps = 0;
  long rhs_evals = 0;
  long err_test_fails = 0;
  long nonlin_iters = 0;
  long nonlin_conv_fails = 0;
  long jac_evals = 0;  // BDF only
  long reinits = 0;    // impulses, thrust boundaries and thrust changes
  int last_order = 0;
  double last_step_s = 0.0;
};

class Propagator {
 public:
  // mass_kg > 0 required (drag scaling, thrust). Errors: bad inputs (invalid_argument) or a CVODE setup flag.
  static Result<std::unique_ptr<Propagator>> create(const force::ForceModel& model, const StateEci& initial,
                                                    double mass_kg, double t0_s,
                                                    const PropagatorConfig& cfg = {});
  ~Propagator();
  Propagator(const Propagator&) = delete;
  Propagator& operator=(const Propagator&) = delete;
  Propagator(Propagator&&) = delete;
  Propagator& operator=(Propagator&&) = delete;

  // Integrates to t_s (≥ time_s()); stops and re-initialises at every thrust-arc boundary on the way.
  // Error solver_failure names the CVODE flag (e.g. CV_TOO_MUCH_WORK).
  Result<StateEci> advance_to(double t_s);

  // Instantaneous Δv (ECI) at the current time; mass by the rocket equation if isp_s > 0.
  Result<void> apply_impulse(const Vec3& dv_eci_mps, double isp_s = 0.0);

  // Holds a finite thrust over [arc.t_start_s, arc.t_end_s); the arc must not start before the current time.
  Result<void> add_thrust(const force::ThrustArc& arc);
  void clear_thrust();

  double time_s() const { return t_s_; }
  const StateEci& state() const { return state_; }
  double mass_kg() const { return mass_kg_; }
  // Total acceleration (gravity, drag, active thrust) at the current state, ECI.
  Vec3 acceleration_eci() const;
  IntegratorStats stats() const;
  const force::ForceModel& force_model() const { return model_; }
  const PropagatorConfig& config() const { return cfg_; }

 private:
  struct Cvode;  // SUNDIALS handles (pimpl: no SUNDIALS header leaks out)
  Propagator(const force::ForceModel& model, const PropagatorConfig& cfg);
  Result<void> init(const StateEci& initial, double mass_kg, double t0_s);
  Result<void> reinit();
  int set_initial_step();
  void select_active_arcs(double t_mid_s);
  double next_breakpoint(double after_s) const;
  void pull_state(double t_s);
  Result<void> load_y();  // writes state_/mass_ into CVODE's vector (rectifying the Encke reference)
  void derivatives(double t_s, const double* y, double* ydot) const;

  force::ForceModel model_;
  PropagatorConfig cfg_;
  std::unique_ptr<Cvode> cv_;
  std::vector<force::ThrustArc> arcs_;
  std::vector<const force::ThrustArc*> active_;
  double t_s_ = 0.0;
  StateEci state_;
  double mass_kg_ = 0.0;
  IntegratorStats totals_;
  bool encke_ = false;
  std::optional<elements::KeplerArc> ref_;  // Encke reference orbit, osculating at t_ref_s_
  double t_ref_s_ = 0.0;
};

}  // namespace ffsim::astro::propagation
