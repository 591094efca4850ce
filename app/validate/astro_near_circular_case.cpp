// `ffsim validate near-circular-j2` (issue 19 item 3): our own acceptance case, not a published one. The
// "published" column is the acceptance bound's centre, 0 (a perfect model), with the bound as the absolute
// tolerance; every computed value is recomputed by `ffsim astro compare` on this case (astro/compare: the
// CVODE J2 truth minus each model started from the mean differential elements).
#include "app/validate/astro_near_circular_case.hpp"

#include <fmt/core.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "app/validate/validation.hpp"
#include "astro/formation/element_formations.hpp"

namespace ffsim::validation {

using namespace ffsim::astro;

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

// Deputy = chief + δ (q1 = e cos ω, q2 = e sin ω, λ = ω + M), classical mean elements.
compare::SpacecraftCase deputy(const std::string& name, double alpha_rad,
                               const compare::SpacecraftCase& chief, const EarthConstants& earth) {
  const auto& c = chief.elements;
  auto d = formation::pco_elements(1000.0, alpha_rad, c.a_m, c.i_rad);
  const double q10 = c.e * std::cos(c.argp_rad), q20 = c.e * std::sin(c.argp_rad);
  const auto dn = formation::with_no_drift(*d, c.a_m, q10, q20, c.i_rad, earth);
  const double q1 = q10 + dn.dq1, q2 = q20 + dn.dq2, w = std::atan2(q2, q1);
  compare::SpacecraftCase s;
  s.name = name;
  s.init = compare::InitKind::mean_elements;
  s.elements = {c.a_m + dn.da_m,
                std::hypot(q1, q2),
                c.i_rad + dn.di_rad,
                c.raan_rad + dn.draan_rad,
                w,
                std::remainder(c.argp_rad + c.mean_anomaly_rad + dn.dlambda_rad - w, 2 * std::numbers::pi)};
  return s;
}

Row abs_row(std::string quantity, std::string unit, std::string source, double computed, double tol) {
  return Row{std::move(quantity),
             std::move(unit),
             std::move(source),
             0.0,
             computed,
             tol,
             false,
             Provenance::requirement,
             "the issue 19 item 3 acceptance bound (ours, not from a source)"};
}

std::vector<Row> near_circular() {
  const std::string src = "issue 19 item 3; ffsim astro compare (CVODE J2 truth)";
  const auto c = near_circular_case();
  const auto r = compare::run_compare(c);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<Row> rows;
  for (const auto& d : c.deputies) {
    const compare::ModelReport* best = nullptr;
    const compare::ModelReport* hcw = nullptr;
    if (r) {
      for (const auto& m : r->rows) {
        if (m.deputy != d.name) continue;
        if (m.model == "cw") {
          hcw = &m;
        } else if (!best || m.along_m.max_abs < best->along_m.max_abs) {
          best = &m;
        }
      }
    }
    const std::string who = best ? best->model : "?";
    const std::string beside =
        hcw ? fmt::format("HCW {:.4g} mm/s", hcw->range_rate_mps.max_abs * 1e3) : "HCW ?";
    rows.push_back(abs_row(fmt::format("{}: best J2 model ({}) max |along-track error| ({})", d.name, who,
                                       hcw ? fmt::format("HCW {:.4g} m", hcw->along_m.max_abs) : "HCW ?"),
                           "m", src, best ? best->along_m.max_abs : nan, 10.0));
    rows.push_back(abs_row(fmt::format("{}: same model max |range-rate error| ({})", d.name, beside), "mm/s",
                           src, best ? best->range_rate_mps.max_abs * 1e3 : nan, 20.0));
  }
  return rows;
}
}  // namespace

compare::CompareCase near_circular_case() {
  compare::CompareCase c;
  c.name = std::string("near-circular-800km-j2");
  c.title = std::string("1 km PCOs (δi and δΩ) at 800 km, mean elements, J2 truth, 4 days");
  c.source = std::string("issue 19 item 3");
  c.earth = kEgm96;
  for (int k = 3; k <= 6; ++k) c.earth.j[static_cast<std::size_t>(k)] = 0.0;
  c.earth.name = "custom";
  c.truth.zonal_degree = 2;
  c.truth.precise = true;
  c.elements_are = compare::ElementConvention::mean;
  c.start = compare::ModelStart::elements;
  c.chief.name = std::string("chief");
  c.chief.init = compare::InitKind::mean_elements;
  c.chief.elements = {7178137.0, 0.0, 98.6 * kDeg, 30.0 * kDeg, 0.0, 90.0 * kDeg};
  c.deputies.push_back(deputy("pco-di", 0.0, c.chief, c.earth));
  c.deputies.push_back(deputy("pco-draan", 90.0 * kDeg, c.chief, c.earth));
  c.models = {compare::ModelKind::cw, compare::ModelKind::ss, compare::ModelKind::vadali,
              compare::ModelKind::ga};
  c.duration_s = 4 * 86400.0;
  c.output_step_s = 60.0;
  return c;
}

FFSIM_VALIDATION_CASE(
    "near-circular-j2",
    "1 km PCOs at 800 km from mean elements, J2 truth, 4 days: best J2 model vs HCW (issue 19)",
    near_circular);

}  // namespace ffsim::validation
