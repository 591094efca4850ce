// Navigation accuracy and formation keeping of the demo from the archive (issue 5, Done when): estimate vs
// truth over the last half orbit, mean over seeds 1–5 and the three deputies, for ranging on (EKF), ranging
// off (EKF) and ranging on (UKF). Each configuration is a real `ffsim run` (world, four spacecraft, ground)
// read back with `ffsim analyze --json` (app/run_summary.hpp). The table is printed for the
// record. Criteria (issue 5): LOS-to-chief RMS with ranging ≤ 1/3 of without; 3D relative-position RMS ≤ 0.6
// × without; relative-state NEES inside its 95 % χ²(6) band on ≥ 90 % of steps; UKF position RMS ≤ 1.1 × EKF.
// The demo runs the joint formation filter (nav.cooperative auto, spacecraft/nav/formation_navigator.hpp):
// measured LOS 0.066 and 3D 0.19 of the ranging-off values. With one filter per deputy they were 0.35 and
// 0.43 (nonlinear J2, same process noise): a lone deputy cannot tell its range bias from the scale of its
// relative orbit.

#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/test_run.hpp"

#pragma GCC diagnostic ignored "-Wrestrict"  // GCC bug 105329 on std::string concatenation at -O2

namespace fs = std::filesystem;

namespace {
const std::string kSource = ffsim::test::source_dir();
const std::string kBinary = ffsim::test::binary_dir();

struct Tmp {
  ffsim::test::TempDir temp{"ffsim-nav-accuracy"};
  const fs::path& dir = temp.path();
};

using ffsim::test::shell;

struct Figures {
  double los_rms_m = 0, pos_rms_m = 0, nees_in_band = 0, nees_mean = 0;
  int n = 0;
};

// Seeds 1–5 of `scenario` (under scenarios/) with `sets`, averaged over every deputy of every run. Each
// deputy's analysis window must hold every step from its start to the end (truth_rows per spacecraft = steps):
// a step whose estimate or truth went missing would silently shrink the average.
Figures run_config(const fs::path& tmp, const std::string& name, const std::string& sets,
                   const std::string& scenario = "demo.yaml") {
  Figures f;
  for (int seed = 1; seed <= 5; ++seed) {
    const auto archive = tmp / (name + "-" + std::to_string(seed) + ".db");
    int code = -1;
    const auto log = shell(kBinary + "/bin/ffsim run " + kSource + "/scenarios/" + scenario +
                               " --set seed=" + std::to_string(seed) + " " + sets + " --runs-dir " +
                               (tmp / "runs").string() + " --archive " + archive.string() + " 2>&1",
                           code);
    EXPECT_EQ(code, 0) << log;
    const auto out = shell(kBinary + "/bin/ffsim analyze --json " + archive.string(), code);
    EXPECT_EQ(code, 0) << out;
    for (const auto& sc : nlohmann::json::parse(out)) {
      if (!sc.contains("nav")) continue;
      const auto steps = sc["truth_rows"].get<std::int64_t>();
      const double from_t_s = sc["nav"]["from_t_s"].get<double>();
      const double dt_s = 1.0;  // both scenarios run at dt = 1 s
      const auto first = static_cast<std::int64_t>(std::ceil(from_t_s / dt_s - 1e-9));
      EXPECT_EQ(sc["nav"]["samples"].get<std::int64_t>(), steps - first)
          << name << " seed " << seed << " sc " << sc["sc_id"] << ": window from t = " << from_t_s << " s";
      f.los_rms_m += sc["nav"]["los_rms_m"].get<double>();
      f.pos_rms_m += sc["nav"]["pos_rms_m"].get<double>();
      f.nees_in_band += sc["nav"]["nees_in_band"].get<double>();
      f.nees_mean += sc["nav"]["nees_mean"].get<double>();
      ++f.n;
    }
    fs::remove(archive);
  }
  if (f.n > 0) {
    f.los_rms_m /= f.n;
    f.pos_rms_m /= f.n;
    f.nees_in_band /= f.n;
    f.nees_mean /= f.n;
  }
  return f;
}
}  // namespace

TEST(NavAccuracy, DemoRangingEkfUkf) {
  Tmp tmp;
  const Figures on = run_config(tmp.dir, "ekf-on", "");
  const Figures off = run_config(tmp.dir, "ekf-off", "--set sensors.ranging.enabled=false");
  const Figures ukf = run_config(tmp.dir, "ukf-on", "--set nav.filter=ukf");
  ASSERT_EQ(on.n, 15);
  ASSERT_EQ(off.n, 15);
  ASSERT_EQ(ukf.n, 15);
  std::printf("configuration      LOS RMS m   3D RMS m   NEES mean   in 95%% band\n");
  for (const auto& [name, f] :
       {std::pair{"ekf, ranging on ", on}, {"ekf, ranging off", off}, {"ukf, ranging on ", ukf}})
    std::printf("%s   %9.4f  %9.4f  %10.2f  %12.3f\n", name, f.los_rms_m, f.pos_rms_m, f.nees_mean,
                f.nees_in_band);
  std::printf("LOS on/off %.3f (≤ 1/3)  3D on/off %.3f (≤ 0.6)  UKF/EKF 3D %.3f (≤ 1.1)\n",
              on.los_rms_m / off.los_rms_m, on.pos_rms_m / off.pos_rms_m, ukf.pos_rms_m / on.pos_rms_m);
  // Absolute levels (issue 15): within 1.5 × what the joint filter gave when it was built (DESIGN §5: LOS 1.7 mm,
  // 3D 7.7 mm, mean of seeds 1–5 and the three deputies). The ratios alone would pass if both grew together.
  EXPECT_LE(on.los_rms_m, 1.5 * 1.7e-3);
  EXPECT_LE(on.pos_rms_m, 1.5 * 7.7e-3);
  EXPECT_LE(on.los_rms_m, off.los_rms_m / 3.0);
  EXPECT_LE(on.pos_rms_m, 0.6 * off.pos_rms_m);
  EXPECT_GE(on.nees_in_band, 0.9);
  EXPECT_GE(ukf.nees_in_band, 0.9);
  EXPECT_LE(ukf.pos_rms_m, 1.1 * on.pos_rms_m);
}

// Above four deputies every deputy runs its own relative filter on the chief's data alone (DESIGN §5, the
// per-deputy filter): a chief and seven deputies (scenarios/pco-eight.yaml, the demo's orbit and sensors),
// seeds 1–5, last half orbit. Levels within 1.5 × what it gave when the chief-only rule was measured (DESIGN §5:
// LOS 9.06 mm, 3D 16.6 mm). It is a conservative filter (its covariance covers the chief's error it cannot
// estimate; measured NEES mean 3.56, 0.89 of steps in the band, the rest below it), so what is asserted of its
// NEES is that it is not overconfident: the mean at most 6, the expectation of χ²(6) for a consistent filter.
TEST(NavAccuracy, PerDeputyFilterChiefAndSevenDeputies) {
  Tmp tmp;
  const Figures f = run_config(tmp.dir, "eight", "", "pco-eight.yaml");
  ASSERT_EQ(f.n, 35) << "5 seeds × 7 deputies";
  std::printf("per-deputy filter, 7 deputies: LOS RMS %.4f m  3D RMS %.4f m  NEES mean %.2f  in band %.3f\n",
              f.los_rms_m, f.pos_rms_m, f.nees_mean, f.nees_in_band);
  EXPECT_LE(f.los_rms_m, 1.5 * 9.06e-3);
  EXPECT_LE(f.pos_rms_m, 1.5 * 16.6e-3);
  EXPECT_LE(f.nees_mean, 6.0) << "overconfident";
}

namespace {
// One run of the demo over 5 orbits at dt = 10 s, read back with `ffsim analyze --json`.
nlohmann::json five_orbits(const fs::path& tmp, const std::string& name, const std::string& sets) {
  const auto archive = tmp / (name + ".db");
  int code = -1;
  const auto log = shell(kBinary + "/bin/ffsim run " + kSource + "/scenarios/demo.yaml --set dt_s=10 --set " +
                             "duration_orbits=5 " + sets + " --runs-dir " + (tmp / "runs").string() +
                             " --archive " + archive.string() + " 2>&1",
                         code);
  EXPECT_EQ(code, 0) << log;
  const auto out = shell(kBinary + "/bin/ffsim analyze --json " + archive.string(), code);
  EXPECT_EQ(code, 0) << out;
  return nlohmann::json::parse(out);
}
}  // namespace

// Formation keeping over 5 orbits of the demo (issue 5, Done when): after the first orbit every deputy stays
// within 50 m of its slot, and with the two-impulse law its cross-track Δv per orbit is within 25 % of book
// (10.47), 3πρJn₀ sin²i₀ |cos α(0)| with J = J2 (R_e/a)² (4.78 mm/s at α(0) = 0, half that at 120° and 240°).
// (10.47) is the cost of fixed phases, so these runs turn the demo's formation rotation off
// (ground.fuel_balancing=none). The DLQR law keeps the same 50 m; both laws' Δv are printed side by side.
//
// Formation rotation (issue 6, Done when), the demo as it is: every slot's FormationGuidance carries the
// book's α̇ (10.52), the deputies keep within 50 m of their moving slots (the analysis's reference phase
// advances at the guidance's α̇), and the cross-track Δv per orbit, unequal across fixed phases (|cos α(0)|),
// comes closer together: its spread across the deputies shrinks.
TEST(FormationKeeping, FiveOrbitsGveAndLqr) {
  Tmp tmp;
  const auto gve = five_orbits(tmp.dir, "gve", "--set ground.fuel_balancing=none");
  const auto lqr = five_orbits(tmp.dir, "lqr", "--set ground.fuel_balancing=none --set control.law=lqr");
  const auto rot = five_orbits(tmp.dir, "rot", "");
  const double mu = 3.986004415e14, re = 6378136.3, j2 = 1.0826267e-3;  // EGM96 constants of the demo
  const double a = 6878137.0, inc = 97.4 * M_PI / 180.0, rho = 500.0;
  const double n = std::sqrt(mu / (a * a * a)), jn = j2 * (re / a) * (re / a);
  const std::map<int, double> alpha0_deg = {{2, 0.0}, {3, 120.0}, {4, 240.0}};
  std::printf(
      "sc   GVE dv_l2 mm/s  GVE cross-track mm/s/orbit (book)  GVE max err m   LQR dv_l2 mm/s  LQR max err "
      "m   rotating: cross-track mm/s/orbit  max err m\n");
  double fixed_min = 1e9, fixed_max = 0, rot_min = 1e9, rot_max = 0;
  for (std::size_t i = 0; i < gve.size(); ++i) {
    const int id = gve[i]["sc_id"].get<int>();
    if (!alpha0_deg.contains(id)) continue;
    const double book = 3.0 * M_PI * rho * jn * n * std::pow(std::sin(inc), 2) *
                        std::fabs(std::cos(alpha0_deg.at(id) * M_PI / 180.0));
    const double dvz = gve[i]["dv_cross_track_per_orbit_mps"].get<double>();
    const double gmax = gve[i]["formation_error_max_after_first_orbit_m"].get<double>();
    const double lmax = lqr[i]["formation_error_max_after_first_orbit_m"].get<double>();
    const double rdvz = rot[i]["dv_cross_track_per_orbit_mps"].get<double>();
    const double rmax = rot[i]["formation_error_max_after_first_orbit_m"].get<double>();
    std::printf("%2d   %14.2f  %14.3f (%5.3f)              %13.1f   %14.2f  %13.1f   %31.3f  %9.1f\n", id,
                1e3 * gve[i]["dv_used_mps"].get<double>(), 1e3 * dvz, 1e3 * book, gmax,
                1e3 * lqr[i]["dv_used_mps"].get<double>(), lmax, 1e3 * rdvz, rmax);
    fixed_min = std::min(fixed_min, dvz);
    fixed_max = std::max(fixed_max, dvz);
    rot_min = std::min(rot_min, rdvz);
    rot_max = std::max(rot_max, rdvz);
    EXPECT_LE(rmax, 50.0) << "sc " << id << " rotating slot";
    EXPECT_LE(gmax, 50.0) << "sc " << id << " GVE";
    EXPECT_LE(lmax, 50.0) << "sc " << id << " LQR";
    EXPECT_NEAR(dvz, book, 0.25 * book) << "sc " << id << " cross-track Δv per orbit vs (10.47)";
  }
  std::printf(
      "cross-track Δv per orbit, spread across deputies: fixed phases %.3f mm/s, rotating %.3f mm/s\n",
      1e3 * (fixed_max - fixed_min), 1e3 * (rot_max - rot_min));
  EXPECT_LT(rot_max - rot_min, fixed_max - fixed_min) << "formation rotation balances the deputies' cost";
  // The rate in every deputy's guidance is the book's (10.52): −(16/17)(¾ J n sin²i) − ω̇0/17, in rad/s.
  const double k = -1.5 * jn * n, argp_dot = -k * (2.0 - 2.5 * std::pow(std::sin(inc), 2));
  const double alpha_dot = -(16.0 / 17.0) * 0.75 * jn * n * std::pow(std::sin(inc), 2) - argp_dot / 17.0;
  int code = -1;
  const auto q =
      shell(kBinary + "/bin/ffsim console archive query --json --file " + (tmp.dir / "rot.db").string() +
                " \"SELECT DISTINCT alpha_dot_radps FROM guidance WHERE rho_m > 0\"",
            code);
  ASSERT_EQ(code, 0) << q;
  const auto rows = nlohmann::json::parse(q)["rows"];
  ASSERT_EQ(rows.size(), 1u) << q;
  const double published =
      rows[0][0].is_string() ? std::stod(rows[0][0].get<std::string>()) : rows[0][0].get<double>();
  std::printf("α̇ in FormationGuidance %.6f °/day, book (10.52) %.6f °/day\n", published * 86400 * 180 / M_PI,
              alpha_dot * 86400 * 180 / M_PI);
  EXPECT_NEAR(published, alpha_dot, 1e-6 * std::fabs(alpha_dot)) << "p̄ = ā(1 − ē²) = ā here (ē = 0)";
}
