// `ffsim console` live commands (issue 6 item 5) against a running system: a demo run paced at 50 × real
// time (`ffsim run --realtime 50`, world, four spacecraft and the ground, each its own participant) in this
// test's network namespace, and the console as its own participant on the run's domain, found from
// runs/*/run.json. The tests run in order on that one run; the last waits for its end and reads the archive.
#include <signal.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#pragma GCC diagnostic ignored "-Wrestrict"  // GCC bug 105329 on std::string concatenation at -O2

#include "astro/constants.hpp"
#include "ground/archive/archive.hpp"
#include "ground/policy/fuel_policy.hpp"
#include "tests/support/test_run.hpp"

namespace fs = std::filesystem;
using ffsim::ground::Archive;
using ffsim::test::run_ffsim;

namespace {
constexpr int kDurationS = 6000;  // at 50 × real time: 120 s of wall time at most, ended by the last test

class ConsoleLive : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    temp_ = new ffsim::test::TempDir("ffsim-console-live");
    runs_ = temp_->path() / "runs";
    archive_ = temp_->path() / "live.db";
    run_ =
        new ffsim::test::BackgroundFfsim({"run", ffsim::test::source_dir() + "/scenarios/demo.yaml", "--set",
                                          "duration_s=" + std::to_string(kDurationS), "--realtime", "50",
                                          "--runs-dir", runs_.string(), "--archive", archive_.string()},
                                         temp_->path() / "run.txt");
    // Up when the console sees every spacecraft's telemetry.
    for (int i = 0; i < 60; ++i) {
      if (console("status --timeout 2").exit_code == 0) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
    }
    ADD_FAILURE() << "the run never answered `console status`";
  }
  static void TearDownTestSuite() {
    delete run_;  // stops the run if a test failed before its end
    delete temp_;
  }
  static ffsim::test::Outcome console(const std::string& args) {
    return run_ffsim("console " + args + " --runs-dir " + runs_.string(), temp_->path());
  }
  static nlohmann::json json_of(const ffsim::test::Outcome& o) {
    // The last line is the JSON object (log lines go before it).
    const auto end = o.output.find_last_not_of('\n');
    const auto start = o.output.rfind('\n', end);
    return nlohmann::json::parse(o.output.substr(start == std::string::npos ? 0 : start + 1));
  }

  static inline ffsim::test::TempDir* temp_ = nullptr;
  static inline fs::path runs_, archive_;
  static inline ffsim::test::BackgroundFfsim* run_ = nullptr;
  static inline std::uint64_t safe_effective_ = 0, chief_effective_ = 0, formation_effective_ = 0;
};

TEST_F(ConsoleLive, StatusListsEverySpacecraft) {
  const auto r = console("status");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* col : {"ROLE", "MODE", "FUEL kg", "NAV σ m", "LAST STEP"})
    EXPECT_NE(r.output.find(col), std::string::npos) << col;
  const auto j = json_of(console("status --json"));
  ASSERT_EQ(j["spacecraft"].size(), 4u);
  EXPECT_GT(j["step"].get<int>(), 0);
  for (const auto& s : j["spacecraft"]) {
    const int id = s["sc_id"];
    EXPECT_EQ(s["role"], id == 1 ? "chief" : "deputy");
    EXPECT_EQ(s["mode"], "keep");
    EXPECT_EQ(s["state"], "live");
    EXPECT_NEAR(s["fuel_kg"].get<double>(), 5.0, 0.1);
    EXPECT_LT(s["nav_sigma_pos_m"].get<double>(), 5.0);
    EXPECT_GE(s["last_step"].get<int>() + 1, j["step"].get<int>()) << "sc " << id << " is current";
  }
}

TEST_F(ConsoleLive, WatchRefreshes) {
  const auto r = console("watch --count 3 --interval 0.2 --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::vector<int> steps;
  std::size_t at = 0;
  while ((at = r.output.find("{\"step\":", at)) != std::string::npos) {
    steps.push_back(std::stoi(r.output.substr(at + 8)));
    ++at;
  }
  ASSERT_EQ(steps.size(), 3u) << r.output;
  EXPECT_LT(steps.front(), steps.back()) << "the run moved on between refreshes";
}

TEST_F(ConsoleLive, BadInputExitsTwoBeforeJoining) {
  struct Case {
    const char* args;
    const char* message;
  } cases[] = {
      {"mode 3 fly", "'fly' is not safe, keep or standby"},
      {"mode x safe", "'x' is not a spacecraft id"},
      {"chief assign 0", "'0' is not a spacecraft id"},
      {"formation set", "nothing to set"},
      {"formation set --rho -5", "is not positive"},
      {"formation set --rotation maybe", "'maybe' is not on or off"},
      {"formation set --phase 3", "is not ID=DEG"},
      {"status --domain 101", "--domain"},
      {"events --file /nonexistent/a.db", "/nonexistent/a.db"},
  };
  for (const auto& c : cases) {
    const auto r = console(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_EQ(r.output.find("console: run"), std::string::npos) << c.args << ": refused before the bus";
  }
}

TEST_F(ConsoleLive, GroundRefusesWhatItCannotDo) {
  auto r = console("mode 9 safe");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("rejected: sc 9 is not in this formation"), std::string::npos) << r.output;
  r = console("chief assign 1");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("rejected"), std::string::npos) << r.output;
}

TEST_F(ConsoleLive, ModeSafeIsCommandedFromTheNextDecisionStep) {
  const auto r = console("mode 3 safe --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = json_of(r);
  EXPECT_EQ(j["status"], "ok");
  safe_effective_ = j["effective_step"];
  EXPECT_EQ(safe_effective_ % 60, 1u) << "a decision step (period 60) + 1";
  // Housekeeping shows it once the run is past the effective step.
  bool seen_past_effective = false;
  for (int i = 0; i < 100 && !seen_past_effective; ++i) {
    const auto s = json_of(console("status --json"));
    if (s["step"].get<std::uint64_t>() > safe_effective_ + 5) {
      seen_past_effective = true;
      for (const auto& sc : s["spacecraft"])
        EXPECT_EQ(sc["mode"], sc["sc_id"] == 3 ? "safe" : "keep") << "sc " << sc["sc_id"];
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }
  ASSERT_TRUE(seen_past_effective) << "the run never got 5 steps past the safe command's effective step "
                                   << safe_effective_ << " within 10 s";
  // A spacecraft in safe mode is no chief candidate.
  const auto c = console("chief assign 3");
  EXPECT_EQ(c.exit_code, 1) << c.output;
  EXPECT_NE(c.output.find("safe"), std::string::npos) << c.output;
}

TEST_F(ConsoleLive, ChiefAssignAndFormationSet) {
  auto r = console("chief assign 2 --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  chief_effective_ = json_of(r)["effective_step"];
  r = console("formation set --rotation off --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  formation_effective_ = json_of(r)["effective_step"];
  EXPECT_GE(formation_effective_, chief_effective_);
}

TEST_F(ConsoleLive, EventsListTheRequests) {
  const auto r = console("events --kind operator_command --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = json_of(r);
  ASSERT_GE(j["rows"].size(), 1u) << r.output;  // committed every 60 steps: at least the first ones
  EXPECT_NE(r.output.find("mode 9 safe"), std::string::npos) << r.output;
}

// The run ends; its archive holds what the console asked for, and a finished run refuses live commands.
TEST_F(ConsoleLive, TheArchiveRecordsTheRequestsAndTheirEffects) {
  ASSERT_GT(safe_effective_, 0u);
  ASSERT_GT(chief_effective_, 0u);
  ::kill(run_->pid(), SIGINT);  // Ctrl-C: everything stops cleanly, the archive stays consistent
  ASSERT_TRUE(run_->wait(std::chrono::seconds(60))) << "the run ended";
  Archive a(archive_.string(), {Archive::Mode::read_only});
  EXPECT_EQ(a.integrity_check(), "ok");
  const auto count = [&](const std::string& sql) { return std::stoll(a.query(sql).rows.at(0).at(0)); };
  const std::string e = std::to_string(safe_effective_);
  // The command: issued at the decision step, accepted and completed by sc 3 at the effective step.
  EXPECT_EQ(count("SELECT COUNT(*) FROM command WHERE sc_id = 3 AND kind = 1 AND effective_step = " + e +
                  " AND issued_step = " + std::to_string(safe_effective_ - 1) +
                  " AND status = 2 AND status_step = " + e),
            1);
  EXPECT_EQ(count("SELECT MIN(step) FROM housekeeping WHERE sc_id = 3 AND mode = 3"),
            static_cast<std::int64_t>(safe_effective_));
  EXPECT_EQ(count("SELECT COUNT(*) FROM maneuver WHERE sc_id = 3 AND step >= " + e), 0);
  // The chief: epoch 2, the operator's, in force from its effective step.
  const auto asg =
      a.query("SELECT chief_id, reason, effective_step FROM chief_assignment WHERE epoch = 2", 0);
  ASSERT_EQ(asg.rows.size(), 1u);
  EXPECT_EQ(asg.rows[0],
            (std::vector<std::string>{"2", "operator request", std::to_string(chief_effective_)}));
  EXPECT_EQ(count("SELECT MIN(step) FROM housekeeping WHERE sc_id = 2 AND role = 1"),
            static_cast<std::int64_t>(chief_effective_));
  // The rotation: the demo rotates from step 0 (ground.fuel_balancing auto: a PCO rotates), so every slotted
  // spacecraft's guidance version 1 carries the book's α̇ (10.52); `--rotation off` made version 2 stop it,
  // with the phase continuous at the effective step.
  const auto rates = ffsim::ground::formation_phase_rates({6878137.0, 0.0, 97.4 * std::numbers::pi / 180.0},
                                                          ffsim::astro::kEgm96);
  ASSERT_TRUE(rates);
  const auto g = a.query(
      "SELECT n.sc_id, n.alpha_dot_radps, n.alpha0_rad, o.alpha0_rad, n.effective_step, n.ref_t, "
      "o.alpha_dot_radps "
      "FROM guidance n JOIN guidance o ON o.sc_id = n.sc_id AND o.version = 1 "
      "WHERE n.version = 2 ORDER BY n.sc_id",
      0);
  ASSERT_EQ(g.rows.size(), 3u) << "sc 2, 3, 4 (sc 1 sits at the reference)";
  for (const auto& row : g.rows) {
    EXPECT_EQ(std::stod(row[1]), 0.0) << "sc " << row[0];
    EXPECT_DOUBLE_EQ(std::stod(row[6]), rates->alpha_dot_radps) << "sc " << row[0];
    const double t_e = std::stod(row[4]) * 1.0 - std::stod(row[5]);  // dt = 1 s
    EXPECT_NEAR(std::stod(row[2]) + std::stod(row[1]) * t_e, std::stod(row[3]) + std::stod(row[6]) * t_e,
                1e-9)
        << "sc " << row[0];
  }
  // A new slot: a deputy that was keeping its slot reconfigures from the effective step (sc 4); one in safe
  // mode stays there (sc 3); the chief keeps no slot (sc 2).
  const std::string f = std::to_string(formation_effective_);
  EXPECT_EQ(count("SELECT mode FROM housekeeping WHERE sc_id = 4 AND step = " + f), 2);
  EXPECT_EQ(count("SELECT mode FROM housekeeping WHERE sc_id = 4 AND step = " + f + " - 1"), 1);
  EXPECT_EQ(count("SELECT mode FROM housekeeping WHERE sc_id = 3 AND step = " + f), 3);
  EXPECT_EQ(count("SELECT mode FROM housekeeping WHERE sc_id = 2 AND step = " + f), 1);
  EXPECT_GE(count("SELECT COUNT(*) FROM event WHERE kind = 'operator_command'"), 6);
  // A finished run: live commands say so (exit 2); events still read its archive.
  const auto s = console("status");
  EXPECT_EQ(s.exit_code, 2) << s.output;
  EXPECT_NE(s.output.find("has finished"), std::string::npos) << s.output;
  EXPECT_EQ(console("events").exit_code, 0);
}

TEST_F(ConsoleLive, HelpForEveryLiveCommand) {
  for (const char* c : {"status", "watch", "chief assign", "mode", "formation set", "events"}) {
    const auto r = console(std::string(c) + " --help");
    EXPECT_EQ(r.exit_code, 0) << c;
    EXPECT_NE(r.output.find("Usage"), std::string::npos) << c;
  }
}
}  // namespace
