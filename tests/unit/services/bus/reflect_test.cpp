// services/bus/reflect: the field visitors generated from idl/ (JSON, test pattern, bitwise flattening).
#include <cmath>

#include <gtest/gtest.h>

#include "services/bus/reflect/flatten.hpp"
#include "services/bus/reflect/json.hpp"
#include "services/bus/reflect/pattern.hpp"

using namespace ffsim::reflect;

TEST(Reflect, JsonKeysAreIdlFieldNamesInOrder) {
  ffsim::TruthState s;
  s.sc_id(3);
  s.step(42);
  s.t(42.0);
  s.pos_eci_m({7000e3, -1.5, 0.25});
  s.mass_kg(std::nan(""));
  const auto j = to_json(s);
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"sc_id", "step", "t", "pos_eci_m", "vel_eci_mps", "mass_kg"}));
  EXPECT_EQ(j["pos_eci_m"][0].get<double>(), 7000e3);
  EXPECT_TRUE(j["mass_kg"].is_null()) << "NaN is not JSON: it becomes null";
  EXPECT_EQ(j["sc_id"].get<int>(), 3);
}

TEST(Reflect, NestedStructsSequencesAndStrings) {
  const auto s = make_pattern<ffsim::StepStatus>(5);
  const auto j = to_json(s);
  ASSERT_TRUE(j["dropped"].is_array());
  ASSERT_FALSE(j["dropped"].empty());
  EXPECT_TRUE(j["dropped"][0].contains("reason"));
  const auto a = make_pattern<ffsim::ChiefAssignment>(5);
  EXPECT_EQ(a.reason().to_string().rfind("s5_", 0), 0u) << a.reason().to_string();
}

TEST(Reflect, PatternFollowsItsRule) {
  // Spelled out once here so the C twin in idl/tools/idl_reflect.py has a reference to agree with.
  const auto g = make_pattern<ffsim::GroundStep>(2);  // leaves: step (c=0), ground_session (c=1)
  EXPECT_EQ(g.step(), 2ull * 2654435761ull + 0ull * 40503ull + 1ull);
  EXPECT_EQ(g.ground_session(), static_cast<std::uint32_t>(2ull * 2654435761ull + 1ull * 40503ull + 1ull));
  const auto t = make_pattern<ffsim::TruthState>(1);  // t is leaf 2: (1000 + 2 + 0.1)/3
  EXPECT_EQ(t.t(), (1002.0 + 0.1) / 3.0);
  EXPECT_EQ(t.pos_eci_m()[0], -((1003.0 + 0.1) / 3.0)) << "leaf 3: 3 % 3 == 0 is negated";
}

TEST(Reflect, FlattenComparesBitwise) {
  auto a = make_pattern<ffsim::NavState>(9);
  auto b = make_pattern<ffsim::NavState>(9);
  EXPECT_FALSE(first_difference(a, b).has_value());
  b.rel_cov()[20] = std::nextafter(b.rel_cov()[20], 1e300);
  EXPECT_EQ(first_difference(a, b).value_or(""), "rel_cov[20]");
  b = a;
  b.abs_pos_eci_m()[1] = 0.0;
  a.abs_pos_eci_m()[1] = -0.0;
  EXPECT_EQ(first_difference(a, b).value_or(""), "abs_pos_eci_m[1]") << "-0.0 and 0.0 differ bitwise";
  EXPECT_TRUE(
      first_difference(make_pattern<ffsim::NavState>(1), make_pattern<ffsim::NavState>(2)).has_value());
}
