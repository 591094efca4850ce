# [Alfriend2010] Sec. 7.3.2, Tables 7.1–7.2 and Figs 7.4–7.5 (book L4155–4178; digest seed-001-book-ch6-8.md
# AC7-9b): the eccentric chief of Table 7.1 (a = 8500 km, e = 0.1, i = 70°, osculating) and the deputy of
# Table 7.2 (chief + the osculating δæ, so every model starts from the exact differential elements:
# `init: elements`), one day under the book's J2–J5 truth. The book: Gim–Alfriend position errors below 2 m
# and velocity errors below 2 mm/s (L4178; curvilinear, here rectilinear LVLH: a difference of order
# ρ²/r ≈ 3 cm). The LVLH state of Table 7.2, (250, 0, 500) m and ẏ = −0.403 m/s, is the same deputy.
name: ga-table71-eccentric
title: "Eccentric chief e = 0.1 at 8500 km, J2-J5 truth, 1 day (book Tables 7.1-7.2)"
source: "[Alfriend2010] Sec. 7.3.2 Tables 7.1, 7.2, Figs 7.4, 7.5"
constants: egm96
truth:
  zonal_degree: 5
  drag: none
chief:
  osculating_elements:   # q1 = 9.397e-2, q2 = 3.420e-2, θ = 170° of Table 7.1
    a_m: 8500.0e3
    e: 0.1
    i_deg: 70.0
    raan_deg: 45.0
    argp_deg: 20.0
    true_anomaly_deg: 150.0
deputies:
  - name: table7.1
    osculating_elements:   # chief + Table 7.2 δæ: δa −103.624 m, δθ −1.104e-3°, δi 7.076e-4°, δq1 4.262e-5,
      a_m: 8499896.376       #   δq2 −9.708e-6, δΩ 3.227e-3° (e, ω, ν from q1, q2, θ)
      e: 0.10003673217523133
      i_deg: 70.0007076
      raan_deg: 45.003227
      argp_deg: 19.98642621010085
      true_anomaly_deg: 150.01246978989917
models: [cw, ya, nonlinear, nonlinear-j2, vadali, ga, ga-mean]
duration_s: 86400
output_step_s: 120
