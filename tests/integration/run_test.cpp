// `ffsim run` end to end (issue: world and lockstep): real processes — world, one per spacecraft, ground —
// over DDS in this test's private network namespace, and the SQLite archive they leave.
#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

// GCC 12 at -O2 warns falsely on std::string concatenation (-Wrestrict, GCC bug 105329); this file builds
// many command lines that way.
#pragma GCC diagnostic ignored "-Wrestrict"

#include "ground/archive/archive.hpp"
#include "tests/support/test_run.hpp"

namespace fs = std::filesystem;
using ffsim::ground::Archive;

namespace {
using ffsim::test::Outcome;
using ffsim::test::run_ffsim;
const std::string kSource = ffsim::test::source_dir();

struct Tmp {
  ffsim::test::TempDir temp{"ffsim-run-test"};
  const fs::path& dir = temp.path();
};

std::int64_t count(const Archive& a, const std::string& sql) {
  return std::stoll(a.query(sql).rows.at(0).at(0));
}

std::string demo() { return kSource + "/scenarios/demo.yaml"; }
}  // namespace

// The archive holds one Housekeeping and one TruthState row per spacecraft per step, one range row per link
// per step (issue 4, Done when).
TEST(Run, DemoCompletesWithCompleteTables) {
  Tmp tmp;
  const auto archive = tmp.dir / "a.db";
  const auto r = run_ffsim("run " + demo() + " --set duration_s=300 --runs-dir " +
                               (tmp.dir / "runs").string() + " --archive " + archive.string(),
                           tmp.dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("nav_rms_m"), std::string::npos) << "summary table";
  Archive a(archive.string(), {Archive::Mode::read_only});
  const std::int64_t steps = 300, n = 4;
  EXPECT_EQ(count(a, "SELECT COUNT(*) FROM housekeeping"), steps * n);
  EXPECT_EQ(count(a, "SELECT COUNT(*) FROM truth_state"), steps * n);
  EXPECT_EQ(count(a, "SELECT COUNT(*) FROM nav_state"), steps * n);
  EXPECT_EQ(count(a, "SELECT COUNT(*) FROM range_measurement"), steps * n * (n - 1));
  EXPECT_EQ(count(a, "SELECT COUNT(*) FROM step_status"), steps);
  EXPECT_EQ(count(a, "SELECT COUNT(DISTINCT step) FROM housekeeping"), steps);
  EXPECT_EQ(count(a, "SELECT COUNT(*) FROM chief_assignment WHERE epoch = 1 AND reason = 'initial'"), 1);
  EXPECT_EQ(count(a, "SELECT COUNT(*) FROM guidance WHERE version = 1"), n);
  EXPECT_EQ(a.run_info().at("deterministic"), "1") << "no wall-clock bound fired";
  EXPECT_EQ(a.integrity_check(), "ok");
  // run.json names the domain, the pids and the archive.
  bool found = false;
  for (const auto& e : fs::directory_iterator(tmp.dir / "runs")) {
    if (e.path().filename().string().starts_with(".")) continue;
    std::ifstream in(e.path() / "run.json");
    std::stringstream ss;
    ss << in.rdbuf();
    EXPECT_NE(ss.str().find("\"domain\""), std::string::npos);
    EXPECT_NE(ss.str().find("\"world\""), std::string::npos);
    EXPECT_NE(ss.str().find(archive.string()), std::string::npos);
    found = true;
  }
  EXPECT_TRUE(found) << "runs/<id>/run.json";
}

// Determinism (DESIGN §4): same seed → identical tables (digest of every table ordered by key, run_info's
// wall fields excluded); another seed → another digest.
TEST(Run, SameSeedGivesIdenticalTablesAnotherSeedDoesNot) {
  Tmp tmp;
  std::map<std::string, std::string> digests[3];
  const char* seeds[3] = {"7", "7", "8"};
  for (int i = 0; i < 3; ++i) {
    const auto archive = tmp.dir / ("d" + std::to_string(i) + ".db");
    const auto r =
        run_ffsim("run " + demo() + " --set duration_s=120 --set seed=" + seeds[i] + " --runs-dir " +
                      (tmp.dir / "runs").string() + " --archive " + archive.string(),
                  tmp.dir);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    digests[i] = Archive(archive.string(), {Archive::Mode::read_only}).digest_all();
  }
  EXPECT_EQ(digests[0], digests[1]);
  // The seed keys the sensor noise: measurements and estimates differ. (Truth does not, over these 120 s: no
  // burn is planned before the navigation has converged, and the demo's thrusters have no execution errors.)
  EXPECT_NE(digests[0].at("range_measurement"), digests[2].at("range_measurement"));
  EXPECT_NE(digests[0].at("nav_state"), digests[2].at("nav_state"));
}

// A deputy SIGKILLed mid-run: the run completes, StepStatus and the archive record the drop, the survivors'
// rows are complete, and the steps after the drop did not wait on the dead peer.
TEST(Run, KilledDeputyIsDroppedAndTheRunCompletes) {
  Tmp tmp;
  std::ifstream in(demo());
  std::stringstream ss;
  ss << in.rdbuf();
  const auto scenario = tmp.dir / "kill.yaml";
  std::string text = ss.str();
  const auto at = text.find("\nevents:");
  ASSERT_NE(at, std::string::npos) << "the demo has an events key";
  text = text.substr(0, at) + "\nevents:\n  - {step: 60, kind: kill_spacecraft, sc_id: 3}\n";
  std::ofstream(scenario) << text;
  const auto archive = tmp.dir / "k.db";
  const auto r = run_ffsim("run " + scenario.string() + " --set duration_s=200 --runs-dir " +
                               (tmp.dir / "runs").string() + " --archive " + archive.string(),
                           tmp.dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  Archive a(archive.string(), {Archive::Mode::read_only});
  for (int id : {1, 2, 4}) {
    EXPECT_EQ(count(a, "SELECT COUNT(*) FROM housekeeping WHERE sc_id = " + std::to_string(id)), 200) << id;
    EXPECT_EQ(count(a, "SELECT COUNT(*) FROM truth_state WHERE sc_id = " + std::to_string(id)), 200) << id;
  }
  const auto killed_rows = count(a, "SELECT COUNT(*) FROM housekeeping WHERE sc_id = 3");
  EXPECT_GE(killed_rows, 60);
  EXPECT_LE(killed_rows, 61);
  const auto last = a.query("SELECT live_ids, dropped FROM step_status ORDER BY step DESC", 1).rows.at(0);
  EXPECT_EQ(last[0].find('3'), std::string::npos) << "live " << last[0];
  EXPECT_NE(last[1].find("\"id\":3"), std::string::npos) << "dropped " << last[1];
  // After the drop the live set excludes it at every step.
  EXPECT_EQ(count(a, "SELECT COUNT(*) FROM step_status WHERE step > 61 AND live_ids LIKE '%3%'"), 0);
  // The event table records the scripted kill and the drop.
  EXPECT_EQ(count(a, "SELECT COUNT(*) FROM event WHERE kind = 'kill_spacecraft' AND step = 60"), 1);
  EXPECT_EQ(count(a, "SELECT COUNT(*) FROM event WHERE kind = 'member_dropped' AND detail LIKE 'sc=3 %'"), 1);
}

// A spacecraft that stalls past lockstep.member_timeout_s is dropped; when it runs again it learns so from
// the world's last SensorFrame (flagged `dropped`: spacecraft do not read StepStatus), goes to safe mode and
// exits 3, while the others finish the run (DESIGN §4).
TEST(Run, StalledDeputyIsDroppedAndExitsThreeWhenItWakes) {
  Tmp tmp;
  const auto archive = tmp.dir / "s.db";
  const auto runs = tmp.dir / "runs";
  Outcome r;
  std::thread run([&] {
    r = run_ffsim("run " + demo() + " --set duration_s=160 --set lockstep.member_timeout_s=1 --realtime 20 " +
                      "--runs-dir " + runs.string() + " --archive " + archive.string(),
                  tmp.dir);
  });
  // sc 3's pid from runs/<id>/run.json, written when the processes start.
  pid_t pid = 0;
  bool stopped = false;
  struct Cleanup {  // on every way out: never leave sc 3 stopped, never leave the run thread unjoined
    std::thread& run;
    const pid_t& pid;
    const bool& stopped;
    ~Cleanup() {
      if (stopped) ::kill(pid, SIGCONT);
      if (run.joinable()) run.join();
    }
  } cleanup{run, pid, stopped};
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (pid == 0 && std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    std::error_code ec;
    if (!fs::exists(runs, ec)) continue;
    for (const auto& d : fs::directory_iterator(runs, ec)) {
      std::ifstream in(d.path() / "run.json");
      const std::string text((std::istreambuf_iterator<char>(in)), {});
      std::smatch m;
      if (std::regex_search(text, m, std::regex("\"sc-3\": ([0-9]+)"))) pid = std::stoi(m[1]);
    }
  }
  ASSERT_GT(pid, 0) << "no run.json with sc-3";
  // Past the Ready handshake: wait for the archive's first committed steps (a fixed wait is too short for a
  // startup under the sanitizers on a loaded machine).
  const auto stepping_by = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  for (std::int64_t steps = 0; steps < 10 && std::chrono::steady_clock::now() < stepping_by;) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    try {
      Archive peek(archive.string(), {Archive::Mode::read_only});
      steps = count(peek, "SELECT COUNT(*) FROM step_status");
    } catch (const std::exception&) {  // not created yet
    }
  }
  ASSERT_EQ(::kill(pid, SIGSTOP), 0);
  stopped = true;
  // Longer than member_timeout_s: the world drops it for the timeout (before the 2 s participant lease can
  // run out), then sends it a frame flagged `dropped` every step.
  std::this_thread::sleep_for(std::chrono::milliseconds(1600));
  ::kill(pid, SIGCONT);
  stopped = false;
  run.join();
  EXPECT_NE(r.exit_code, 0) << "a spacecraft exited 3: the run reports a failed process";
  EXPECT_NE(r.output.find("process sc-3 (pid " + std::to_string(pid) + ") exited with 3"), std::string::npos)
      << r.output;
  // The run reaches its end. (With a 1 s member timeout a peer can be dropped too: when sc 3 exits, a write
  // to it can stall about a second inside Fast DDS's shared-memory transport; the default timeout is 10 s.)
  Archive a(archive.string(), {Archive::Mode::read_only});
  EXPECT_EQ(count(a, "SELECT COUNT(*) FROM step_status"), 160);
  EXPECT_EQ(count(a, "SELECT COUNT(*) FROM housekeeping WHERE sc_id = 1"), 160) << "the chief finishes\n"
                                                                                << r.output;
  EXPECT_LT(count(a, "SELECT COUNT(*) FROM housekeeping WHERE sc_id = 3"), 160);
  const auto last =
      a.query("SELECT dropped, deterministic FROM step_status ORDER BY step DESC", 1).rows.at(0);
  EXPECT_NE(last[0].find("\"id\":3"), std::string::npos) << last[0];
  EXPECT_NE(last[0].find("\"reason\":1"), std::string::npos) << "DROP_TIMEOUT: " << last[0];
  EXPECT_EQ(last[1], "0") << "a wall-clock bound fired: the run is not deterministic";
  EXPECT_EQ(a.run_info().at("deterministic"), "0") << "run_info follows the world's StepStatus";
}

namespace {
// The demo with its `events:` list replaced.
fs::path demo_with_events(const fs::path& dir, const std::string& events) {
  std::ifstream in(demo());
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  text = text.substr(0, text.find("\nevents:")) + "\nevents:\n" + events;
  const auto file = dir / "events.yaml";
  std::ofstream(file) << text;
  return file;
}
}  // namespace

// Scripted events other than kill (issue 4 item 2): each takes effect at its step and is archived.
TEST(Run, ScriptedEventsTakeEffectAndAreArchived) {
  Tmp tmp;
  const auto scenario = demo_with_events(tmp.dir,
                                         "  - {step: 20, kind: gnss_off, sc_id: 2}\n"
                                         "  - {step: 40, kind: gnss_on, sc_id: 2}\n"
                                         "  - {step: 30, kind: ranging_off, sc_id: 4}\n"
                                         "  - {step: 50, kind: ranging_on, sc_id: 4}\n"
                                         "  - {step: 25, kind: ranging_bias_step, sc_id: 3, value: 1.5}\n"
                                         "  - {step: 10, kind: thruster_scale, sc_id: 2, value: 0.5}\n"
                                         "  - {step: 10, kind: thruster_stuck, sc_id: 4, value: 0}\n"
                                         "  - {step: 50, kind: ground_command, text: 'mode 2 safe'}\n");
  const auto archive = tmp.dir / "e.db";
  const auto r = run_ffsim("run " + scenario.string() + " --set duration_s=100 --runs-dir " +
                               (tmp.dir / "runs").string() + " --archive " + archive.string(),
                           tmp.dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  Archive a(archive.string(), {Archive::Mode::read_only});
  EXPECT_EQ(count(a, "SELECT COUNT(*) FROM event WHERE source = 'scenario'"), 8);
  EXPECT_EQ(count(a,
                  "SELECT COUNT(*) FROM event WHERE kind = 'ranging_bias_step' AND step = 25 AND "
                  "detail = 'sc=3 value=1.5'"),
            1);
  EXPECT_EQ(
      count(a, "SELECT COUNT(*) FROM event WHERE kind = 'ground_command' AND detail LIKE '%mode 2 safe%'"),
      1);
  // The ground carries the scripted command out at its first decision step at or after step 50 (60),
  // effective at 61: sc 2 answers it (accepted, then completed) and is in safe mode from 61 on, not before.
  EXPECT_EQ(count(a,
                  "SELECT COUNT(*) FROM event WHERE kind = 'operator_command' AND step = 60 AND "
                  "source = 'ground' AND detail LIKE 'scenario ''mode 2 safe'' → ok%'"),
            1);
  EXPECT_EQ(count(a,
                  "SELECT COUNT(*) FROM command WHERE sc_id = 2 AND effective_step = 61 AND issued_step = 60 "
                  "AND status = 2 AND status_step = 61"),
            1);
  EXPECT_EQ(count(a, "SELECT COUNT(*) FROM housekeeping WHERE sc_id = 2 AND mode = 3"), 100 - 61);
  EXPECT_EQ(count(a, "SELECT MIN(step) FROM housekeeping WHERE sc_id = 2 AND mode = 3"), 61);
  // GNSS of sc 2 off for steps 20..39 exactly (NavState k carries the own raw fix of t_k).
  EXPECT_EQ(count(a, "SELECT COUNT(*) FROM nav_state WHERE sc_id = 2 AND raw_gnss_valid = 0"), 20);
  EXPECT_EQ(count(a, "SELECT MIN(step) FROM nav_state WHERE sc_id = 2 AND raw_gnss_valid = 0"), 20);
  // Ranging of sc 4 off for steps 30..49: no valid link from it there, valid ones around.
  EXPECT_EQ(count(a,
                  "SELECT COUNT(*) FROM range_measurement WHERE from_id = 4 AND step BETWEEN 30 AND 49 "
                  "AND valid = 1"),
            0);
  EXPECT_GT(count(a, "SELECT COUNT(*) FROM range_measurement WHERE from_id = 4 AND step >= 50 AND valid = 1"),
            100);
  // sc 3's range bias: 0.2 m before step 25, 1.7 m after (mean of range − truth over its links; noise 5 cm).
  const auto rows = a.query(
      "SELECT m.step, m.range_m, f.pos_eci_x_m - t.pos_eci_x_m, f.pos_eci_y_m - t.pos_eci_y_m, "
      "f.pos_eci_z_m - t.pos_eci_z_m FROM range_measurement m "
      "JOIN truth_state f ON f.sc_id = m.from_id AND f.step = m.step "
      "JOIN truth_state t ON t.sc_id = m.to_id AND t.step = m.step WHERE m.from_id = 3 AND m.valid = 1",
      0);
  double before = 0, after = 0;
  int nb = 0, na = 0;
  for (const auto& row : rows.rows) {
    const double d = std::stod(row[1]) - std::hypot(std::stod(row[2]), std::stod(row[3]), std::stod(row[4]));
    (std::stoi(row[0]) < 25 ? (++nb, before) : (++na, after)) += d;
  }
  ASSERT_GT(nb, 0);
  ASSERT_GT(na, 0);
  EXPECT_NEAR(before / nb, 0.2, 0.05);
  EXPECT_NEAR(after / na, 1.7, 0.05);
}

namespace {
// After a chief change effective at step E of a 400-step run, every spacecraft but the new chief estimates
// itself relative to the new chief at every step from E (re-referenced: σ stays at the re-referenced level,
// far below the cold-start P0 of 10 m per axis), and its range to the new chief at the end is right.
void expect_rereferenced(const Archive& a, int new_chief, std::int64_t effective,
                         const std::vector<int>& ids) {
  for (int id : ids) {
    const std::string sc = std::to_string(id), e = std::to_string(effective);
    EXPECT_EQ(count(a, "SELECT COUNT(*) FROM nav_state WHERE sc_id = " + sc + " AND step >= " + e +
                           " AND rel_valid = 1 AND chief_id = " + std::to_string(new_chief)),
              400 - effective)
        << "sc " << id << " estimates relative to the new chief at every step from E";
    const auto sigma =
        a.query("SELECT nav_sigma_pos_m FROM housekeeping WHERE sc_id = " + sc + " AND step = " + e, 1);
    ASSERT_EQ(sigma.rows.size(), 1u);
    EXPECT_LT(std::stod(sigma.rows[0][0]), 5.0) << "sc " << id << ": re-referenced, not restarted (P0 17 m)";
  }
  // The relative estimates about the new chief are right (truth in the new chief's LVLH).
  const auto end = a.query(
      "SELECT n.sc_id, n.rel_pos_lvlh_x_m, n.rel_pos_lvlh_y_m, n.rel_pos_lvlh_z_m, "
      "d.pos_eci_x_m - c.pos_eci_x_m, d.pos_eci_y_m - c.pos_eci_y_m, "
      "d.pos_eci_z_m - c.pos_eci_z_m FROM nav_state n "
      "JOIN truth_state d ON d.sc_id = n.sc_id AND d.step = n.step "
      "JOIN truth_state c ON c.sc_id = n.chief_id AND c.step = n.step "
      "WHERE n.step = 399 AND n.rel_valid = 1",
      0);
  EXPECT_EQ(end.rows.size(), ids.size());
  for (const auto& row : end.rows) {
    const double est = std::hypot(std::stod(row[1]), std::stod(row[2]), std::stod(row[3]));
    const double tru = std::hypot(std::stod(row[4]), std::stod(row[5]), std::stod(row[6]));
    EXPECT_NEAR(est, tru, 1.0) << "sc " << row[0] << ": range to the new chief, estimate vs truth";
  }
}

// The chief SIGKILLed mid-run (issue 6 / issue 5 item 3): the ground assigns a new chief within one decision
// period of the drop (reason "chief lost", effective the step after the decision); the deputies re-reference
// with no cold start, and the archive records the drop and the assignment. `sets`: the navigation under test.
void expect_chief_lost_is_replaced(const std::string& sets) {
  Tmp tmp;
  const auto scenario = demo_with_events(tmp.dir, "  - {step: 100, kind: kill_spacecraft, sc_id: 1}\n");
  const auto archive = tmp.dir / "c.db";
  const auto r = run_ffsim("run " + scenario.string() + " --set duration_s=400 " + sets + " --runs-dir " +
                               (tmp.dir / "runs").string() + " --archive " + archive.string(),
                           tmp.dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  Archive a(archive.string(), {Archive::Mode::read_only});
  const auto drop =
      a.query("SELECT step FROM event WHERE kind = 'member_dropped' AND detail LIKE 'sc=1 %'", 1);
  ASSERT_EQ(drop.rows.size(), 1u);
  const std::int64_t drop_step = std::stoll(drop.rows[0][0]);
  const auto asg = a.query(
      "SELECT chief_id, reason, decided_step, effective_step FROM chief_assignment WHERE epoch = 2", 1);
  ASSERT_EQ(asg.rows.size(), 1u) << "a second assignment";
  const auto new_chief = std::stoi(asg.rows[0][0]);
  EXPECT_NE(new_chief, 1);
  EXPECT_EQ(asg.rows[0][1], "chief lost");
  const std::int64_t decided = std::stoll(asg.rows[0][2]), effective = std::stoll(asg.rows[0][3]);
  EXPECT_EQ(effective, decided + 1);
  EXPECT_LE(effective - drop_step, 60 + 1) << "within one decision period (60 steps) of the drop";
  EXPECT_EQ(count(a, "SELECT COUNT(*) FROM event WHERE kind = 'chief_assigned'"), 1);
  // The new chief flies as chief from E on; the other deputies follow it.
  EXPECT_EQ(count(a, "SELECT COUNT(*) FROM housekeeping WHERE sc_id = " + std::to_string(new_chief) +
                         " AND step >= " + std::to_string(effective) + " AND role = 1"),
            400 - effective);
  std::vector<int> others;
  for (int id : {2, 3, 4})
    if (id != new_chief) others.push_back(id);
  expect_rereferenced(a, new_chief, effective, others);
}
}  // namespace

TEST(Run, ChiefLostIsReplacedAndTheDeputiesReReference) { expect_chief_lost_is_replaced(""); }

// The same with one filter per deputy, where the deputies read only the chief's NavState (DESIGN §4): the
// new chief's NavState(E − 1) reaches them because it republishes it in sc/chief at E.
TEST(Run, ChiefLostIsReplacedWhenTheDeputiesReadOnlyTheChief) {
  expect_chief_lost_is_replaced("--set nav.cooperative=off");
}

// A chief change with the old chief alive (an operator's `chief assign`), deputies reading only the chief:
// the old chief re-references from its own absolute estimate and the new chief's republished NavState(E − 1),
// the other deputies from both chiefs' step-(E − 1) reports; nobody restarts.
TEST(Run, AssignedChiefWhenTheDeputiesReadOnlyTheChief) {
  Tmp tmp;
  const auto scenario =
      demo_with_events(tmp.dir, "  - {step: 100, kind: ground_command, text: 'chief assign 3'}\n");
  const auto archive = tmp.dir / "a.db";
  const auto r =
      run_ffsim("run " + scenario.string() + " --set duration_s=400 --set nav.cooperative=off" +
                    " --runs-dir " + (tmp.dir / "runs").string() + " --archive " + archive.string(),
                tmp.dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  Archive a(archive.string(), {Archive::Mode::read_only});
  const auto asg =
      a.query("SELECT chief_id, decided_step, effective_step FROM chief_assignment WHERE epoch = 2", 1);
  ASSERT_EQ(asg.rows.size(), 1u) << "a second assignment";
  EXPECT_EQ(asg.rows[0][0], "3");
  EXPECT_EQ(asg.rows[0][1], "120") << "the first decision step at or after the command's step";
  const std::int64_t effective = std::stoll(asg.rows[0][2]);
  EXPECT_EQ(effective, 121);
  EXPECT_EQ(count(a, "SELECT COUNT(*) FROM housekeeping WHERE sc_id = 1 AND step >= 121 AND role = 0"),
            400 - 121)
      << "the old chief flies as a deputy from E";
  EXPECT_EQ(count(a, "SELECT COUNT(*) FROM nav_state"), 4 * 400)
      << "one NavState row per spacecraft per step";
  expect_rereferenced(a, 3, effective, {1, 2, 4});
}

// --realtime R paces the run at R × real time with the barrier kept: 200 s of simulated time at R = 100 take
// at least 2 s of wall time (a lower bound only: the machine may be slower, never faster), and the tables are
// complete.
TEST(Run, RealtimePacingKeepsTheBarrier) {
  Tmp tmp;
  const auto archive = tmp.dir / "rt.db";
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = run_ffsim("run " + demo() + " --set duration_s=200 --realtime 100 --runs-dir " +
                               (tmp.dir / "runs").string() + " --archive " + archive.string(),
                           tmp.dir);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_GE(wall, 2.0);
  Archive a(archive.string(), {Archive::Mode::read_only});
  EXPECT_EQ(count(a, "SELECT COUNT(*) FROM housekeeping"), 800);
  EXPECT_EQ(count(a, "SELECT COUNT(*) FROM step_status"), 200);
}

// `ffsim topic echo ffsim/formation/nav --sc ID` while the deputies read only the chief's NavState: the chief
// writes in sc/chief, not sc/<id>, and the tool still shows its samples, and only its (DESIGN §4).
TEST(Run, TopicEchoOfOneSpacecraftFollowsItIntoTheChiefPartition) {
  Tmp tmp;
  ffsim::test::BackgroundFfsim run(
      {"run", demo(), "--set", "duration_s=600", "--set", "nav.cooperative=off", "--realtime", "20",
       "--domain", "77", "--runs-dir", (tmp.dir / "runs").string(), "--archive", (tmp.dir / "t.db").string()},
      tmp.dir / "run.txt");
  for (const int sc : {1, 2}) {
    const auto echo = run_ffsim("topic echo ffsim/formation/nav --sc " + std::to_string(sc) +
                                    " --json --count 3 --timeout 20 --domain 77",
                                tmp.dir);
    ASSERT_EQ(echo.exit_code, 0) << echo.output;
    std::istringstream lines(echo.output);
    int samples = 0;
    for (std::string line; std::getline(lines, line);) {
      if (line.empty() || line[0] != '{') continue;
      ++samples;
      EXPECT_NE(line.find("\"sc_id\":" + std::to_string(sc) + ","), std::string::npos) << line;
    }
    EXPECT_EQ(samples, 3) << echo.output;
  }
}

// --spacecraft-per-process K: K participants in one process, the same tables as one process each; kill
// events need one spacecraft per process and are refused otherwise. `ffsim analyze --json` reads the result.
TEST(Run, SpacecraftPerProcessHostsSeveralParticipants) {
  Tmp tmp;
  const auto archive = tmp.dir / "k.db";
  const auto r = run_ffsim("run " + demo() + " --set duration_s=100 --spacecraft-per-process 2 --runs-dir " +
                               (tmp.dir / "runs").string() + " --archive " + archive.string(),
                           tmp.dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  {
    Archive a(archive.string(), {Archive::Mode::read_only});
    EXPECT_EQ(count(a, "SELECT COUNT(*) FROM housekeeping"), 400);
    EXPECT_EQ(count(a, "SELECT COUNT(*) FROM nav_state"), 400);
    EXPECT_EQ(count(a, "SELECT COUNT(*) FROM range_measurement"), 1200);
  }
  bool two_groups = false;
  for (const auto& e : fs::directory_iterator(tmp.dir / "runs")) {
    if (e.path().filename().string().starts_with(".")) continue;
    std::ifstream in(e.path() / "run.json");
    std::stringstream ss;
    ss << in.rdbuf();
    two_groups =
        ss.str().find("\"sc-1+2\"") != std::string::npos && ss.str().find("\"sc-3+4\"") != std::string::npos;
  }
  EXPECT_TRUE(two_groups) << "run.json names the processes sc-1+2 and sc-3+4";
  const auto an = run_ffsim("analyze --json " + archive.string(), tmp.dir);
  EXPECT_EQ(an.exit_code, 0) << an.output;
  EXPECT_NE(an.output.find("\"nees_in_band\""), std::string::npos) << an.output;
  EXPECT_EQ(run_ffsim("analyze " + (tmp.dir / "none.db").string(), tmp.dir).exit_code, 2);

  const auto kill = demo_with_events(tmp.dir, "  - {step: 5, kind: kill_spacecraft, sc_id: 3}\n");
  const auto refused = run_ffsim(
      "run " + kill.string() + " --spacecraft-per-process 2 --runs-dir " + (tmp.dir / "runs2").string(),
      tmp.dir);
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_NE(refused.output.find("kill_spacecraft"), std::string::npos) << refused.output;
}

// Bad scenario input: a message naming file, line and field; exit code 2; no process started (no run dir).
TEST(Run, BadScenarioInputIsRefusedBeforeAnythingStarts) {
  Tmp tmp;
  std::ifstream in(demo());
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string good = ss.str();
  struct Case {
    std::string what, from, to, field;
  };
  const std::vector<Case> cases = {
      {"unknown key", "dt_s: 1", "dt_s: 1\nwarp_factor: 9", "warp_factor"},
      {"wrong type", "seed: 1", "seed: lots", "seed"},
      {"out of range", "e: 0.0", "e: 1.5", "e"},
      {"negative duration", "duration_orbits: 1", "duration_s: -5", "duration_s"},
      {"bad enum", "filter: ekf", "filter: kalman9000", "filter"},
      {"bad epoch", "\"2025-01-01T00:00:00Z\"", "\"2025-13-45T99:00:00Z\"", "epoch_utc"},
      {"duplicate sc_id", "sc_id: 3", "sc_id: 2", "sc_id"},
      {"fuel above mass", "fuel_kg: 5.0", "fuel_kg: 500.0", "fuel_kg"},
      {"missing field", "  a_m: 6878137.0\n", "", "a_m"},
  };
  for (const auto& c : cases) {
    std::string text = good;
    const auto at = text.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.what;
    text.replace(at, c.from.size(), c.to);
    const auto file = tmp.dir / "bad.yaml";
    std::ofstream(file) << text;
    const auto runs = tmp.dir / ("runs-" + std::to_string(&c - cases.data()));
    const auto r = run_ffsim("run " + file.string() + " --runs-dir " + runs.string(), tmp.dir);
    EXPECT_EQ(r.exit_code, 2) << c.what << ": " << r.output;
    EXPECT_TRUE(std::regex_search(r.output, std::regex(file.filename().string() + ":[0-9]+:")))
        << c.what << ": no file:line in " << r.output;
    EXPECT_NE(r.output.find(c.field), std::string::npos) << c.what << ": field not named in " << r.output;
    EXPECT_FALSE(fs::exists(runs)) << c.what << ": something was started";
  }
  const auto r =
      run_ffsim("run " + demo() + " --set nav.filter=nope --runs-dir " + (tmp.dir / "r").string(), tmp.dir);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("nav.filter"), std::string::npos) << r.output;
}

// Keep-out monitoring (issue 6 item 1): sc 4 flies a 100 m PCO at α(0) = 90° inside the 500 m one, so it
// starts 111.8 m from the chief (ρ√1.25) and comes to 100 m a quarter orbit later (CW: |r|² = ρ²(cos² +
// 1.25 sin²) of the phase). With ground.keep_out_m = 105 the start is legal and the first decision step
// with relative estimates (k = 60; at k = 0 none is initialised) predicts the approach: event keep_out for
// the pair (1, 4), and sc 4, the one whose motion closes the gap (the chief sits at the origin), is commanded
// to safe mode once, effective at 61, and flies in safe mode from there with no burn.
TEST(Run, KeepOutApproachSafesTheClosingSpacecraft) {
  Tmp tmp;
  const auto archive = tmp.dir / "k.db";
  const auto r =
      run_ffsim("run " + demo() +
                    " --set duration_s=200 --set spacecraft[3].slot.rho_m=100"
                    " --set spacecraft[3].slot.alpha0_deg=90 --set ground.keep_out_m=105 --runs-dir " +
                    (tmp.dir / "runs").string() + " --archive " + archive.string(),
                tmp.dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  Archive a(archive.string(), {Archive::Mode::read_only});
  const auto ev = a.query("SELECT step, detail FROM event WHERE kind = 'keep_out'", 0);
  ASSERT_EQ(ev.rows.size(), 1u) << "one event while the pair stays in alert";
  EXPECT_EQ(ev.rows[0][0], "60");
  EXPECT_EQ(ev.rows[0][1].rfind("keep-out sc 1-sc 4: predicted ", 0), 0u) << ev.rows[0][1];
  EXPECT_NE(ev.rows[0][1].find("< 105.0 m"), std::string::npos) << ev.rows[0][1];
  EXPECT_NE(ev.rows[0][1].find("; sc 4 closing"), std::string::npos) << ev.rows[0][1];
  const auto cmd = a.query("SELECT sc_id, kind, effective_step, status FROM command", 0);
  ASSERT_EQ(cmd.rows.size(), 1u) << "sc 4 commanded once";
  EXPECT_EQ(cmd.rows[0], (std::vector<std::string>{"4", "1", "61", "2"}));  // CMD_MODE_SAFE, ACK_COMPLETED
  EXPECT_EQ(count(a, "SELECT COUNT(*) FROM housekeeping WHERE sc_id = 4 AND mode = 3"), 200 - 61);
  EXPECT_EQ(count(a, "SELECT COUNT(*) FROM housekeeping WHERE sc_id <> 4 AND mode = 3"), 0);
  EXPECT_EQ(count(a, "SELECT COUNT(*) FROM maneuver WHERE sc_id = 4 AND step >= 61"), 0);
}

// Lossless archive across a ground restart (issue 6 item 4, DESIGN §6): the ground SIGKILLed mid-run is
// restarted once by `ffsim run` with --resume (ground.restart: on-failure) as session 2; the spacecraft and
// the world replay on ffsim/tm/playback what they kept past its last watermark, so afterwards every table
// holds every step of every spacecraft exactly once and the file is sound. Paced at 100 × real time so the
// kill lands mid-run (2400 steps: 24 s of wall time at least).
TEST(Run, KilledGroundRestartsAndTheArchiveLosesNothing) {
  Tmp tmp;
  const auto archive = tmp.dir / "g.db";
  const auto runs = tmp.dir / "runs";
  constexpr int kSteps = 2400, kSpacecraft = 4;
  ffsim::test::BackgroundFfsim run(
      {"run", demo(), "--set", "duration_s=" + std::to_string(kSteps), "--realtime", "100", "--runs-dir",
       runs.string(), "--archive", archive.string()},
      tmp.dir / "run.txt");
  // The ground's pid from run.json, once the archive has committed a few hundred steps.
  int ground_pid = 0;
  for (int i = 0; i < 600 && ground_pid == 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    if (!fs::exists(archive)) continue;
    try {
      Archive a(archive.string(), {Archive::Mode::read_only});
      if (count(a, "SELECT COALESCE(MAX(step), 0) FROM step_status") < 600) continue;
    } catch (const std::exception&) {
      continue;  // not an archive yet
    }
    for (const auto& d : fs::directory_iterator(runs)) {
      std::ifstream in(d.path() / "run.json");
      std::stringstream ss;
      ss << in.rdbuf();
      std::smatch m;
      const std::string text = ss.str();
      if (std::regex_search(text, m, std::regex("\"ground\": (\\d+)"))) ground_pid = std::stoi(m[1]);
    }
  }
  ASSERT_GT(ground_pid, 0) << "the run never got going";
  ASSERT_EQ(::kill(ground_pid, SIGKILL), 0);
  const auto code = run.wait(std::chrono::seconds(180));
  ASSERT_TRUE(code) << "the run ended";
  std::ifstream log(tmp.dir / "run.txt");
  const std::string out{std::istreambuf_iterator<char>(log), std::istreambuf_iterator<char>()};
  EXPECT_EQ(*code, 0) << out;
  EXPECT_NE(out.find("ground restarted"), std::string::npos) << out;
  Archive a(archive.string(), {Archive::Mode::read_only});
  EXPECT_EQ(a.integrity_check(), "ok");
  EXPECT_EQ(a.run_info().at("ground_session"), "2");
  EXPECT_EQ(count(a, "SELECT COUNT(*) FROM event WHERE kind = 'ground_resumed' AND detail = 'session=2'"), 1);
  // Every step of every spacecraft, once (the UNIQUE keys make a duplicate impossible; counted anyway).
  std::int64_t lost = 0;
  for (const auto& [table, per_step] :
       std::vector<std::pair<std::string, int>>{{"housekeeping", kSpacecraft},
                                                {"nav_state", kSpacecraft},
                                                {"truth_state", kSpacecraft},
                                                {"range_measurement", kSpacecraft * (kSpacecraft - 1)},
                                                {"step_status", 1}}) {
    const auto rows = count(a, "SELECT COUNT(*) FROM " + table);
    EXPECT_EQ(rows, std::int64_t{kSteps} * per_step) << table;
    EXPECT_EQ(count(a, "SELECT COUNT(DISTINCT step) FROM " + table), kSteps) << table;
    lost += std::int64_t{kSteps} * per_step - rows;
  }
  std::printf("ground SIGKILLed and restarted: rows lost %lld\n", static_cast<long long>(lost));
  // The world went on without the ground, then took the restarted one back into the barrier.
  EXPECT_GT(count(a, "SELECT COUNT(*) FROM step_status WHERE ground_present = 0"), 0);
  EXPECT_EQ(count(a, "SELECT ground_present FROM step_status WHERE step = " + std::to_string(kSteps - 1)), 1);
}

// After a chief loss the formation keeps its shape about a virtual chief where the lost chief was (issue 6,
// Done when; DESIGN §5): the ground re-expresses every slot about the new chief (a PCO slot minus the new
// chief's is a PCO slot: 2ρ sin(Δα/2) = 866.0 m for 500 m slots 120° apart), the new chief keeps its own slot
// (it is the reference now and does not maneuver), and over the two orbits after the loss every deputy stays
// within 50 m of its slot (three orbits in all, the chief SIGKILLed at step 300).
TEST(Run, AfterAChiefLossTheFormationKeepsItsSlotsAboutTheVirtualChief) {
  Tmp tmp;
  const auto scenario = demo_with_events(tmp.dir, "  - {step: 300, kind: kill_spacecraft, sc_id: 1}\n");
  const auto archive = tmp.dir / "v.db";
  const auto r = run_ffsim("run " + scenario.string() + " --set duration_orbits=3 --runs-dir " +
                               (tmp.dir / "runs").string() + " --archive " + archive.string(),
                           tmp.dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  Archive a(archive.string(), {Archive::Mode::read_only});
  const auto asg =
      a.query("SELECT chief_id, decided_step, effective_step FROM chief_assignment WHERE epoch = 2", 1);
  ASSERT_EQ(asg.rows.size(), 1u);
  const std::string new_chief = asg.rows[0][0], decided = asg.rows[0][1], effective = asg.rows[0][2];
  EXPECT_EQ(count(a, "SELECT COUNT(*) FROM event WHERE kind = 'virtual_chief' AND step = " + decided), 1);
  const auto g = a.query(
      "SELECT sc_id, rho_m, virtual_chief, effective_step FROM guidance WHERE version = 2 ORDER BY sc_id", 0);
  ASSERT_EQ(g.rows.size(), 3u) << "every survivor gets its slot about the virtual chief";
  for (const auto& row : g.rows) {
    EXPECT_EQ(row[2], "1");
    EXPECT_EQ(row[3], effective);
    if (row[0] == new_chief) {
      EXPECT_EQ(std::stod(row[1]), 0.0) << "the new chief sits at the reference";
    } else {
      EXPECT_NEAR(std::stod(row[1]), 2 * 500.0 * std::sin(M_PI / 3), 1e-6) << "sc " << row[0];
    }
  }
  EXPECT_EQ(
      count(a, "SELECT COUNT(*) FROM maneuver WHERE sc_id = " + new_chief + " AND step >= " + effective), 0);
  const auto out = run_ffsim("analyze --json " + archive.string(), tmp.dir);
  ASSERT_EQ(out.exit_code, 0) << out.output;
  const auto start = out.output.find('[');
  ASSERT_NE(start, std::string::npos) << out.output;
  const std::string json = out.output.substr(start);
  int deputies = 0;
  for (const auto& id : {"2", "3", "4"}) {
    if (id == new_chief) continue;
    const std::regex max_err(std::string("\"sc_id\":") + id +
                             "[^}]*\"formation_error_max_after_first_orbit_m\":([-0-9.eE+]+)");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(json, m, max_err)) << json;
    EXPECT_LE(std::stod(m[1]), 50.0) << "sc " << id << " about the virtual chief";
    ++deputies;
  }
  EXPECT_EQ(deputies, 2);
}
