// Fuel balancing by chief rotation (issue 6, Done when): scenarios/leader-follower.yaml (four spacecraft
// along-track at 200 m spacing, δi = δΩ = 0, ten orbits), the same seed with and without rotation. A chief
// rests while its deputies keep their slots, so without rotation the fuel use is as unequal as it gets; the
// ground swaps the chief in place when the fuel-used spread exceeds ground.chief_rotation_spread_kg. Targets:
// the Δv spread across spacecraft ≤ 0.5 × the spread without rotation, the total Δv ≤ 1.1 × the total
// without. And on the demo (a PCO, whose chief sits at the centre) the policy declines with reason "swap cost
// exceeds budget" (moving two spacecraft between the centre and a 500 m slot costs ~0.67 m/s each).
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#pragma GCC diagnostic ignored "-Wrestrict"  // GCC bug 105329 on std::string concatenation at -O2

#include "tests/support/test_run.hpp"

namespace fs = std::filesystem;

namespace {
const std::string kSource = ffsim::test::source_dir();
const std::string kBinary = ffsim::test::binary_dir();

using ffsim::test::shell;

struct DvFigures {
  double total_mps = 0.0, spread_mps = 0.0, max_formation_error_m = 0.0;
};

DvFigures run_leader_follower(const fs::path& tmp, const std::string& name, const std::string& sets) {
  const auto archive = tmp / (name + ".db");
  int code = -1;
  const auto log =
      shell(kBinary + "/bin/ffsim run " + kSource + "/scenarios/leader-follower.yaml " + sets +
                " --runs-dir " + (tmp / "runs").string() + " --archive " + archive.string() + " 2>&1",
            code);
  EXPECT_EQ(code, 0) << log;
  const auto out = shell(kBinary + "/bin/ffsim analyze --json " + archive.string(), code);
  EXPECT_EQ(code, 0) << out;
  DvFigures f;
  double lo = 1e9, hi = 0.0;
  for (const auto& sc : nlohmann::json::parse(out)) {
    const double dv = sc["dv_used_mps"].get<double>();
    f.total_mps += dv;
    lo = std::min(lo, dv);
    hi = std::max(hi, dv);
    if (sc["formation_error_max_after_first_orbit_m"].is_number())
      f.max_formation_error_m =
          std::max(f.max_formation_error_m, sc["formation_error_max_after_first_orbit_m"].get<double>());
  }
  f.spread_mps = hi - lo;
  return f;
}
}  // namespace

TEST(FuelBalancing, ChiefRotationEvensTheLeaderFollowersFuel) {
  ffsim::test::TempDir tmp("ffsim-fuel-balancing");
  const auto fixed = run_leader_follower(tmp.path(), "fixed", "--set ground.fuel_balancing=none");
  const auto rotating = run_leader_follower(tmp.path(), "rotating", "");
  std::printf("leader-follower, 10 orbits   total Δv mm/s   spread mm/s   max slot error m\n");
  std::printf("  fixed chief                 %12.2f  %12.2f  %16.1f\n", 1e3 * fixed.total_mps,
              1e3 * fixed.spread_mps, fixed.max_formation_error_m);
  std::printf("  chief rotation              %12.2f  %12.2f  %16.1f\n", 1e3 * rotating.total_mps,
              1e3 * rotating.spread_mps, rotating.max_formation_error_m);
  std::printf("  ratio                       %12.3f  %12.3f\n", rotating.total_mps / fixed.total_mps,
              rotating.spread_mps / fixed.spread_mps);
  EXPECT_LE(rotating.spread_mps, 0.5 * fixed.spread_mps);
  EXPECT_LE(rotating.total_mps, 1.1 * fixed.total_mps);
  EXPECT_LE(rotating.max_formation_error_m, 50.0) << "the slots are kept through the swaps";
  int code = -1;
  const auto swaps =
      shell(kBinary + "/bin/ffsim console archive query --file " + (tmp.path() / "rotating.db").string() +
                " \"SELECT COUNT(*) FROM chief_assignment WHERE reason = 'fuel balance'\" --json",
            code);
  ASSERT_EQ(code, 0) << swaps;
  const auto doc = nlohmann::json::parse(swaps.substr(swaps.find('{')));
  EXPECT_GE(doc.at("rows").at(0).at(0).get<int>(), 1) << "at least one swap\n" << swaps;
}

TEST(FuelBalancing, ChiefRotationOnAPcoIsDeclinedWithItsReason) {
  ffsim::test::TempDir tmp("ffsim-fuel-balancing");
  const auto archive = tmp.path() / "pco.db";
  int code = -1;
  const auto log =
      shell(kBinary + "/bin/ffsim run " + kSource +
                "/scenarios/demo.yaml --set duration_orbits=2 --set ground.fuel_balancing=chief_rotation "
                "--set ground.chief_rotation_spread_kg=0.0001 --runs-dir " +
                (tmp.path() / "runs").string() + " --archive " + archive.string() + " 2>&1",
            code);
  ASSERT_EQ(code, 0) << log;
  const auto q = shell(kBinary + "/bin/ffsim console archive query --json --file " + archive.string() +
                           " \"SELECT detail FROM event WHERE kind = 'chief_rotation_declined'\"",
                       code);
  ASSERT_EQ(code, 0) << q;
  const auto rows = nlohmann::json::parse(q)["rows"];
  ASSERT_EQ(rows.size(), 1u) << "one event for the decline (not one per decision step)\n" << q;
  EXPECT_EQ(rows[0][0].get<std::string>().rfind("swap cost exceeds budget", 0), 0u) << q;
  const auto chiefs = shell(kBinary + "/bin/ffsim console archive query --json --file " + archive.string() +
                                " \"SELECT COUNT(*) FROM chief_assignment\"",
                            code);
  EXPECT_NE(chiefs.find("[[1]]"), std::string::npos) << "the chief stays\n" << chiefs;
}
