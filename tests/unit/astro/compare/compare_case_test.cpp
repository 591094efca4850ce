// Tests of astro/compare/compare_case.hpp (the core of `ffsim astro compare`) on small cases with known
// answers. (Kept beside the case-file tests; tests/unit/astro/ lists only the library's own parts.)
#include "astro/compare/compare_case.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>

#include "astro/elements/brouwer.hpp"
#include "astro/elements/orbital_elements.hpp"

namespace ffsim::astro::compare {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

CompareCase two_body_pco() {
  CompareCase c;
  c.name = std::string("two-body-pco");  // a temporary: GCC 12 -Wrestrict false positive on = "literal"
  c.truth.zonal_degree = 0;
  c.chief.elements = {7000e3, 0.0, 50 * kDeg, 0.0, 0.0, 0.0};
  const double n = std::sqrt(c.earth.mu_m3ps2 / std::pow(7000e3, 3));
  SpacecraftCase d;
  d.name = std::string("pco");
  d.init = InitKind::relative_lvlh;
  d.rel_lvlh << 0.0, 1000.0, 0.0, 500.0 * n, 0.0, 1000.0 * n;  // CW PCO ρ = 1 km, (5.24)–(5.36)
  c.deputies.push_back(d);
  c.models = {ModelKind::cw, ModelKind::nonlinear};
  c.duration_s = 2 * 2 * std::numbers::pi / n;
  c.output_step_s = 120.0;
  return c;
}

TEST(Compare, NonlinearKeplerMatchesTwoBodyTruth) {
  // With a two-body truth the nonlinear Keplerian model has the same dynamics: the errors are the truth
  // integrator's (default preset, Encke: ~1e-6 m over two orbits) and the model's RK4 (~1e-11 relative), so
  // 1e-4 m is a loose bound. CW's linearisation error is (3/2)(ρ²/a)-sized per orbit: between 0.1 and 20 m.
  const auto r = run_compare(two_body_pco());
  ASSERT_TRUE(r.has_value()) << r.error().message;
  ASSERT_EQ(r->rows.size(), 2u);
  const auto& cw = r->rows[0];
  const auto& nl = r->rows[1];
  EXPECT_EQ(cw.model, "cw");
  EXPECT_EQ(nl.model, "nonlinear");
  EXPECT_LT(nl.along_m.max_abs, 1e-4);
  EXPECT_LT(nl.radial_m.max_abs, 1e-4);
  EXPECT_LT(nl.range_rate_mps.max_abs, 1e-7);
  EXPECT_GT(cw.along_m.max_abs, 0.1);
  EXPECT_LT(cw.along_m.max_abs, 20.0);
  EXPECT_NEAR(r->truth_range0_m, 1000.0, 1e-9);
  EXPECT_LE(cw.along_m.rms, cw.along_m.max_abs);
  EXPECT_EQ(r->samples, static_cast<int>(std::ceil(two_body_pco().duration_s / 120.0 - 1e-9)) + 1);
}

TEST(Compare, RejectsBadCases) {
  auto c = two_body_pco();
  c.duration_s = -1.0;
  EXPECT_EQ(run_compare(c).error().code, ErrorCode::invalid_argument);
  c = two_body_pco();
  c.chief.elements.e = 1.0;
  EXPECT_NE(run_compare(c).error().message.find("chief.e"), std::string::npos);
  c = two_body_pco();
  c.models.clear();
  EXPECT_FALSE(run_compare(c).has_value());
}

// [Alfriend2010] Ex 7.3/7.4 given as the book builds them (digest seed-001-book-ch6-8.md §2.5 [V]): mean
// chief ā = 7100 km, ī = 70°, Ω̄ = 45°, θ̄ = 0; PCO ρ = 0.5 km, α = 0 (δi, J2-matched δā (7.140) = −0.983 m)
// and α = 90° (δΩ, δā = 0), plus α = 45°; mean elements, J2-only truth, 15 chief orbits.
CompareCase ex73_mean(std::optional<ModelStart> start) {
  constexpr EarthConstants kEx73{
      "ex73", 3.986004415e14, 6378137.0, {0, 0, 1.0826267e-3, 0, 0, 0, 0}, 7.292115e-5};
  CompareCase c;
  c.name = std::string("ex73-mean");
  c.earth = kEx73;
  c.truth.zonal_degree = 2;
  c.chief.init = InitKind::mean_elements;
  c.chief.elements = {7100e3, 0.0, 70 * kDeg, 45 * kDeg, 0.0, 0.0};
  const double a = 7100e3, rho = 500.0, di = rho / a;
  const double da = -3.5 * kEx73.j2() * std::pow(kEx73.radius_m / a, 2) * std::sin(140 * kDeg) * di * a;
  SpacecraftCase d;
  d.init = InitKind::mean_elements;
  d.name = std::string("alpha0");
  d.elements = {a + da, rho / (2 * a), 70 * kDeg + di, 45 * kDeg, 270 * kDeg, 90 * kDeg};  // δq2 = −ρ/2a
  c.deputies.push_back(d);
  d.name = std::string("alpha90");  // δq1 = −ρ/2a, δΩ = −ρ/(a sin i), δλ = ρ cos i/(a sin i)
  const double dl = rho * std::cos(70 * kDeg) / (a * std::sin(70 * kDeg));
  d.elements = {a,          rho / (2 * a),  70 * kDeg, 45 * kDeg - rho / (a * std::sin(70 * kDeg)),
                180 * kDeg, dl - 180 * kDeg};
  c.deputies.push_back(d);
  // α = 45°: δi and δΩ both, so the planes' nodes part at δΩ̇ = (dΩ̇/di) δi and SS's l (B.15) is not 0.
  const double s45 = std::sqrt(0.5), di45 = di * s45, dq = -rho / (2 * a) * s45, w45 = std::atan2(dq, dq);
  const double da45 = -3.5 * kEx73.j2() * std::pow(kEx73.radius_m / a, 2) * std::sin(140 * kDeg) * di45 * a;
  d.name = std::string("alpha45");
  d.elements = {a + da45, rho / (2 * a), 70 * kDeg + di45, 45 * kDeg - rho * s45 / (a * std::sin(70 * kDeg)),
                w45,      dl * s45 - w45};
  c.deputies.push_back(d);
  c.models = {ModelKind::ss, ModelKind::ga};
  c.start = start;
  const double n = std::sqrt(kEx73.mu_m3ps2 / std::pow(a, 3));
  c.duration_s = 15 * 2 * std::numbers::pi / n;
  c.output_step_s = 120.0;
  return c;
}

TEST(Compare, ElementStartRemovesTheSecondOrderDeltaADrift) {
  // Issue 19 item 1. From the state, GA drifts along-track by the (5.64) two-body linearisation of the
  // start: 9πρ²(2 + cos 2α)/(4a) per orbit, 11.2 m (α = 0) and 3.7 m (α = 90°) in 15 orbits (digest [V]);
  // from δæ with D(t0) that drift is gone: below 2 m for both (the book's ~1 m/day GA accuracy, Sec. 7.3.2).
  const auto el = run_compare(ex73_mean(std::nullopt));  // default: elements for element-given deputies
  const auto st = run_compare(ex73_mean(ModelStart::state));
  ASSERT_TRUE(el.has_value()) << el.error().message;
  ASSERT_TRUE(st.has_value()) << st.error().message;
  ASSERT_EQ(el->rows.size(), 6u);
  EXPECT_EQ(el->rows[1].model, "ga");
  EXPECT_EQ(el->rows[1].start, ModelStart::elements);
  EXPECT_EQ(st->rows[1].start, ModelStart::state);
  EXPECT_EQ(el->starts[0].mean_from, "as given");
  EXPECT_NEAR(st->rows[1].along_m.final_value, 11.2, 1.0);
  EXPECT_NEAR(st->rows[3].along_m.final_value, 3.7, 0.5);
  EXPECT_LT(el->rows[1].along_m.max_abs, 2.0);
  EXPECT_LT(el->rows[3].along_m.max_abs, 2.0);
}

TEST(Compare, SsHasNoInclinationDrift) {
  // Issue 19 item 2: why SS is worse than CW on Ex 7.3. SS's in-plane equations do not depend on δi, so a
  // J2-matched δi formation (δā = −0.983 m, (7.140): no drift in truth) is predicted to drift at
  // −(3/2) n δā: +139 m in 15 orbits, which is SS's along-track error (±10 %: periodic and O(J2²) parts).
  // Without δi (α = 90°, δΩ only) SS from the mean elements is within 5 m, and its radial and cross-track
  // errors stay at metres (the r̄ reference radius, ss_reference_from_mean).
  const auto r = run_compare(ex73_mean(std::nullopt));
  ASSERT_TRUE(r.has_value()) << r.error().message;
  const auto& ss0 = r->rows[0];
  const auto& ss90 = r->rows[2];
  ASSERT_EQ(ss0.model, "ss");
  const double n = std::sqrt(3.986004415e14 / std::pow(7100e3, 3));
  EXPECT_NEAR(ss0.along_m.final_value, -1.5 * n * -0.9828 * r->duration_s, 14.0);
  EXPECT_LT(ss90.along_m.max_abs, 5.0);
  EXPECT_LT(ss0.radial_m.max_abs, 2.0);
  EXPECT_LT(ss90.cross_m.max_abs, 5.0);
  // SS's secular cross-track amplitude l (B.15): with δi and δΩ (α = 45°) the planes part and the truth's
  // cross-track amplitude grows by l·t ≈ 27 m in 15 orbits; with (B.15)'s printed sign against our δΩ it
  // shrank instead (≈ 55 m cross-track error). Now within 5 m.
  const auto& ss45 = r->rows[4];
  ASSERT_EQ(ss45.deputy, "alpha45");
  EXPECT_LT(ss45.cross_m.max_abs, 5.0);
}

TEST(Compare, OsculatingElementsReachTheMeanModelsThroughTheBrouwerInverse) {
  // The same case given in osculating elements (App. E of the mean ones): GA still starts from the exact
  // δæ, the mean models from δǣ by the Brouwer inverse, and the report says so; the GA result is the same
  // to the inverse's round trip (well below the 2 m of the mean-element case).
  auto c = ex73_mean(std::nullopt);
  for (auto* sc : {&c.chief, &c.deputies[0], &c.deputies[1], &c.deputies[2]}) {
    auto ns = elements::to_nonsingular(sc->elements);
    ASSERT_TRUE(ns.has_value());
    auto osc = elements::to_classical(elements::mean_to_osculating(*ns, c.earth));
    ASSERT_TRUE(osc.has_value());
    sc->elements = *osc;
    sc->init = InitKind::osculating_elements;
  }
  const auto r = run_compare(c);
  ASSERT_TRUE(r.has_value()) << r.error().message;
  EXPECT_EQ(r->starts[0].mean_from, "Brouwer inverse of the osculating elements");
  EXPECT_EQ(r->rows[0].init, "Σ̄δǣ+SS ẏ0 mean (from osc)");
  EXPECT_EQ(r->rows[1].init, "δæ osc, D(t0)");
  EXPECT_LT(r->rows[1].along_m.max_abs, 2.0);
  EXPECT_LT(r->rows[3].along_m.max_abs, 2.0);
}

TEST(Compare, ElementStartNeedsElements) {
  auto c = two_body_pco();
  c.start = ModelStart::elements;
  const auto r = run_compare(c);
  ASSERT_FALSE(r.has_value());
  EXPECT_NE(r.error().message.find("init = elements"), std::string::npos);
  auto m = ex73_mean(std::nullopt);
  m.elements_are = ElementConvention::osculating;
  const auto e = check_case(m);
  ASSERT_FALSE(e.has_value());
  EXPECT_NE(e.error().message.find("elements_are: osculating"), std::string::npos);
}

TEST(Compare, ModelNamesRoundTrip) {
  for (auto name : model_names()) {
    const auto k = model_from_name(name);
    ASSERT_TRUE(k.has_value()) << name;
    EXPECT_EQ(model_name(*k), name);
  }
  EXPECT_FALSE(model_from_name("hill").has_value());
}

}  // namespace
}  // namespace ffsim::astro::compare
