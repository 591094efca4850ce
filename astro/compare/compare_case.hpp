#pragma once
// Relative-motion model comparison against a numerical truth (`ffsim astro compare`, issue 3 item 7).
// What it does: the chief and every deputy are propagated with the truth force model (astro/propagation,
//   CVODE, one integrator per spacecraft); each relative model is started from the same initial condition
//   in its native form, and its predictions are mapped back to the osculating LVLH relative state of the
//   deputy, where they are compared with the truth at every output step.
// Starts (issue 19 item 1), per deputy:
//   elements — the deputy is given in mean or osculating elements: models with an element form start from
//     the exact differential elements, differences of the elements (not of states): ga from δæ (osculating)
//     through D(t0) (propagate_elements, [Alfriend2010] (7.61)–(7.64)); ga-mean from δǣ (7.66); vadali from
//     x0 = Σ(t0) D(t0) δǣ, ss-drag-ecc from x̄0 = Σ̄(t0) δǣ (the linear maps of the mean differential
//     elements into each model's state), ss and ss-drag from Σ̄(t0) δǣ with SS's own ẏ0
//     (relative::ss_start_from_mean_lvlh); cw, ya, nonlinear, nonlinear-j2 from the state.
//     Mean elements come from the case when it gives them, else from osculating ones by the Brouwer
//     inverse (astro/elements/brouwer.hpp), and the report says which.
//   state — every model from the truth's Cartesian initial state mapped to its native state (linear maps):
//     this drops the second-order part of δa (~ρ²/a) and drifts along-track at (3/2)n·δa.
// Native states (astro/relative/relative_model.hpp):
//   cw, ya, nonlinear, nonlinear-j2, vadali, ga — the osculating LVLH state; the reference chief is the
//     osculating chief (cw, ya, nonlinear) or its Brouwer-mean elements ([Alfriend2010] App. E) for vadali,
//     ga.
//   ss, ss-drag, ss-drag-ecc, ga-mean — the LVLH state built from the Brouwer-mean elements of chief and
//     deputy (two-body frame rate; ga-mean: the J2 frame rate at the mean chief, GimAlfriendModel's own);
//     SS's reference radius is r̄ (relative::ss_reference_from_mean), not ā; outputs are mapped back through the chief's mean elements propagated with
//     the J2 secular rates (astro/elements/secular.hpp), mean → osculating for both spacecraft, then LVLH.
// LVLH convention: astro/frames/lvlh.hpp with the chief's perturbing acceleration under the truth force model
//   (ω_x ≠ 0), for the truth and for every model output. Positions, range and range-rate do not depend on it.
// Errors reported per (deputy, model): radial x, along-track y, cross-track z (model − truth, m), range and
//   range-rate (m, m/s): max |·|, RMS over the samples, and the signed final value.
// Pure: no I/O; progress is reported through an optional callback.
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "astro/constants.hpp"
#include "astro/elements/orbital_elements.hpp"
#include "astro/force/force_model.hpp"
#include "astro/time/epoch.hpp"
#include "astro/types.hpp"
#include "base/result.hpp"

namespace ffsim::astro::compare {

enum class ModelKind { cw, ya, nonlinear, nonlinear_j2, ss, ss_drag, ss_drag_ecc, vadali, ga, ga_mean };

// Case-file names: "cw", "ya", "nonlinear", "nonlinear-j2", "ss", "ss-drag", "ss-drag-ecc", "vadali", "ga",
// "ga-mean".
std::optional<ModelKind> model_from_name(std::string_view name);
std::string_view model_name(ModelKind kind);
std::span<const std::string_view> model_names();

// Which initial condition the models with an element form start from (case key `init`).
enum class ModelStart { elements, state };
std::string_view start_name(ModelStart s);  // "elements", "state"

// The convention of element-given initial states (case key `elements_are`).
enum class ElementConvention { mean, osculating };
std::string_view convention_name(ElementConvention c);  // "mean", "osculating"

// How a spacecraft's initial state is given.
enum class InitKind {
  osculating_elements,  // classical osculating elements at the epoch
  mean_elements,        // classical Brouwer-mean elements at the epoch (App. E to osculating)
  eci,                  // osculating ECI position and velocity at the epoch (m, m/s)
  relative_lvlh,        // deputies only: osculating LVLH state relative to the chief (m, m/s)
};

struct SpacecraftCase {
  std::string name;
  InitKind init = InitKind::osculating_elements;
  elements::ClassicalElements elements;  // for the element kinds
  Vec6 rel_lvlh = Vec6::Zero();          // for relative_lvlh: [x y z ẋ ẏ ż]
  StateEci eci;                          // for eci
  double mass_kg = 100.0;
  std::optional<double> cd_area_over_mass_m2pkg;  // empty: the truth default
  std::optional<double> cr_area_over_mass_m2pkg;  // SRP C_R·A/m; empty: the truth default
  std::optional<ModelStart> start;                // deputies: empty = the case's
};

struct TruthCase {
  int zonal_degree = 2;  // 0 (two-body) or 2..6
  force::DragModel drag = force::DragModel::none;
  double cd_area_over_mass_m2pkg = 0.0;  // default C_D·A/m of every spacecraft
  bool precise = false;                  // propagation preset: default or precise
  // Off by default (issue 19 item 4; astro/force/force_model.hpp): cannonball SRP, the Sun and the Moon.
  bool srp = false;
  force::ShadowModel shadow = force::ShadowModel::conical;
  double cr_area_over_mass_m2pkg = 0.0;  // default C_R·A/m of every spacecraft
  bool sun_third_body = false;
  bool moon_third_body = false;
};

struct CompareCase {
  std::string name;
  std::string title;
  std::string source;  // citation of the published case
  time::Epoch epoch;
  EarthConstants earth = kEgm96;
  TruthCase truth;
  SpacecraftCase chief;
  std::vector<SpacecraftCase> deputies;
  std::vector<ModelKind> models;
  // Empty: elements for deputies given in elements, state otherwise. `elements` for a deputy given as a
  // state is an error.
  std::optional<ModelStart> start;
  // Stated by the case: every element-given spacecraft must be given in this convention (check_case).
  std::optional<ElementConvention> elements_are;
  double duration_s = 0.0;
  double output_step_s = 60.0;
};

// Checks the case (positive duration and step, e in [0, 1), a > 0, zonal degree, masses, at least one deputy
// and one model, chief not relative, an element start only for element-given deputies, elements in the
// stated convention). Error invalid_argument names the field.
Result<void> check_case(const CompareCase& c);

struct ErrorStats {
  double max_abs = 0.0;
  double rms = 0.0;
  double final_value = 0.0;  // signed, model − truth at the last sample
};

// The start a deputy's models had: start_of(deputy); the per-model detail is in ModelReport::init.
ModelStart start_of(const CompareCase& c, const SpacecraftCase& deputy);

struct ModelReport {
  std::string deputy;
  std::string model;
  ModelStart start = ModelStart::state;  // what this model started from
  std::string init;  // "state", "δæ osc, D(t0)", "δǣ mean", "Σ D δǣ mean", "Σ̄ δǣ mean", "… (from osc)"
  ErrorStats radial_m, along_m, cross_m, range_m, range_rate_mps;
};

struct DeputyStart {
  std::string deputy;
  ModelStart start = ModelStart::state;
  std::string given;      // "mean elements", "osculating elements", "eci state", "relative lvlh state"
  std::string mean_from;  // elements start: "as given" or "Brouwer inverse of the osculating elements"
};

struct CompareReport {
  std::vector<ModelReport> rows;    // deputy-major, in case order
  std::vector<DeputyStart> starts;  // one per deputy
  int samples = 0;                  // output times including t = 0
  double duration_s = 0.0;
  double truth_range0_m = 0.0;  // initial range of the first deputy (context for the table)
};

// fraction in [0, 1] of the work done and a short label of the current stage.
using ProgressFn = std::function<void(double fraction, std::string_view stage)>;

Result<CompareReport> run_compare(const CompareCase& c, const ProgressFn& progress = {});

// The truth force model of one spacecraft of the case (its C_D·A/m and C_R·A/m or the truth's defaults).
force::ForceModelConfig truth_force_config(const CompareCase& c, const SpacecraftCase& sc);
// The osculating ECI state at the epoch of a spacecraft given in elements or ECI (invalid_argument for a
// relative_lvlh deputy).
Result<StateEci> initial_state(const CompareCase& c, const SpacecraftCase& sc);

}  // namespace ffsim::astro::compare
