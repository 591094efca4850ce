# [Reid2009] Ch. 3 Fig. 3-6 (digest seed-000-reid-drag.md §4.A, checks §5.11, §5.15): TECSAS PCO of radius
# 100 m at 300 km, i = 78°, Ω = 320°, J2 and drag from the thesis's exponential table, 24 h. The thesis reports
# a negative in-track drift and a shrinking in-plane ellipse (digest reproduction of its Ch. 3 model: −4.6 m,
# −2.5 % in 24 h). The truth here shrinks the ellipse by ≈ 2.3 % but its drag-induced drift is +0.2 m (as the
# digest's Ch. 5 model), and the SS state below drifts +7.1 m/day under J2 alone (its mean δa is not the
# truth's no-drift one): `ffsim validate reid-drag`, tests/validation/shipped_cases_test.cpp. Both spacecraft are TECSAS (C_D A/m = 0.029177 m²/kg, Table 3-1); the deputy starts at the SS PCO state of
# §4.A (x0 = 50 m, z0 = 100 m, ẏ0 = −2nc·50 m).
name: reid-tecsas-300km-drag
title: "TECSAS PCO 100 m at 300 km, J2 + exponential drag, 24 h (Reid Fig. 3-6)"
source: "[Reid2009] Sec. 3, Fig. 3-6, Tables 3-1, 3-4; digest seed-000-reid-drag.md §4.A, §5.11, §5.15"
constants:               # the thesis's: μ = 3.986005e14 m³/s², J2 = 1.08263e-3, Re = 6378.137 km
  base: egm96
  mu_m3ps2: 3.986005e14
  radius_m: 6378137.0
  j2: 1.08263e-3
truth:
  zonal_degree: 2
  drag: exponential
  cd_area_over_mass_m2pkg: 0.029177
chief:
  name: tecsas-c
  mass_kg: 175
  mean_elements:
    a_m: 6678.137e3
    e: 0.0
    i_deg: 78.0
    raan_deg: 320.0
    argp_deg: 0.0
    mean_anomaly_deg: 0.0
deputies:
  - name: tecsas-d
    mass_kg: 175
    relative_lvlh:
      pos_m: [50.0, 0.0, 100.0]
      vel_mps: [0.0, -0.115650, 0.0]
models: [cw, ss, ss-drag, ss-drag-ecc, nonlinear-j2, vadali, ga]
duration_s: 86400
output_step_s: 120
