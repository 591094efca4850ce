# [Alfriend2010] Sec. 7.5, Examples 7.3 and 7.4 (digest shared/research/seed-001-book-ch6-8.md AC7-7):
# a 0.5 km projected circular orbit about a mean-circular chief (ā = 7100 km, ī = 70°, Ω = 45°) under J2,
# 15 chief orbits. The book gives the ECI initial states; its result is the in-track drift of Vadali's
# linearised J2 model vs the nonlinear simulation in 15 orbits, read off Figs 7.9/7.10 and printed as −11 m
# (Ex 7.3, α = 0: cross-track from δi, J2-matched δā = −0.983 m (7.140)) and −3.5 m (Ex 7.4, α = 90°: from
# δΩ, δā = 0), truth − model; ffsim's model − truth is +11.34 / +3.29 m (as the digest's recomputation). Given as states, every model starts
# from the state (init: state); SS's ≈ 150 m along-track on Ex 7.3 is its missing δi coupling (README).
name: vadali-ex73-pco-j2
title: "PCO ρ = 0.5 km at 7100 km, J2 truth, 15 orbits (book Ex 7.3/7.4)"
source: "[Alfriend2010] Sec. 7.5 Ex 7.3, 7.4; digest seed-001-book-ch6-8.md AC7-7"
epoch: "2000-01-01T12:00:00Z"
constants:              # the examples' constants: μ = 398600.4415 km³/s², Re = 6378.137 km, J2 only
  base: egm96
  mu_m3ps2: 3.986004415e14
  radius_m: 6378137.0
  j2: 1.0826267e-3
  j3: 0.0
  j4: 0.0
  j5: 0.0
  j6: 0.0
truth:
  zonal_degree: 2
  drag: none
  preset: default
chief:
  name: chief
  eci:
    pos_m: [5023558.528005, 5023558.528005, 0.0]
    vel_mps: [-1810.956397226, 1810.956397226, 7041.120373157]
deputies:
  - name: ex7.3
    eci:
      pos_m: [5023437.579954, 5023679.067423, 469.973680]
      vel_mps: [-1810.792589537, 1810.419297938, 7041.300610075]
  - name: ex7.4
    eci:
      pos_m: [5024067.715322, 5023402.914470, 171.195964]
      vel_mps: [-1810.892863426, 1810.892391776, 7040.872374521]
models: [cw, ya, nonlinear, nonlinear-j2, ss, vadali, ga, ga-mean]
duration_s: 89307.876   # 15 periods of the mean chief, 2π·15/n̄
output_step_s: 60
