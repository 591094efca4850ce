// Tests of app/run_discovery.hpp: how the console finds a run of `ffsim run` (the newest
// under runs/, or one named by id or directory) and what it reads from its run.json (domain, archive,
// pids, exit codes); bad input is an InputError naming the directory or file (STYLE §6, §8: exit 2).
#include "app/run_discovery.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "base/error.hpp"

namespace ffsim::cli {
namespace {
namespace fs = std::filesystem;

struct TmpDir {
  fs::path dir;
  TmpDir() {
    char name[] = "/tmp/ffsim-run-discovery-XXXXXX";
    dir = ::mkdtemp(name);
  }
  ~TmpDir() { fs::remove_all(dir); }
};

// A run.json as `ffsim run` writes it at start (exit codes added at the end when `finished`).
std::string run_json(const std::string& id, int domain, const std::string& archive, bool finished) {
  std::string j = "{\n  \"id\": \"" + id + "\",\n  \"scenario\": \"/s/demo.yaml\",\n  \"overrides\": [],\n" +
                  "  \"domain\": " + std::to_string(domain) + ",\n  \"archive\": \"" + archive + "\",\n" +
                  "  \"pids\": {\"ground\": 101, \"sc-1\": 102, \"world\": 103},\n  \"launcher_pid\": 100";
  if (finished) j += ",\n  \"exit_codes\": {\"ground\": 0, \"sc-1\": 3, \"world\": 0},\n  \"wall_s\": 1.5";
  return j + "\n}\n";
}

fs::path make_run(const fs::path& runs, const std::string& id, int domain, const std::string& archive,
                  bool finished = true) {
  const auto dir = runs / id;
  fs::create_directories(dir);
  std::ofstream(dir / "run.json") << run_json(id, domain, archive, finished);
  return dir;
}

void set_mtime(const fs::path& file, int seconds_ago) {
  fs::last_write_time(file, fs::file_time_type::clock::now() - std::chrono::seconds(seconds_ago));
}

template <class F>
std::string input_error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}
}  // namespace

TEST(RunDiscovery, RunInfoReadsEveryField) {
  TmpDir t;
  const auto dir = make_run(t.dir, "20260101T000000Z-1", 7, "/abs/archive.db");
  for (const auto& path : {dir, dir / "run.json"}) {  // the directory or its run.json
    const auto r = run_info(path);
    EXPECT_EQ(r.id, "20260101T000000Z-1");
    EXPECT_EQ(r.dir, dir);
    EXPECT_EQ(r.run_json, dir / "run.json");
    EXPECT_EQ(r.domain, 7u);
    EXPECT_EQ(r.archive, "/abs/archive.db");
    EXPECT_EQ(r.scenario, "/s/demo.yaml");
    EXPECT_EQ(r.pids.size(), 3u);
    EXPECT_EQ(r.pids.at("sc-1"), 102);
    ASSERT_TRUE(r.launcher_pid.has_value());
    EXPECT_EQ(*r.launcher_pid, 100);
    EXPECT_TRUE(r.finished);
    EXPECT_EQ(r.exit_codes.at("sc-1"), 3);
  }
}

TEST(RunDiscovery, RunningRunHasNoExitCodes) {
  TmpDir t;
  const auto r = run_info(make_run(t.dir, "a", 3, "/x.db", /*finished=*/false));
  EXPECT_FALSE(r.finished);
  EXPECT_TRUE(r.exit_codes.empty());
  EXPECT_EQ(r.pids.at("world"), 103);
}

TEST(RunDiscovery, RelativeArchiveIsTakenFromTheRunDirectory) {
  TmpDir t;
  const auto dir = make_run(t.dir, "a", 1, "archive.db");
  EXPECT_EQ(run_info(dir).archive, (dir / "archive.db").string());
}

TEST(RunDiscovery, NewestIsTheLastWrittenRunJson) {
  TmpDir t;
  const auto a = make_run(t.dir, "20260101T000003Z-9", 1, "/a.db");  // the greatest id, written earliest
  const auto b = make_run(t.dir, "20260101T000001Z-9", 2, "/b.db");
  const auto c = make_run(t.dir, "20260101T000002Z-9", 3, "/c.db");
  set_mtime(a / "run.json", 300);
  set_mtime(b / "run.json", 10);  // rewritten at its end: the newest
  set_mtime(c / "run.json", 100);
  fs::create_directories(t.dir / ".locks");              // hidden: skipped
  fs::create_directories(t.dir / "20260101T000009Z-9");  // no run.json (refused before start): skipped
  std::ofstream(t.dir / "stray.txt") << "not a run\n";   // a file: skipped
  const auto r = newest_run(t.dir);
  EXPECT_EQ(r.id, "20260101T000001Z-9");
  EXPECT_EQ(r.domain, 2u);
  EXPECT_EQ(r.archive, "/b.db");
}

TEST(RunDiscovery, NewestTieGoesToTheGreaterId) {
  TmpDir t;
  const auto a = make_run(t.dir, "20260101T000001Z-1", 1, "/a.db");
  const auto b = make_run(t.dir, "20260101T000002Z-1", 2, "/b.db");
  const auto when = fs::file_time_type::clock::now() - std::chrono::seconds(5);
  fs::last_write_time(a / "run.json", when);
  fs::last_write_time(b / "run.json", when);
  EXPECT_EQ(newest_run(t.dir).id, "20260101T000002Z-1");
}

TEST(RunDiscovery, FindRunByIdOrDirectory) {
  TmpDir t;
  const auto dir = make_run(t.dir, "20260101T000001Z-1", 4, "/a.db");
  make_run(t.dir, "20260101T000002Z-1", 5, "/b.db");
  EXPECT_EQ(find_run(t.dir, "20260101T000001Z-1").domain, 4u);
  EXPECT_EQ(find_run("/nonexistent-runs-dir", dir.string()).domain, 4u);
  EXPECT_EQ(find_run("/nonexistent-runs-dir", (dir / "run.json").string()).domain, 4u);
}

TEST(RunDiscovery, BadInputNamesTheDirectoryOrFile) {
  TmpDir t;
  // No runs directory, an empty one, one holding only refused runs.
  EXPECT_NE(input_error_of([&] {
              newest_run(t.dir / "missing");
            }).find((t.dir / "missing").string() + ": no runs directory"),
            std::string::npos);
  EXPECT_NE(input_error_of([&] { newest_run(t.dir); }).find("no runs found"), std::string::npos);
  fs::create_directories(t.dir / "refused");
  EXPECT_NE(input_error_of([&] { newest_run(t.dir); }).find(t.dir.string() + ": no runs found"),
            std::string::npos);
  // An unknown id; a directory that is not a run.
  EXPECT_NE(input_error_of([&] { find_run(t.dir, "nope"); }).find("--run nope: no such run"),
            std::string::npos);
  EXPECT_NE(input_error_of([&] { run_info(t.dir / "refused"); }).find("refused: no run.json"),
            std::string::npos);
  // A run.json that is not JSON, or lacks the domain or the archive.
  const auto bad = t.dir / "bad";
  fs::create_directories(bad);
  std::ofstream(bad / "run.json") << "{\"id\": \"bad\", \"domain\": ";
  EXPECT_NE(input_error_of([&] { run_info(bad); }).find((bad / "run.json").string() + ": not a run.json"),
            std::string::npos);
  std::ofstream(bad / "run.json") << "{\"id\": \"bad\", \"archive\": \"/a.db\"}";
  EXPECT_NE(input_error_of([&] { run_info(bad); }).find("no \"domain\""), std::string::npos);
  std::ofstream(bad / "run.json") << "{\"id\": \"bad\", \"domain\": 2}";
  EXPECT_NE(input_error_of([&] { run_info(bad); }).find("no \"archive\""), std::string::npos);
  std::ofstream(bad / "run.json") << "{\"domain\": 2, \"archive\": \"/a.db\", \"pids\": {\"world\": \"x\"}}";
  EXPECT_NE(input_error_of([&] { run_info(bad); }).find("\"pids\".\"world\" is not an integer"),
            std::string::npos);
  // The newest run's run.json being bad is reported, not skipped for an older run.
  make_run(t.dir, "old", 1, "/old.db");
  set_mtime(t.dir / "old" / "run.json", 100);
  EXPECT_NE(input_error_of([&] { newest_run(t.dir); }).find("bad/run.json"), std::string::npos);
}

TEST(RunDiscovery, IdDefaultsToTheDirectoryName) {
  TmpDir t;
  const auto dir = t.dir / "20260101T000001Z-7";
  fs::create_directories(dir);
  std::ofstream(dir / "run.json") << "{\"domain\": 9, \"archive\": \"/a.db\"}";
  const auto r = run_info(dir);
  EXPECT_EQ(r.id, "20260101T000001Z-7");
  EXPECT_FALSE(r.finished);
  EXPECT_FALSE(r.launcher_pid.has_value());
}

}  // namespace ffsim::cli
