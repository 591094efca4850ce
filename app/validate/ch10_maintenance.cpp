// `ffsim validate ch10-maintenance`: [Alfriend2010] Sec. 10.5.3, the seven-satellite year of two-impulse-per-
// orbit formation keeping (digest seed-001-book-ch9-10.md §6.5, acceptance checks AC10-12/13).
// Setup (book (10.48), errata "7.092 km" → 7092 km): chief mean a0 = 7092 km, θ0 = 0, i0 = 70°, q1 = q2 = 0,
//   Ω0 = 45°; seven deputies on a ρ = 1 km PCO, α(0) = 0°, 15°, …, 90°, α̇ = 0 and α̇ = −2.723°/day (the value
//   the book's simulations used; (10.52) gives −2.772, digest ⚠).
// Truth: one CVODE propagator per spacecraft (astro Propagator, Encke, Adams), two-body + J2 only (the book's
//   ch. 10 examples: "J2 only", digest §10), book constants (astro::kBook). Initial states: mean elements
//   (chief + (10.41) + (8.15)) → osculating by Brouwer (App. E) → ECI. No navigation noise, no DDS.
// Control: spacecraft/control/gve_impulsive.hpp on mean elements from the true osculating states (Brouwer
//   inverse), replanned at the start of every chief orbit, impulses at the nearest 1 s step, applied in the
//   deputy's own LVLH; no minimum impulse bit (the book has no thruster model).
// Cost: Σ_j ‖Δv_j‖₂ per deputy (AC10-13), integrated over kDays and scaled to 365.25 days. kDays is the full
//   year: the α̇ ≠ 0 cost of one deputy varies with α(t) over 66 days, so a shorter run would not give each
//   deputy its yearly mix of "good" and "bad" phases.
#include <fmt/format.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "app/validate/validation.hpp"
#include "astro/constants.hpp"
#include "astro/elements/brouwer.hpp"
#include "astro/elements/orbital_elements.hpp"
#include "astro/force/force_model.hpp"
#include "astro/formation/element_mapping.hpp"
#include "astro/frames/lvlh.hpp"
#include "astro/propagation/propagator.hpp"
#include "spacecraft/control/gve_impulsive.hpp"
#include "spacecraft/control/thruster.hpp"

namespace ffsim::validation {
namespace {

namespace el = astro::elements;
namespace ctl = fsw::control;
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kDay_s = 86400.0;
constexpr double kYear_s = 365.25 * kDay_s;
constexpr double kDays = 365.25;
constexpr double kMass_kg = 100.0;

struct Ch10Result {
  std::vector<double> dv_per_year;  // per deputy, Σ‖Δv‖₂ scaled to a year
  std::vector<double> dv_l1_per_year;
  std::string error;
};

// One formation (7 deputies, common α̇) over `days`.
Ch10Result run_formation(double alpha_dot_radps, double days) {
  Ch10Result out;
  const astro::EarthConstants earth = astro::kBook;
  astro::force::ForceModelConfig fm;
  fm.earth = earth;
  fm.zonal_max_degree = 2;
  const astro::force::ForceModel model(fm, astro::time::Epoch{});
  astro::propagation::PropagatorConfig pc;  // Encke + Adams, default tolerances (rtol 1e-11, 1e-5 m)

  const el::NonsingularElements chief_mean{7092e3, 0.0, 70.0 * kDeg, 0.0, 0.0, 45.0 * kDeg};
  auto make =
      [&](const el::NonsingularElements& mean) -> Result<std::unique_ptr<astro::propagation::Propagator>> {
    const auto osc = el::mean_to_osculating(mean, earth);
    auto s = el::to_state(osc, earth.mu_m3ps2);
    if (!s) return tl::unexpected(s.error());
    return astro::propagation::Propagator::create(model, *s, kMass_kg, 0.0, pc);
  };
  auto chief = make(chief_mean);
  if (!chief) return {{}, {}, chief.error().message};

  struct Deputy {
    ctl::PcoSlot slot;
    std::unique_ptr<astro::propagation::Propagator> prop;
    ctl::TwoImpulseKeeper keeper;
    ctl::DeltaVLedger ledger;
  };
  ctl::KeeperConfig kc;
  kc.dt_s = 1.0;
  kc.thruster.min_impulse_bit_ns = 0.0;
  kc.thruster.max_thrust_n = 1e3;  // impulsive
  kc.earth = earth;
  std::vector<Deputy> deps;
  for (int k = 0; k <= 6; ++k) {
    ctl::PcoSlot slot{1000.0, 15.0 * k * kDeg, alpha_dot_radps, 0.0};
    auto d = ctl::pco_reference(slot, 0.0, chief_mean.a_m, chief_mean.i_rad, earth);
    if (!d) return {{}, {}, d.error().message};
    auto dth = astro::formation::to_delta_theta(chief_mean, *d);
    if (!dth) return {{}, {}, dth.error().message};
    el::NonsingularElements m = chief_mean;
    m.a_m += (*dth)(0), m.theta_rad += (*dth)(1), m.i_rad += (*dth)(2);
    m.q1 += (*dth)(3), m.q2 += (*dth)(4), m.raan_rad += (*dth)(5);
    auto p = make(m);
    if (!p) return {{}, {}, p.error().message};
    deps.push_back(Deputy{slot, std::move(*p), ctl::TwoImpulseKeeper(kc), ctl::DeltaVLedger(kMass_kg, 0.0)});
  }

  const double t_end = days * kDay_s;
  double t = 0.0;
  while (true) {
    // Burns due at this step (each deputy is advanced only to its own events).
    for (auto& dp : deps) {
      const auto due = dp.keeper.next_burn_step_s();
      if (!due || std::abs(*due - t) > 0.5 * kc.dt_s) continue;
      auto s = dp.prop->advance_to(t);
      if (!s) return {{}, {}, s.error().message};
      if (auto dv = dp.keeper.burn_at(t, dp.prop->mass_kg())) {
        if (auto ok = dp.prop->apply_impulse(astro::frames::lvlh_vector_to_eci(*s, *dv)); !ok) {
          return {{}, {}, ok.error().message};
        }
        dp.ledger.book(*dv);
      }
    }
    if (deps.front().keeper.replan_due(t)) {  // all deputies share the chief's orbit clock
      auto cs = (*chief)->advance_to(t);
      if (!cs) return {{}, {}, cs.error().message};
      for (auto& dp : deps) {
        auto s = dp.prop->advance_to(t);
        if (!s) return {{}, {}, s.error().message};
        auto rel = ctl::mean_relative_state(t, *cs, *s, earth);
        if (!rel) return {{}, {}, rel.error().message};
        auto plan = dp.keeper.replan(rel->chief, rel->d, dp.slot);
        if (!plan) return {{}, {}, plan.error().message};
      }
    }
    double t_next = deps.front().keeper.next_replan_s();
    for (const auto& dp : deps) {
      if (auto b = dp.keeper.next_burn_step_s()) t_next = std::min(t_next, *b);
    }
    t_next = std::round(t_next / kc.dt_s) * kc.dt_s;
    if (t_next > t_end) break;
    t = t_next;
  }
  for (const auto& dp : deps) {
    out.dv_per_year.push_back(dp.ledger.total_dv_l2_mps() * kYear_s / t_end);
    out.dv_l1_per_year.push_back(dp.ledger.total_dv_l1_mps() * kYear_s / t_end);
  }
  return out;
}

double sum(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s;
}

std::vector<Row> run_case(double days) {
  const std::string src = "[Alfriend2010] Sec. 10.5.3 L6169 (text on Fig. 10.19)";
  // Printed values to half a unit in their last digit (41, 185, 181, "6": ±0.5 m/s/yr). The book gives 25.8
  // as the average per satellite of the fuel-balanced formation, whose seven lines Fig. 10.19 shows
  // superposed: each deputy's row is that figure reading (the text has no figure to read the spread off;
  // ±0.5 m/s/yr assumed, the one-digit precision of the other values).
  const std::string b05 = "half a unit in the last printed digit";
  const std::string b25 =
      "Fig. 10.19 shows the seven lines on the printed average 25.8; reading ±0.5 assumed";
  const auto r0 = run_formation(0.0, days);
  const auto r1 = run_formation(-2.723 * kDeg / kDay_s, days);
  std::vector<Row> rows;
  if (!r0.error.empty() || !r1.error.empty()) {
    rows.push_back(
        {"run failed: " + r0.error + r1.error, "", src, 1.0, NAN, 0.0, true, Provenance::unspecified, ""});
    return rows;
  }
  const auto P = Provenance::printed;
  rows.push_back(
      {"Δv per year, α(0) = 0°, α̇ = 0", "m/s/yr", src, 41.0, r0.dv_per_year[0], 0.5, false, P, b05});
  rows.push_back(
      {"Δv per year, α(0) = 90°, α̇ = 0", "m/s/yr", src, 6.0, r0.dv_per_year[6], 0.5, false, P, b05});
  rows.push_back(
      {"Δv per year, 7 deputies, α̇ = 0", "m/s/yr", src, 185.0, sum(r0.dv_per_year), 0.5, false, P, b05});
  for (int k = 0; k <= 6; ++k) {
    rows.push_back({fmt::format("Δv per year, α(0) = {}°, α̇ = −2.723°/day", 15 * k), "m/s/yr", src, 25.8,
                    r1.dv_per_year[k], 0.5, false, Provenance::figure, b25});
  }
  rows.push_back({"Δv per year, 7 deputies, α̇ = −2.723°/day", "m/s/yr", src, 181.0, sum(r1.dv_per_year), 0.5,
                  false, P, b05});
  return rows;
}

}  // namespace

// For tests and benchmarks: the same rows over a shorter integration (scaled to a year).
std::vector<Row> ch10_maintenance_rows(double days) { return run_case(days); }

FFSIM_VALIDATION_CASE("ch10-maintenance",
                      "Sec. 10.5 two-impulse formation keeping, 7 deputies, 1 year, CVODE J2 truth",
                      [] { return run_case(kDays); });

}  // namespace ffsim::validation
