#pragma once
// A scenario: everything one `ffsim run` needs, read from YAML (scenarios/*.yaml), overridden by `--set`,
// validated, and resolved to initial truth states. DESIGN §1 (processes), §4 (lockstep, events), §5 (models).
// Keys, types, defaults and units: README.md, "Scenario files: every key". Every struct here is plain data,
// SI units (m, s, kg, rad, N), frame and unit in the name; defaults are the member initialisers.
//
// Resolution of initial states (load_scenario): the chief/reference orbit is given in Brouwer-mean classical
// elements; each spacecraft's slot is designed in differential mean elements (astro/formation/
// element_formations.hpp: PCO (6.69)–(6.74), GCO, along-track, in-track; optional no-along-track-drift δa of
// [Alfriend2010] (8.15)), added to the reference, mapped mean → osculating with App. E
// (astro/elements/brouwer.hpp) and then to ECI (astro/elements/orbital_elements.hpp to_state).
//
// Errors: Result<T> (base/result.hpp), ErrorCode::parse_error, each line "FILE:LINE: FIELD: problem"
// (several problems are reported together, one per line); a `--set` value is located as "FILE: --set K=V".
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "astro/elements/orbital_elements.hpp"
#include "astro/force/force_model.hpp"
#include "astro/formation/element_formations.hpp"
#include "astro/time/epoch.hpp"
#include "astro/types.hpp"
#include "base/result.hpp"

namespace ffsim::scenario {

// ---- truth ----------------------------------------------------------------------------------------------
struct TruthModel {
  int zonal_max_degree = 6;  // 0 (two-body) or 2..6
  astro::force::DragModel drag =
      astro::force::DragModel::harris_priester;  // none|exponential|harris_priester
  double harris_priester_n = 6.0;                // cos^n exponent: 2 low inclination … 6 polar
  std::string integrator_preset = "default";     // default|precise (astro propagator presets)
  // Off by default (issue 19 item 4): cannonball SRP with each spacecraft's cr and srp_area_m2 at its truth
  // mass, in the Earth's shadow of `shadow`; the Sun's and the Moon's point masses (astro/force/ephemeris.hpp).
  bool srp = false;
  astro::force::ShadowModel shadow = astro::force::ShadowModel::conical;  // conical|cylindrical|none
  bool sun_third_body = false;
  bool moon_third_body = false;
};

// The formation reference orbit at the epoch (initially the chief's), Brouwer-mean classical elements.
struct ReferenceOrbit {
  astro::elements::ClassicalElements mean;  // a_m, e, i_rad, raan_rad, argp_rad, mean_anomaly_rad
};

// ---- formation ------------------------------------------------------------------------------------------
enum class Geometry { pco, gco, along_track, in_track, explicit_elements };  // YAML: explicit

struct Formation {
  Geometry geometry = Geometry::pco;
  double rho_m = 0.0;    // PCO radius ρ / GCO radius R (per-slot rho_m overrides)
  bool no_drift = true;  // set δa by (8.15) (no along-track drift under J2)
};

// One spacecraft's place in the formation, about the reference orbit.
struct Slot {
  bool at_reference = true;    // no slot given: the spacecraft sits on the reference orbit
  double rho_m = 0.0;          // pco/gco: radius (defaults to formation.rho_m)
  double alpha0_rad = 0.0;     // pco/gco: phase α(0)
  double along_track_m = 0.0;  // along_track/in_track: separation, + ahead of the reference
  // Resolved by the loader for every geometry (explicit: as given): differential MEAN elements
  // {δa, δλ, δi, δq1, δq2, δΩ} w.r.t. the reference, including the no-drift δa when formation.no_drift.
  astro::formation::DifferentialElements delta_mean;
};

struct SpacecraftConfig {
  std::uint32_t sc_id = 0;  // ≥ 1, unique
  std::string name;         // default "sc<id>"
  double mass_kg = 100.0;   // total wet mass at the epoch, fuel included
  double fuel_kg = 5.0;     // usable propellant, < mass_kg
  double isp_s = 60.0;
  double max_thrust_n = 0.1;
  double min_impulse_bit_ns = 1e-3;  // N·s
  double cd = 2.2;
  double area_m2 = 1.0;               // drag reference area
  double cr = 1.5;                    // SRP radiation pressure coefficient, 1 (absorbing) … 2
  std::optional<double> srp_area_m2;  // SRP cross-section; absent: area_m2
  double srp_area() const { return srp_area_m2.value_or(area_m2); }
  double thruster_magnitude_sigma = 0.0;     // 1σ relative magnitude error (truth only)
  double thruster_pointing_sigma_rad = 0.0;  // 1σ pointing error (truth only)
  Slot slot;
  // Resolved by the loader (truth; never given to flight software):
  astro::elements::ClassicalElements initial_mean;        // Brouwer mean at the epoch
  astro::elements::ClassicalElements initial_osculating;  // after App. E
  astro::StateEci initial_eci;                            // osculating ECI truth state at the epoch
  double dry_mass_kg() const { return mass_kg - fuel_kg; }
};

// ---- sensors (world-side models; nominal values also known to flight software) -------------------------
struct Gnss {
  bool enabled = true;
  double white_sigma_m = 0.5;          // per axis per receiver
  double white_sigma_vel_mps = 0.005;  // per axis per receiver
  double common_sigma_m = 2.0;         // Gauss–Markov steady-state σ per axis, same for all receivers
  double common_tau_s = 1800.0;        // Gauss–Markov correlation time
};
struct Ranging {
  bool enabled = true;
  double range_sigma_m = 0.05;
  double range_bias_m = 0.2;
  double range_rate_sigma_mps = 5e-4;
  double dropout_probability = 0.01;  // per link per step
  double max_range_m = 100e3;
};
struct Sensors {
  Gnss gnss;
  Ranging ranging;
};

// ---- flight software ------------------------------------------------------------------------------------
enum class FilterKind { ekf, ukf };
enum class PredictionModel { hcw, ss_j2, nonlinear_j2 };
// Relative navigation: one filter per deputy (off), or every spacecraft estimating the whole formation
// (on: spacecraft/nav/formation_navigator.hpp); auto: on up to cooperative_max_deputies deputies.
enum class Cooperative { automatic, on, off };

struct Nav {
  FilterKind filter = FilterKind::ekf;
  PredictionModel prediction = PredictionModel::nonlinear_j2;
  Cooperative cooperative = Cooperative::automatic;
  std::uint32_t cooperative_max_deputies = 4;  // the joint filter's step costs grow as (7 deputies)³ and more
  // Per-deputy filter only: also fuse the non-chief partners' links from their published estimates (the
  // partner-link rule, DESIGN §5). It needs every peer's NavState each step, N(N − 1) deliveries instead of
  // the chief's N − 1, for ~4 % of 3D accuracy at N = 8 (measured, DESIGN §5): off by default.
  bool partner_links = false;
  double p0_pos_m = 10.0;        // initial 1σ relative position per axis
  double p0_vel_mps = 0.05;      // initial 1σ relative velocity per axis
  double p0_range_bias_m = 0.5;  // initial 1σ of the range-bias state
  // Unmodelled differential acceleration, 1σ per axis, as a Gauss–Markov process of correlation time τ: the
  // filter's white-noise PSD is its zero-frequency value q = 2σ²τ (m²/s³). The default suits the nonlinear-J2
  // model and identical spacecraft a few km apart: what it leaves out (J3–J6, drag) differs across 500 m by
  // ~5e-9 m/s² (J3 gradient) and ~3e-9 m/s² (drag density gradient). SS-J2 misses the periodic J2 terms,
  // ~1e-6 m/s² at 500 m; spacecraft of different ballistic coefficients need their differential drag here.
  double process_noise_accel_mps2 = 3e-9;
  double process_noise_tau_s = 600.0;
  double gate_probability = 0.9999;             // chi-square gate (0,1)
  double rereference_inflation = 4.0;           // P multiplier at a chief change (≥ 1)
  std::uint32_t rereference_settle_steps = 30;  // steps of relaxed gating after a chief change
  double ukf_alpha = 1.0;
  double ukf_beta = 2.0;
  std::optional<double> ukf_kappa;  // absent: 3 − n
};

enum class ControlLaw { gve, lqr };

struct Control {
  bool enabled = true;
  ControlLaw law = ControlLaw::gve;        // gve: two impulses per orbit (book 10.5); lqr: DLQR on SS-J2
  double maintenance_period_orbits = 1.0;  // gve: recompute once per this many orbits
  double deadband_m = 10.0;                // lqr: no burn while ‖ρ − ρ_ref‖ < deadband
  double lqr_q_pos = 1.0;                  // lqr state weight on position (1/m²)
  double lqr_q_vel = 1.0e4;                // lqr state weight on velocity (s²/m²)
  double lqr_r = 1.0e9;                    // lqr control weight on Δv (s²/m²)
  std::uint32_t lqr_period_steps = 60;     // lqr: steps between control decisions
};

// ---- ground, lockstep, recorder -------------------------------------------------------------------------
enum class RestartPolicy { never, on_failure };                                    // YAML: never|on-failure
enum class FuelBalancing { none, formation_rotation, chief_rotation, automatic };  // YAML: ...|auto

struct Ground {
  std::uint32_t decision_period_steps = 60;
  double keep_out_m = 50.0;
  double keep_out_horizon_orbits = 1.0;
  RestartPolicy restart = RestartPolicy::on_failure;
  std::uint32_t housekeeping_stale_steps = 5;  // a Housekeeping older than this marks a spacecraft stale
  double nav_healthy_sigma_m = 10.0;           // chief candidates need nav σ below this
  FuelBalancing fuel_balancing = FuelBalancing::automatic;  // auto: PCO/GCO rotate, along-track swap chief
  std::optional<double> alpha_dot_radps;   // formation rotation rate; absent ("auto"): the book's α̇
  double chief_rotation_spread_kg = 0.05;  // swap chief when the fuel-used spread exceeds this
};

struct Lockstep {
  double member_timeout_s = 10.0;  // DESIGN §4
  double ready_timeout_s = 30.0;   // Ready handshake bound before step 0
};

struct Recorder {
  std::uint64_t max_steps = 3600;          // steps kept past the ArchiveWatermark for replay
  std::uint32_t commit_period_steps = 60;  // archive transaction batch
};

// ---- events ---------------------------------------------------------------------------------------------
enum class EventKind {
  kill_spacecraft,  // SIGKILL the process of sc_id
  gnss_off,
  gnss_on,
  ranging_off,
  ranging_on,
  ranging_bias_step,  // add value (m) to sc_id's range bias
  thruster_stuck,     // sc_id's thruster stuck at value × max thrust along its last direction (0: stuck off)
  thruster_scale,     // multiply sc_id's delivered thrust by value (> 0)
  ground_command,     // text: a console command line, issued by the ground at step
};

struct Event {
  std::uint64_t step = 0;  // < steps()
  EventKind kind = EventKind::kill_spacecraft;
  std::uint32_t sc_id = 0;  // 0: not applicable (ground_command)
  double value = 0.0;
  std::string text;
};

// ---- the scenario ---------------------------------------------------------------------------------------
struct Scenario {
  std::string source_path;
  std::string name;
  std::string epoch_utc;  // as written
  astro::time::Epoch epoch;
  double dt_s = 1.0;
  double duration_s = 0.0;  // resolved (from duration_s or duration_orbits); an integer multiple of dt_s
  std::uint64_t seed = 1;
  std::uint64_t steps() const;
  std::string constants = "egm96";  // astro::earth_constants_by_name
  TruthModel truth;
  ReferenceOrbit chief;
  Formation formation;
  std::vector<SpacecraftConfig> spacecraft;  // in file order
  std::uint32_t initial_chief_id = 0;        // default: lowest sc_id
  Sensors sensors;
  Nav nav;
  Control control;
  Ground ground;
  Lockstep lockstep;
  Recorder recorder;
  std::vector<Event> events;           // sorted by step (stable)
  std::vector<std::string> overrides;  // the --set lines applied, "key.path=value"

  const SpacecraftConfig* find(std::uint32_t sc_id) const;
  astro::EarthConstants earth() const;  // constants by name (validated)
};

// Loads, applies `--set key.path=value` overrides (value parsed as a YAML scalar/flow node) before
// validation, validates and resolves. Error: ErrorCode::parse_error (or io_error: unreadable file),
// "FILE:LINE: FIELD: …".
Result<Scenario> load_scenario(const std::string& path, const std::vector<std::string>& set_overrides = {});
// The same from text (tests; source_name is used in messages).
Result<Scenario> load_scenario_text(const std::string& yaml_text, const std::string& source_name,
                                    const std::vector<std::string>& set_overrides = {});

// The joint formation filter runs: nav.cooperative on, or auto with at most cooperative_max_deputies.
bool joint_filter_runs(const Nav& nav, std::size_t deputies);
// Every spacecraft reads every peer's NavState each step (the joint filter, or nav.partner_links); otherwise
// the deputies read only the chief's (DESIGN §4).
bool reads_every_peer(const Nav& nav, std::size_t deputies);

// ---- what ONE spacecraft process may know ----------------------------------------------------------------
// Its own id and hardware, the nav/control settings, time base, lockstep timeout and its designed slot about
// the reference mean orbit; never a truth state, a thruster error or another spacecraft's truth.
struct FlightSoftwareConfig {
  std::string scenario_name;
  std::uint32_t sc_id = 0;
  std::string name;
  std::string epoch_utc;
  astro::time::Epoch epoch;
  double dt_s = 1.0;
  std::uint64_t steps = 0;
  std::uint64_t seed = 1;
  std::string constants = "egm96";
  std::uint32_t initial_chief_id = 0;
  std::vector<std::uint32_t> member_ids;  // every sc_id of the formation, ascending
  // own hardware (nominal)
  double mass_kg = 100.0;
  double fuel_kg = 5.0;
  double isp_s = 60.0;
  double max_thrust_n = 0.1;
  double min_impulse_bit_ns = 1e-3;
  double cd = 2.2;
  double area_m2 = 1.0;
  // design
  ReferenceOrbit reference;  // the formation reference mean orbit at the epoch (design, not a state)
  Formation formation;
  Slot slot;  // own slot (delta_mean resolved)
  // onboard settings
  Sensors sensors;  // nominal sensor noise (for the filter's R)
  Nav nav;
  Control control;
  double member_timeout_s = 10.0;
  double ready_timeout_s = 30.0;  // lockstep.ready_timeout_s: the Ready handshake's bound
  std::uint64_t recorder_max_steps = 3600;
};

// Error invalid_argument if sc_id is not in the scenario.
Result<FlightSoftwareConfig> flight_software_part(const Scenario& s, std::uint32_t sc_id);

// YAML text (doubles with 17 significant digits: an exact round trip) and back; unknown keys are errors.
std::string to_yaml(const FlightSoftwareConfig& c);
Result<FlightSoftwareConfig> from_yaml(const std::string& yaml_text, const std::string& source_name);
Result<void> write_flight_software_file(const std::string& path, const FlightSoftwareConfig& c);
Result<FlightSoftwareConfig> read_flight_software_file(const std::string& path);

// Enum names as written in YAML.
const char* to_string(Geometry g);
const char* to_string(FilterKind f);
const char* to_string(PredictionModel p);
const char* to_string(Cooperative c);
const char* to_string(ControlLaw c);
const char* to_string(RestartPolicy r);
const char* to_string(FuelBalancing f);
const char* to_string(EventKind k);
const char* to_string(astro::force::DragModel d);
const char* to_string(astro::force::ShadowModel m);

}  // namespace ffsim::scenario
