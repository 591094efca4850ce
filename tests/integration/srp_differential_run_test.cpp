// scenarios/srp-differential.yaml closed loop (issue 19 item 5): real processes over DDS, formation control on,
// against its SRP-free twin (`truth.srp=false`), three orbits each, with deputy-1's SRP area raised to 10 m²
// (C_R·A/m 0.2 against the chief's 0.01: ΔP ≈ 9e-7 m/s²) so that its share stands out of the keeping Δv.
// Measured (seed 1): Δv L2 16.13 vs 15.18 mm/s, L1 23.15 vs 18.96 mm/s, formation error RMS 14.5 vs 7.5 m.
// Hand estimate of the extra keeping: (na/2)·Δe per orbit, Δe ≈ 6.2 ΔP/(n²a) with the 68° eclipse half-angle
// (the δe drift of a Sun-fixed push, ∫_lit (1 + sin²u) du), ≈ 3.1 ΔP/n ≈ 2.5 mm/s per orbit; the GVE keeping
// pays part of it (the formation error doubles instead). The test asks for what is robust: more Δv than the
// twin in both norms, the L1 excess above 10 % (measured 22 %).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "ground/archive/archive.hpp"
#include "tests/support/test_run.hpp"

namespace {
using ffsim::ground::Archive;
using ffsim::test::run_ffsim;

struct Dv {
  double l2 = 0.0, l1 = 0.0;
};

Dv dv_used(const std::string& archive, int sc_id) {
  Archive a(archive, {Archive::Mode::read_only});
  const auto q =
      a.query("SELECT dv_used_mps, dv_used_l1_mps FROM housekeeping WHERE sc_id = " + std::to_string(sc_id) +
              " ORDER BY step DESC LIMIT 1");
  return {std::stod(q.rows.at(0).at(0)), std::stod(q.rows.at(0).at(1))};
}

TEST(SrpDifferentialRun, ControlPaysForTheDifferentialSrp) {
  ffsim::test::TempDir tmp("ffsim-srp-run");
  const std::string scenario = ffsim::test::source_dir() + "/scenarios/srp-differential.yaml";
  const std::string on = (tmp.path() / "on.db").string(), off = (tmp.path() / "off.db").string();
  const std::string common = " --set duration_orbits=3 --set spacecraft[1].srp_area_m2=10 --runs-dir " +
                             (tmp.path() / "runs").string();
  auto r = run_ffsim("run " + scenario + common + " --archive " + on, tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_ffsim("run " + scenario + common + " --set truth.srp=false --archive " + off, tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Dv d_on = dv_used(on, 2), d_off = dv_used(off, 2);
  std::printf("deputy-1 dv L2 %.5f (twin %.5f), L1 %.5f (twin %.5f) m/s\n", d_on.l2, d_off.l2, d_on.l1,
              d_off.l1);
  EXPECT_GT(d_on.l2, d_off.l2);
  EXPECT_GT(d_on.l1, 1.10 * d_off.l1);
}

}  // namespace
