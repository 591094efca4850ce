// `ffsim astro forces` (app/astro_forces.hpp) on scenarios/cases/demo-orbit-forces.yaml, the demo orbit with
// every force on: the LEO ordering and magnitudes of [MontenbruckGill2000] Fig. 3.1 (figure: orders of
// magnitude at ~500 km, read as bands of a factor ~3), and the exact values where there are ones.
#include "app/astro_forces.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <string>

#include "app/astro_case_yaml.hpp"
#include "astro/force/srp.hpp"

namespace ffsim::cli {
namespace {

std::map<std::string, ForceRow> rows() {
  const char* d = std::getenv("FFSIM_SOURCE_DIR");
  auto c = load_compare_case(std::string(d ? d : ".") + "/scenarios/cases/demo-orbit-forces.yaml");
  EXPECT_TRUE(c.has_value()) << (c ? "" : c.error().message);
  auto r = force_magnitudes(*c);
  EXPECT_TRUE(r.has_value()) << (r ? "" : r.error().message);
  std::map<std::string, ForceRow> out;
  for (const auto& row : r->rows) out[row.name] = row;
  // 500 km: the shadow half-angle asin(R_e/r) = 68° → ≈ 62 % sunlit (β of the demo orbit is large: more).
  EXPECT_GT(r->sunlit_fraction, 0.6);
  EXPECT_LE(r->sunlit_fraction, 1.0);
  return out;
}

TEST(AstroForces, DemoOrbitOrderingAndMagnitudes) {
  auto f = rows();
  for (const char* name : {"two-body", "J2", "J3-J6", "drag", "SRP", "Sun", "Moon"}) {
    ASSERT_TRUE(f.count(name)) << name;
    EXPECT_TRUE(f[name].on) << name;
  }
  // two-body μ/r² at 6878 km ≈ 8.43 m/s²; J2 (3/2) J2 μ R²/r⁴ × [1, 3] ≈ 1.2e-2 … 3.5e-2 over latitudes.
  EXPECT_NEAR(f["two-body"].orbit_mean_mps2, 8.43, 0.05);
  EXPECT_GT(f["J2"].orbit_mean_mps2, 5e-3);
  EXPECT_LT(f["J2"].orbit_max_mps2, 4e-2);
  // Fig. 3.1 at LEO: J3–J6 ~1e-5…1e-4; Moon ~1e-6; Sun ~5e-7; drag ~1e-7…1e-6 (500 km, A/m 0.01); SRP ~1e-7.
  EXPECT_GT(f["J3-J6"].orbit_mean_mps2, 5e-6);
  EXPECT_LT(f["J3-J6"].orbit_max_mps2, 2e-4);
  EXPECT_GT(f["Moon"].orbit_max_mps2, 5e-7);
  EXPECT_LT(f["Moon"].orbit_max_mps2, 3e-6);
  EXPECT_GT(f["Sun"].orbit_max_mps2, 2e-7);
  EXPECT_LT(f["Sun"].orbit_max_mps2, 1e-6);
  EXPECT_GT(f["drag"].orbit_mean_mps2, 3e-8);
  EXPECT_LT(f["drag"].orbit_mean_mps2, 3e-6);
  // Ordering at LEO: two-body > J2 > J3–J6 > Moon > Sun (tidal ratio (GM☾/GM⊙)(AU/384400 km)³ ≈ 2.2).
  EXPECT_GT(f["two-body"].orbit_mean_mps2, f["J2"].orbit_mean_mps2);
  EXPECT_GT(f["J2"].orbit_mean_mps2, f["J3-J6"].orbit_mean_mps2);
  EXPECT_GT(f["J3-J6"].orbit_mean_mps2, f["Moon"].orbit_max_mps2);
  EXPECT_GT(f["Moon"].orbit_max_mps2, f["Sun"].orbit_max_mps2);
  // SRP in full sunlight is exactly P⊙ C_R A/m (AU/|r⊙ − r|)²: with |r⊙| in January 0.9833 AU (perihelion)
  // the maximum over the orbit is 4.56e-6 · 0.015 / 0.9833² = 7.07e-8 within the Earth–Sun distance's change
  // over the orbit and the ±R/AU parallax (< 1e-3).
  EXPECT_NEAR(f["SRP"].orbit_max_mps2 / (astro::force::kSolarPressure_Npm2 * 0.015 / (0.9833 * 0.9833)), 1.0,
              1e-3);
}

}  // namespace
}  // namespace ffsim::cli
