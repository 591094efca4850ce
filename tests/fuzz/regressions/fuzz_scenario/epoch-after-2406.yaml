# The README's demo (issue 4 item 6): a chief and three deputies on a projected circular orbit (PCO) of
# rho = 500 m at alpha(0) = 0, 120, 240 deg, designed in Brouwer-mean elements with the no-along-track-drift
# delta-a of [Alfriend2010] (8.15), mapped to osculating with App. E. Truth J2..J6 + Harris-Priester drag.
# Every key: README.md, "Scenario files: every key".
name: demo
epoch_utc: "2500-01-01T00:00:00Z"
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
    slot: {alpha0_deg: 0}
  - sc_id: 3
    name: deputy-2
    slot: {alpha0_deg: 120}
  - sc_id: 4
    name: deputy-3
    slot: {alpha0_deg: 240}

sensors:
  gnss: {enabled: true, white_sigma_m: 0.5, white_sigma_vel_mps: 0.005, common_sigma_m: 2.0, common_tau_s: 1800}
  ranging: {enabled: true, range_sigma_m: 0.05, range_bias_m: 0.2, range_rate_sigma_mps: 0.0005,
            dropout_probability: 0.01, max_range_m: 100000}

nav:
  filter: ekf
  prediction: nonlinear_j2
  cooperative: auto         # three deputies: one joint filter of the formation on every spacecraft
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
