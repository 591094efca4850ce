# The demo's orbit (scenarios/demo.yaml: Brouwer-mean a = 6878.137 km, e = 0, i = 97.4°, Ω = 0, epoch
# 2025-01-01) with every truth force on, for `ffsim astro forces` (issue 19 item 4): J2…J6, Harris–Priester
# drag with the demo's C_D·A/m = 2.2 · 1 m² / 100 kg, cannonball SRP with C_R·A/m = 1.5 · 1 m² / 100 kg in
# the conical shadow, the Sun and the Moon. A valid compare case too (one 500 m PCO deputy, CW): `ffsim astro
# compare` on it shows what the new forces do to a formation of equal spacecraft (nothing differential).
name: demo-orbit-forces
title: "The demo orbit, every truth force on"
source: "scenarios/demo.yaml (orbit, hardware); forces: astro/force/force_model.hpp"
epoch: "2025-01-01T00:00:00Z"
constants: egm96
truth:
  zonal_degree: 6
  drag: harris-priester
  cd_area_over_mass_m2pkg: 0.022
  srp: true
  shadow: conical
  cr_area_over_mass_m2pkg: 0.015
  sun_third_body: true
  moon_third_body: true
chief:
  name: chief
  mass_kg: 100
  mean_elements:
    a_m: 6878137.0
    e: 0.0
    i_deg: 97.4
    raan_deg: 0.0
    argp_deg: 0.0
    mean_anomaly_deg: 0.0
deputies:
  - name: deputy-1
    mass_kg: 100
    relative_lvlh:
      pos_m: [0.0, 500.0, 0.0]
      vel_mps: [0.0, 0.0, 0.0]
models: [cw]
duration_orbits: 1
output_step_s: 60
