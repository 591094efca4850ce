// `ffsim validate` cases for the [Alfriend2010] worked examples of issue 3. Every reference value was checked
// against the full text (shared/seeds/001_*.txt; the text has no page numbers, so rows cite example, equation,
// table or section and the text line L…); digests shared/research/seed-001-book-ch1-5.md and -ch6-8.md.
// Provenance per row: `printed` (the book's number, tolerance half a unit in its last printed digit plus any
// model difference said in the row), `figure` (read off a plot by the book's authors), `recomputed` (the
// digest author's independent scratch re-implementation "[V]", or another named computation). The unit tests
// named on each case assert the same numbers.
#include <cmath>
#include <numbers>

#include "app/validate/validation.hpp"
#include "astro/constants.hpp"
#include "astro/elements/brouwer.hpp"
#include "astro/elements/secular.hpp"
#include "astro/formation/element_formations.hpp"
#include "astro/frames/lvlh.hpp"
#include "astro/relative/cw.hpp"
#include "astro/relative/gim_alfriend.hpp"
#include "astro/relative/nonlinear.hpp"
#include "astro/relative/vadali_j2.hpp"
#include "astro/relative/zonal_truth.hpp"

namespace ffsim::validation {
namespace {

using namespace ffsim::astro;

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

Row printed(std::string quantity, std::string unit, std::string source, double published, double computed,
            double tol, std::string basis = "half a unit in the last printed digit") {
  return Row{std::move(quantity), std::move(unit), std::move(source), published, computed, tol, false,
             Provenance::printed, std::move(basis)};
}
Row recomputed(std::string quantity, std::string unit, std::string source, double published, double computed,
               double tol, std::string basis = "half a unit in the last digit the recomputation prints") {
  return Row{std::move(quantity),    std::move(unit), std::move(source), published, computed, tol, false,
             Provenance::recomputed, std::move(basis)};
}
Row figure(std::string quantity, std::string unit, std::string source, double published, double computed,
           double tol, std::string basis) {
  return Row{std::move(quantity), std::move(unit), std::move(source), published, computed, tol, false,
             Provenance::figure,  std::move(basis)};
}
// The book prints J2 = 1082.63e-6 (L984): ±0.005e-6, i.e. ±4.6e-6 relative on anything proportional to J2, for
// examples that do not state their constants (Ex 3.1, Table 8.3).
constexpr double kJ2Rel = 0.005 / 1082.63;
const std::string kJ2Basis =
    "half a unit in the last printed digit + 4.6e-6 × the J2 term (the book's J2 is printed "
    "to 6 digits, L984; the example does not state its constants)";
// The digest's independent re-implementation ("[V]" values).
const std::string kV1 = "digest seed-001-book-ch1-5.md [V] (scratch re-implementation)";
const std::string kV7 = "digest seed-001-book-ch6-8.md [V] (scratch re-implementation)";

// Ex 2.2 / 2.3 (book L1094–1108; digest §2.8, AC-03, AC-04); unit test
// tests/unit/astro/elements/orbital_elements_test.cpp. Constants as the book's Ex 2.2 text (astro::kBook).
std::vector<Row> ch2_j2() {
  const std::string s22 = "[Alfriend2010] Ex 2.2 (L1096)", s23 = "[Alfriend2010] Ex 2.3 (L1102–1108)";
  const double a = 7100e3, i = 70 * kDeg;
  const auto r = elements::j2_secular_rates(a, 0.0, i, kBook);
  const double period = 2 * kPi / r.mean_motion_radps;
  const double d_raan = r.raan_dot_radps * period;
  const double dv = std::abs(d_raan * std::sqrt(kBook.mu_m3ps2 / a) * std::sin(i));
  const double h = 1e-7, di = 1.0 / 7100.0;
  const double dOm_di = (elements::j2_secular_rates(a, 0.0, i + h, kBook).raan_dot_radps -
                         elements::j2_secular_rates(a, 0.0, i - h, kBook).raan_dot_radps) /
                        (2 * h);
  const double d_raan_23 = dOm_di * di * period;
  const double dv23 = std::abs(d_raan_23 * std::sqrt(kBook.mu_m3ps2 / a) * std::sin(i));
  const double per_year = dv23 * 365.25 * 86400.0 / period;
  return {
      printed("δΩ per orbit (ī = 70°), from (2.115d)", "rad", s22, -0.00282, d_raan, 5e-6),
      printed("Δv per orbit to cancel δΩ", "m/s", s22 + ", (2.117)", 19.829, dv, 5e-4),
      printed("Δv per orbit to cancel the differential δΩ, δi = 1/7100", "m/s", s23 + ", (2.118)", 7.6732e-3,
              dv23, 5e-8),
      printed("Δv per year", "m/s", s23 + " \"41 m/s\"", 41.0, per_year, 0.5,
              "printed to 2 digits: ±0.5 m/s (the book does not give its year; 365 vs 365.25 d is 0.03 m/s)"),
      recomputed("mean motion n (ā = 7100 km)", "rad/s", kV1 + " AC-03", 1.0553184e-3, r.mean_motion_radps,
                 5e-11),
      recomputed("period", "s", kV1 + " AC-03", 5953.83, period, 0.005),
      recomputed("δΩ per orbit", "rad", kV1 + " AC-03", -2.81627e-3, d_raan, 5e-9),
      recomputed("differential δΩ per orbit, δi = 1/7100", "rad", kV1 + " §2.8", 1.0898e-6, d_raan_23, 5e-11),
      recomputed("Δv per year", "m/s", kV1 + " §2.8 (40.67 at 5300.4 orbits/yr)", 40.67, per_year, 0.005),
  };
}

// Ex 3.1 / 3.2 (book L1267–1285, (3.24)–(3.26); digest §3 table, AC-08, AC-09); unit test
// tests/unit/astro/elements/brouwer_test.cpp. The book's Ex 3.2 takes "the osculating elements of the previous
// example as given"; the inverse of (3.25) rounded as printed misses (3.26) by ~3e-6 in q2 and i, so the book
// used its unrounded values, as ffsim does.
std::vector<Row> ch3_brouwer() {
  const std::string s31 = "[Alfriend2010] Ex 3.1, (3.25) L1275", s32 = "[Alfriend2010] Ex 3.2, (3.26) L1283";
  const elements::NonsingularElements mean{7100e3, 0.0, 70 * kDeg, 0.05, 0.05, 45 * kDeg};
  const auto osc = elements::mean_to_osculating(mean, kBook);
  const auto back = elements::osculating_to_mean_first_order(osc, kBook);
  // Ex 3.2: first-order inverse, "minor differences" from Ex 3.1's inputs (L1285). Those differences (the
  // book's own round trip, (3.26) − (3.24)) are the O(J2²) terms a first-order inverse leaves, and so the
  // amount by which two first-order implementations may differ: the model-difference part of the tolerance.
  auto rt = [](double printed_mean, double input, double half_unit) {
    return half_unit + std::abs(printed_mean - input);
  };
  const std::string b32 =
      "half a unit in the last printed digit + |(3.26) − (3.24)|, the book's own round-trip "
      "residual (O(J2²), what a first-order inverse leaves)";
  return {
      printed("osculating a (mean → osc)", "km", s31, 7109.31795, osc.a_m / 1e3,
              5e-6 + kJ2Rel * std::abs(osc.a_m - mean.a_m) / 1e3, kJ2Basis),
      printed("osculating θ", "rad", s31, 0.00005, osc.theta_rad, 5e-6),
      printed("osculating i", "rad", s31, 1.22196, osc.i_rad, 5e-6),
      printed("osculating q1", "-", s31, 0.05063, osc.q1, 5e-6),
      printed("osculating q2", "-", s31, 0.05003, osc.q2, 5e-6),
      printed("osculating Ω", "rad", s31, 0.78547, osc.raan_rad, 5e-6),
      printed("mean a (first-order inverse)", "km", s32, 7099.996055, back.a_m / 1e3,
              rt(7099.996055, 7100.0, 5e-7), b32),
      printed("mean θ", "rad", s32, 0.000008, back.theta_rad, rt(0.000008, 0.0, 5e-7), b32),
      printed("mean i", "rad", s32, 1.221731, back.i_rad, rt(1.221731, 70 * kDeg, 5e-7), b32),
      printed("mean q1", "-", s32, 0.0500006, back.q1, rt(0.0500006, 0.05, 5e-8), b32),
      printed("mean q2", "-", s32, 0.04999994, back.q2, rt(0.04999994, 0.05, 5e-9), b32),
      printed("mean Ω", "rad", s32, 0.7853984, back.raan_rad, rt(0.7853984, 45 * kDeg, 5e-8), b32),
      recomputed("osculating a", "km", kV1 + " §3 Ex 3.1", 7109.317980, osc.a_m / 1e3, 5e-7),
      recomputed("mean a", "km", kV1 + " §3 Ex 3.2", 7099.996139, back.a_m / 1e3, 5e-7),
      recomputed("mean i", "rad", kV1 + " §3 Ex 3.2", 1.22173098, back.i_rad, 5e-9),
      recomputed("mean q1", "-", kV1 + " §3 Ex 3.2", 0.05000060, back.q1, 5e-9),
      recomputed("mean q2", "-", kV1 + " §3 Ex 3.2", 0.04999994, back.q2, 5e-9),
      recomputed("mean Ω", "rad", kV1 + " §3 Ex 3.2", 0.78539838, back.raan_rad, 5e-9),
  };
}

// Ex 5.1 / 5.2 (book L2363–2451; digest AC-19, AC-20 with the errata n·t_f = 2 rad: the text's "3.22 hours"
// and "= 2" disagree, and Ex 5.1's ȳ'(0) = −0.002 disagrees with its ẏ(0) = −151.116 m/s = −0.02·a n, used
// here); unit test tests/unit/astro/relative/cw_test.cpp.
std::vector<Row> ch5_cw() {
  const std::string s52 = "[Alfriend2010] Ex 5.2";
  const double a = 6978e3, n = std::sqrt(3.986e14 / (a * a * a)), vn = a * n;
  Vec6 x1;
  x1 << 0.01 * a, 0.02 * a, 0.015 * a, 0.001 * vn, -0.02 * vn, 0.002 * vn;
  const auto p = relative::cw_bounded_params(x1, n);
  Vec6 x2;
  x2 << 0.01 * a, 0.02 * a, 0.015 * a, 0.001 * vn, 0.001 * vn, 0.001 * vn;
  const auto r = relative::cw_two_impulse_rendezvous(x2, n, 2.0 / n);
  const double nan = std::nan("");
  const Vec3 dv1 = r ? Vec3(r->dv1_lvlh_mps / vn) : Vec3::Constant(nan);
  const Vec3 dv2 = r ? Vec3(r->dv2_lvlh_mps / vn) : Vec3::Constant(nan);
  const std::string k19 = kV1 + " AC-19 (Ex 5.1 prints only Fig. 5.2)";
  const std::string k20 = kV1 + " AC-20";
  const std::string conv =
      "half a unit in the last printed digit; (5.43) lists v(t_f) = −Δv_II ((5.39)), "
      "so ffsim's −Δv_II is compared";
  return {
      recomputed("ρx", "km", k19, 70.128, p.rho_x_m / 1e3, 5e-4),
      recomputed("ρy", "km", k19, 125.604, p.rho_y_m / 1e3, 5e-4),
      recomputed("ρz", "km", k19, 105.596, p.rho_z_m / 1e3, 5e-4),
      recomputed("αx", "deg", k19, 84.289, p.alpha_x_rad / kDeg, 5e-4),
      recomputed("αz", "deg", k19, 82.405, p.alpha_z_rad / kDeg, 5e-4),
      recomputed("Δv1 x / (a n) (the book's (5.42) prints −0.00178)", "-", k20, -0.0017993, dv1(0), 5e-8),
      printed("Δv1 y / (a n)", "-", s52 + " (5.42)", -0.01927, dv1(1), 5e-6),
      printed("Δv1 z / (a n)", "-", s52 + " (5.42)", 0.005865, dv1(2), 5e-7),
      printed("v(t_f) x / (a n) = −Δv2 x", "-", s52 + " (5.43)", -0.00562, -dv2(0), 5e-6, conv),
      printed("v(t_f) y / (a n) = −Δv2 y", "-", s52 + " (5.43)", 0.00173, -dv2(1), 5e-6, conv),
      printed("v(t_f) z / (a n) = −Δv2 z", "-", s52 + " (5.43)", -0.0165, -dv2(2), 5e-5, conv),
      printed("total Δv / (a n), (5.41) 2-norms", "-", s52 + " L2451", 0.03774, r ? r->total_mps() / vn : nan,
              5e-6),
      recomputed("total Δv / (a n)", "-", k20, 0.0377399, r ? r->total_mps() / vn : nan, 5e-8),
  };
}

// (8.15) via (8.48): Table 8.3 (book L4905–4928, Ex 8.1: a0 = 8000 km, e0 = 0.01, i0 = 50°, δi = ρ/a0,
// δq2 = −ρ/(2a0) so δη = 0), first-order column, printed to 0.1 mm; the 0.80 km row prints −0.1879, a misprint
// of −1.8979 (the other columns read −1.89…). The other rows are the digest's [V] (AC-32, AC7-8, AC8-4): the
// book prints the formulas (7.140), (8.14), (8.15) but no numbers for them. Unit test
// tests/unit/astro/formation/formation_test.cpp.
std::vector<Row> ch8_no_drift() {
  constexpr EarthConstants kCh8{
      "ch8", 3.986004418e14, 6378137.0, {0, 0, 1.08263e-3, 0, 0, 0, 0}, 7.292115e-5};
  const std::string t83 = "[Alfriend2010] Table 8.3 L4918, first-order column";
  const auto inv_a = formation::j2_invariant_from_di(7500e3, 0.01, 65 * kDeg, 1.0 / 7500, kCh8);
  const auto inv_b = formation::j2_invariant_from_de(7500e3, 0.1, 50 * kDeg, 1.0 / 15000.0, kCh8);
  const double nan = std::nan("");
  auto table83 = [&](double rho_m) {
    return formation::no_drift_delta_a(8000e3, 0.01, 50 * kDeg, 0.0, rho_m / 8000e3, kCh8);
  };
  return {
      printed("δa no drift, ρ = 1.6 km", "m", t83, -3.7958, table83(1.6e3), 5e-5 + kJ2Rel * 3.7958, kJ2Basis),
      printed("δa no drift, ρ = 8 km", "m", t83, -18.9790, table83(8e3), 5e-5 + kJ2Rel * 18.9790, kJ2Basis),
      printed("δa no drift, ρ = 160 km", "m", t83, -379.5801, table83(160e3), 5e-5 + kJ2Rel * 379.5801,
              kJ2Basis),
      recomputed("δa no drift, δi = 1e-4 (7100 km, e 0.05, 50°)", "m", kV1 + " AC-32 (8.15)", -2.148,
                 formation::no_drift_delta_a(7100e3, 0.05, 50 * kDeg, 0.0, 1e-4, kCh8), 5e-4),
      recomputed("δa no drift, δη = 1e-4", "m", kV1 + " AC-32 (8.15)", -0.523,
                 formation::no_drift_delta_a(7100e3, 0.05, 50 * kDeg, 1e-4, 0.0, kCh8), 5e-4),
      recomputed("δa mean-circular, δi = 0.5/7100 (70°)", "m", kV7 + " AC7-8 (7.140)", -0.983,
                 formation::no_drift_delta_a_circular(7100e3, 70 * kDeg, 0.5 / 7100, kCh8), 5e-4),
      recomputed("J2-invariant δe, δi = 1/7500 (65°)", "-", kV7 + " AC8-4 (8.14)", 0.005587,
                 inv_a ? inv_a->de : nan, 5e-7),
      recomputed("J2-invariant δi, δe = 1/15000 (e 0.1, 50°)", "rad", kV7 + " AC8-4 (8.14)", 2.261e-5,
                 inv_b ? inv_b->di_rad : nan, 5e-9),
  };
}

// Ex 7.3 / 7.4 (book Sec. 7.5 L4376–4392, Figs 7.9–7.10; digest seed-001-book-ch6-8.md §7.5, AC7-7); unit test
// tests/unit/astro/relative/j2_models_test.cpp. Vadali's model vs a J2 numerical truth, along-track, after 15
// chief orbits. The book prints only its reading of the figures' in-track drift, as "errors … between the
// linear and the nonlinear simulation" of −11 m (Ex 7.3) and −3.5 m (Ex 7.4): truth − model (the digest's
// reading; ffsim's model − truth is +), so the `figure` rows compare truth − model. The book's own (5.64)
// two-body estimates of the same drift are −11.2 and −3.73 m. The `recomputed` rows are the digest's
// pure-Python re-implementation (model − truth).
std::vector<Row> ch7_vadali() {
  constexpr EarthConstants kEx73{
      "ex73", 3.986004415e14, 6378137.0, {0, 0, 1.0826267e-3, 0, 0, 0, 0}, 7.292115e-5};
  const StateEci c0{Vec3(5023.558528005, 5023.558528005, 0) * 1e3,
                    Vec3(-1.810956397226, 1.810956397226, 7.041120373157) * 1e3};
  const StateEci d73{Vec3(5023.437579954, 5023.679067423, 0.469973680) * 1e3,
                     Vec3(-1.810792589537, 1.810419297938, 7.041300610075) * 1e3};
  const StateEci d74{Vec3(5024.067715322, 5023.402914470, 0.171195964) * 1e3,
                     Vec3(-1.810892863426, 1.810892391776, 7.040872374521) * 1e3};
  relative::ChiefReference mean;
  mean.a_m = 7100e3;
  mean.i_rad = 70 * kDeg;
  mean.raan_rad = 45 * kDeg;
  mean.earth = kEx73;
  const relative::VadaliJ2Model model(mean);
  const relative::NonlinearJ2Model truth(c0, 0.0, kEx73, 2.0);
  const double t15 = 15 * 2 * kPi / std::sqrt(kEx73.mu_m3ps2 / std::pow(7100e3, 3));
  const Vec3 acc = relative::j2_gravity_eci(c0.pos_eci_m, kEx73);
  auto along_error = [&](const StateEci& d0) {
    const Vec6 x0 = frames::eci_to_lvlh(c0, d0, &acc);
    auto m = model.propagate(x0, 0.0, t15);
    auto t = truth.propagate(x0, 0.0, t15);
    return m && t ? (*m)(1) - (*t)(1) : std::nan("");
  };
  const double e73 = along_error(d73), e74 = along_error(d74);
  return {
      figure("truth − Vadali along-track drift, 15 orbits (Ex 7.3)", "m",
             "[Alfriend2010] Ex 7.3 L4384, read off Fig. 7.9", -11.0, -e73, 0.5,
             "printed \"-11 m\" to the unit: ±0.5 m (the book's (5.64) value −11.2 lies inside)"),
      figure("truth − Vadali along-track drift, 15 orbits (Ex 7.4)", "m",
             "[Alfriend2010] Ex 7.4 L4394, read off Fig. 7.10", -3.5, -e74, 0.25,
             "a figure reading printed to 0.1 m; its uncertainty is at least the book's own spread between "
             "the reading −3.5 and its (5.64) estimate −3.73 m (0.23 m), taken as ±0.25 m"),
      recomputed("Vadali − truth along-track, 15 orbits (Ex 7.3)", "m", kV7 + " §7.5", 11.34, e73, 0.005),
      recomputed("Vadali − truth along-track, 15 orbits (Ex 7.4)", "m", kV7 + " §7.5", 3.29, e74, 0.005),
  };
}

// Tables 7.1–7.2 (book Sec. 7.3.2 L4155–4170; digest seed-001-book-ch6-8.md AC7-9b); unit test
// GimAlfriend.Table72OneDayVersusJ2J5Truth in tests/unit/astro/relative/j2_models_test.cpp, through the same
// code (astro/relative/zonal_truth.hpp). Chief: Table 7.1 (osculating; Brouwer mean for the model). Deputy:
// chief + δæ of Table 7.2. GA driven by δæ (propagate_elements) against the book's J2–J5 curvilinear truth,
// 5-min samples over one day. The book prints bounds, not values (L4178): "The position errors are less than
// 2 m and the velocity errors are less than 2 mm/s after one day", about Figs 7.4–7.5, which plot the errors
// over the day. Read as bounds on the whole plotted day (peak |component|) and at its end; the rows are
// reference 0 (a perfect model) with the bound as the tolerance. "2" is printed to one digit, so the bound is
// < 2.5 (half a unit in the last printed digit); the truth is the book's own (J2–J5, both spacecraft in ECI,
// curvilinear differencing), so no model-difference term is added.
std::vector<Row> ch7_ga() {
  const std::string s = "[Alfriend2010] Sec. 7.3.2 L4178, Tables 7.1–7.2, Figs 7.4–7.5";
  const std::string b = "bound \"less than 2\" printed to one digit: < 2.5";
  const elements::NonsingularElements chief_osc{8500e3, 170 * kDeg, 70 * kDeg, 9.397e-2, 3.420e-2, 45 * kDeg};
  Vec6 dae;  // [δa δθ δi δq1 δq2 δΩ], m, rad, –
  dae << -103.624, -1.104e-3 * kDeg, 7.076e-4 * kDeg, 4.262e-5, -9.708e-6, 3.227e-3 * kDeg;
  const auto chief = relative::mean_chief_reference(chief_osc, kEgm96);
  const double nan = std::nan("");
  Result<relative::ElementDrivenErrors> run = make_error(ErrorCode::invalid_argument, "no chief");
  if (chief) {
    const relative::GimAlfriendModel ga(*chief);
    run = relative::ga_elements_vs_zonal_truth(ga, chief_osc, dae, kEgm96, 86400.0, 300.0);
  }
  return {
      printed("GA − truth, position error norm at 1 day (book: < 2 m)", "m", s, 0.0,
              run ? run->final_error.head<3>().norm() : nan, 2.5, b),
      printed("GA − truth, velocity error norm at 1 day (book: < 2 mm/s)", "mm/s", s, 0.0,
              run ? run->final_error.tail<3>().norm() * 1e3 : nan, 2.5, b),
      printed("peak |position error component| over the day (book: < 2 m)", "m", s, 0.0,
              run ? run->max_pos_m : nan, 2.5, b),
      printed("peak |velocity error component| over the day (book: < 2 mm/s)", "mm/s", s, 0.0,
              run ? run->max_vel_mps * 1e3 : nan, 2.5, b),
  };
}

}  // namespace

FFSIM_VALIDATION_CASE("ch2-j2", "J2 secular rates and the Δv to cancel them ([Alfriend2010] Ex 2.2, 2.3)",
                      ch2_j2);
FFSIM_VALIDATION_CASE("ch3-brouwer", "Brouwer mean ↔ osculating ([Alfriend2010] Ex 3.1, 3.2, App. E)",
                      ch3_brouwer);
FFSIM_VALIDATION_CASE("ch5-cw", "CW bounded motion and two-impulse rendezvous ([Alfriend2010] Ex 5.1, 5.2)",
                      ch5_cw);
FFSIM_VALIDATION_CASE("ch7-vadali", "Vadali's J2 model vs a J2 truth, 15 orbits ([Alfriend2010] Ex 7.3, 7.4)",
                      ch7_vadali);
FFSIM_VALIDATION_CASE("ch7-ga",
                      "Gim–Alfriend STM vs a J2–J5 truth, 1 day ([Alfriend2010] Sec. 7.3, Tables 7.1, 7.2)",
                      ch7_ga);
FFSIM_VALIDATION_CASE("ch8-no-drift",
                      "No-drift and J2-invariant conditions ([Alfriend2010] 8.14, 8.15, 7.140)",
                      ch8_no_drift);

}  // namespace ffsim::validation
