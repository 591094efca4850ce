# Differential solar radiation pressure (issue 19 item 5): the demo's 500 m PCO (chief + three deputies) on a
# noon-midnight sun-synchronous orbit (RAAN 281 deg at 2025-01-01: the Sun at RA 281.3 deg, beta = 3 deg), so
# every orbit has a 35-min eclipse, with unequal C_R*A/m: the chief 1.0 * 1 m^2 / 100 kg = 0.01 m^2/kg,
# deputy-1 2.0 * 4 m^2 = 0.08 (solar arrays), deputy-2 1.5 * 3 m^2 = 0.045, deputy-3 as the chief (0.01: no
# differential SRP, the control of the experiment). Drag areas (C_D*A/m) are equal, so differential drag is
# only the density gradient across 500 m. The SRP-free twin: `--set truth.srp=false`.
# Hand estimate (circular orbit, Sun in the plane, cylindrical shadow of half-angle phi = asin(R_e/r) = 68 deg,
# u measured from the sub-solar point, df = P * d(C_R A/m) (AU/r_sun)^2 = 3.3e-7 m/s^2 for deputy-1):
#   mean radial  -df sin(phi)/pi (the eclipse removes the anti-Sun half's push)  -> along-track +2 df sin(phi)/(pi n)
#   mean along-track 0 (the shadow is symmetric about the anti-Sun line), so no secular da; the periodic
#   da(u) = (2 df/n^2)(g(u) - g(u0)), g = 1 - cos u (sunlit), 1 + cos(phi) (shadow), has a mean offset set by the
#   start u0 = 23 deg, which drifts at -(3/2) n <da>.
#   tests/unit/services/world/srp_differential_test.cpp checks the truth's drift against this (open loop, six
#   orbits: deputy-1 -5.04e-4 m/s = -43.5 m/day against -5.10e-4 estimated; start at u0 = 83 deg: +2.02e-4
#   against +2.03e-4, the eclipse part).
# Closed loop (ffsim run, six orbits, seed 1), Delta-v with SRP vs the twin: deputy-1 30.17 vs 30.05 mm/s,
#   deputy-2 21.18 vs 20.19, deputy-3 18.21 vs 18.63. The keeping pays little measurable extra: the delta-e
#   correction (na/2)*de ~ 3.1 df/n ~ 0.9 mm/s per orbit for deputy-1 adds to the keeping burns (~5 mm/s per
#   orbit) in the L2 sum, where a component across them counts only to second order (not verified).
#   With deputy-1's srp_area_m2 = 10 (C_R*A/m 0.2) over three orbits: L2 16.13 vs 15.18 mm/s, L1 23.15 vs
#   18.96, formation error RMS 14.5 vs 7.5 m (tests/integration/srp_differential_run_test.cpp).
name: srp-differential
epoch_utc: "2025-01-01T00:00:00Z"
dt_s: 1
duration_orbits: 6          # six Keplerian periods of the chief's mean a, rounded to whole steps
seed: 1
constants: egm96

truth:
  zonal_max_degree: 6       # J2..J6
  drag: harris_priester
  harris_priester_n: 6      # polar orbit
  srp: true                 # cannonball SRP with each spacecraft's cr and srp_area_m2
  shadow: conical
  sun_third_body: true
  moon_third_body: true

chief:                      # Brouwer-mean classical elements at the epoch (the formation reference)
  a_m: 6878137.0
  e: 0.0
  i_deg: 97.4
  raan_deg: 281.0           # noon-midnight: eclipses every orbit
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
  area_m2: 1.0              # drag area, equal for all
  cr: 1.0
  srp_area_m2: 1.0

initial_chief_id: 1
spacecraft:
  - sc_id: 1
    name: chief             # no slot: on the reference orbit
  - sc_id: 2
    name: deputy-1
    cr: 2.0
    srp_area_m2: 4.0        # C_R A/m = 0.08 m^2/kg
    slot: {alpha0_deg: 0}
  - sc_id: 3
    name: deputy-2
    cr: 1.5
    srp_area_m2: 3.0        # 0.045 m^2/kg
    slot: {alpha0_deg: 120}
  - sc_id: 4
    name: deputy-3          # as the chief: 0.01 m^2/kg
    slot: {alpha0_deg: 240}

sensors:
  gnss: {enabled: true, white_sigma_m: 0.5, white_sigma_vel_mps: 0.005, common_sigma_m: 2.0, common_tau_s: 1800}
  ranging: {enabled: true, range_sigma_m: 0.05, range_bias_m: 0.2, range_rate_sigma_mps: 0.0005,
            dropout_probability: 0.01, max_range_m: 100000}

nav:
  filter: ekf
  prediction: nonlinear_j2
  cooperative: auto         # three deputies: one joint filter of the formation on every spacecraft
  process_noise_accel_mps2: 3.0e-7   # covers the differential SRP (3.3e-7 m/s^2 for deputy-1); the demo's 3e-9
                                     # left deputy-1's filter overconfident (NEES 7768 over the last half)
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
  fuel_balancing: none      # no formation rotation: the Delta-v is keeping alone, so the twins compare

lockstep:
  member_timeout_s: 10

recorder:
  max_steps: 3600

events: []
