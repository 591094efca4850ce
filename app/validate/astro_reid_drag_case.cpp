// `ffsim validate reid-drag`: [Reid2009] Sec. 3.2.1, the TECSAS projected-circular formation (ρ = 100 m) at
// 300 km, i = 78°, J2 + drag, 24 h (Fig. 3-6), and the deputy area increase that cancels its in-track drift
// (thesis L1212, Figs 3-10/3-11: "an increase in area of the Deputy by an amount of 0.0025% of the nominal
// value was found to compensate for the previously found drift over a period of 24 hours").
// The thesis prints no drift or shrink in numbers (digest seed-000-reid-drag.md §4.A "Nothing else"); Fig. 3-6
// shows a negative in-track drift and a shrinking ellipse. The digest reproduced its models (§4.B): the Ch. 3
// model (SS equations + non-linear drag, each spacecraft about the SS circular reference) gives −4.6 m and
// −2.5 %, the Ch. 5 linear model +0.20 m and −2.79 %.
// Here: the ffsim truth (astro Propagator, CVODE precise, J2 + the thesis's exponential table at the height
// above the ellipsoid, TECSAS C_D·A/m = 2.3·2.22/175, Table 3-1), chief from the Brouwer mean circular orbit,
// deputy at the SS PCO state of §4.A (x0 = 50 m, z0 = 100 m, ẏ0 = −2nc·50 m), i.e.
// scenarios/cases/reid-tecsas-300km-drag.yaml. Metrics as the digest's §4.B: drift = change of the one-orbit
// mean of the LVLH Δy between the first and the last orbit of the 24 h; shrink = change of half the
// peak-to-peak Δx, first orbit vs last orbit. That SS state is not drift-free under a full J2 truth (its mean
// δa is off by ~5 cm: +7.1 m in 24 h with J2 alone), so the drag-induced drift is J2 + drag minus J2 only.
// Measured: drag-induced drift +0.2 m (as the digest's Ch. 5 model, not the Ch. 3 model's −4.6 m, which comes
// from the chief's km-scale oscillation about the SS reference at the orbital frequency modulating the
// density — an artefact of that model's reference, absent when both spacecraft are integrated in ECI);
// shrink −2.3 %; a +0.0025 % deputy area moves the drift by +4.2 m, the amount the thesis's compensation
// implies (+4.6 m). So ffsim reproduces the thesis's damping and its drag sensitivity, not its drift.
#include "app/validate/astro_reid_drag_case.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "app/validate/validation.hpp"
#include "astro/elements/brouwer.hpp"
#include "astro/elements/orbital_elements.hpp"
#include "astro/force/force_model.hpp"
#include "astro/frames/lvlh.hpp"
#include "astro/propagation/propagator.hpp"

namespace ffsim::validation {

using namespace ffsim::astro;

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

Result<StateEci> initial_state(const compare::SpacecraftCase& sc, const EarthConstants& earth) {
  switch (sc.init) {
    case compare::InitKind::eci:
      return sc.eci;
    case compare::InitKind::osculating_elements:
      return elements::to_state(sc.elements, earth.mu_m3ps2);
    case compare::InitKind::mean_elements: {
      auto ns = elements::to_nonsingular(sc.elements);
      if (!ns) return tl::unexpected(ns.error());
      return elements::to_state(elements::mean_to_osculating(*ns, earth), earth.mu_m3ps2);
    }
    case compare::InitKind::relative_lvlh:
      break;
  }
  return make_error(ErrorCode::invalid_argument, "reid drag: the chief must not be relative");
}
}  // namespace

compare::CompareCase reid_tecsas_case() {
  compare::CompareCase c;
  c.name = "reid-tecsas-300km-drag";
  c.earth = {"custom", 3.986005e14, 6378137.0, kEgm96.j, kEgm96.omega_radps};
  for (std::size_t k = 3; k < c.earth.j.size(); ++k) c.earth.j[k] = 0.0;
  c.earth.j[2] = 1.08263e-3;
  c.truth.zonal_degree = 2;
  c.truth.drag = force::DragModel::exponential;
  c.truth.cd_area_over_mass_m2pkg = 0.029177;  // 2.3·2.22/175, Table 3-1
  c.chief.name = "tecsas-c";
  c.chief.mass_kg = 175.0;
  c.chief.init = compare::InitKind::mean_elements;
  c.chief.elements = {6678.137e3, 0.0, 78.0 * kDeg, 320.0 * kDeg, 0.0, 0.0};
  compare::SpacecraftCase d;
  d.name = "tecsas-d";
  d.mass_kg = 175.0;
  d.init = compare::InitKind::relative_lvlh;
  d.rel_lvlh << 50.0, 0.0, 100.0, 0.0, -0.115650, 0.0;  // reid-ss row "PCO 100 m drift-free ẏ0"
  c.deputies.push_back(d);
  c.duration_s = 86400.0;
  return c;
}

Result<std::vector<DriftShrink>> truth_drift_shrink(const compare::CompareCase& c,
                                                    const std::vector<double>& deputy_area_factor,
                                                    double step_s) {
  if (c.deputies.empty() || c.deputies.front().init != compare::InitKind::relative_lvlh) {
    return make_error(ErrorCode::invalid_argument, "reid drag: needs a first deputy given relative_lvlh");
  }
  auto config = [&](const compare::SpacecraftCase& sc, double factor) {
    force::ForceModelConfig f;
    f.earth = c.earth;
    f.zonal_max_degree = c.truth.zonal_degree;
    f.drag = c.truth.drag;
    f.cd_area_over_mass_m2pkg = factor * sc.cd_area_over_mass_m2pkg.value_or(c.truth.cd_area_over_mass_m2pkg);
    f.reference_mass_kg = sc.mass_kg;
    return f;
  };
  const auto& dep = c.deputies.front();
  const force::ForceModel chief_force(config(c.chief, 1.0), c.epoch);
  auto chief0 = initial_state(c.chief, c.earth);
  if (!chief0) return tl::unexpected(chief0.error());
  const Vec3 acc0 =
      chief_force.perturbing_acceleration(0.0, chief0->pos_eci_m, chief0->vel_eci_mps, c.chief.mass_kg);
  const StateEci dep0 = frames::lvlh_to_eci(*chief0, dep.rel_lvlh, &acc0);
  propagation::PropagatorConfig pc;
  pc.tol = propagation::precise_tolerances();
  auto chief = propagation::Propagator::create(chief_force, *chief0, c.chief.mass_kg, 0.0, pc);
  if (!chief) return tl::unexpected(chief.error());
  std::vector<force::ForceModel> forces;
  forces.reserve(deputy_area_factor.size());
  std::vector<std::unique_ptr<propagation::Propagator>> deps;
  for (double f : deputy_area_factor) {
    forces.emplace_back(config(dep, f), c.epoch);
    auto p = propagation::Propagator::create(forces.back(), dep0, dep.mass_kg, 0.0, pc);
    if (!p) return tl::unexpected(p.error());
    deps.push_back(std::move(*p));
  }
  auto osc = elements::to_classical(*chief0, c.earth.mu_m3ps2);
  if (!osc) return tl::unexpected(osc.error());
  const double a = c.chief.init == compare::InitKind::mean_elements ? c.chief.elements.a_m : osc->a_m;
  const double period = 2 * std::numbers::pi * std::sqrt(std::pow(a, 3) / c.earth.mu_m3ps2);
  const auto per_orbit = static_cast<std::size_t>(std::round(period / step_s));
  const auto steps = static_cast<std::size_t>(std::round(c.duration_s / step_s));
  if (steps + 1 < 2 * per_orbit)
    return make_error(ErrorCode::invalid_argument, "reid drag: under two orbits");
  std::vector<std::vector<Vec6>> x(deps.size());
  for (std::size_t k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) * step_s;
    auto cs = (*chief)->advance_to(t);
    if (!cs) return tl::unexpected(cs.error());
    const Vec3 acc = chief_force.perturbing_acceleration(t, cs->pos_eci_m, cs->vel_eci_mps, c.chief.mass_kg);
    for (std::size_t i = 0; i < deps.size(); ++i) {
      auto ds = deps[i]->advance_to(t);
      if (!ds) return tl::unexpected(ds.error());
      x[i].push_back(frames::eci_to_lvlh(*cs, *ds, &acc));
    }
  }
  std::vector<DriftShrink> out;
  for (const auto& s : x) {
    auto window = [&](std::size_t first) {
      double ysum = 0, xmin = s[first](0), xmax = s[first](0);
      for (std::size_t k = first; k < first + per_orbit; ++k) {
        ysum += s[k](1);
        xmin = std::min(xmin, s[k](0));
        xmax = std::max(xmax, s[k](0));
      }
      return std::pair{ysum / static_cast<double>(per_orbit), 0.5 * (xmax - xmin)};
    };
    const auto [y0, ax0] = window(0);
    const auto [y1, ax1] = window(s.size() - per_orbit);
    out.push_back({y1 - y0, ax1 / ax0 - 1.0});
  }
  return out;
}

namespace {

std::vector<Row> reid_drag() {
  const double probe = 1.0 + 0.0025e-2;  // the thesis's +0.0025 %
  const auto run = truth_drift_shrink(reid_tecsas_case(), {1.0, probe});
  auto j2_case = reid_tecsas_case();
  j2_case.truth.drag = force::DragModel::none;
  const auto j2 = truth_drift_shrink(j2_case, {1.0});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double d0 = run ? (*run)[0].drift_m : nan, d1 = run ? (*run)[1].drift_m : nan;
  const double dj2 = j2 ? (*j2)[0].drift_m : nan;
  const double shrink = run ? (*run)[0].shrink : nan;
  const std::string s4b = "digest seed-000-reid-drag.md §4.B";
  return {
      {"drag-induced in-track drift in 24 h (J2 + drag minus J2 only)", "m",
       s4b + ", Ch. 5 model reproduced, PCO 300 km e = 0 (+0.20 m)", 0.20, d0 - dj2, 0.4, false,
       Provenance::recomputed,
       "±0.4 m: the digest's spread of this drift metric with the averaging window (§4.B); the thesis's Ch. "
       "3 "
       "model gives −4.6 m instead (not reproduced by a full truth, see the case's comment)"},
      {"in-plane shrink in 24 h (half peak-to-peak Δx, last/first − 1)", "%",
       s4b + ", Ch. 3 model reproduced (−2.50 %; Ch. 5 model −2.79 %)", -2.5, shrink * 100, 0.5, false,
       Provenance::recomputed,
       "±0.5 %: the digest's own two models differ by 0.3 % and its ε/n estimate says 2.8 % (§2.7); the "
       "thesis's Fig. 3-6 shows the shrink, not its size"},
      {"drift change from a +0.0025 % deputy area (the thesis's compensation)", "m",
       "[Reid2009] Sec. 3.2.1 L1212 (0.0025 % cancels the 24 h drift); " + s4b + " −4.6 → −0.04 m", 4.56,
       d1 - d0, 0.5, false, Provenance::recomputed,
       "±0.5 m: 0.0025 printed to 2 digits (±2 %, ±0.09 m) plus the ±0.4 m window spread of the drift "
       "metric"},
  };
}

}  // namespace

FFSIM_VALIDATION_CASE("reid-drag",
                      "TECSAS PCO at 300 km, J2 + drag, 24 h: drift, shrink, the 0.0025 % area that cancels "
                      "the drift ([Reid2009] Sec. 3.2.1)",
                      reid_drag);

}  // namespace ffsim::validation
