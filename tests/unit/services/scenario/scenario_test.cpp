// services/scenario: validation messages (issue 4 item 3: file, line and field for every error), --set
// overrides, and the resolution of the demo and leader-follower designs (issue 4 item 6, issue 6).
#include "services/scenario/scenario.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "astro/frames/lvlh.hpp"

namespace ffsim::scenario {
namespace {

std::string source_dir() {
  const char* d = std::getenv("FFSIM_SOURCE_DIR");
  return d != nullptr ? d : ".";
}

// A small valid scenario; line numbers matter to the tests below.
const std::vector<std::string> kBase = {
    "name: t",                              // 1
    "epoch_utc: \"2025-01-01T00:00:00Z\"",  // 2
    "dt_s: 1",                              // 3
    "duration_s: 600",                      // 4
    "seed: 7",                              // 5
    "chief:",                               // 6
    "  a_m: 6878137.0",                     // 7
    "  e: 0.0",                             // 8
    "  i_deg: 97.4",                        // 9
    "formation:",                           // 10
    "  geometry: pco",                      // 11
    "  rho_m: 500",                         // 12
    "spacecraft:",                          // 13
    "  - sc_id: 1",                         // 14
    "  - sc_id: 2",                         // 15
    "    slot: {alpha0_deg: 0}",            // 16
    "  - sc_id: 3",                         // 17
    "    slot: {alpha0_deg: 180}",          // 18
    "nav:",                                 // 19
    "  filter: ekf",                        // 20
};

// The base with line `line` (1-based) replaced (empty replacement: line removed) and extra lines appended.
std::string variant(int line = 0, const std::string& replacement = "",
                    const std::vector<std::string>& extra = {}) {
  std::ostringstream out;
  for (int k = 1; k <= static_cast<int>(kBase.size()); ++k) {
    if (k == line) {
      out << replacement << "\n";  // an empty line keeps the numbering of the lines below
    } else {
      out << kBase[k - 1] << "\n";
    }
  }
  for (const auto& e : extra) out << e << "\n";
  return out.str();
}

// Loads text that must fail, and checks the message names FILE:LINE (or the --set) and FIELD.
void expect_error(const std::string& text, const std::string& location, const std::string& field,
                  const std::string& problem, const std::vector<std::string>& sets = {}) {
  const auto r = load_scenario_text(text, "bad.yaml", sets);
  ASSERT_FALSE(r.has_value()) << "accepted:\n" << text;
  EXPECT_EQ(r.error().code, ErrorCode::parse_error);
  const std::string& m = r.error().message;
  EXPECT_NE(m.find(location + ": " + field + ": "), std::string::npos) << m;
  EXPECT_NE(m.find(problem), std::string::npos) << m;
}

TEST(Scenario, BaseIsValid) {
  const auto r = load_scenario_text(variant(), "ok.yaml");
  ASSERT_TRUE(r.has_value()) << r.error().message;
  EXPECT_EQ(r->steps(), 600u);
  EXPECT_EQ(r->seed, 7u);
  EXPECT_EQ(r->spacecraft.size(), 3u);
  EXPECT_EQ(r->initial_chief_id, 1u);  // default: lowest sc_id
  EXPECT_EQ(r->nav.p0_pos_m, 10.0);    // issue 5 defaults
  EXPECT_EQ(r->nav.rereference_settle_steps, 30u);
  EXPECT_EQ(r->lockstep.member_timeout_s, 10.0);
  EXPECT_EQ(r->ground.decision_period_steps, 60u);
  EXPECT_EQ(r->sensors.ranging.range_bias_m, 0.2);
}

// ---- bad inputs: each names file, line and field ----------------------------------------------------------

TEST(ScenarioErrors, UnknownKey) {
  expect_error(variant(20, "  filtr: ekf"), "bad.yaml:20", "nav.filtr", "unknown key");
}
TEST(ScenarioErrors, UnknownTopLevelKey) {
  expect_error(variant(0, "", {"dt: 1"}), "bad.yaml:21", "dt", "unknown key");
}
TEST(ScenarioErrors, WrongType) { expect_error(variant(3, "dt_s: one"), "bad.yaml:3", "dt_s", "wrong type"); }
TEST(ScenarioErrors, WrongTypeMapForScalar) {
  expect_error(variant(5, "seed: {a: 1}"), "bad.yaml:5", "seed", "wrong type");
}
TEST(ScenarioErrors, NegativeSeed) {
  expect_error(variant(5, "seed: -3"), "bad.yaml:5", "seed", "out of range");
}
TEST(ScenarioErrors, OutOfRange) {
  expect_error(variant(9, "  i_deg: 200"), "bad.yaml:9", "chief.i_deg", "out of range");
}
TEST(ScenarioErrors, MissingRequired) {
  expect_error(variant(2, ""), "bad.yaml:1", "epoch_utc", "missing required field");
}
TEST(ScenarioErrors, BadEnum) {
  expect_error(variant(20, "  filter: kalman"), "bad.yaml:20", "nav.filter",
               "bad value 'kalman' (expected ekf|ukf)");
}
TEST(ScenarioErrors, BadEpoch) {
  expect_error(variant(2, "epoch_utc: \"2025-13-01T00:00:00Z\""), "bad.yaml:2", "epoch_utc", "bad epoch");
}
// Found by tests/fuzz/fuzz_scenario: an epoch the models are not valid for loaded, and its flight-software part
// then did not read back. Both ends of the span are accepted, a day outside either is refused.
TEST(ScenarioErrors, EpochOutsideTheModelledSpan) {
  expect_error(variant(2, "epoch_utc: \"1899-12-31T23:59:59Z\""), "bad.yaml:2", "epoch_utc",
               "outside 1900-01-01");
  expect_error(variant(2, "epoch_utc: \"2101-01-01T00:00:00Z\""), "bad.yaml:2", "epoch_utc", "2100-12-31");
  EXPECT_TRUE(load_scenario_text(variant(2, "epoch_utc: \"1900-01-01T00:00:00Z\""), "ok.yaml").has_value());
  EXPECT_TRUE(load_scenario_text(variant(2, "epoch_utc: \"2100-12-31T12:00:00Z\""), "ok.yaml").has_value());
}
TEST(ScenarioErrors, DuplicateScId) {
  expect_error(variant(17, "  - sc_id: 2"), "bad.yaml:17", "spacecraft[2].sc_id",
               "duplicate sc_id 2 (first at line 15)");
}
TEST(ScenarioErrors, DurationNotMultipleOfDt) {
  expect_error(variant(4, "duration_s: 600.5"), "bad.yaml:4", "duration_s",
               "not a positive multiple of dt_s");
}
TEST(ScenarioErrors, FuelNotBelowMass) {
  expect_error(variant(14, "  - {sc_id: 1, mass_kg: 5, fuel_kg: 6}"), "bad.yaml:14", "spacecraft[0].fuel_kg",
               "infeasible");
}
TEST(ScenarioErrors, InfeasibleDesignInsideKeepOut) {
  // Two deputies on the same PCO phase start at the same point.
  expect_error(variant(18, "    slot: {alpha0_deg: 0}"), "bad.yaml:18", "spacecraft[2].slot",
               "inside ground.keep_out_m");
}
TEST(ScenarioErrors, InfeasibleMinimumImpulseBit) {
  expect_error(variant(14, "  - {sc_id: 1, max_thrust_n: 0.0001, min_impulse_bit_ns: 0.01}"), "bad.yaml:14",
               "spacecraft[0].min_impulse_bit_ns", "infeasible");
}
TEST(ScenarioErrors, SlotKeyOfAnotherGeometry) {
  expect_error(variant(16, "    slot: {alpha0_deg: 0, along_track_m: 5}"), "bad.yaml:16",
               "spacecraft[1].slot.along_track_m", "unknown key");
}
TEST(ScenarioErrors, EventPastTheEnd) {
  expect_error(variant(0, "", {"events:", "  - {step: 600, kind: gnss_off, sc_id: 2}"}), "bad.yaml:22",
               "events[0].step", "past the run's last step 599");
}
TEST(ScenarioErrors, EventUnknownSpacecraft) {
  expect_error(variant(0, "", {"events:", "  - {step: 5, kind: ranging_off, sc_id: 9}"}), "bad.yaml:22",
               "events[0].sc_id", "no spacecraft has sc_id 9");
}
TEST(ScenarioErrors, EventMissingValue) {
  expect_error(variant(0, "", {"events:", "  - {step: 5, kind: thruster_scale, sc_id: 2}"}), "bad.yaml:22",
               "events[0].value", "missing required field");
}
TEST(ScenarioErrors, ZonalDegreeOne) {
  expect_error(variant(0, "", {"truth: {zonal_max_degree: 1}"}), "bad.yaml:21", "truth.zonal_max_degree",
               "out of range");
}
TEST(ScenarioErrors, DuplicateKey) {
  expect_error(variant(0, "", {"seed: 8"}), "bad.yaml:21", "seed", "duplicate key (first at line 5)");
}
TEST(ScenarioErrors, YamlSyntax) {
  expect_error(variant(12, "  rho_m: [500"), "bad.yaml:13", "(document)", "YAML syntax error");
}
TEST(ScenarioErrors, SeveralAtOnce) {
  std::string text = variant(3, "dt_s: -1");
  text += "bogus: 1\n";
  const auto r = load_scenario_text(text, "bad.yaml");
  ASSERT_FALSE(r.has_value());
  EXPECT_NE(r.error().message.find("bad.yaml:3: dt_s: out of range"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("bad.yaml:21: bogus: unknown key"), std::string::npos)
      << r.error().message;
}
TEST(ScenarioErrors, MissingFile) {
  const auto r = load_scenario("/nonexistent/x.yaml", {});
  ASSERT_FALSE(r.has_value());
  EXPECT_EQ(r.error().code, ErrorCode::io_error);
  EXPECT_NE(r.error().message.find("/nonexistent/x.yaml"), std::string::npos);
}

// ---- --set ------------------------------------------------------------------------------------------------

TEST(ScenarioSet, OverridesBeforeValidation) {
  const auto r = load_scenario_text(
      variant(), "ok.yaml",
      {"seed=42", "dt_s=10", "duration_s=1200", "nav.filter=ukf", "sensors.ranging.enabled=false",
       "spacecraft[1].fuel_kg=4", "spacecraft.2.name=third", "ground.keep_out_m=20"});
  ASSERT_TRUE(r.has_value()) << r.error().message;
  EXPECT_EQ(r->seed, 42u);
  EXPECT_EQ(r->dt_s, 10.0);
  EXPECT_EQ(r->steps(), 120u);
  EXPECT_EQ(r->nav.filter, FilterKind::ukf);
  EXPECT_FALSE(r->sensors.ranging.enabled);
  EXPECT_EQ(r->spacecraft[1].fuel_kg, 4.0);
  EXPECT_EQ(r->spacecraft[2].name, "third");
  EXPECT_EQ(r->ground.keep_out_m, 20.0);
  EXPECT_EQ(r->overrides.size(), 8u);
}
TEST(ScenarioSet, UnknownKeyPathIsNamed) {
  expect_error(variant(), "bad.yaml: --set nav.filtr=ukf", "nav.filtr", "unknown key", {"nav.filtr=ukf"});
}
TEST(ScenarioSet, BadValueIsNamed) {
  expect_error(variant(), "bad.yaml: --set seed=abc", "seed", "wrong type", {"seed=abc"});
  expect_error(variant(), "bad.yaml: --set sensors.ranging.enabled=maybe", "sensors.ranging.enabled",
               "expected true|false", {"sensors.ranging.enabled=maybe"});
}
TEST(ScenarioSet, OverrideMakesInvalidDuration) {
  // The cross-field check is located at the file's duration_s line; the message gives the overridden dt_s.
  expect_error(variant(), "bad.yaml:4", "duration_s", "not a positive multiple of dt_s 7", {"dt_s=7"});
}
TEST(ScenarioSet, NoSuchElement) {
  expect_error(variant(), "bad.yaml", "spacecraft[5]", "no element 5", {"spacecraft[5].fuel_kg=1"});
}
TEST(ScenarioSet, MissingEquals) {
  const auto r = load_scenario_text(variant(), "bad.yaml", {"seed"});
  ASSERT_FALSE(r.has_value());
  EXPECT_NE(r.error().message.find("expected key.path=value"), std::string::npos) << r.error().message;
}
TEST(ScenarioSet, DurationSReplacesDurationOrbits) {
  const auto r = load_scenario(source_dir() + "/scenarios/demo.yaml", {"duration_s=600", "dt_s=10"});
  ASSERT_TRUE(r.has_value()) << r.error().message;
  EXPECT_EQ(r->steps(), 60u);
}

// ---- resolution
// --------------------------------------------------------------------------------------------

TEST(ScenarioDemo, ResolvesPcoOf500m) {
  const auto r = load_scenario(source_dir() + "/scenarios/demo.yaml", {});
  ASSERT_TRUE(r.has_value()) << r.error().message;
  const Scenario& s = *r;
  // One Keplerian orbit of a = 6878.137 km: T = 2π√(a³/μ) = 5676.98 s → 5677 steps of 1 s.
  EXPECT_EQ(s.steps(), 5677u);
  EXPECT_EQ(s.epoch.to_iso8601(), "2025-01-01T00:00:00.000Z");
  ASSERT_EQ(s.spacecraft.size(), 4u);
  EXPECT_EQ(s.truth.zonal_max_degree, 6);
  EXPECT_EQ(s.truth.drag, astro::force::DragModel::harris_priester);
  const auto& chief = *s.find(1);
  EXPECT_TRUE(chief.slot.at_reference);
  EXPECT_NEAR(chief.initial_mean.a_m, 6878137.0, 1e-6);
  for (const auto& sc : s.spacecraft) {
    EXPECT_EQ(sc.mass_kg, 100.0);
    EXPECT_EQ(sc.fuel_kg, 5.0);
    EXPECT_EQ(sc.isp_s, 60.0);
    EXPECT_EQ(sc.min_impulse_bit_ns, 1e-3);
  }
  const double alphas_deg[] = {0.0, 120.0, 240.0};
  for (int k = 0; k < 3; ++k) {
    const auto& dep = *s.find(2 + k);
    const astro::Vec6 x = astro::frames::eci_to_lvlh(chief.initial_eci, dep.initial_eci);
    // PCO (book (5.24)–(5.36), lvlh_formations.hpp): √(y² + z²) = ρ = 500 m. Tolerance 5 m: the design is
    // first order in ρ/a (7e-5 → 0.04 m) and in J2 (the differential short-periodic terms, ~J2·ρ ≈ 0.5 m),
    // plus the mean-vs-osculating frame of the LVLH (a few tenths of a metre).
    const double rho_yz = std::hypot(x(1), x(2));
    EXPECT_NEAR(rho_yz, 500.0, 5.0) << "deputy " << dep.sc_id;
    // The phase of (y, z) = ρ(cos α, sin α) at t = 0, and x = (ρ/2) sin α.
    const double alpha = std::atan2(x(2), x(1));
    const double want = alphas_deg[k] * std::numbers::pi / 180.0;
    EXPECT_NEAR(std::remainder(alpha - want, 2.0 * std::numbers::pi), 0.0, 0.02) << "deputy " << dep.sc_id;
    EXPECT_NEAR(x(0), 250.0 * std::sin(want), 5.0) << "deputy " << dep.sc_id;
    // The no-drift δa of (8.15) is applied: nonzero for a PCO (δi ≠ 0 except where cos α = 0).
    EXPECT_NE(dep.slot.delta_mean.da_m, 0.0);
    EXPECT_LT(std::abs(dep.slot.delta_mean.da_m), 5.0);
  }
}

TEST(ScenarioLeaderFollower, AlongTrack200mSpacing) {
  const auto r = load_scenario(source_dir() + "/scenarios/leader-follower.yaml", {});
  ASSERT_TRUE(r.has_value()) << r.error().message;
  const Scenario& s = *r;
  EXPECT_EQ(s.dt_s, 10.0);
  EXPECT_GE(s.duration_s, 10.0 * 5676.0);
  ASSERT_EQ(s.spacecraft.size(), 4u);
  const auto& lead = *s.find(1);
  for (int k = 1; k < 4; ++k) {
    const auto& f = *s.find(1 + k);
    EXPECT_EQ(f.slot.delta_mean.di_rad, 0.0);
    EXPECT_EQ(f.slot.delta_mean.draan_rad, 0.0);
    const astro::Vec6 x = astro::frames::eci_to_lvlh(lead.initial_eci, f.initial_eci);
    // Along-track arc −200k m on a 6878 km circle: the chord differs from the arc by ~d³/(24a²) < 1 mm; the
    // curvilinear-vs-Cartesian radial offset is d²/(2a) ≤ 0.03 m; the App. E short-periodic terms differ by
    // ~J2·(Re/a)²·d ≈ 0.15 m per 200 m between the two (measured: |z| = 0.036 m per 200 m) → 1 m and 0.2 m.
    EXPECT_NEAR(x(1), -200.0 * k, 1.0);
    EXPECT_NEAR(x(0), 0.0, 1.0);
    EXPECT_NEAR(x(2), 0.0, 0.2);
  }
}

}  // namespace
}  // namespace ffsim::scenario
