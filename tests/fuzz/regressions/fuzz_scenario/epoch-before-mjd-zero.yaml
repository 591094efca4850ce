# A chief and seven deputies on the demo's 500 m projected circular orbit, alpha(0) = 0, 360/7, ... deg: the
# demo with more deputies than the joint formation filter takes (nav.cooperative auto, up to 4), so every deputy
# runs its own relative filter on the chief's data alone (DESIGN §5). Used by tests/validation/nav_accuracy_test.cpp.
# Every key: README.md, "Scenario files: every key".
name: pco-eight
epoch_utc: "1503-01-01T00:00:00Z"
dt_s: 1
duration_orbits: 1          # one Keplerian period of the chief's mean a, rounded to whole steps
seed: 1
constants: egm96

truth:
  zonal_max_degree: 6       # J2..J6
  drag: harris_priester
  harris_priester_n: 6      # polar orbit

chief:                      # Brouwer-mean classical elements at the epoch (the formation reference)
  a_m: 6878137.0
  e: 0.0
  i_deg: 97.4
  raan_deg: 0.0
  argp_deg: 0.0
  mean_anomaly_deg: 0.0     # with e = 0: theta = argp + M = 0

formation:
  geometry: pco
  rho_m: 500.0
  no_drift: true

spacecraft_defaults:        # each spacecraft: 100 kg including 5 kg fuel
  mass_kg: 100.0
  fuel_kg: 5.0
  isp_s: 60.0
  max_thrust_n: 0.1
  min_impulse_bit_ns: 0.001 # 1 mN s
  cd: 2.2
  area_m2: 1.0

initial_chief_id: 1
spacecraft:
  - sc_id: 1
    name: chief             # no slot: on the reference orbit
  - sc_id: 2
    name: deputy-1
    slot: {alpha0_deg: 0.0000}
  - sc_id: 3
    name: deputy-2
    slot: {alpha0_deg: 51.4286}
  - sc_id: 4
    name: deputy-3
    slot: {alpha0_deg: 102.8571}
  - sc_id: 5
    name: deputy-4
    slot: {alpha0_deg: 154.2857}
  - sc_id: 6
    name: deputy-5
    slot: {alpha0_deg: 205.7143}
  - sc_id: 7
    name: deputy-6
    slot: {alpha0_deg: 257.1429}
  - sc_id: 8
    name: deputy-7
    slot: {alpha0_deg: 308.5714}

sensors:
  gnss: {enabled: true, white_sigma_m: 0.5, white_sigma_vel_mps: 0.005, common_sigma_m: 2.0, common_tau_s: 1800}
  ranging: {enabled: true, range_sigma_m: 0.05, range_bias_m: 0.2, range_rate_sigma_mps: 0.0005,
            dropout_probability: 0.01, max_range_m: 100000}

nav:
  filter: ekf
  prediction: nonlinear_j2
  cooperative: auto         # seven deputies: one relative filter per deputy
  process_noise_accel_mps2: 3.0e-9
  p0_pos_m: 10
  p0_vel_mps: 0.05
  rereference_inflation: 4
  rereference_settle_steps: 30

control:
  law: gve
  maintenance_period_orbits: 1

ground:
  decision_period_steps: 60
  keep_out_m: 50
  restart: on-failure
  fuel_balancing: auto      # PCO: formation rotation at the book's alpha-dot

lockstep:
  member_timeout_s: 10

recorder:
  max_steps: 3600

events: []
