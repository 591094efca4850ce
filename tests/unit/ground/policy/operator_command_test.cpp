// ground/policy/operator_command: the one command language of `ffsim console` and scripted ground_command
// events. Exact: parsing is string work (numbers by std::from_chars, which round-trips).
#include "ground/policy/operator_command.hpp"

#include <gtest/gtest.h>

namespace ffsim::ground {
namespace {

TEST(OperatorCommand, ParsesEveryVerb) {
  auto c = parse_operator_command("chief assign 3");
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(std::get<ChiefAssignCommand>(*c).sc_id, 3u);
  EXPECT_EQ(verb_of(*c), "chief assign");

  for (auto [word, mode] :
       {std::pair{"safe", SpacecraftMode::safe}, std::pair{"keep", SpacecraftMode::formation_keeping},
        std::pair{"standby", SpacecraftMode::standby}}) {
    c = parse_operator_command(std::string("  mode\t12 ") + word + " ");
    ASSERT_TRUE(c) << c.error().message;
    EXPECT_EQ(std::get<ModeCommand>(*c).sc_id, 12u);
    EXPECT_EQ(std::get<ModeCommand>(*c).mode, mode);
    EXPECT_EQ(to_text(*c), std::string("mode 12 ") + word);
  }

  c = parse_operator_command("formation set --rho 650.5 --rotation off --phase 2=90 --phase 4=-45");
  ASSERT_TRUE(c) << c.error().message;
  const auto& f = std::get<FormationSetCommand>(*c);
  EXPECT_EQ(f.rho_m, 650.5);
  EXPECT_EQ(f.rotation, false);
  ASSERT_EQ(f.phases.size(), 2u);
  EXPECT_EQ(f.phases[0].sc_id, 2u);
  EXPECT_EQ(f.phases[0].alpha_deg, 90.0);
  EXPECT_EQ(f.phases[1].alpha_deg, -45.0);
  EXPECT_EQ(verb_of(*c), "formation set");
}

TEST(OperatorCommand, CanonicalTextParsesBackToTheSameCommand) {
  for (const char* line : {"chief assign 7", "mode 2 standby", "formation set --rotation on",
                           "formation set --rho 500 --phase 3=120"}) {
    const auto c = parse_operator_command(line);
    ASSERT_TRUE(c) << line;
    const auto again = parse_operator_command(to_text(*c));
    ASSERT_TRUE(again) << to_text(*c);
    EXPECT_EQ(to_text(*again), to_text(*c));
    EXPECT_EQ(to_text(*c), line);
  }
}

TEST(OperatorCommand, BadInputNamesTheToken) {
  struct Case {
    const char* line;
    const char* message;
  } cases[] = {
      {"", "empty command"},
      {"launch 3", "unknown command 'launch'"},
      {"chief 3", "expected 'chief assign ID'"},
      {"chief assign", "exactly one spacecraft id"},
      {"chief assign 2 3", "exactly one spacecraft id"},
      {"chief assign -1", "'-1' is not a spacecraft id"},
      {"chief assign 4294967296", "'4294967296' is not a spacecraft id"},
      {"mode 3", "expected 'mode ID safe|keep|standby'"},
      {"mode 3 off", "'off' is not safe, keep or standby"},
      {"mode 0 safe", "'0' is not a spacecraft id"},
      {"formation", "expected 'formation set OPTIONS'"},
      {"formation set", "nothing to set"},
      {"formation set --rho", "--rho needs a value"},
      {"formation set --rho abc", "'abc' is not a number"},
      {"formation set --rho 0", "is not positive"},
      {"formation set --rho inf", "'inf' is not a number"},
      {"formation set --rotation yes", "'yes' is not on or off"},
      {"formation set --phase 3", "'3' is not ID=DEG"},
      {"formation set --phase 3=x", "'x' is not a number"},
      {"formation set --phase 3=1 --phase 3=2", "sc 3 named twice"},
      {"formation set --size 3", "unknown option '--size'"},
  };
  for (const auto& c : cases) {
    const auto r = parse_operator_command(c.line);
    ASSERT_FALSE(r) << c.line;
    EXPECT_NE(r.error().message.find(c.message), std::string::npos) << c.line << ": " << r.error().message;
  }
}

}  // namespace
}  // namespace ffsim::ground
