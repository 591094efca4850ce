# Issue 19 item 3: the near-circular acceptance case (our own, not a published one). A formation designer's
# input: 1 km projected circular orbits in a near-circular 800 km sun-synchronous orbit, given in
# Brouwer-mean elements, J2-only truth, four days. Acceptance (the `ffsim validate near-circular-j2` case,
# app/validate/astro_near_circular_case.cpp, recomputed by this comparison): the best J2 model within 10 m
# along-track and 20 mm/s range-rate; HCW printed beside it.
# Chief: mean-circular (ī = 98.6°). Deputies: PCOs ρ = 1 km from [Alfriend2010] (6.69)–(6.74) (astro/formation
# pco_elements), δā for no along-track drift under J2 from (8.15)/(8.61) (with_no_drift); elements =
# chief + δ (q1 = e cos ω, q2 = e sin ω, λ = ω + M):
#   pco-di    α = 0:   cross-track from δi = ρ/ā, δq2 = −ρ/(2ā), δā = +0.884655 m;
#   pco-draan α = 90°: cross-track from δΩ = −ρ/(ā sin ī), δq1 = −ρ/(2ā), δλ = ρ cos ī/(ā sin ī), δā = 0.
name: near-circular-800km-j2
title: "1 km PCOs (δi and δΩ) at 800 km, mean elements, J2 truth, 4 days"
source: "issue 19 item 3"
constants:              # EGM96 μ, Re, J2; J3..J6 off (the truth is J2-only)
  base: egm96
  j3: 0.0
  j4: 0.0
  j5: 0.0
  j6: 0.0
truth:
  zonal_degree: 2
  drag: none
  preset: precise
elements_are: mean
init: elements          # the default for element-given deputies; `init: state` gives the linear-map start
chief:
  name: chief
  mean_elements:        # mean-circular (the osculating e is ≈ 4e-4, J2's short-periodic part)
    a_m: 7178137.0
    e: 0.0
    i_deg: 98.6
    raan_deg: 30.0
    argp_deg: 0.0
    mean_anomaly_deg: 90.0
deputies:
  - name: pco-di
    mean_elements:
      a_m: 7178137.884655
      e: 0.000069655957
      i_deg: 98.607981984673
      raan_deg: 30.0
      argp_deg: 270.0
      mean_anomaly_deg: 180.0
  - name: pco-draan
    mean_elements:
      a_m: 7178137.0
      e: 0.000069655957
      i_deg: 98.6
      raan_deg: 29.991927248384
      argp_deg: 180.0
      mean_anomaly_deg: 269.998792838315
models: [cw, ss, vadali, ga]   # HCW beside the J2 models
duration_s: 345600      # four days
output_step_s: 60
