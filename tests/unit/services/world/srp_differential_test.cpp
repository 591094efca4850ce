// The world's truth with differential SRP (issue 19 item 5): scenarios/srp-differential.yaml run open-loop
// (WorldCore, no thrust) against its SRP-free twin (`truth.srp=false`); the along-track drift that SRP adds to
// each deputy relative to the chief, y_srp − y_twin in the chief's LVLH, is checked against the hand estimate
// of the scenario's header:
//   df = P⊙ Δ(C_R A/m) (AU/|r⊙|)² cos β   (in-plane differential SRP, β the Sun's elevation over the orbit plane),
//   cylindrical shadow half-angle φ in the plane: cos φ = √(1 − R_e²/r²)/cos β,
//   mean radial differential acceleration ā_R = −df sin φ/π → along-track drift −2ā_R/n (Gauss' equation of the
//   mean longitude for e = 0: dλ/dt = n − 2a_R/(na)),
//   periodic Δa(u) = (2df/n²)(g(u) − g(u0)), g = 1 − cos u sunlit, 1 + cos φ in shadow (da/du = (2/n²) a_T,
//   a_T = df sin u), whose orbit mean ⟨Δa⟩ = (2df/n²)(ḡ − g(u0)), ḡ = 1 − (sin φ − φ cos φ)/π, drifts at
//   −(3/2) n ⟨Δa⟩;
//   ẏ = −(3/2) n ⟨Δa⟩ + 2 df sin φ/(π n),   u measured from the Sun's direction projected on the orbit plane.
// The drift is the slope of the per-orbit means of y_srp − y_twin over six orbits (an orbit mean removes the
// once-per-orbit terms, also the resonant ellipse growth SRP causes, whose orbit mean is constant).
// Tolerance 10 %: what the estimate leaves out — e ≈ 1e-3 (J2's periodic terms) and its coupling, the conical
// penumbra (symmetric, second order), the Sun's 0.35° motion over the 9.5 h, J2's O(1e-3) change of the drift
// coefficient — is a few per cent at most.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdlib>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "astro/force/ephemeris.hpp"
#include "astro/force/srp.hpp"
#include "astro/frames/lvlh.hpp"
#include "astro/time/sun.hpp"
#include "services/scenario/scenario.hpp"
#include "services/world/core/world_core.hpp"

namespace {
using namespace ffsim;
using astro::Vec3;

std::string scenario_path() {
  const char* d = std::getenv("FFSIM_SOURCE_DIR");
  return std::string(d ? d : ".") + "/scenarios/srp-differential.yaml";
}

// Along-track y of every deputy in the chief's LVLH at every step.
std::map<std::uint32_t, std::vector<double>> along_track(const scenario::Scenario& s) {
  auto core = world::WorldCore::create(s);
  EXPECT_TRUE(core.has_value()) << (core ? "" : core.error().message);
  std::map<std::uint32_t, std::vector<double>> y;
  const auto ids = (*core)->ids();
  for (std::uint64_t k = 0; k <= s.steps(); ++k) {
    const auto chief = (*core)->truth(s.initial_chief_id).state;
    for (auto id : ids) {
      if (id == s.initial_chief_id) continue;
      y[id].push_back(astro::frames::eci_to_lvlh(chief, (*core)->truth(id).state)[1]);
    }
    if (k == s.steps()) break;
    EXPECT_TRUE((*core)->advance({}, ids).has_value());
  }
  return y;
}

// Least-squares slope of the per-orbit means (m/s).
double orbit_mean_slope(const std::vector<double>& v, double dt_s, int orbits) {
  const std::size_t per = (v.size() - 1) / orbits;
  std::vector<double> t, m;
  for (int k = 0; k < orbits; ++k) {
    double sum = 0.0;
    for (std::size_t i = k * per; i < (k + 1) * per; ++i) sum += v[i];
    m.push_back(sum / per);
    t.push_back((k + 0.5) * per * dt_s);
  }
  double tm = 0, mm = 0;
  for (int k = 0; k < orbits; ++k) tm += t[k] / orbits, mm += m[k] / orbits;
  double num = 0, den = 0;
  for (int k = 0; k < orbits; ++k) num += (t[k] - tm) * (m[k] - mm), den += (t[k] - tm) * (t[k] - tm);
  return num / den;
}

// The shipped scenario (start 23° past the sub-solar point: the start part dominates, −), a start at u0 = 83°
// near the neutral phase (cos u0 = (sin φ − φ cos φ)/π for β = 0: the eclipse part dominates, +), and the
// shipped start without the shadow (φ = 0: the start part alone).
void check_drift(const std::vector<std::string>& extra) {
  constexpr int kOrbits = 6;
  std::vector<std::string> set_on = {"dt_s=10"}, set_off = {"dt_s=10", "truth.srp=false"};
  set_on.insert(set_on.end(), extra.begin(), extra.end());
  set_off.insert(set_off.end(), extra.begin(), extra.end());
  auto on = scenario::load_scenario(scenario_path(), set_on);
  ASSERT_TRUE(on.has_value()) << on.error().message;
  auto off = scenario::load_scenario(scenario_path(), set_off);
  ASSERT_TRUE(off.has_value()) << off.error().message;
  ASSERT_TRUE(on->truth.srp);
  const auto y_on = along_track(*on), y_off = along_track(*off);

  const auto& chief = *on->find(on->initial_chief_id);
  const Vec3 r0 = chief.initial_eci.pos_eci_m, h = r0.cross(chief.initial_eci.vel_eci_mps).normalized();
  const Vec3 sun = astro::force::sun_position_j2000_m(on->epoch);
  const Vec3 s_hat = sun.normalized();
  const Vec3 sp = s_hat - s_hat.dot(h) * h;
  const double cos_beta = sp.norm();
  const Vec3 sp_hat = sp / cos_beta;
  const double u0 = std::atan2(sp_hat.cross(r0).dot(h), sp_hat.dot(r0));
  const double a = on->chief.mean.a_m, mu = on->earth().mu_m3ps2;
  const double n = std::sqrt(mu / (a * a * a));
  const double re = on->earth().radius_m;
  const double phi = on->truth.shadow == astro::force::ShadowModel::none
                         ? 0.0
                         : std::acos(std::sqrt(1.0 - re * re / (a * a)) / cos_beta);
  const double pi = std::numbers::pi;
  const double g_bar = 1.0 - (std::sin(phi) - phi * std::cos(phi)) / pi;
  const double g0 =
      std::abs(std::remainder(u0, 2 * pi)) < pi - phi ? 1.0 - std::cos(u0) : 1.0 + std::cos(phi);
  const double au2 = std::pow(astro::time::kAstronomicalUnit_m / sun.norm(), 2);
  const auto cram = [](const scenario::SpacecraftConfig& sc) { return sc.cr * sc.srp_area() / sc.mass_kg; };

  std::map<std::uint32_t, double> measured, estimate;
  for (const auto& [id, yv] : y_on) {
    std::vector<double> d(yv.size());
    for (std::size_t i = 0; i < d.size(); ++i) d[i] = yv[i] - y_off.at(id)[i];
    measured[id] = orbit_mean_slope(d, on->dt_s, kOrbits);
    const double df =
        astro::force::kSolarPressure_Npm2 * (cram(*on->find(id)) - cram(chief)) * au2 * cos_beta;
    const double da_mean = 2.0 * df / (n * n) * (g_bar - g0);
    estimate[id] = -1.5 * n * da_mean + 2.0 * df * std::sin(phi) / (pi * n);
    std::printf(
        "deputy %u: d(C_R A/m) %.4f m2/kg, df %.3e m/s2, u0 %.1f deg, beta %.1f deg, phi %.1f deg: "
        "drift %.4e m/s (%.1f m/day), hand estimate %.4e m/s (eclipse part %.4e, start part %.4e)\n",
        id, cram(*on->find(id)) - cram(chief), df, u0 * 180 / pi, std::acos(cos_beta) * 180 / pi,
        phi * 180 / pi, measured[id], measured[id] * 86400, estimate[id], 2.0 * df * std::sin(phi) / (pi * n),
        -1.5 * n * da_mean);
  }
  // deputy-1 (Δ = 0.07 m²/kg) and deputy-2 (0.035): sign and magnitude; deputy-3 (Δ = 0): nothing beyond 2 % of
  // deputy-1's (what differs between the twins for it is the chief's own SRP seen over 500 m, second order).
  for (std::uint32_t id : {2u, 3u}) {
    EXPECT_GT(std::abs(measured[id]), 0.0);
    EXPECT_EQ(std::signbit(measured[id]), std::signbit(estimate[id])) << id;
    EXPECT_NEAR(measured[id] / estimate[id], 1.0, 0.10) << id;
  }
  EXPECT_LT(std::abs(measured[4]), 0.02 * std::abs(measured[2]));
}

TEST(SrpDifferential, AlongTrackDriftMatchesTheHandEstimate) { check_drift({}); }
TEST(SrpDifferential, EclipsePartAloneFromTheNeutralStart) { check_drift({"chief.mean_anomaly_deg=60"}); }
TEST(SrpDifferential, NoShadowStartPartAlone) { check_drift({"truth.shadow=none"}); }

}  // namespace
