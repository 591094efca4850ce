// Nothing lost, nothing hidden (issue 15 items 1 and 2), end to end through `ffsim run`:
// - back-pressure: the ground SIGKILLed early in a full-speed run (no --realtime) is restarted with --resume
//   while the world holds its next step for the archive instead of the sources dropping what the ground has
//   not archived; every table then holds every step of every source exactly once and the run exits 0. Before
//   issue 15 the sources forgot samples older than recorder.max_steps and the run said nothing.
// - honest ends: the archive's file system full (a small tmpfs, mounted in this test's own mount namespace,
//   tests/support/isolated.sh) fails the ground's commit: `ffsim run` exits non-zero, and run.json names what
//   the archive lacks (per source, the tables and the steps).
#include <sys/wait.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#pragma GCC diagnostic ignored "-Wrestrict"  // GCC bug 105329 on string concatenation (as run_test.cpp)

#include "ground/archive/archive.hpp"
#include "tests/support/test_run.hpp"

namespace fs = std::filesystem;
using ffsim::ground::Archive;

namespace {
const std::string kSource = ffsim::test::source_dir();

std::int64_t count(const Archive& a, const std::string& sql) {
  return std::stoll(a.query(sql).rows.at(0).at(0));
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The demo with its chief and deputy-1 only (the reproduction).
fs::path chief_and_deputy_1(const fs::path& dir) {
  std::string text = read(kSource + "/scenarios/demo.yaml");
  const auto from = text.find("  - sc_id: 3");
  const auto to = text.find("\nsensors:");
  EXPECT_NE(from, std::string::npos);
  EXPECT_NE(to, std::string::npos);
  text.erase(from, to - from);
  const auto file = dir / "two.yaml";
  std::ofstream(file) << text;
  return file;
}

nlohmann::json run_json(const fs::path& runs) {
  for (const auto& d : fs::directory_iterator(runs)) {
    if (fs::exists(d.path() / "run.json")) return nlohmann::json::parse(read(d.path() / "run.json"));
  }
  return {};
}
}  // namespace

// The reproduction: chief + deputy-1, three orbits (17031 steps), full speed, the ground SIGKILLed
// about 300 steps in. recorder.max_steps 300 (default 3600): a ground restart takes 4 s and more, over 300
// steps at anything above 75 steps/s (seen: 225 steps/s with the machine's load at 29 on 2 cores, ~1500 idle),
// so without back-pressure samples are certainly lost.
TEST(Lossless, GroundKilledAtFullSpeedLosesNothing) {
  ffsim::test::TempDir tmp("ffsim-lossless");
  const auto archive = tmp.path() / "a.db";
  const auto runs = tmp.path() / "runs";
  const auto scenario = chief_and_deputy_1(tmp.path());
  ffsim::test::BackgroundFfsim run(
      {"run", scenario.string(), "--set", "duration_orbits=3", "--set", "recorder.max_steps=300",
       "--runs-dir", runs.string(), "--archive", archive.string()},
      tmp.path() / "run.txt");
  int ground_pid = 0;
  for (int i = 0; i < 3000 && ground_pid == 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (!fs::exists(archive) || !fs::exists(runs)) continue;
    try {
      Archive a(archive.string(), {Archive::Mode::read_only});
      if (count(a, "SELECT COALESCE(MAX(step), 0) FROM step_status") < 300) continue;
    } catch (const std::exception&) {
      continue;  // not an archive yet
    }
    const auto j = run_json(runs);
    if (j.contains("pids")) ground_pid = j["pids"]["ground"].get<int>();
  }
  ASSERT_GT(ground_pid, 0) << "the run never got going";
  ASSERT_EQ(::kill(ground_pid, SIGKILL), 0);
  const auto code = run.wait(std::chrono::seconds(400));
  ASSERT_TRUE(code) << "the run ended";
  const std::string out = read(tmp.path() / "run.txt");
  EXPECT_NE(out.find("ground restarted"), std::string::npos) << out;
  EXPECT_NE(out.find("archive back-pressure"), std::string::npos) << "the world held a step: " << out;
  Archive a(archive.string(), {Archive::Mode::read_only});
  const std::int64_t steps = count(a, "SELECT MAX(step) + 1 FROM step_status");
  EXPECT_EQ(steps, 17031) << "three orbits of the demo's chief, whole steps";
  const std::int64_t sources = 2;
  std::int64_t lost = 0;
  for (const std::string table : {"housekeeping", "truth_state", "nav_state"}) {
    const auto rows = count(a, "SELECT COUNT(*) FROM " + table);
    EXPECT_EQ(rows, steps * sources) << table;
    lost += steps * sources - rows;
    EXPECT_EQ(count(a, "SELECT COUNT(*) FROM (SELECT sc_id, step FROM " + table +
                           " GROUP BY sc_id, step HAVING COUNT(*) > 1)"),
              0)
        << table << ": duplicates";
  }
  EXPECT_EQ(count(a, "SELECT COUNT(*) FROM step_status"), steps);
  std::printf("ground SIGKILLed at full speed: %lld steps, rows archived %lld of %lld (hk + truth + nav)\n",
              static_cast<long long>(steps), static_cast<long long>(3 * steps * sources - lost),
              static_cast<long long>(3 * steps * sources));
  EXPECT_EQ(count(a, "SELECT COUNT(*) FROM event WHERE kind = 'samples_lost'"), 0);
  EXPECT_EQ(a.integrity_check(), "ok");
  EXPECT_EQ(*code, 0) << out;
  EXPECT_FALSE(run_json(runs).contains("lost")) << out;
}

// The archive's file system fills mid-run: the ground's commit fails (its error says so), `ffsim run` exits
// non-zero, and run.json lists per source what the archive lacks. ground.restart never: a resumed ground on
// the full file system would fail again, or hang in its resume (waiting for a StepStatus after the world ended).
TEST(Lossless, ArchiveFileSystemFullIsAFailureThatSaysWhatIsMissing) {
  ffsim::test::TempDir tmp("ffsim-lossless-full");
  const auto small = tmp.path() / "small";
  fs::create_directories(small);
  int code = -1;
  const auto mounted =
      ffsim::test::shell("mount -t tmpfs -o size=1m ffsim-full " + small.string() + " 2>&1", code);
  ASSERT_EQ(code, 0) << "this test runs in its own mount namespace (tests/support/isolated.sh): " << mounted;
  const auto archive = small / "a.db";
  const auto runs = tmp.path() / "runs";
  const auto r = ffsim::test::run_ffsim(
      "run " + kSource + "/scenarios/demo.yaml --set duration_s=1200 --set ground.restart=never --runs-dir " +
          runs.string() + " --archive " + archive.string(),
      tmp.path());
  ffsim::test::shell("umount " + small.string() + " 2>/dev/null", code);
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("database or disk is full"), std::string::npos) << r.output;
  const auto j = run_json(runs);
  ASSERT_TRUE(j.contains("exit_codes")) << j.dump();
  EXPECT_EQ(j["exit_codes"]["ground"], 1) << j.dump();
  ASSERT_TRUE(j.contains("lost")) << j.dump();
  ASSERT_FALSE(j["lost"].empty());
  for (const auto& l : j["lost"]) {
    EXPECT_TRUE(l.contains("source") && l.contains("first_step") && l.contains("last_step") &&
                l.contains("missing"))
        << l.dump();
    EXPECT_LE(l["first_step"].get<std::int64_t>(), l["last_step"].get<std::int64_t>());
    EXPECT_LT(l["last_step"].get<std::int64_t>(), 1200);
  }
  EXPECT_NE(r.output.find("LOST: "), std::string::npos) << r.output;
}
