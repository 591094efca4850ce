// `ffsim validate` cases for the [Alfriend2010] worked examples of issue 3 (digests
// shared/research/seed-001-book-ch1-5.md §7 and seed-001-book-ch6-8.md). The same numbers are asserted by the
// unit tests named on each case; tolerances are half a unit of the last printed digit unless said otherwise.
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

Row abs_row(std::string quantity, std::string unit, std::string source, double published, double computed,
            double tol) {
  return Row{std::move(quantity), std::move(unit), std::move(source), published, computed, tol, false};
}

// Ex 2.2 / 2.3 (digest AC-03, AC-04); unit test tests/unit/astro/elements/orbital_elements_test.cpp.
std::vector<Row> ch2_j2() {
  const std::string s22 = "[Alfriend2010] Ex 2.2, AC-03", s23 = "[Alfriend2010] Ex 2.3, AC-04";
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
  return {
      abs_row("mean motion n (ā = 7100 km)", "rad/s", s22, 1.0553184e-3, r.mean_motion_radps, 5e-11),
      abs_row("period", "s", s22, 5953.83, period, 0.005),
      abs_row("δΩ per orbit (ī = 70°)", "rad", s22, -2.81627e-3, d_raan, 5e-9),
      abs_row("Δv per orbit to cancel δΩ", "m/s", s22, 19.829, dv, 5e-4),
      abs_row("differential δΩ per orbit, δi = 1/7100", "rad", s23, 1.0898e-6, d_raan_23, 5e-11),
      abs_row("Δv per orbit to cancel it", "m/s", s23, 7.6732e-3, dv23, 5e-8),
      abs_row("Δv per year", "m/s", s23, 40.7, dv23 * 365.25 * 86400.0 / period, 0.05),
  };
}

// Ex 3.1 / 3.2 (digest AC-08, AC-09); unit test tests/unit/astro/elements/brouwer_test.cpp.
std::vector<Row> ch3_brouwer() {
  const std::string s31 = "[Alfriend2010] Ex 3.1, AC-08", s32 = "[Alfriend2010] Ex 3.2, AC-09";
  const elements::NonsingularElements mean{7100e3, 0.0, 70 * kDeg, 0.05, 0.05, 45 * kDeg};
  const auto osc = elements::mean_to_osculating(mean, kBook);
  const auto back = elements::osculating_to_mean_first_order(osc, kBook);
  return {
      abs_row("osculating a (mean → osc)", "km", s31, 7109.3180, osc.a_m / 1e3, 1e-4),
      abs_row("osculating θ", "rad", s31, 5.0e-5, osc.theta_rad, 1e-6),
      abs_row("osculating i", "rad", s31, 1.221957, osc.i_rad, 5e-6),
      abs_row("osculating q1", "-", s31, 0.050625, osc.q1, 5e-6),
      abs_row("osculating q2", "-", s31, 0.050027, osc.q2, 5e-6),
      abs_row("osculating Ω", "rad", s31, 0.785467, osc.raan_rad, 5e-6),
      abs_row("mean a (first-order inverse)", "km", s32, 7099.99614, back.a_m / 1e3, 2e-4),
      abs_row("mean i", "rad", s32, 1.221731, back.i_rad, 5e-7),
      abs_row("mean q1", "-", s32, 0.0500006, back.q1, 5e-7),
      abs_row("mean q2", "-", s32, 0.04999994, back.q2, 5e-7),
      abs_row("mean Ω", "rad", s32, 0.7853984, back.raan_rad, 5e-7),
  };
}

// Ex 5.1 / 5.2 (digest AC-19, AC-20 with the errata n·t_f = 2 rad); unit test
// tests/unit/astro/relative/cw_test.cpp.
std::vector<Row> ch5_cw() {
  const std::string s51 = "[Alfriend2010] Ex 5.1, AC-19", s52 = "[Alfriend2010] Ex 5.2, AC-20";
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
  return {
      abs_row("ρx", "km", s51, 70.128, p.rho_x_m / 1e3, 5e-4),
      abs_row("ρy", "km", s51, 125.604, p.rho_y_m / 1e3, 5e-4),
      abs_row("ρz", "km", s51, 105.596, p.rho_z_m / 1e3, 5e-4),
      abs_row("αx", "deg", s51, 84.289, p.alpha_x_rad / kDeg, 5e-4),
      abs_row("αz", "deg", s51, 82.405, p.alpha_z_rad / kDeg, 5e-4),
      abs_row("Δv1 x / (a n)", "-", s52, -0.0017993, dv1(0), 1e-7),
      abs_row("Δv1 y / (a n)", "-", s52, -0.0192741, dv1(1), 1e-7),
      abs_row("Δv1 z / (a n)", "-", s52, 0.0058649, dv1(2), 1e-7),
      abs_row("Δv2 x / (a n)", "-", s52, 0.0056216, dv2(0), 1e-7),
      abs_row("Δv2 y / (a n)", "-", s52, -0.0017259, dv2(1), 1e-7),
      abs_row("Δv2 z / (a n)", "-", s52, 0.0164963, dv2(2), 1e-7),
      abs_row("total Δv / (a n)", "-", s52, 0.0377399, r ? r->total_mps() / vn : nan, 1e-7),
  };
}

// AC-32 (8.15), AC7-8 (7.140), AC8-4 (8.14); unit test tests/unit/astro/formation/formation_test.cpp.
std::vector<Row> ch8_no_drift() {
  constexpr EarthConstants kCh8{
      "ch8", 3.986004418e14, 6378137.0, {0, 0, 1.08263e-3, 0, 0, 0, 0}, 7.292115e-5};
  const std::string s = "[Alfriend2010] (8.15), AC-32";
  const auto inv_a = formation::j2_invariant_from_di(7500e3, 0.01, 65 * kDeg, 1.0 / 7500, kCh8);
  const auto inv_b = formation::j2_invariant_from_de(7500e3, 0.1, 50 * kDeg, 1.0 / 15000.0, kCh8);
  const double nan = std::nan("");
  return {
      abs_row("δa no drift, δi = 1e-4 (7100 km, e 0.05, 50°)", "m", s, -2.148,
              formation::no_drift_delta_a(7100e3, 0.05, 50 * kDeg, 0.0, 1e-4, kCh8), 5e-4),
      abs_row("δa no drift, δη = 1e-4", "m", s, -0.523,
              formation::no_drift_delta_a(7100e3, 0.05, 50 * kDeg, 1e-4, 0.0, kCh8), 5e-4),
      abs_row("δa per km of ρ (8000 km, e 0.01, 50°)", "m/km", "[Alfriend2010] Table 8.3, AC8-1", -2.37239,
              formation::no_drift_delta_a(8000e3, 0.01, 50 * kDeg, 0.0, 1.0 / 8000.0, kCh8),
              1e-5),  // as the unit test: the table's first-order column to ~1e-5
      abs_row("δa mean-circular, δi = 0.5/7100 (70°)", "m", "[Alfriend2010] (7.140), AC7-8", -0.983,
              formation::no_drift_delta_a_circular(7100e3, 70 * kDeg, 0.5 / 7100, kCh8), 5e-4),
      abs_row("J2-invariant δe, δi = 1/7500 (65°)", "-", "[Alfriend2010] (8.14), AC8-4", 0.005587,
              inv_a ? inv_a->de : nan, 5e-7),
      abs_row("J2-invariant δi, δe = 1/15000 (e 0.1, 50°)", "rad", "[Alfriend2010] (8.14), AC8-4", 2.261e-5,
              inv_b ? inv_b->di_rad : nan, 5e-9),
  };
}

// Ex 7.3 / 7.4 (digest seed-001-book-ch6-8.md AC7-7); unit test tests/unit/astro/relative/j2_models_test.cpp.
// Vadali's model minus a J2 numerical truth, along-track, after 15 chief orbits; the digest's suggested
// tolerances (0.5 m, 0.3 m) cover the truth integrator and the book's rounding of the initial states.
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
  return {
      abs_row("Vadali − truth along-track, 15 orbits (Ex 7.3)", "m", "[Alfriend2010] Ex 7.3, AC7-7", 11.34,
              along_error(d73), 0.5),
      abs_row("Vadali − truth along-track, 15 orbits (Ex 7.4)", "m", "[Alfriend2010] Ex 7.4, AC7-7", 3.29,
              along_error(d74), 0.3),
  };
}

// Tables 7.1–7.2 (digest seed-001-book-ch6-8.md AC7-9b); unit test GimAlfriend.Table72OneDayVersusJ2J5Truth
// in tests/unit/astro/relative/j2_models_test.cpp, through the same code (astro/relative/zonal_truth.hpp).
// Chief: Table 7.1 (osculating; Brouwer mean for the model). Deputy: chief + δæ of Table 7.2. GA driven by δæ
// (propagate_elements) against the book's J2–J5 curvilinear truth, 5-min samples over one day.
// The book gives bounds, not values: after one day the position error is below 2 m and the velocity error
// below 2 mm/s (Sec. 7.3.2). Those rows are published 0 (a perfect model) with the bound as the absolute
// tolerance. The peaks over the day are read off Figs 7.4–7.5 (about 2 m, 2 mm/s) and bounded as in the unit
// test (2.2 m, 2.3 mm/s).
std::vector<Row> ch7_ga() {
  const std::string s = "[Alfriend2010] Sec. 7.3.2, Tables 7.1–7.2, AC7-9b";
  const std::string sf = "[Alfriend2010] Figs 7.4–7.5 (envelope)";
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
      abs_row("GA − truth, position error norm at 1 day (book: < 2 m)", "m", s, 0.0,
              run ? run->final_error.head<3>().norm() : nan, 2.0),
      abs_row("GA − truth, velocity error norm at 1 day (book: < 2 mm/s)", "mm/s", s, 0.0,
              run ? run->final_error.tail<3>().norm() * 1e3 : nan, 2.0),
      abs_row("peak |position error component| over the day (≈ 2 m)", "m", sf, 0.0,
              run ? run->max_pos_m : nan, 2.2),
      abs_row("peak |velocity error component| over the day (≈ 2 mm/s)", "mm/s", sf, 0.0,
              run ? run->max_vel_mps * 1e3 : nan, 2.3),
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
