// `ffsim validate reid-ss`: Schweighart–Sedwick constants and the drag-augmented secular rates of [Reid2009]
// (digest shared/research/seed-000-reid-drag.md §2.12, §5 checks 5, 8, 11). The thesis (shared/seeds/000_*.txt)
// prints none of these numbers: they are the digest author's independent evaluation ("D") of the thesis's
// equations (App. B (B.17) corrected, (3.3)–(3.4), (4.38)) with its constants (L2537), Table 3-1 and the
// Table 4-2 orbit with ρ = 2.42e-11 held constant (L1665): `recomputed`, tolerance half a unit in the last
// digit the digest prints. Only TECSAS's ballistic coefficient is printed (Table 3-1). The unit test
// tests/unit/astro/relative/ss_test.cpp asserts the same.
#include <cmath>
#include <numbers>

#include "app/validate/validation.hpp"
#include "astro/relative/ss_drag.hpp"
#include "astro/relative/ss_j2.hpp"

namespace ffsim::validation {
namespace {

using namespace ffsim::astro;

constexpr double kDeg = std::numbers::pi / 180.0;
// Thesis constants (digest §2.2): μ = 3.986005e14 (printed 1e-14, a typo), J2 = 1.08263e-3, Re = 6378.137 km.
constexpr EarthConstants kReid{"reid", 3.986005e14, 6378137.0, {0, 0, 1.08263e-3, 0, 0, 0, 0}, 7.2921150e-5};

Row rec(std::string quantity, std::string unit, std::string source, double published, double computed,
        double tol) {
  return Row{std::move(quantity),
             std::move(unit),
             std::move(source),
             published,
             computed,
             tol,
             false,
             Provenance::recomputed,
             "half a unit in the last digit the digest prints"};
}

std::vector<Row> reid_ss() {
  const std::string s5 = "digest seed-000-reid-drag.md §2.12, §5 check 5 (D)";
  const relative::SsConstants k = relative::ss_constants(kReid.radius_m + 300e3, 78 * kDeg, kReid);
  Vec6 x0;
  x0 << 50, 0, 100, 0, 0, 0;
  const double ydot0 = relative::ss_drift_free(x0, k)(4);
  // Table 4-2 orbit, constant ρ = 2.42e-11 kg/m³, TECSAS C_D A/m = 2.3·2.22/175 (check 8).
  const double a = 6814.426e3, e = 0.02, i = 97.13523 * kDeg;
  const double ib = relative::ss_inv_beta(2.42e-11, 2.3 * 2.22 / 175.0, a);
  const Vec6 r = relative::ss_drag_secular_rates(a, e, i, ib, kReid);
  const double n = std::sqrt(kReid.mu_m3ps2 / (a * a * a)), day = 86400.0;
  const std::string s8 = "digest seed-000-reid-drag.md §5 check 8 (D): (4.38), Table 4-2";
  return {
      Row{"TECSAS ballistic coefficient m/(C_D A)", "kg/m²", "[Reid2009] Table 3-1 (L1066–1073)", 34.27,
          175.0 / (2.3 * 2.22), 0.005, false, Provenance::printed, "half a unit in the last printed digit"},
      rec("SS n at 300 km, i = 78°", "rad/s", s5, 1.15687366e-3, k.n_radps, 5e-12),
      rec("SS s", "-", s5, -6.446091e-4, k.s, 5e-11),
      rec("SS c", "-", s5, 0.999677644, k.c, 5e-10),
      rec("SS k/n", "-", s5, 0.999741677, k.k_radps / k.n_radps, 5e-10),
      rec("SS Ω̇", "deg/day", s5, -1.76380, k.raan_dot_radps * day / kDeg, 5e-6),
      rec("SS P (B.17, corrected)", "m/s", s5, 5.4762, k.p_mps, 5e-5),
      rec("PCO 100 m drift-free ẏ0 = −2nc·50", "m/s", "digest §5 check 11 (D): (3.3)-(3.4)", -0.115650, ydot0,
          5e-7),
      rec("1/β (TECSAS, ρ = 2.42e-11)", "-", s8, 4.8116e-6, ib, 5e-11),
      rec("dā/dt", "m/s", s8, -3.7393e-2, r(0), 5e-7),
      rec("dē/dt", "1/day", s8, -4.666e-6, r(1) * day, 5e-10),
      rec("dī/dt", "deg/day", s8, -4.309e-4, r(2) * day / kDeg, 5e-8),
      rec("dΩ̄/dt", "deg/day", s8, 0.98180, r(3) * day / kDeg, 5e-6),
      rec("dω̄/dt", "deg/day", s8, -3.64726, r(4) * day / kDeg, 5e-6),
      rec("dM̄/dt − n", "deg/day", s8, -3.76921, (r(5) - n) * day / kDeg, 5e-6),
  };
}

}  // namespace

FFSIM_VALIDATION_CASE("reid-ss",
                      "Schweighart–Sedwick constants and drag secular rates ([Reid2009], digest §5)",
                      reid_ss);

}  // namespace ffsim::validation
