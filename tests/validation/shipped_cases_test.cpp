// Every shipped scenarios/cases/*.yaml is run (as `ffsim astro compare` runs it: app/astro_case_yaml.hpp +
// astro/compare) and checked against the result its README row ("Shipped cases") claims. A case file without a
// claim here fails the test, so a new case needs both. Tolerances are said per claim.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <numbers>
#include <string>

#include "app/astro_case_yaml.hpp"
#include "app/astro_forces.hpp"
#include "app/validate/astro_reid_drag_case.hpp"

namespace ffsim {
namespace {

using astro::compare::CompareReport;
using astro::compare::ModelReport;

std::string cases_dir() {
  const char* src = std::getenv("FFSIM_SOURCE_DIR");
  return std::string(src ? src : ".") + "/scenarios/cases";
}

const ModelReport& row(const CompareReport& r, const std::string& deputy, const std::string& model) {
  const auto it = std::find_if(r.rows.begin(), r.rows.end(),
                               [&](const ModelReport& m) { return m.deputy == deputy && m.model == model; });
  if (it == r.rows.end()) throw std::runtime_error("no row " + deputy + "/" + model);
  return *it;
}

CompareReport run(const std::string& file) {
  auto c = cli::load_compare_case(cases_dir() + "/" + file);
  if (!c) throw std::runtime_error(file + ": " + c.error().message);
  auto r = astro::compare::run_compare(*c);
  if (!r) throw std::runtime_error(file + ": " + r.error().message);
  return *r;
}

// README: "[Alfriend2010] Ex 7.3/7.4 … Vadali along-track drift after 15 orbits: book (truth − model, read off
// Figs 7.9/7.10) −11 m / −3.5 m". Same tolerances as `ffsim validate ch7-vadali` (the figure rows there): ±0.5 m
// ("−11" printed to the unit) and ±0.25 m (the book's own spread, reading −3.5 vs its (5.64) −3.73 m).
void vadali_ex73() {
  const auto r = run("vadali-ex73-pco-j2.yaml");
  const double e73 = row(r, "ex7.3", "vadali").along_m.final_value;
  const double e74 = row(r, "ex7.4", "vadali").along_m.final_value;
  EXPECT_NEAR(-e73, -11.0, 0.5) << "Ex 7.3";
  EXPECT_NEAR(-e74, -3.5, 0.25) << "Ex 7.4";
  ::testing::Test::RecordProperty("vadali_ex73_along_final_m", std::to_string(e73));
  ::testing::Test::RecordProperty("vadali_ex74_along_final_m", std::to_string(e74));
}

// README: GA along-track, cross-track and range errors < 2 m: the book's bound (Sec. 7.3.2 L4178) "less than 2
// m … after one day", printed to one digit → < 2.5 m, over the whole day. The radial component is not asserted:
// through astro/compare it reaches 8.2 m (rectilinear LVLH; the same model and start in `ffsim validate ch7-ga`,
// curvilinear through astro/relative/zonal_truth, peak 2.0 m), a disagreement the README row states.
void ga_table71() {
  const auto r = run("ga-table71-eccentric.yaml");
  const auto& ga = row(r, "table7.1", "ga");
  EXPECT_LT(ga.along_m.max_abs, 2.5);
  EXPECT_LT(ga.cross_m.max_abs, 2.5);
  EXPECT_LT(ga.range_m.max_abs, 2.5);
  ::testing::Test::RecordProperty("ga_max_radial_m", std::to_string(ga.radial_m.max_abs));
}

// README: under the truth the in-plane ellipse shrinks by ≈ 2.5 % in 24 h ([Reid2009] Fig. 3-6; the digest's
// reproduction, ±0.5 %) and the drag-induced in-track drift (J2 + drag minus J2 only) is +0.2 m ± 0.4 m (the
// digest's Ch. 5 model; the thesis's Ch. 3 model's −4.6 m is not reproduced). As `ffsim validate reid-drag`,
// which runs the same case (checked field by field here).
void reid_tecsas() {
  auto c = cli::load_compare_case(cases_dir() + "/reid-tecsas-300km-drag.yaml");
  ASSERT_TRUE(c) << c.error().message;
  const auto v = validation::reid_tecsas_case();
  EXPECT_EQ(c->earth.mu_m3ps2, v.earth.mu_m3ps2);
  EXPECT_EQ(c->earth.radius_m, v.earth.radius_m);
  EXPECT_EQ(c->earth.j[2], v.earth.j[2]);  // J3…J6 are unused at zonal degree 2
  EXPECT_EQ(c->truth.drag, v.truth.drag);
  EXPECT_EQ(c->truth.zonal_degree, v.truth.zonal_degree);
  EXPECT_EQ(c->truth.cd_area_over_mass_m2pkg, v.truth.cd_area_over_mass_m2pkg);
  EXPECT_EQ(c->chief.init, v.chief.init);
  EXPECT_DOUBLE_EQ(c->chief.elements.a_m, v.chief.elements.a_m);
  EXPECT_DOUBLE_EQ(c->chief.elements.i_rad, v.chief.elements.i_rad);
  EXPECT_DOUBLE_EQ(c->chief.elements.raan_rad, v.chief.elements.raan_rad);
  EXPECT_EQ(c->chief.mass_kg, v.chief.mass_kg);
  EXPECT_EQ(c->deputies.at(0).rel_lvlh, v.deputies.at(0).rel_lvlh);
  EXPECT_EQ(c->duration_s, v.duration_s);
  const auto r = validation::truth_drift_shrink(*c, {1.0});
  auto j2_only = *c;
  j2_only.truth.drag = astro::force::DragModel::none;
  const auto j2 = validation::truth_drift_shrink(j2_only, {1.0});
  ASSERT_TRUE(r && j2);
  EXPECT_NEAR(r->at(0).drift_m - j2->at(0).drift_m, 0.2, 0.4);
  EXPECT_NEAR(r->at(0).shrink * 100, -2.5, 0.5);
  ::testing::Test::RecordProperty("reid_drag_drift_m", std::to_string(r->at(0).drift_m - j2->at(0).drift_m));
  ::testing::Test::RecordProperty("reid_shrink_pct", std::to_string(r->at(0).shrink * 100));
}

// README: "best J2 model < 10 m along-track, < 20 mm/s range-rate" (issue 19 item 3 acceptance bound, ours).
void near_circular() {
  const auto r = run("near-circular-800km-j2.yaml");
  for (const std::string d : {"pco-di", "pco-draan"}) {
    double best_along = 1e300, best_rr = 1e300;
    for (const auto& m : r.rows) {
      if (m.deputy != d || m.model == "cw") continue;
      if (m.along_m.max_abs < best_along) best_along = m.along_m.max_abs, best_rr = m.range_rate_mps.max_abs;
    }
    EXPECT_LT(best_along, 10.0) << d;
    EXPECT_LT(best_rr * 1e3, 20.0) << d;
  }
}

// README: "linearisation error only for CW/YA; nonlinear exact". The nonlinear Keplerian model shares the
// two-body truth's dynamics: its range error is the two integrators' (relative tolerance 1e-11 on a 7000 km
// orbit over 10 orbits ≪ 1 mm), asserted < 1 mm. CW and YA (circular chief: the same) drift along-track by
// the second-order (5.64) amount 9πρ²(2 + cos 2α)/(4a) per orbit = 3.029 m (ρ = 1 km, α = 0, a = 7000 km),
// 30.29 m in 10 orbits; the tolerance 0.5 m covers the periodic second-order terms (3ρ²/(2a) ≈ 0.2 m) and the
// third-order ones (ρ/a ≈ 1.4e-4 of the drift).
void cw_two_body() {
  const auto r = run("cw-pco-two-body.yaml");
  EXPECT_LT(row(r, "pco-1km", "nonlinear").range_m.max_abs, 1e-3);
  const double drift = 10 * 9 * std::numbers::pi * 1e6 * 3 / (4 * 7000e3);
  for (const std::string m : {"cw", "ya"}) {
    EXPECT_NEAR(std::abs(row(r, "pco-1km", m).along_m.final_value), drift, 0.5) << m;
  }
}

// README: "[MontenbruckGill2000] Fig. 3.1 orders of magnitude" at the demo orbit with every truth force on. The
// figure is a log-scale plot: each term is checked against the band read off it (a factor ~3 either side) and
// against the figure's ordering at ~500 km (two-body > J2 > J3-J6 > Moon > Sun > SRP at C_R·A/m = 0.015).
void demo_orbit_forces() {
  auto c = cli::load_compare_case(cases_dir() + "/demo-orbit-forces.yaml");
  if (!c) throw std::runtime_error("demo-orbit-forces.yaml: " + c.error().message);
  const auto r = cli::force_magnitudes(*c);
  ASSERT_TRUE(r.has_value()) << r.error().message;
  std::map<std::string, double> mean;
  for (const auto& f : r->rows) {
    EXPECT_TRUE(f.on) << f.name;
    mean[f.name] = f.orbit_mean_mps2;
  }
  EXPECT_NEAR(mean["two-body"], 8.4, 0.1);
  EXPECT_GT(mean["J2"], 5e-3);
  EXPECT_LT(mean["J2"], 4e-2);
  EXPECT_GT(mean["Moon"], 3e-7);
  EXPECT_LT(mean["Moon"], 3e-6);
  EXPECT_GT(mean["Sun"], 1e-7);
  EXPECT_LT(mean["Sun"], 1e-6);
  EXPECT_GT(mean["two-body"], mean["J2"]);
  EXPECT_GT(mean["J2"], mean["J3-J6"]);
  EXPECT_GT(mean["J3-J6"], mean["Moon"]);
  EXPECT_GT(mean["Moon"], mean["Sun"]);
  EXPECT_GT(mean["Sun"], mean["SRP"]);
}

TEST(ShippedCases, EachMeetsItsReadmeClaim) {
  const std::map<std::string, void (*)()> claims = {
      {"vadali-ex73-pco-j2.yaml", vadali_ex73},     {"ga-table71-eccentric.yaml", ga_table71},
      {"reid-tecsas-300km-drag.yaml", reid_tecsas}, {"near-circular-800km-j2.yaml", near_circular},
      {"cw-pco-two-body.yaml", cw_two_body},        {"demo-orbit-forces.yaml", demo_orbit_forces},
  };
  int seen = 0;
  for (const auto& e : std::filesystem::directory_iterator(cases_dir())) {
    if (e.path().extension() != ".yaml") continue;
    const auto name = e.path().filename().string();
    ++seen;
    const auto it = claims.find(name);
    if (it == claims.end()) {
      ADD_FAILURE() << name << ": no README claim checked here";
      continue;
    }
    SCOPED_TRACE(name);
    it->second();
  }
  EXPECT_EQ(seen, static_cast<int>(claims.size()));
}

}  // namespace
}  // namespace ffsim
