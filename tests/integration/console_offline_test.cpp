// `ffsim console` offline commands end to end (DESIGN §6: the console reads the archive): a short demo run
// (real processes over DDS in this test's private network namespace), then every offline command on its
// archive, found by --file, by --run (id and directory) and as the newest run: archive query (table,
// --json, --limit, writes refused), export csv (files, header, rows = steps × spacecraft), export oem
// (parsed back: header, one META per spacecraft, one data line per step), plot (PNGs), and bad input
// (exit 2, the message naming the problem).
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

// GCC 12 at -O2 warns falsely on std::string concatenation (-Wrestrict, GCC bug 105329); this file builds
// many command lines that way.
#pragma GCC diagnostic ignored "-Wrestrict"

#include "ground/console/csv.hpp"
#include "ground/console/gnuplot.hpp"
#include "ground/console/oem.hpp"

namespace fs = std::filesystem;
namespace gc = ffsim::ground::console;

namespace {
const std::string kSource = std::getenv("FFSIM_SOURCE_DIR") ? std::getenv("FFSIM_SOURCE_DIR") : ".";
const std::string kBinary = std::getenv("FFSIM_BINARY_DIR") ? std::getenv("FFSIM_BINARY_DIR") : "build";
constexpr int kSteps = 120;  // duration_s = 120 at the demo's dt_s = 1
constexpr int kSpacecraft = 4;

std::string read(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Outcome {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

// Runs ffsim with arguments (already quoted for sh); stdout and stderr captured apart.
Outcome run_ffsim(const std::string& args, const fs::path& tmp) {
  const auto out = tmp / "stdout.txt", err = tmp / "stderr.txt";
  const std::string cmd = kBinary + "/bin/ffsim " + args + " > " + out.string() + " 2> " + err.string();
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read(out), read(err)};
}

std::string quoted(const std::string& s) { return "'" + s + "'"; }

std::size_t count_lines(const std::string& text, const std::string& prefix) {
  std::size_t n = 0;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) n += line.starts_with(prefix);
  return n;
}
}  // namespace

class ConsoleOffline : public ::testing::Test {
 protected:
  // One demo run for the whole suite, left in tmp/runs/<id>/ with its archive (the default
  // runs/<id>/archive.db), so that --run and the newest-run default find it.
  static void SetUpTestSuite() {
    char name[] = "/tmp/ffsim-console-test-XXXXXX";
    tmp_ = ::mkdtemp(name);
    runs_ = tmp_ / "runs";
    const auto r =
        run_ffsim("run " + kSource + "/scenarios/demo.yaml --set duration_s=" + std::to_string(kSteps) +
                      " --runs-dir " + runs_.string(),
                  tmp_);
    run_output_ = r.out + r.err;
    if (r.exit_code != 0) return;
    for (const auto& e : fs::directory_iterator(runs_)) {
      if (!e.path().filename().string().starts_with(".") && fs::exists(e.path() / "run.json"))
        run_dir_ = e.path();
    }
    archive_ = run_dir_ / "archive.db";
  }
  static void TearDownTestSuite() { fs::remove_all(tmp_); }

  void SetUp() override {
    ASSERT_FALSE(run_dir_.empty()) << "the demo run failed:\n" << run_output_;
    ASSERT_TRUE(fs::exists(archive_)) << archive_;
    work_ = tmp_ / ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::create_directories(work_);
  }

  // Every console command reads the run's archive from runs_ unless told otherwise.
  Outcome console(const std::string& args) { return run_ffsim("console " + args, work_); }
  std::string runs() const { return " --runs-dir " + runs_.string(); }

  static fs::path tmp_, runs_, run_dir_, archive_;
  static std::string run_output_;
  fs::path work_;
};

fs::path ConsoleOffline::tmp_, ConsoleOffline::runs_, ConsoleOffline::run_dir_, ConsoleOffline::archive_;
std::string ConsoleOffline::run_output_;

// The same archive by --file, --run ID, --run DIR and as the newest run under --runs-dir.
TEST_F(ConsoleOffline, QueryFindsTheArchiveEveryWay) {
  const std::string sql = quoted("SELECT COUNT(*) AS n FROM truth_state");
  const std::string total = std::to_string(kSteps * kSpacecraft);
  for (const std::string& where :
       {" --file " + archive_.string(), " --run " + run_dir_.filename().string() + runs(),
        " --run " + run_dir_.string(), runs()}) {
    const auto r = console("archive query " + sql + " --json" + where);
    ASSERT_EQ(r.exit_code, 0) << where << "\n" << r.err;
    const auto j = nlohmann::json::parse(r.out);  // stdout is JSON only
    EXPECT_EQ(j.at("columns"), nlohmann::json::array({"n"})) << where;
    EXPECT_EQ(j.at("rows").at(0).at(0), kSteps * kSpacecraft) << where;
    EXPECT_EQ(j.at("row_count"), 1) << where;
    EXPECT_EQ(j.at("truncated"), false) << where;
  }
  // The table form: header, dashes, the value, a footer.
  const auto t = console("archive query " + sql + runs());
  ASSERT_EQ(t.exit_code, 0) << t.err;
  EXPECT_NE(t.out.find("n\n"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("---"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find(total), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("1 row"), std::string::npos) << t.out;
}

TEST_F(ConsoleOffline, QueryLimitCutsAndSaysSo) {
  const std::string sql = quoted("SELECT sc_id, step, t FROM truth_state ORDER BY sc_id, step");
  auto r = console("archive query " + sql + " --limit 5 --json" + runs());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("row_count"), 5);
  EXPECT_EQ(j.at("rows").size(), 5u);
  EXPECT_EQ(j.at("truncated"), true);
  EXPECT_EQ(j.at("rows").at(4), nlohmann::json::array({1, 4, 4.0}));   // sc 1, step 4, t = 4 s
  r = console("archive query " + sql + " --limit 0 --json" + runs());  // 0: all
  ASSERT_EQ(r.exit_code, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("row_count"), kSteps * kSpacecraft);
  EXPECT_EQ(j.at("truncated"), false);
  r = console("archive query " + sql + " --limit 3" + runs());  // table: the footer says it was cut
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("first 3 rows"), std::string::npos) << r.out;
}

// Writes are refused (exit 2, archive unchanged); bad SQL names the problem.
TEST_F(ConsoleOffline, QueryRefusesWritesAndBadSql) {
  for (const char* sql : {"DELETE FROM truth_state", "DROP TABLE truth_state", "UPDATE truth_state SET t = 0",
                          "INSERT INTO event VALUES (1,2,3,4,5)", "SELECT 1; DELETE FROM truth_state",
                          "PRAGMA user_version = 9"}) {
    const auto r = console("archive query " + quoted(sql) + " --file " + archive_.string());
    EXPECT_EQ(r.exit_code, 2) << sql << "\n" << r.out << r.err;
    EXPECT_NE(r.err.find(archive_.string()), std::string::npos) << sql << "\n" << r.err;
  }
  auto r = console("archive query " + quoted("SELECT nope FROM truth_state") + runs());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no such column: nope"), std::string::npos) << r.err;
  r = console("archive query " + quoted("SELECT * FROM no_table") + runs());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no_table"), std::string::npos) << r.err;
  r = console("archive query " + quoted("SELECT COUNT(*) FROM truth_state") + " --json" + runs());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out).at("rows").at(0).at(0), kSteps * kSpacecraft) << "archive unchanged";
}

TEST_F(ConsoleOffline, ExportCsvTruthNavAndTables) {
  const auto out = work_ / "csv";
  const auto r = console("export csv truth nav housekeeping step_status --out " + out.string() +
                         " --json --run " + run_dir_.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.at("files").size(), 4u);
  const std::pair<const char*, int> expected[] = {{"truth", kSteps * kSpacecraft},
                                                  {"nav", kSteps * kSpacecraft},
                                                  {"housekeeping", kSteps * kSpacecraft},
                                                  {"step_status", kSteps}};
  for (std::size_t i = 0; i < 4; ++i) {
    const auto& [dataset, rows] = expected[i];
    const auto& f = j.at("files").at(i);
    EXPECT_EQ(f.at("dataset"), dataset);
    EXPECT_EQ(f.at("rows"), rows) << dataset;
    const fs::path file = out / (std::string(dataset) + ".csv");
    EXPECT_EQ(f.at("path"), file.string());
    ASSERT_TRUE(fs::exists(file)) << file;
    const auto text = read(file);
    EXPECT_NE(text.find("\r\n"), std::string::npos) << "RFC 4180 CRLF records";
    const auto records = gc::parse_csv(text);
    ASSERT_EQ(records.size(), static_cast<std::size_t>(rows) + 1) << dataset << ": header + one row per step";
    const auto& header = records.front();
    EXPECT_EQ(header.at(0), std::string(dataset) == "step_status" ? "step" : "sc_id") << dataset;
    std::size_t ragged = 0, first_ragged = 0;  // records whose field count differs from the header's
    for (std::size_t k = 1; k < records.size(); ++k) {
      if (records[k].size() != header.size() && ragged++ == 0) first_ragged = k;
    }
    EXPECT_EQ(ragged, 0u) << dataset << ": first at record " << first_ragged << " ("
                          << records[first_ragged].size() << " fields, header " << header.size() << ")";
  }
  const auto truth = gc::parse_csv(read(out / "truth.csv"));
  const auto& h = truth.front();
  for (const char* col :
       {"step", "t", "epoch_utc", "pos_eci_x_m", "vel_eci_z_mps", "chief_id", "rel_pos_lvlh_y_m"})
    EXPECT_NE(std::find(h.begin(), h.end(), col), h.end()) << col;
  // Rows by sc_id then step: the first block is sc 1, steps 0…kSteps-1.
  EXPECT_EQ(truth.at(1).at(0), "1");
  EXPECT_EQ(truth.at(1).at(1), "0");
  EXPECT_EQ(truth.at(kSteps).at(1), std::to_string(kSteps - 1));
  EXPECT_EQ(truth.at(kSteps + 1).at(0), "2");
}

TEST_F(ConsoleOffline, ExportCsvSelectsSpacecraftAndDefaultsToAll) {
  auto out = work_ / "sc";
  auto r = console("export csv truth --sc 2 --sc 4 --lf --out " + out.string() + runs());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto text = read(out / "truth.csv");
  EXPECT_EQ(text.find('\r'), std::string::npos) << "--lf";
  auto records = gc::parse_csv(text);
  ASSERT_EQ(records.size(), 2u * kSteps + 1);
  EXPECT_EQ(records.at(1).at(0), "2");
  EXPECT_EQ(records.back().at(0), "4");
  r = console("export csv truth --sc 3,1 --out " + out.string() + runs());  // comma-separated
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(gc::parse_csv(read(out / "truth.csv")).size(), 2u * kSteps + 1);
  // No dataset named: every dataset and table, one file each.
  out = work_ / "all";
  r = console("export csv --out " + out.string() + " --file " + archive_.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"truth", "nav", "housekeeping", "nav_state", "truth_state", "range_measurement",
                        "step_status", "chief_assignment", "guidance", "event", "command", "run_info"})
    EXPECT_TRUE(fs::exists(out / (std::string(f) + ".csv"))) << f;
  EXPECT_EQ(gc::parse_csv(read(out / "range_measurement.csv")).size(),
            static_cast<std::size_t>(kSteps * kSpacecraft * (kSpacecraft - 1)) + 1);
  EXPECT_NE(r.out.find("files written to " + out.string()), std::string::npos) << r.out;
}

TEST_F(ConsoleOffline, ExportOemParsesBack) {
  const auto file = work_ / "demo.oem";
  auto r = console("export oem --source truth --out " + file.string() + " --run " +
                   run_dir_.filename().string() + runs());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto m = gc::parse_oem(read(file), file.string());
  EXPECT_EQ(m.version, "2.0");
  ASSERT_NE(m.find("CREATION_DATE"), nullptr);
  ASSERT_NE(m.find("ORIGINATOR"), nullptr);
  EXPECT_EQ(*m.find("ORIGINATOR"), "FFSIM");
  ASSERT_EQ(m.segments.size(), static_cast<std::size_t>(kSpacecraft)) << "one META block per spacecraft";
  const char* names[] = {"chief", "deputy-1", "deputy-2", "deputy-3"};
  for (int i = 0; i < kSpacecraft; ++i) {
    const auto& s = m.segments[static_cast<std::size_t>(i)];
    ASSERT_NE(s.find("OBJECT_NAME"), nullptr);
    EXPECT_EQ(*s.find("OBJECT_NAME"), names[i]);
    EXPECT_EQ(*s.find("OBJECT_ID"), "FFSIM-" + std::to_string(i + 1));
    EXPECT_EQ(*s.find("CENTER_NAME"), "EARTH");
    EXPECT_EQ(*s.find("REF_FRAME"), "EME2000");
    EXPECT_EQ(*s.find("TIME_SYSTEM"), "UTC");
    ASSERT_EQ(s.data.size(), static_cast<std::size_t>(kSteps)) << "one data line per step";
    EXPECT_EQ(*s.find("START_TIME"), s.data.front().epoch);
    EXPECT_EQ(*s.find("STOP_TIME"), s.data.back().epoch);
    // 1 s apart; a LEO radius in km.
    EXPECT_NEAR(*gc::oem_epoch_seconds(s.data[1].epoch) - *gc::oem_epoch_seconds(s.data[0].epoch), 1.0, 1e-6);
    const auto& x = s.data.front().state;
    EXPECT_NEAR(std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]), 6878.0, 50.0);
  }
  // Both sources (the default) with covariance: a truth and a nav segment per spacecraft whose estimate is
  // valid; the nav lines are the archive's abs_valid steps.
  r = console("export oem --covariance --json --originator TEST --out " + file.string() + runs());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  m = gc::parse_oem(read(file), file.string());
  EXPECT_EQ(*m.find("ORIGINATOR"), "TEST");
  ASSERT_EQ(m.segments.size(), j.at("segments").size());
  EXPECT_GE(m.segments.size(), static_cast<std::size_t>(kSpacecraft));
  for (std::size_t i = 0; i < m.segments.size(); ++i) {
    const auto& js = j.at("segments").at(i);
    const auto& s = m.segments[i];
    EXPECT_EQ(js.at("lines"), s.data.size());
    EXPECT_EQ(*s.find("OBJECT_ID"), "FFSIM-" + std::to_string(js.at("sc_id").get<int>()));
    if (js.at("source") == "nav") {
      EXPECT_EQ(s.covariance.size(), s.data.size()) << "a COVARIANCE per data line";
      const auto q = run_ffsim("console archive query " +
                                   quoted("SELECT COUNT(*) FROM nav_state WHERE abs_valid = 1 AND sc_id = " +
                                          std::to_string(js.at("sc_id").get<int>())) +
                                   " --json --file " + archive_.string(),
                               work_);
      ASSERT_EQ(q.exit_code, 0) << q.err;
      EXPECT_EQ(nlohmann::json::parse(q.out).at("rows").at(0).at(0), s.data.size());
    } else {
      EXPECT_EQ(s.data.size(), static_cast<std::size_t>(kSteps));
    }
  }
  // --sc selects; the text form lists the segments.
  r = console("export oem --source truth --sc 3 --out " + file.string() + runs());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  m = gc::parse_oem(read(file), file.string());
  ASSERT_EQ(m.segments.size(), 1u);
  EXPECT_EQ(*m.segments[0].find("OBJECT_NAME"), "deputy-2");
  EXPECT_NE(r.out.find("1 segment written to " + file.string()), std::string::npos) << r.out;
}

TEST_F(ConsoleOffline, PlotWritesPngs) {
  if (!gc::find_on_path("gnuplot")) GTEST_SKIP() << "gnuplot is not installed";
  const auto out = work_ / "plots";
  auto r = console("plot --out " + out.string() + " --json --width 640 --height 480" + runs());
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("files").size(), 3u) << r.out;
  for (const char* png : {"rel_traj_lvlh.png", "nav_error.png", "fuel.png"}) {
    const auto f = out / png;
    ASSERT_TRUE(fs::exists(f)) << f;
    const auto bytes = read(f);
    EXPECT_GT(bytes.size(), 1000u) << f;
    EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << f;
  }
  const auto fuel = work_ / "fuel";
  r = console("plot --kind fuel --out " + fuel.string() + " --file " + archive_.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(fuel / "fuel.png"));
  EXPECT_FALSE(fs::exists(fuel / "nav_error.png"));
  EXPECT_EQ(count_lines(r.out, fuel.string()), 1u) << r.out;
}

// Bad input: exit 2, the message naming the file or the problem; nothing written.
TEST_F(ConsoleOffline, BadInputExits2) {
  const auto empty_runs = work_ / "empty-runs";
  fs::create_directories(empty_runs / ".locks");
  // A run whose archive is gone, newer than nothing else in its runs dir.
  const auto lost_runs = work_ / "lost-runs";
  fs::create_directories(lost_runs / "lost");
  std::ofstream(lost_runs / "lost" / "run.json")
      << "{\"id\": \"lost\", \"domain\": 1, \"archive\": \"" << (work_ / "gone.db").string() << "\"}\n";
  const std::string q = "archive query " + quoted("SELECT 1");
  const auto out = work_ / "out";
  const struct {
    std::string args, message;
  } cases[] = {
      {q + " --file " + (work_ / "missing.db").string(), (work_ / "missing.db").string() + ": no such file"},
      {q + " --file " + run_dir_.string(), "is a directory"},
      {q + " --runs-dir " + empty_runs.string(), empty_runs.string() + ": no runs found"},
      {q + " --runs-dir " + (work_ / "nowhere").string(), "no runs directory"},
      {q + " --run no-such-run" + runs(), "--run no-such-run: no such run"},
      {q + " --runs-dir " + lost_runs.string(), "run lost (" + (lost_runs / "lost" / "run.json").string()},
      {q + " --file " + (work_ / "missing.db").string() + " --run x", "excludes"},
      {"export csv nosuch --out " + out.string() + runs(), "unknown table or dataset 'nosuch'"},
      {"export csv truth --sc 99 --out " + out.string() + runs(), "no spacecraft with sc_id 99"},
      {"export csv truth" + runs(), "--out is required"},
      {"export oem --source moon --out " + (work_ / "x.oem").string() + runs(), "unknown source 'moon'"},
      {"export oem --out " + (work_ / "no" / "dir" / "x.oem").string() + runs(), "cannot write"},
      {"plot --kind pie --out " + out.string() + runs(), "unknown plot 'pie'"},
      {"plot --out " + out.string() + " --sc 0" + runs(), "no spacecraft with sc_id 0"},
      {"archive", "A subcommand is required"},
      {"frobnicate", "A subcommand is required"},
  };
  for (const auto& c : cases) {
    const auto r = console(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.out << r.err;
    EXPECT_NE((r.out + r.err).find(c.message), std::string::npos) << c.args << "\n" << r.out << r.err;
  }
  EXPECT_FALSE(fs::exists(out / "nosuch.csv"));
}

TEST_F(ConsoleOffline, HelpForEveryCommand) {
  for (const char* c : {"", "archive", "archive query", "export", "export csv", "export oem", "plot"}) {
    const auto r = console(std::string(c) + " --help");
    EXPECT_EQ(r.exit_code, 0) << c;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << c << "\n" << r.out;
  }
  const auto r = console("archive query --help");
  for (const char* opt : {"--limit", "--json", "--file", "--run", "--runs-dir"})
    EXPECT_NE(r.out.find(opt), std::string::npos) << opt;
}
