// Tests of app/astro_case_yaml.hpp: the `ffsim astro compare` case files (issue 3 "Done when":
// bad input names the file, the field and the problem; STYLE §6 messages carry file:line).
#include "app/astro_case_yaml.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <string>
#include <utility>

#include "app/validate/astro_near_circular_case.hpp"

namespace ffsim::cli {
namespace {

using astro::compare::InitKind;
using astro::compare::ModelKind;

// A valid case; tests replace one line at a time.
const std::string kGood = R"(name: good
title: PCO test
constants: egm96
truth:
  zonal_degree: 2
  drag: none
chief:
  mean_elements:
    a_m: 7100.0e3
    e: 0.001
    i_deg: 70.0
    raan_deg: 45.0
    argp_deg: 0.0
    mean_anomaly_deg: 0.0
deputies:
  - name: d1
    relative_lvlh: {pos_m: [0, 1000, 0], vel_mps: [0.5, 0, 1.0]}
models: [cw, ss, vadali, ga]
duration_s: 6000
output_step_s: 60
)";

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto p = text.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  if (p != std::string::npos) text.replace(p, from.size(), to);
  return text;
}

// Expects a parse_error whose message contains every fragment.
void expect_error(const std::string& yaml, std::initializer_list<std::string> fragments) {
  const auto r = parse_compare_case(yaml, "case.yaml");
  ASSERT_FALSE(r.has_value()) << yaml;
  EXPECT_EQ(r.error().code, ErrorCode::parse_error);
  for (const auto& f : fragments)
    EXPECT_NE(r.error().message.find(f), std::string::npos) << r.error().message;
}

TEST(AstroCaseYaml, ParsesAGoodCase) {
  const auto r = parse_compare_case(kGood, "case.yaml");
  ASSERT_TRUE(r.has_value()) << r.error().message;
  EXPECT_EQ(r->name, "good");
  EXPECT_EQ(r->chief.init, InitKind::mean_elements);
  EXPECT_DOUBLE_EQ(r->chief.elements.a_m, 7100e3);
  EXPECT_NEAR(r->chief.elements.i_rad, 70.0 * std::numbers::pi / 180.0, 1e-15);
  ASSERT_EQ(r->deputies.size(), 1u);
  EXPECT_EQ(r->deputies[0].init, InitKind::relative_lvlh);
  EXPECT_DOUBLE_EQ(r->deputies[0].rel_lvlh(1), 1000.0);
  EXPECT_DOUBLE_EQ(r->deputies[0].rel_lvlh(5), 1.0);
  ASSERT_EQ(r->models.size(), 4u);
  EXPECT_EQ(r->models[3], ModelKind::ga);
  EXPECT_DOUBLE_EQ(r->duration_s, 6000.0);
}

TEST(AstroCaseYaml, DurationInOrbitsUsesTheChiefPeriod) {
  const auto r = parse_compare_case(replace(kGood, "duration_s: 6000", "duration_orbits: 2"), "case.yaml");
  ASSERT_TRUE(r.has_value()) << r.error().message;
  const double t = 2.0 * std::numbers::pi * std::sqrt(std::pow(7100e3, 3) / 3.986004415e14);
  EXPECT_NEAR(r->duration_s, 2.0 * t, 1e-6);
}

TEST(AstroCaseYaml, UnknownModelNamesFileLineAndField) {
  // models is on line 18 of kGood; the second entry is the bad one.
  expect_error(replace(kGood, "[cw, ss, vadali, ga]", "[cw, warp, vadali]"),
               {"case.yaml:18:", "models[1]", "unknown model 'warp'", "known:"});
}

TEST(AstroCaseYaml, NegativeDuration) {
  expect_error(replace(kGood, "duration_s: 6000", "duration_s: -10"),
               {"case.yaml:19:", "duration_s", "not in (0, inf"});
}

TEST(AstroCaseYaml, EccentricityAtLeastOne) {
  expect_error(replace(kGood, "e: 0.001", "e: 1.2"), {"case.yaml:10:", "chief.mean_elements.e", "[0, 1)"});
}

TEST(AstroCaseYaml, MissingField) {
  expect_error(replace(kGood, "    a_m: 7100.0e3\n", ""),
               {"case.yaml:", "chief.mean_elements.a_m", "missing required field"});
  expect_error(replace(kGood, "output_step_s: 60\n", ""), {"output_step_s", "missing required field"});
  expect_error(replace(kGood, "    relative_lvlh: {pos_m: [0, 1000, 0], vel_mps: [0.5, 0, 1.0]}\n", ""),
               {"deputies[0]", "missing required field: the initial state"});
}

TEST(AstroCaseYaml, UnknownKey) {
  expect_error(replace(kGood, "  drag: none", "  dragg: none"),
               {"case.yaml:6:", "truth.dragg", "unknown key"});
}

TEST(AstroCaseYaml, WrongType) {
  expect_error(replace(kGood, "i_deg: 70.0", "i_deg: seventy"),
               {"case.yaml:11:", "chief.mean_elements.i_deg", "expected a number, got 'seventy'"});
  expect_error(replace(kGood, "pos_m: [0, 1000, 0]", "pos_m: [0, 1000]"),
               {"deputies[0].relative_lvlh.pos_m", "3 numbers"});
  expect_error(replace(kGood, "zonal_degree: 2", "zonal_degree: [2]"), {"truth.zonal_degree", "integer"});
}

TEST(AstroCaseYaml, OtherChecks) {
  expect_error(replace(kGood, "zonal_degree: 2", "zonal_degree: 7"),
               {"truth.zonal_degree", "0 (two-body) or 2..6"});
  expect_error(replace(kGood, "drag: none", "drag: jacchia"),
               {"truth.drag", "bad value 'jacchia' (expected none|exponential|harris-priester)"});
  expect_error(replace(kGood, "constants: egm96", "constants: wgs84"),
               {"case.yaml:3: constants: bad value 'wgs84' (expected egm96|"});
  expect_error(replace(kGood, "duration_s: 6000", "duration_s: 6000\nduration_orbits: 1"), {"not both"});
  expect_error("name: [unclosed", {"case.yaml:", "YAML syntax"});
  expect_error("- just\n- a list\n", {"case.yaml:1: (document): expected a map"});
}

TEST(AstroCaseYaml, ShippedCasesParse) {
  // Every scenarios/cases/*.yaml parses (FFSIM_SOURCE_DIR is set by ffsim_add_unit_test).
  const char* src = std::getenv("FFSIM_SOURCE_DIR");
  ASSERT_NE(src, nullptr);
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(src) / "scenarios/cases")) {
    if (e.path().extension() != ".yaml") continue;
    const auto r = load_compare_case(e.path().string());
    EXPECT_TRUE(r.has_value()) << (r ? "" : r.error().message);
    ++n;
  }
  EXPECT_GE(n, 3);
}

TEST(AstroCaseYaml, InitAndElementConvention) {
  // Issue 19 item 1: `init` (case or deputy) and `elements_are`; `elements:` never guesses its convention.
  const std::string el =
      replace(kGood, "    relative_lvlh: {pos_m: [0, 1000, 0], vel_mps: [0.5, 0, 1.0]}",
              "    mean_elements: {a_m: 7100.0e3, e: 0.001, i_deg: 70.01, raan_deg: 45.0}");
  auto r = parse_compare_case(el, "case.yaml");
  ASSERT_TRUE(r.has_value()) << r.error().message;
  EXPECT_FALSE(r->start.has_value());
  EXPECT_EQ(astro::compare::start_of(*r, r->deputies[0]), astro::compare::ModelStart::elements);
  r = parse_compare_case(replace(el, "duration_s: 6000", "duration_s: 6000\ninit: state"), "case.yaml");
  ASSERT_TRUE(r.has_value()) << r.error().message;
  EXPECT_EQ(astro::compare::start_of(*r, r->deputies[0]), astro::compare::ModelStart::state);
  r = parse_compare_case(replace(el, "  - name: d1", "  - name: d1\n    init: state"), "case.yaml");
  ASSERT_TRUE(r.has_value()) << r.error().message;
  EXPECT_EQ(r->deputies[0].start, astro::compare::ModelStart::state);
  r = parse_compare_case(replace(replace(el, "duration_s: 6000", "duration_s: 6000\nelements_are: mean"),
                                 "    mean_elements: {a_m", "    elements: {a_m"),
                         "case.yaml");
  ASSERT_TRUE(r.has_value()) << r.error().message;
  EXPECT_EQ(r->deputies[0].init, InitKind::mean_elements);
  EXPECT_EQ(r->elements_are, astro::compare::ElementConvention::mean);
  expect_error(replace(el, "    mean_elements: {a_m", "    elements: {a_m"),
               {"case.yaml:17:", "deputies[0].elements", "elements_are: mean|osculating"});
  expect_error(replace(el, "duration_s: 6000", "duration_s: 6000\nelements_are: osculating"),
               {"case.yaml:", "chief.mean_elements", "the case says elements_are: osculating"});
  expect_error(replace(el, "duration_s: 6000", "duration_s: 6000\nelements_are: average"),
               {"elements_are", "expected mean|osculating"});
  expect_error(replace(kGood, "duration_s: 6000", "duration_s: 6000\ninit: elements"),
               {"deputies[0]", "init = elements needs"});
  expect_error(replace(kGood, "duration_s: 6000", "duration_s: 6000\ninit: both"),
               {"init", "expected elements|state"});
}

TEST(AstroCaseYaml, NearCircularCaseIsTheValidateCase) {
  // scenarios/cases/near-circular-800km-j2.yaml and `ffsim validate near-circular-j2` are one case: the
  // yaml's elements are printed to 1e-12 deg and 1e-6 m (so 1e-10 rad, 1e-5 m bounds).
  const char* src = std::getenv("FFSIM_SOURCE_DIR");
  ASSERT_NE(src, nullptr);
  const auto y = load_compare_case(std::string(src) + "/scenarios/cases/near-circular-800km-j2.yaml");
  ASSERT_TRUE(y.has_value()) << y.error().message;
  const auto v = validation::near_circular_case();
  EXPECT_EQ(y->name, v.name);
  EXPECT_EQ(y->start, v.start);
  EXPECT_EQ(y->elements_are, v.elements_are);
  EXPECT_EQ(y->models, v.models);
  EXPECT_EQ(y->truth.zonal_degree, v.truth.zonal_degree);
  EXPECT_EQ(y->truth.precise, v.truth.precise);
  EXPECT_EQ(y->earth.mu_m3ps2, v.earth.mu_m3ps2);
  EXPECT_EQ(y->earth.radius_m, v.earth.radius_m);
  EXPECT_EQ(y->earth.j, v.earth.j);
  EXPECT_EQ(y->duration_s, v.duration_s);
  EXPECT_EQ(y->output_step_s, v.output_step_s);
  ASSERT_EQ(y->deputies.size(), v.deputies.size());
  auto same = [](const astro::compare::SpacecraftCase& a, const astro::compare::SpacecraftCase& b) {
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.init, b.init);
    EXPECT_NEAR(a.elements.a_m, b.elements.a_m, 1e-5) << a.name;
    EXPECT_NEAR(a.elements.e, b.elements.e, 1e-12) << a.name;
    for (auto [p, q] : {std::pair{a.elements.i_rad, b.elements.i_rad},
                        {a.elements.raan_rad, b.elements.raan_rad},
                        {a.elements.argp_rad + a.elements.mean_anomaly_rad,
                         b.elements.argp_rad + b.elements.mean_anomaly_rad}}) {
      EXPECT_NEAR(std::remainder(p - q, 2 * std::numbers::pi), 0.0, 1e-10) << a.name;
    }
    if (a.elements.e > 0) {
      EXPECT_NEAR(std::remainder(a.elements.argp_rad - b.elements.argp_rad, 2 * std::numbers::pi), 0.0, 1e-10)
          << a.name;
    }
  };
  same(y->chief, v.chief);
  for (std::size_t i = 0; i < v.deputies.size(); ++i) same(y->deputies[i], v.deputies[i]);
}

TEST(AstroCaseYaml, MissingFileIsAnIoError) {
  const auto r = load_compare_case("/nonexistent/case.yaml");
  ASSERT_FALSE(r.has_value());
  EXPECT_EQ(r.error().code, ErrorCode::io_error);
  EXPECT_NE(r.error().message.find("/nonexistent/case.yaml"), std::string::npos);
}

}  // namespace
}  // namespace ffsim::cli

namespace ffsim::cli {
namespace {
TEST(AstroCaseYaml, NewForceKeysOffByDefaultAndRead) {
  // Issue 19 item 4: the SRP, shadow and third-body keys are off by default, read when given, and reach the
  // truth force model of each spacecraft (a deputy's C_R·A/m overrides the truth's).
  auto r = parse_compare_case(kGood, "case.yaml");
  ASSERT_TRUE(r.has_value()) << r.error().message;
  EXPECT_FALSE(r->truth.srp);
  EXPECT_FALSE(r->truth.sun_third_body);
  EXPECT_FALSE(r->truth.moon_third_body);
  const auto f0 = astro::compare::truth_force_config(*r, r->chief);
  EXPECT_FALSE(f0.srp || f0.sun_gravity || f0.moon_gravity);
  const std::string on =
      replace(replace(kGood, "  drag: none",
                      "  drag: none\n  srp: true\n  shadow: cylindrical\n  cr_area_over_mass_m2pkg: 0.02\n"
                      "  sun_third_body: true\n  moon_third_body: true"),
              "  - name: d1", "  - name: d1\n    cr_area_over_mass_m2pkg: 0.05");
  r = parse_compare_case(on, "case.yaml");
  ASSERT_TRUE(r.has_value()) << r.error().message;
  const auto fc = astro::compare::truth_force_config(*r, r->chief);
  const auto fd = astro::compare::truth_force_config(*r, r->deputies[0]);
  EXPECT_TRUE(fc.srp && fc.sun_gravity && fc.moon_gravity);
  EXPECT_EQ(fc.shadow, astro::force::ShadowModel::cylindrical);
  EXPECT_DOUBLE_EQ(fc.cr_area_over_mass_m2pkg, 0.02);
  EXPECT_DOUBLE_EQ(fd.cr_area_over_mass_m2pkg, 0.05);
  expect_error(replace(kGood, "  drag: none", "  drag: none\n  shadow: penumbral"), {"truth.shadow"});
  expect_error(replace(kGood, "  drag: none", "  drag: none\n  srp: maybe"), {"truth.srp"});
}
}  // namespace
}  // namespace ffsim::cli
