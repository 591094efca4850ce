// Tests of astro/compare/compare_case.hpp (the core of `ffsim astro compare`) on small cases with known
// answers. (Kept beside the case-file tests; tests/unit/astro/ lists only the library's own parts.)
#include "astro/compare/compare_case.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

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
