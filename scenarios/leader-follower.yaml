# Leader-follower (issue 6, chief rotation): four spacecraft along-track at 200 m spacing on the chief's orbit
# (delta-i = delta-Omega = 0), ten orbits at dt = 10 s. The ground swaps the chief when the fuel-used spread
# exceeds ground.chief_rotation_spread_kg. Every key: README.md, "Scenario files: every key".
name: leader-follower
epoch_utc: "2025-01-01T00:00:00Z"
dt_s: 10
duration_orbits: 10
seed: 1

truth:
  zonal_max_degree: 6
  drag: harris_priester
  harris_priester_n: 6

chief:
  a_m: 6878137.0
  e: 0.0
  i_deg: 97.4
  raan_deg: 0.0
  argp_deg: 0.0
  mean_anomaly_deg: 0.0

formation:
  geometry: along_track     # delta-lambda = dy / a only: delta-i = delta-Omega = 0
  no_drift: true            # delta-a = 0 here ((8.15) with delta-eta = delta-i = 0)

spacecraft_defaults:
  mass_kg: 100.0
  fuel_kg: 5.0
  isp_s: 60.0
  max_thrust_n: 0.1
  min_impulse_bit_ns: 0.001
  cd: 2.2
  area_m2: 1.0

initial_chief_id: 1
spacecraft:
  - {sc_id: 1, name: leader}                            # on the reference orbit
  - {sc_id: 2, name: follower-1, slot: {along_track_m: -200}}
  - {sc_id: 3, name: follower-2, slot: {along_track_m: -400}}
  - {sc_id: 4, name: follower-3, slot: {along_track_m: -600}}

nav:
  filter: ekf

control:
  law: gve

ground:
  decision_period_steps: 6  # one decision per minute at dt = 10 s
  fuel_balancing: chief_rotation
  chief_rotation_spread_kg: 0.0015  # 1.5 g: one swap in ten orbits (each costs a re-reference transient)
