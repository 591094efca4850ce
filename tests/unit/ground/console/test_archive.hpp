#pragma once
// A small finished run archive for the console tests, written with the ground's own Archive writer: three
// spacecraft × 20 steps of 10 s on real two-body Keplerian orbits (a = 6878 km, the deputies a few hundred
// metres off the chief), onboard estimates = truth + known offsets (the relative ones against the truth at
// t_k⁺ of truth_relative.hpp), one burn, fuel decreasing, a chief change at step 15. The truth is kept to
// check exports against.
#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <utility>

#include "astro/constants.hpp"
#include "astro/elements/orbital_elements.hpp"
#include "astro/frames/lvlh.hpp"
#include "ground/archive/archive.hpp"
#include "ground/console/truth_relative.hpp"

namespace ffsim::ground::console::test {

inline constexpr const char* kScenarioYaml = R"(name: console-test
epoch_utc: "2025-01-01T00:00:00Z"
dt_s: 10
duration_s: 190
chief: {a_m: 6878137.0, e: 0.0, i_deg: 97.4, raan_deg: 10.0, argp_deg: 0.0, mean_anomaly_deg: 0.0}
formation: {geometry: pco, rho_m: 500.0}
spacecraft:
  - {sc_id: 1, name: chief}
  - {sc_id: 2, name: deputy-1, slot: {alpha0_deg: 0}}
  - {sc_id: 3, name: deputy-2, slot: {alpha0_deg: 120}}
)";

inline constexpr std::uint32_t kSpacecraft = 3;  // sc_id 1..3
inline constexpr std::uint64_t kSteps = 20;
inline constexpr double kDt_s = 10.0;
inline constexpr std::uint64_t kChiefChangeStep = 15;  // chief 1 → 2 (epoch 2)
inline constexpr std::uint32_t kBurnSc = 2;  // sc 2 burns at step 7: its NavState(7) includes the Δv
inline constexpr std::uint64_t kBurnStep = 7;
inline astro::Vec3 burn_dv() { return {0.002, -0.015, 0.004}; }  // own LVLH, m/s

// The onboard errors put into nav_state (estimate − truth).
inline astro::Vec3 abs_pos_offset(std::uint32_t sc) { return {1.0 * sc, -2.0, 0.5}; }
inline astro::Vec3 abs_vel_offset(std::uint32_t sc) { return {0.01, 0.002 * sc, -0.003}; }
inline astro::Vec6 rel_offset(std::uint32_t sc) {
  astro::Vec6 v;
  v << 0.3 * sc, -0.2, 0.1, 1e-3, -2e-3 * sc, 5e-4;
  return v;
}

struct TestRun {
  std::map<std::pair<std::uint32_t, std::uint64_t>, astro::StateEci> truth;  // (sc_id, step)
  const astro::StateEci& at(std::uint32_t sc, std::uint64_t k) const { return truth.at({sc, k}); }
};

inline astro::elements::ClassicalElements elements_of(std::uint32_t sc) {
  astro::elements::ClassicalElements el;
  el.a_m = 6878137.0;
  el.e = 0.001;
  el.i_rad = 97.4 * M_PI / 180.0;
  el.raan_rad = 10.0 * M_PI / 180.0;
  el.argp_rad = 30.0 * M_PI / 180.0;
  el.mean_anomaly_rad = 0.0;
  if (sc == 2) {  // ~500 m ahead and a small cross-track swing
    el.mean_anomaly_rad += 500.0 / el.a_m;
    el.i_rad += 5e-5;
  } else if (sc == 3) {  // a radial/along-track ellipse and a node offset
    el.e += 5e-5;
    el.raan_rad += 4e-5;
  }
  return el;
}

// Writes the archive at `path`; `scenario_yaml` and `overrides` go to run_info.
inline TestRun write_test_archive(const std::string& path, const std::string& scenario_yaml = kScenarioYaml,
                                  const std::string& overrides = "") {
  TestRun run;
  const double mu = astro::kEgm96.mu_m3ps2;
  for (std::uint32_t sc = 1; sc <= kSpacecraft; ++sc) {
    const auto el0 = elements_of(sc);
    const double n = std::sqrt(mu / (el0.a_m * el0.a_m * el0.a_m));
    for (std::uint64_t k = 0; k < kSteps; ++k) {
      auto el = el0;
      el.mean_anomaly_rad += n * kDt_s * static_cast<double>(k);  // two-body: M = M0 + n t
      run.truth[{sc, k}] = astro::elements::to_state(el, mu).value();
    }
  }

  Archive a(path);
  RunInfo info;
  info.scenario = scenario_yaml;
  info.overrides = overrides;
  info.seed = 7;
  info.git_hash = "test";
  info.wall_start = "2025-01-01T00:00:00.000Z";
  info.wall_end = "2025-01-01T00:01:00.000Z";
  a.write_run_info(info);

  ChiefAssignment c;
  c.formation_id(0);
  c.epoch(1);
  c.chief_id(1);
  c.reason("initial");
  c.decided_step(0);
  c.effective_step(0);
  a.insert(c);
  c.epoch(2);
  c.chief_id(2);
  c.reason("operator");
  c.decided_step(kChiefChangeStep - 1);
  c.effective_step(kChiefChangeStep);
  a.insert(c);

  for (std::uint64_t k = 0; k < kSteps; ++k) {
    const double t = kDt_s * static_cast<double>(k);
    for (std::uint32_t sc = 1; sc <= kSpacecraft; ++sc) {
      const auto& s = run.at(sc, k);
      TruthState ts;
      ts.sc_id(sc);
      ts.step(k);
      ts.t(t);
      ts.pos_eci_m({s.pos_eci_m.x(), s.pos_eci_m.y(), s.pos_eci_m.z()});
      ts.vel_eci_mps({s.vel_eci_mps.x(), s.vel_eci_mps.y(), s.vel_eci_mps.z()});
      ts.mass_kg(100.0 - 1e-3 * static_cast<double>(k));
      a.insert(ts);

      Housekeeping hk;
      hk.sc_id(sc);
      hk.step(k);
      hk.t(t);
      hk.mode(MODE_FORMATION_KEEPING);
      hk.role(sc == (k < kChiefChangeStep ? 1u : 2u) ? ROLE_CHIEF : ROLE_DEPUTY);
      hk.fuel_kg(5.0 - 1e-3 * sc * static_cast<double>(k));
      hk.mass_kg(100.0);
      hk.chief_id(k < kChiefChangeStep ? 1 : 2);
      a.insert(hk);

      NavState nav;
      nav.sc_id(sc);
      nav.step(k);
      nav.t(t);
      nav.abs_valid(sc != 3);  // sc 3 never has an absolute estimate
      if (sc != 3) {
        const astro::Vec3 p = s.pos_eci_m + abs_pos_offset(sc);
        const astro::Vec3 v = s.vel_eci_mps + abs_vel_offset(sc);
        nav.abs_pos_eci_m({p.x(), p.y(), p.z()});
        nav.abs_vel_eci_mps({v.x(), v.y(), v.z()});
        for (std::size_t i = 0; i < 21; ++i) nav.abs_cov()[i] = 0.01 * static_cast<double>(i + 1);
        for (const std::size_t d : {0, 6, 11}) nav.abs_cov()[d] = 4.0;     // σ = 2 m
        for (const std::size_t d : {15, 18, 20}) nav.abs_cov()[d] = 1e-4;  // σ = 0.01 m/s
      }
      nav.chief_id(1);  // the estimates stay relative to sc 1 throughout
      nav.chief_epoch(1);
      nav.rel_valid(sc != 1);
      if (sc != 1) {
        // The estimate at t_k⁺ (after the step's burn) = the truth the console compares it with + the offset.
        const astro::Vec3 dv = sc == kBurnSc && k == kBurnStep ? burn_dv() : astro::Vec3::Zero();
        const astro::Vec6 rel = truth_relative_lvlh(run.at(1, k), s, astro::kEgm96, dv) + rel_offset(sc);
        nav.rel_pos_lvlh_m({rel[0], rel[1], rel[2]});
        nav.rel_vel_lvlh_mps({rel[3], rel[4], rel[5]});
        for (const std::size_t d : {0, 6, 11}) nav.rel_cov()[d] = 0.25;
        for (const std::size_t d : {15, 18, 20}) nav.rel_cov()[d] = 1e-6;
      }
      a.insert(nav);
      if (sc == kBurnSc && k == kBurnStep) {
        ManeuverReport m;
        m.sc_id(sc);
        m.step(k);
        m.t(t);
        m.maneuver_id(1);
        m.dv_lvlh_mps({burn_dv().x(), burn_dv().y(), burn_dv().z()});
        m.fuel_used_kg(1e-3);
        m.fuel_left_kg(4.9);
        a.insert(m);
      }
    }
  }
  a.commit();
  return run;
}

}  // namespace ffsim::ground::console::test
