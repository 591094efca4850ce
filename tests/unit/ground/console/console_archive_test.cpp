// ground/console/console_archive: the console's offline commands on a finished archive (DESIGN §6: query,
// CSV and CCSDS OEM export, PNG plots), on an archive written by the ground's own Archive writer.
#include "ground/console/console_archive.hpp"

#include <fmt/core.h>
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "base/error.hpp"
#include "ground/console/csv.hpp"
#include "ground/console/gnuplot.hpp"
#include "ground/console/oem.hpp"
#include "ground/console/query_format.hpp"
#include "tests/unit/ground/console/test_archive.hpp"

namespace ffsim::ground::console {
namespace {

namespace fs = std::filesystem;

class ConsoleArchiveTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("ffsim_console_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    archive_path_ = file("run.sqlite");
    run_ = test::write_test_archive(archive_path_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string file(const std::string& name) const { return (dir_ / name).string(); }

  static std::string read(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }

  // The message of the InputError f throws (a failure when it throws nothing or something else).
  template <class F>
  static std::string input_error(F&& f) {
    try {
      f();
    } catch (const InputError& e) {
      return e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not an InputError: " << e.what();
      return {};
    }
    ADD_FAILURE() << "no exception";
    return {};
  }

  fs::path dir_;
  std::string archive_path_;
  test::TestRun run_;
};

double num(const std::string& s) { return std::strtod(s.c_str(), nullptr); }

std::size_t column(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return i;
  }
  ADD_FAILURE() << "no column " << name;
  return 0;
}

// ---- opening ---------------------------------------------------------------------------------------------

TEST_F(ConsoleArchiveTest, OpensAFinishedArchiveWithItsRunContext) {
  ConsoleArchive a(archive_path_);
  EXPECT_TRUE(a.archive().read_only());
  ASSERT_TRUE(a.context().epoch) << a.context().epoch_problem;
  EXPECT_EQ(format_utc_us(*a.context().epoch), "2025-01-01T00:00:00.000000");
  EXPECT_EQ(a.context().scenario_name, "console-test");
  EXPECT_EQ(a.context().name_of(2), "deputy-1");
  EXPECT_EQ(a.context().name_of(9), "sc9");
}

TEST_F(ConsoleArchiveTest, BadFilesAreInputErrorsNamingTheFile) {
  const std::string missing = file("nope.sqlite");
  auto msg = input_error([&] { ConsoleArchive a(missing); });
  EXPECT_NE(msg.find(missing), std::string::npos) << msg;
  EXPECT_NE(msg.find("no such file"), std::string::npos) << msg;

  msg = input_error([&] { ConsoleArchive a(dir_.string()); });
  EXPECT_NE(msg.find("is a directory"), std::string::npos) << msg;

  const std::string text = file("notes.txt");
  std::ofstream(text) << "this is not a database, just some text that is long enough to have a header\n";
  msg = input_error([&] { ConsoleArchive a(text); });
  EXPECT_NE(msg.find(text), std::string::npos) << msg;
  EXPECT_NE(msg.find("not an ffsim archive"), std::string::npos) << msg;

  const std::string other = file("other.sqlite");  // a SQLite file, but not ours
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(other.c_str(), &db), SQLITE_OK);
  sqlite3_exec(db, "CREATE TABLE t (x INTEGER)", nullptr, nullptr, nullptr);
  sqlite3_close(db);
  msg = input_error([&] { ConsoleArchive a(other); });
  EXPECT_NE(msg.find(other), std::string::npos) << msg;
  EXPECT_NE(msg.find("not an ffsim archive"), std::string::npos) << msg;

  const std::string versioned = file("versioned.sqlite");  // right user_version, tables missing
  ASSERT_EQ(sqlite3_open(versioned.c_str(), &db), SQLITE_OK);
  sqlite3_exec(db,
               "PRAGMA user_version = 1; CREATE TABLE run_info (key TEXT, value TEXT); "
               "CREATE TABLE archive_watermark (source INTEGER PRIMARY KEY, committed_step INTEGER)",
               nullptr, nullptr, nullptr);
  sqlite3_close(db);
  msg = input_error([&] { ConsoleArchive a(versioned); });
  EXPECT_NE(msg.find("not an ffsim archive: no table"), std::string::npos) << msg;
}

// ---- query -----------------------------------------------------------------------------------------------

TEST_F(ConsoleArchiveTest, QueryReturnsRowsUpToTheLimit) {
  ConsoleArchive a(archive_path_);
  const auto r =
      a.query("SELECT sc_id, step, pos_eci_x_m FROM truth_state WHERE step < 2 ORDER BY sc_id, step");
  ASSERT_EQ(r.columns, (std::vector<std::string>{"sc_id", "step", "pos_eci_x_m"}));
  ASSERT_EQ(r.rows.size(), 6u);
  EXPECT_FALSE(r.truncated);
  EXPECT_EQ(num(r.rows[1][2]), run_.at(1, 1).pos_eci_m.x());  // 17 significant digits: exact

  const auto limited = a.query("SELECT * FROM truth_state", {5});
  EXPECT_EQ(limited.rows.size(), 5u);
  EXPECT_TRUE(limited.truncated);
  EXPECT_EQ(a.query("SELECT * FROM truth_state", {0}).rows.size(), 60u);  // 0: all

  const auto table = format_table(a.query("SELECT COUNT(*) AS n FROM housekeeping"));
  EXPECT_EQ(table, "n\n--\n60\n(1 row)\n");
}

TEST_F(ConsoleArchiveTest, QueryRefusesWritesAndReportsBadSql) {
  ConsoleArchive a(archive_path_);
  auto msg = input_error([&] { a.query("DELETE FROM truth_state"); });
  EXPECT_NE(msg.find(archive_path_), std::string::npos) << msg;
  EXPECT_NE(msg.find("only SELECT"), std::string::npos) << msg;
  msg = input_error([&] { a.query("WITH x AS (SELECT 1) DELETE FROM truth_state"); });
  EXPECT_NE(msg.find("would write"), std::string::npos) << msg;
  msg = input_error([&] { a.query("SELECT 1; DROP TABLE truth_state"); });
  EXPECT_NE(msg.find("one statement"), std::string::npos) << msg;
  msg = input_error([&] { a.query("PRAGMA user_version = 5"); });
  EXPECT_NE(msg.find("only SELECT"), std::string::npos) << msg;
  msg = input_error([&] { a.query("SELECT no_col FROM truth_state"); });
  EXPECT_NE(msg.find("no such column: no_col"), std::string::npos) << msg;
  msg = input_error([&] { a.query("SELECT * FROM no_table"); });
  EXPECT_NE(msg.find("no such table: no_table"), std::string::npos) << msg;
  msg = input_error([&] { a.query("SELEC 1"); });
  EXPECT_NE(msg.find("only SELECT"), std::string::npos) << msg;
  EXPECT_EQ(a.query("SELECT COUNT(*) FROM truth_state").rows[0][0], "60");  // nothing was written
}

// ---- CSV -------------------------------------------------------------------------------------------------

TEST_F(ConsoleArchiveTest, CsvTruthHoldsTheArchivedTruthExactlyAndTheChiefRelativeState) {
  ConsoleArchive a(archive_path_);
  const auto out = a.export_csv({{"truth"}, file("csv"), {}, {}, true});
  ASSERT_EQ(out.files.size(), 1u);
  EXPECT_EQ(out.files[0].rows, 60u);
  const std::string text = read(out.files[0].path);
  EXPECT_NE(text.find("\r\n"), std::string::npos);  // RFC 4180 records end in CRLF
  const auto rec = parse_csv(text);
  ASSERT_EQ(rec.size(), 61u);  // header + 3 × 20
  const auto& h = rec[0];
  EXPECT_EQ(h[0], "sc_id");
  for (std::size_t i = 1; i < rec.size(); ++i) {
    const auto& r = rec[i];
    ASSERT_EQ(r.size(), h.size());
    const auto sc = static_cast<std::uint32_t>(std::stoul(r[column(h, "sc_id")]));
    const auto k = static_cast<std::uint64_t>(std::stoull(r[column(h, "step")]));
    const auto& s = run_.at(sc, k);
    EXPECT_EQ(num(r[column(h, "pos_eci_x_m")]), s.pos_eci_m.x());  // shortest round-trip text: exact
    EXPECT_EQ(num(r[column(h, "vel_eci_z_mps")]), s.vel_eci_mps.z());
    EXPECT_EQ(r[column(h, "epoch_utc")],
              fmt::format("2025-01-01T00:{:02}:{:02}.000000Z", (10 * k) / 60, (10 * k) % 60));
    const std::uint32_t chief = k < test::kChiefChangeStep ? 1 : 2;  // chief_assignment epoch 2 at step 15
    EXPECT_EQ(r[column(h, "chief_id")], std::to_string(chief));
    // The truth at t_k (no burn) in the chief's LVLH with its J2 ω_x (truth_relative.hpp), exactly.
    const astro::Vec6 rel = truth_relative_lvlh(run_.at(chief, k), s, astro::kEgm96);
    EXPECT_EQ(num(r[column(h, "rel_pos_lvlh_y_m")]), rel[1]);
    EXPECT_EQ(num(r[column(h, "rel_vel_lvlh_x_mps")]), rel[3]);
    EXPECT_EQ(num(r[column(h, "rel_vel_lvlh_y_mps")]), rel[4]);
    if (sc == 2 && k == 5) {
      EXPECT_GT(rel.head<3>().norm(), 100.0);  // a few hundred metres apart: a physically sensible formation
      EXPECT_LT(rel.head<3>().norm(), 2000.0);
    }
  }
}

TEST_F(ConsoleArchiveTest, CsvNavGivesTheEstimateErrors) {
  ConsoleArchive a(archive_path_);
  const auto out = a.export_csv({{"nav"}, file("csv"), {2, 3}, {}, true});
  const auto rec = parse_csv(read(out.files[0].path));
  ASSERT_EQ(rec.size(), 41u);  // sc 2 and 3 only
  const auto& h = rec[0];
  for (std::size_t i = 1; i < rec.size(); ++i) {
    const auto& r = rec[i];
    const auto sc = static_cast<std::uint32_t>(std::stoul(r[column(h, "sc_id")]));
    ASSERT_NE(sc, 1u);
    const astro::Vec6 e = test::rel_offset(sc);
    // est = truth + offset was computed in the writer's LVLH; the export recomputes the same truth: ~1e-9 m
    EXPECT_NEAR(num(r[column(h, "err_rel_pos_lvlh_x_m")]), e[0], 1e-9);
    EXPECT_NEAR(num(r[column(h, "err_rel_pos_lvlh_y_m")]), e[1], 1e-9);
    // At the burn step too: the truth the estimate (t_k⁺) is compared with has the burn's Δv.
    EXPECT_NEAR(num(r[column(h, "err_rel_vel_lvlh_x_mps")]), e[3], 1e-12);
    EXPECT_NEAR(num(r[column(h, "err_rel_vel_lvlh_y_mps")]), e[4], 1e-12);
    EXPECT_NEAR(num(r[column(h, "err_rel_vel_mps")]), e.tail<3>().norm(), 1e-12);
    EXPECT_NEAR(num(r[column(h, "err_rel_pos_m")]), e.head<3>().norm(), 1e-9);
    EXPECT_EQ(num(r[column(h, "sigma_rel_pos_lvlh_z_m")]), 0.5);
    if (sc == 2) {
      EXPECT_EQ(r[column(h, "abs_valid")], "1");
      EXPECT_NEAR(num(r[column(h, "err_abs_pos_eci_x_m")]), test::abs_pos_offset(sc).x(), 1e-8);  // 7e6 m ulp
      EXPECT_EQ(num(r[column(h, "sigma_abs_pos_eci_y_m")]), 2.0);
    } else {
      EXPECT_EQ(r[column(h, "abs_valid")], "0");
      EXPECT_EQ(r[column(h, "est_abs_pos_eci_x_m")], "");  // no estimate: empty fields
    }
  }
}

TEST_F(ConsoleArchiveTest, CsvTablesAreDumpedAsStoredWithRfc4180Quoting) {
  ConsoleArchive a(archive_path_);
  const auto out = a.export_csv({{"truth_state", "run_info", "chief_assignment"}, file("csv"), {}, {}, true});
  ASSERT_EQ(out.files.size(), 3u);
  EXPECT_EQ(fs::path(out.files[1].path).filename(), "run_info.csv");

  const auto truth = parse_csv(read(out.files[0].path));
  ASSERT_EQ(truth.size(), 61u);
  EXPECT_EQ(truth[0], a.query("SELECT * FROM truth_state LIMIT 0").columns);
  EXPECT_EQ(truth[1][0], "1");  // by the UNIQUE key (sc_id, step)
  EXPECT_EQ(truth[2][1], "1");
  EXPECT_EQ(num(truth[2][3]), run_.at(1, 1).pos_eci_m.x());

  const auto info = parse_csv(read(out.files[1].path));
  bool found = false;
  for (const auto& r : info) {
    if (r[0] == "scenario") {
      EXPECT_EQ(r[1], test::kScenarioYaml);  // newlines, commas, quotes survive the quoting
      found = true;
    }
  }
  EXPECT_TRUE(found);
  const std::string raw = read(out.files[1].path);
  EXPECT_NE(raw.find("scenario,\"name: console-test\n"), std::string::npos);

  const auto chief = parse_csv(read(out.files[2].path));
  ASSERT_EQ(chief.size(), 3u);
  EXPECT_EQ(chief[2][column(chief[0], "reason")], "operator");
}

TEST_F(ConsoleArchiveTest, CsvRejectsUnknownNamesAndIds) {
  ConsoleArchive a(archive_path_);
  auto msg = input_error([&] { a.export_csv({{"truth_stat"}, file("csv"), {}, {}, true}); });
  EXPECT_NE(msg.find("unknown table or dataset 'truth_stat'"), std::string::npos) << msg;
  EXPECT_NE(msg.find(archive_path_), std::string::npos) << msg;
  msg = input_error([&] { a.export_csv({{}, file("csv"), {}, {}, true}); });
  EXPECT_NE(msg.find("name a table"), std::string::npos) << msg;
  msg = input_error([&] { a.export_csv({{"truth"}, file("csv"), {7}, {}, true}); });
  EXPECT_NE(msg.find("no spacecraft with sc_id 7"), std::string::npos) << msg;
  const auto all = a.export_csv({{"all"}, file("all"), {}, {}, false});
  EXPECT_EQ(all.files.size(), ConsoleArchive::csv_datasets().size());
  for (const auto& f : all.files) EXPECT_TRUE(fs::exists(f.path)) << f.path;
}

// ---- OEM -------------------------------------------------------------------------------------------------

TEST_F(ConsoleArchiveTest, OemHasHeaderMetaAndOneLinePerStepInKm) {
  ConsoleArchive a(archive_path_);
  OemOptions o;
  o.path = file("run.oem");
  o.creation_date = "2025-02-03T04:05:06.000000";
  const auto out = a.export_oem(o);
  ASSERT_EQ(out.segments.size(), 5u);  // sc 1, 2: truth + estimate; sc 3: truth only
  ASSERT_EQ(out.notes.size(), 1u);
  EXPECT_NE(out.notes[0].find("sc 3: nav_state holds no valid absolute estimate"), std::string::npos);

  const auto m = parse_oem(read(o.path), o.path);
  EXPECT_EQ(m.version, "2.0");
  EXPECT_EQ(*m.find("CREATION_DATE"), "2025-02-03T04:05:06.000000");
  EXPECT_EQ(*m.find("ORIGINATOR"), "FFSIM");
  ASSERT_EQ(m.segments.size(), 5u);
  const std::vector<std::pair<std::uint32_t, bool>> expected = {
      {1, false}, {1, true}, {2, false}, {2, true}, {3, false}};  // (sc, estimate)
  const char* names[] = {"", "chief", "deputy-1", "deputy-2"};
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const auto& seg = m.segments[i];
    const auto [sc, estimate] = expected[i];
    EXPECT_EQ(*seg.find("OBJECT_NAME"), names[sc]);
    EXPECT_EQ(*seg.find("OBJECT_ID"), "FFSIM-" + std::to_string(sc));
    EXPECT_EQ(*seg.find("CENTER_NAME"), "EARTH");
    EXPECT_EQ(*seg.find("REF_FRAME"), "EME2000");
    EXPECT_EQ(*seg.find("TIME_SYSTEM"), "UTC");
    EXPECT_EQ(*seg.find("START_TIME"), "2025-01-01T00:00:00.000000");
    EXPECT_EQ(*seg.find("STOP_TIME"), "2025-01-01T00:03:10.000000");  // step 19 at t = 190 s
    ASSERT_EQ(seg.comments.size(), 1u);
    EXPECT_NE(seg.comments[0].find(estimate ? "onboard absolute navigation estimate" : "truth"),
              std::string::npos);
    ASSERT_EQ(seg.data.size(), test::kSteps);  // one data line per step
    for (std::uint64_t k = 0; k < test::kSteps; ++k) {
      const auto& d = seg.data[k];
      EXPECT_EQ(d.epoch, fmt::format("2025-01-01T00:{:02}:{:02}.000000", (10 * k) / 60, (10 * k) % 60));
      const auto& s = run_.at(sc, k);
      const astro::Vec3 p = estimate ? astro::Vec3(s.pos_eci_m + test::abs_pos_offset(sc)) : s.pos_eci_m;
      const astro::Vec3 v = estimate ? astro::Vec3(s.vel_eci_mps + test::abs_vel_offset(sc)) : s.vel_eci_mps;
      for (int j = 0; j < 3; ++j) {  // m → km, printed as the shortest exact decimal: equal bit for bit
        EXPECT_EQ(d.state[static_cast<std::size_t>(j)], p[j] * 1e-3) << "sc " << sc << " k " << k;
        EXPECT_EQ(d.state[static_cast<std::size_t>(j) + 3], v[j] * 1e-3) << "sc " << sc << " k " << k;
      }
    }
    EXPECT_TRUE(seg.covariance.empty());
  }
  EXPECT_NEAR(m.segments[0].data[0].state[0] * m.segments[0].data[0].state[0] +
                  m.segments[0].data[0].state[1] * m.segments[0].data[0].state[1] +
                  m.segments[0].data[0].state[2] * m.segments[0].data[0].state[2],
              std::pow(6878.137 * (1 - 0.001), 2), 1.0);  // at perigee, r = a(1 − e) [km]
}

TEST_F(ConsoleArchiveTest, OemEstimateCovarianceInKm) {
  ConsoleArchive a(archive_path_);
  OemOptions o;
  o.path = file("nav.oem");
  o.sources = {OemSource::nav_estimate};
  o.sc_ids = {2};
  o.covariance = true;
  const auto out = a.export_oem(o);
  ASSERT_EQ(out.segments.size(), 1u);
  const auto m = parse_oem(read(o.path), o.path);
  ASSERT_EQ(m.segments.size(), 1u);
  const auto& cov = m.segments[0].covariance;
  ASSERT_EQ(cov.size(), test::kSteps);
  EXPECT_EQ(cov[3].epoch, m.segments[0].data[3].epoch);
  EXPECT_EQ(cov[3].ref_frame, "EME2000");
  EXPECT_EQ(cov[3].lower[0], 4.0 * 1e-6);          // C11 = σx² [km²]
  EXPECT_EQ(cov[3].lower[1], 0.01 * 2.0 * 1e-6);   // C21 = upper (0,1), the archive's index 1
  EXPECT_EQ(cov[3].lower[20], 1e-4 * 1e-6);        // C66 [km²/s²]
  EXPECT_EQ(cov[3].lower[15], 0.01 * 6.0 * 1e-6);  // C61 = upper (0,5), index 5
}

TEST_F(ConsoleArchiveTest, OemBadOutputAndIds) {
  ConsoleArchive a(archive_path_);
  OemOptions o;
  o.path = file("no/such/dir/run.oem");
  auto msg = input_error([&] { a.export_oem(o); });
  EXPECT_NE(msg.find("cannot write " + o.path), std::string::npos) << msg;
  o.path = file("run.oem");
  o.sc_ids = {4};
  msg = input_error([&] { a.export_oem(o); });
  EXPECT_NE(msg.find("no spacecraft with sc_id 4 (archived: 1, 2, 3)"), std::string::npos) << msg;
  EXPECT_EQ(parse_oem_source("nav"), OemSource::nav_estimate);
  EXPECT_THROW(parse_oem_source("gps"), InputError);
}

TEST_F(ConsoleArchiveTest, OemNeedsTheScenarioEpoch) {
  const std::string no_epoch = file("no_epoch.sqlite");
  test::write_test_archive(no_epoch, "name: broken\nspacecraft: []\n");
  ConsoleArchive a(no_epoch);
  EXPECT_FALSE(a.context().epoch);
  OemOptions o;
  o.path = file("x.oem");
  const auto msg = input_error([&] { a.export_oem(o); });
  EXPECT_NE(msg.find("no scenario epoch"), std::string::npos) << msg;
  EXPECT_NE(msg.find(no_epoch), std::string::npos) << msg;
  EXPECT_FALSE(fs::exists(o.path));
}

TEST_F(ConsoleArchiveTest, EpochFromAnUnvalidatedScenarioWithItsOverride) {
  const std::string old = file("old.sqlite");  // a scenario that no longer validates, and an --set epoch
  test::write_test_archive(old, "name: old\nepoch_utc: \"2024-06-01T00:00:00Z\"\nnot_a_key: 1\n",
                           "epoch_utc=\"2024-06-02T12:00:00Z\"\n");
  ConsoleArchive a(old);
  ASSERT_TRUE(a.context().epoch) << a.context().epoch_problem;
  EXPECT_EQ(format_utc_us(*a.context().epoch), "2024-06-02T12:00:00.000000");
  EXPECT_EQ(a.context().scenario_name, "old");
}

TEST(ConsoleTime, MicrosecondEpochsRoundAcrossMidnight) {
  const auto e = astro::time::Epoch::from_mjd(60676, 86399.9999996);
  EXPECT_EQ(format_utc_us(e), "2025-01-02T00:00:00.000000");  // MJD 60676 = 2025-01-01
  EXPECT_EQ(format_utc_us(astro::time::Epoch::from_mjd(60676, 1.25)), "2025-01-01T00:00:01.250000");
}

// ---- plots -----------------------------------------------------------------------------------------------

TEST_F(ConsoleArchiveTest, PlotsArePngFiles) {
  if (!find_on_path("gnuplot")) GTEST_SKIP() << "gnuplot not on PATH";
  ConsoleArchive a(archive_path_);
  PlotOptions o;
  o.out_dir = file("plots/sub");  // created
  o.keep_work_dir = true;
  const auto out = a.plot(o);
  EXPECT_TRUE(out.notes.empty());
  ASSERT_EQ(out.files.size(), 3u);
  for (const auto& name : {"rel_traj_lvlh.png", "nav_error.png", "fuel.png"}) {
    const fs::path p = fs::path(o.out_dir) / name;
    ASSERT_TRUE(fs::exists(p)) << p;
    EXPECT_GT(fs::file_size(p), 1000u) << p;
    EXPECT_EQ(read(p.string()).substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << p;
  }
  ASSERT_FALSE(out.work_dir.empty());
  EXPECT_TRUE(fs::exists(fs::path(out.work_dir) / "rel-traj.gp"));
  EXPECT_TRUE(fs::exists(fs::path(out.work_dir) / "rel_2.dat"));
  fs::remove_all(out.work_dir);
}

TEST_F(ConsoleArchiveTest, PlotCleansUpAndReportsMissingData) {
  if (!find_on_path("gnuplot")) GTEST_SKIP() << "gnuplot not on PATH";
  {  // the work directory (under TMPDIR) is gone afterwards
    const fs::path tmp = dir_ / "tmp";
    fs::create_directories(tmp);
    const char* old = std::getenv("TMPDIR");
    const std::string saved = old ? old : "";
    ::setenv("TMPDIR", tmp.c_str(), 1);
    ConsoleArchive a(archive_path_);
    PlotOptions o;
    o.out_dir = file("fuel_only");
    o.kinds = {PlotKind::fuel};
    const auto out = a.plot(o);
    old ? ::setenv("TMPDIR", saved.c_str(), 1) : ::unsetenv("TMPDIR");
    EXPECT_EQ(out.files.size(), 1u);
    EXPECT_TRUE(fs::is_empty(tmp));
  }
  const std::string empty = file("empty.sqlite");
  { Archive w(empty); }  // the schema and nothing else
  ConsoleArchive a(empty);
  PlotOptions o;
  o.out_dir = file("plots");
  const auto out = a.plot(o);
  EXPECT_TRUE(out.files.empty());
  EXPECT_EQ(out.notes.size(), 3u);
  EXPECT_TRUE(out.work_dir.empty());
}

TEST_F(ConsoleArchiveTest, PlotErrors) {
  ConsoleArchive a(archive_path_);
  PlotOptions o;
  o.out_dir = file("plots");
  o.gnuplot = "ffsim-no-such-gnuplot";
  EXPECT_THROW(a.plot(o), RuntimeError);  // the environment, not the user's input: exit 1
  if (!find_on_path("gnuplot")) GTEST_SKIP() << "gnuplot not on PATH";
  o.gnuplot = "gnuplot";
  o.kinds = {PlotKind::fuel};
  o.terminal = "no-such-terminal";
  try {
    a.plot(o);
    ADD_FAILURE() << "gnuplot accepted a bad terminal";
  } catch (const InputError&) {
    ADD_FAILURE() << "a gnuplot failure is not an input error";
  } catch (const RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("exited with status"), std::string::npos) << e.what();
  }
  const std::string blocker = file("blocker");
  std::ofstream(blocker) << "x";
  o.out_dir = blocker + "/plots";
  const auto msg = input_error([&] { a.plot(o); });
  EXPECT_NE(msg.find("cannot create output directory"), std::string::npos) << msg;
  EXPECT_EQ(parse_plot_kind("nav-error"), PlotKind::nav_error);
  EXPECT_THROW(parse_plot_kind("speed"), InputError);
}

}  // namespace
}  // namespace ffsim::ground::console
