# A case with an unknown relative model: `ffsim astro compare` must exit 2 naming file:line and models[1].
name: bad-unknown-model
truth:
  zonal_degree: 2
chief:
  mean_elements: {a_m: 7100.0e3, e: 0.0, i_deg: 70.0}
deputies:
  - relative_lvlh: {pos_m: [0, 1000, 0], vel_mps: [0.5, 0, 1.0]}
models: [cw, hill-warp, ss]
duration_s: 600
output_step_s: 60
