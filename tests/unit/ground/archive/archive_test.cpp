// ground/policy/archive: the SQLite run archive of DESIGN §6 (issue 4 item 4, issue 6 item 4).
#include "ground/archive/archive.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <string>

namespace ffsim::ground {
namespace {

namespace fs = std::filesystem;

class ArchiveTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("ffsim_archive_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string file(const std::string& name) const { return (dir_ / name).string(); }

  fs::path dir_;
};

Housekeeping make_hk(std::uint32_t sc, std::uint64_t k) {
  Housekeeping hk;
  hk.sc_id(sc);
  hk.step(k);
  hk.t(static_cast<double>(k));
  hk.mode(MODE_FORMATION_KEEPING);
  hk.role(sc == 1 ? ROLE_CHIEF : ROLE_DEPUTY);
  hk.fuel_kg(5.0 - 1e-4 * static_cast<double>(k));
  hk.dv_used_mps(1e-3 * static_cast<double>(k));
  hk.chief_id(1);
  hk.chief_epoch(1);
  return hk;
}

NavState make_nav(std::uint32_t sc, std::uint64_t k, std::initializer_list<std::uint32_t> links_to = {}) {
  NavState n;
  n.sc_id(sc);
  n.step(k);
  n.t(static_cast<double>(k));
  for (const auto id : links_to) {
    RangeLink link;
    link.to_id(id);
    link.valid(true);
    link.range_m(500.0 + id);
    link.range_rate_mps(0.1 * id);
    n.links().push_back(link);
  }
  n.raw_gnss().valid(true);
  n.raw_gnss().pos_eci_m({7e6, 1.0, 2.0});
  n.abs_valid(true);
  n.rel_valid(true);
  n.chief_id(1);
  n.chief_epoch(1);
  n.rel_pos_lvlh_m({10.0, 20.0, 30.0});
  for (std::size_t i = 0; i < 21; ++i) n.rel_cov()[i] = static_cast<double>(i);
  return n;
}

TruthState make_truth(std::uint32_t sc, std::uint64_t k) {
  TruthState s;
  s.sc_id(sc);
  s.step(k);
  s.t(static_cast<double>(k));
  s.pos_eci_m({6878137.0, 1.5 * sc, -2.0});
  s.vel_eci_mps({0.0, 7612.0, 3.25});
  s.mass_kg(100.0);
  return s;
}

StepStatus make_status(std::uint64_t k, std::initializer_list<std::uint32_t> live) {
  StepStatus s;
  s.step(k);
  s.t(static_cast<double>(k));
  for (const auto id : live) s.live_ids().push_back(id);
  s.ground_present(true);
  s.deterministic(true);
  return s;
}

// A spacecraft's full step: the two parts its watermark needs.
void insert_sc_step(Archive& a, std::uint32_t sc, std::uint64_t k) {
  a.insert(make_hk(sc, k));
  a.insert(make_nav(sc, k, {sc + 1}));
}

void insert_everything(Archive& a) {
  a.insert(make_hk(2, 0));
  a.insert(make_nav(2, 0, {3, 4, 5}));
  a.insert(make_truth(2, 0));
  ManeuverReport m;
  m.sc_id(2);
  m.step(0);
  m.maneuver_id(1);
  m.dv_lvlh_mps({1e-3, -2e-3, 0.0});
  a.insert(m);
  ChiefAssignment c;
  c.formation_id(0);
  c.epoch(1);
  c.chief_id(1);
  c.reason("initial");
  a.insert(c);
  FormationGuidance g;
  g.sc_id(2);
  g.version(1);
  g.rho_m(500.0);
  a.insert(g);
  a.insert(make_status(0, {1, 2, 3, 4}));
  a.insert(ArchiveEvent{0, 0.0, "ground", "chief_assigned", "to=1 reason=initial"});
  Command cmd;
  cmd.sc_id(3);
  cmd.cmd_id(7);
  cmd.effective_step(5);
  cmd.kind(CMD_MODE_SAFE);
  a.insert_command(cmd, 4);
}

TEST_F(ArchiveTest, SchemaCreatedTwiceIsIdempotent) {
  const auto path = file("a.sqlite");
  { Archive a(path); }
  Archive a(path);
  const auto q = a.query("SELECT COUNT(*) FROM sqlite_master WHERE type = 'table'");
  EXPECT_EQ(q.rows.at(0).at(0), std::to_string(Archive::tables().size() + 2));  // + run_info, watermarks
  for (const auto& [table, n] : a.row_counts()) EXPECT_EQ(n, 0) << table;
}

TEST_F(ArchiveTest, WalModeAndSynchronousNormal) {
  Archive a(file("a.sqlite"));
  EXPECT_EQ(a.journal_mode(), "wal");
  EXPECT_EQ(a.query("SELECT synchronous FROM pragma_synchronous").rows.at(0).at(0), "1");  // 1 = NORMAL
  // The console reads a live run: a read-only reader sees committed rows while the writer stays open.
  insert_sc_step(a, 2, 0);
  a.commit();
  Archive r(file("a.sqlite"), Archive::Options{.mode = Archive::Mode::read_only});
  EXPECT_EQ(r.row_counts().at("housekeeping"), 1);
  EXPECT_EQ(r.committed_step(2), 0u);
  a.insert(make_hk(2, 1));  // an open batch is invisible to the reader
  EXPECT_EQ(r.row_counts().at("housekeeping"), 1);
  a.commit();
  EXPECT_EQ(r.row_counts().at("housekeeping"), 2);
}

TEST_F(ArchiveTest, OneRowPerSampleAndOneRangeRowPerLink) {
  Archive a(file("a.sqlite"));
  insert_everything(a);
  a.commit();
  const auto n = a.row_counts();
  EXPECT_EQ(n.at("housekeeping"), 1);
  EXPECT_EQ(n.at("range_measurement"), 3);
  for (const char* t : {"nav_state", "truth_state", "maneuver", "chief_assignment", "guidance", "step_status",
                        "event", "command"}) {
    EXPECT_EQ(n.at(t), 1) << t;
  }
  // Column naming: array axis before the unit suffix, covariance by its (row, column), nested structs
  // prefixed.
  auto q = a.query("SELECT pos_eci_x_m, pos_eci_y_m, vel_eci_z_mps, mass_kg FROM truth_state");
  EXPECT_EQ(q.columns, (std::vector<std::string>{"pos_eci_x_m", "pos_eci_y_m", "vel_eci_z_mps", "mass_kg"}));
  EXPECT_EQ(q.rows.at(0), (std::vector<std::string>{"6878137", "3", "3.25", "100"}));
  q = a.query(
      "SELECT rel_pos_lvlh_z_m, rel_cov_00, rel_cov_05, rel_cov_11, rel_cov_55, raw_gnss_pos_eci_x_m "
      "FROM nav_state");
  EXPECT_EQ(q.rows.at(0), (std::vector<std::string>{"30", "0", "5", "6", "20", "7000000"}));
  q = a.query("SELECT to_id, range_m FROM range_measurement WHERE from_id = 2 ORDER BY to_id");
  ASSERT_EQ(q.rows.size(), 3u);
  EXPECT_EQ(q.rows[2], (std::vector<std::string>{"5", "505"}));
  q = a.query("SELECT live_ids, dropped FROM step_status");
  EXPECT_EQ(q.rows.at(0), (std::vector<std::string>{"[1,2,3,4]", "[]"}));
  q = a.query("SELECT dv_lvlh_y_mps FROM maneuver");
  EXPECT_EQ(q.rows.at(0).at(0), "-0.002");
}

TEST_F(ArchiveTest, ReplayingTheSameRowsChangesNothing) {
  Archive a(file("a.sqlite"));
  insert_everything(a);
  a.commit();
  const auto counts = a.row_counts();
  const auto digests = a.digest_all();
  insert_everything(a);
  a.commit();
  EXPECT_EQ(a.row_counts(), counts);
  EXPECT_EQ(a.digest_all(), digests);
}

TEST_F(ArchiveTest, WatermarkStopsAtTheFirstGapAndMovesOnlyOnCommit) {
  const auto path = file("a.sqlite");
  {
    Archive a(path);
    for (std::uint64_t k : {0, 1, 3}) insert_sc_step(a, 2, k);
    a.insert(make_hk(3, 0));            // sc 3 step 0 lacks nav (and its links)
    EXPECT_FALSE(a.committed_step(2));  // nothing committed yet
    EXPECT_EQ(a.commit(), (std::vector<Watermark>{{2, 1}}));
    EXPECT_FALSE(a.committed_step(3));
    insert_sc_step(a, 2, 2);
    a.commit();
    EXPECT_EQ(a.committed_step(2), 3u);
    // World: status plus the truth of every live spacecraft.
    a.insert(make_status(0, {2, 3}));
    a.insert(make_truth(2, 0));
    a.commit();
    EXPECT_FALSE(a.committed_step(WORLD_SOURCE_ID));
    a.insert(make_truth(3, 0));
    EXPECT_EQ(a.commit(), (std::vector<Watermark>{{WORLD_SOURCE_ID, 0}}));
  }
  // A restarted ground resumes from the stored watermarks; a replay of old steps changes nothing.
  Archive b(path);
  EXPECT_EQ(b.committed_step(2), 3u);
  EXPECT_EQ(b.committed_step(WORLD_SOURCE_ID), 0u);
  const auto counts = b.row_counts();
  insert_sc_step(b, 2, 3);
  EXPECT_TRUE(b.commit().empty());
  EXPECT_EQ(b.row_counts(), counts);
  insert_sc_step(b, 2, 4);
  b.commit();
  EXPECT_EQ(b.committed_step(2), 4u);
}

TEST_F(ArchiveTest, AutomaticBatchCommitsReportTheirWatermarksAtTheNextCommit) {
  Archive a(file("a.sqlite"), Archive::Options{.batch_rows = 7});
  for (std::uint64_t k = 0; k < 10; ++k) insert_sc_step(a, 2, k);  // 30 rows: commits at 7, 14, 21, 28 rows
  EXPECT_LT(a.pending_rows(), 7u);
  EXPECT_TRUE(a.committed_step(2).has_value());
  EXPECT_EQ(a.commit(), (std::vector<Watermark>{{2, 9}}));
}

TEST_F(ArchiveTest, DigestIgnoresInsertOrderAndWallTimesButNotValues) {
  Archive a(file("a.sqlite"));
  Archive b(file("b.sqlite"));
  RunInfo info;
  info.seed = 42;
  info.wall_start = "2025-01-01T00:00:00Z";
  a.write_run_info(info);
  info.wall_start = "2025-06-01T12:00:00Z";
  info.domain = 7;
  b.write_run_info(info);
  for (std::uint64_t k = 0; k < 5; ++k) {
    for (std::uint32_t sc = 1; sc <= 3; ++sc) {
      a.insert(make_truth(sc, k));
      a.insert(make_nav(sc, k, {1, 2, 3}));
    }
  }
  for (std::uint64_t k = 5; k-- > 0;) {
    for (std::uint32_t sc = 3; sc >= 1; --sc) {
      b.insert(make_nav(sc, k, {3, 2, 1}));
      b.insert(make_truth(sc, k));
    }
  }
  a.commit();
  b.commit();
  EXPECT_EQ(a.digest_all(), b.digest_all());

  Archive c(file("c.sqlite"));
  c.write_run_info(info);
  for (std::uint64_t k = 0; k < 5; ++k) {
    for (std::uint32_t sc = 1; sc <= 3; ++sc) {
      auto truth = make_truth(sc, k);
      if (sc == 2 && k == 3) truth.mass_kg(std::nextafter(truth.mass_kg(), 0.0));  // one ulp
      c.insert(truth);
      c.insert(make_nav(sc, k, {1, 2, 3}));
    }
  }
  c.commit();
  EXPECT_NE(c.table_digest("truth_state"), a.table_digest("truth_state"));
  EXPECT_EQ(c.table_digest("range_measurement"), a.table_digest("range_measurement"));
  c.set_run_info("seed", "43");
  c.commit();
  EXPECT_NE(c.table_digest("run_info"), a.table_digest("run_info"));
}

TEST_F(ArchiveTest, ReadOnlyQueriesRefuseWrites) {
  const auto path = file("a.sqlite");
  {
    Archive a(path);
    insert_everything(a);
    a.commit();
    EXPECT_THROW(a.query("INSERT INTO event (step, t, source, kind, detail) VALUES (1, 1, 'x', 'y', 'z')"),
                 InputError);
  }
  Archive r(path, Archive::Options{.mode = Archive::Mode::read_only});
  EXPECT_TRUE(r.read_only());
  EXPECT_THROW(r.query("INSERT INTO event (step, t, source, kind, detail) VALUES (1, 1, 'x', 'y', 'z')"),
               InputError);
  EXPECT_THROW(r.query("DROP TABLE housekeeping"), InputError);
  EXPECT_THROW(r.query("SELECT 1; DROP TABLE housekeeping"), InputError);
  EXPECT_THROW(r.query("WITH x AS (SELECT 1) DELETE FROM event"), InputError);
  EXPECT_THROW(r.query("SELECT nonsense FROM nowhere"), InputError);
  EXPECT_THROW(r.insert(make_hk(9, 9)), archive::SqliteError);
  const auto q = r.query("SELECT from_id, to_id FROM range_measurement ORDER BY to_id", 2);
  EXPECT_EQ(q.rows.size(), 2u);
  EXPECT_TRUE(q.truncated);
  EXPECT_EQ(r.row_counts().at("range_measurement"), 3);
  EXPECT_EQ(r.integrity_check(), "ok");
}

TEST_F(ArchiveTest, RestartedGroundReadsEpochsVersionsAndCommandIds) {
  Archive a(file("a.sqlite"));
  EXPECT_FALSE(a.max_chief_epoch());
  EXPECT_FALSE(a.last_chief_assignment(0));
  insert_everything(a);
  ChiefAssignment c;
  c.formation_id(0);
  c.epoch(2);
  c.chief_id(3);
  c.reason("chief lost");
  c.decided_step(100);
  c.effective_step(101);
  a.insert(c);
  a.commit();
  EXPECT_EQ(a.max_chief_epoch(), 2u);
  EXPECT_EQ(a.max_guidance_version(), 1u);
  EXPECT_EQ(a.max_cmd_id(), 7u);
  const auto last = a.last_chief_assignment(0);
  ASSERT_TRUE(last);
  EXPECT_EQ(*last, c);
  const auto g = a.last_guidance(2);
  ASSERT_TRUE(g);
  EXPECT_EQ(g->rho_m(), 500.0);
}

TEST_F(ArchiveTest, CommandStatusOnlyMovesForward) {
  Archive a(file("a.sqlite"));
  insert_everything(a);
  CommandAck ack;
  ack.sc_id(3);
  ack.cmd_id(7);
  ack.step(5);
  ack.status(ACK_ACCEPTED);
  a.insert_command_ack(ack);
  ack.step(6);
  ack.status(ACK_COMPLETED);
  ack.reason("done");
  a.insert_command_ack(ack);
  ack.step(7);
  ack.status(ACK_ACCEPTED);  // late duplicate
  a.insert_command_ack(ack);
  CommandAck orphan;  // an ack whose command this session never saw
  orphan.sc_id(4);
  orphan.cmd_id(1);
  orphan.status(ACK_REJECTED);
  a.insert_command_ack(orphan);
  a.commit();
  const auto q = a.query(
      "SELECT sc_id, cmd_id, kind, issued_step, status, status_step, reason FROM command "
      "ORDER BY sc_id");
  ASSERT_EQ(q.rows.size(), 2u);
  EXPECT_EQ(q.rows[0], (std::vector<std::string>{"3", "7", "1", "4", "2", "6", "done"}));
  EXPECT_EQ(q.rows[1], (std::vector<std::string>{"4", "1", "NULL", "NULL", "1", "0", ""}));
}

TEST_F(ArchiveTest, ErrorsNameTheFile) {
  const auto path = file("missing/dir/a.sqlite");
  try {
    Archive a(path);
    FAIL() << "opened " << path;
  } catch (const archive::SqliteError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  const auto other = file("other.sqlite");
  {
    std::FILE* f = std::fopen(other.c_str(), "w");
    std::fclose(f);
  }
  EXPECT_THROW(Archive(other, Archive::Options{.mode = Archive::Mode::read_only}), archive::SqliteError);
}

TEST_F(ArchiveTest, TenThousandRowBatchCommitTime) {
  Archive a(file("a.sqlite"), Archive::Options{.batch_rows = 1'000'000});
  const auto t0 = std::chrono::steady_clock::now();
  for (std::uint64_t k = 0; k < 2500; ++k) {
    for (std::uint32_t sc = 1; sc <= 4; ++sc) a.insert(make_hk(sc, k));
  }
  const auto t1 = std::chrono::steady_clock::now();
  a.commit();
  const auto t2 = std::chrono::steady_clock::now();
  using ms = std::chrono::duration<double, std::milli>;
  std::printf("[archive] 10000 housekeeping rows: insert %.1f ms, commit %.1f ms\n", ms(t1 - t0).count(),
              ms(t2 - t1).count());
  EXPECT_EQ(a.row_counts().at("housekeeping"), 10000);
  EXPECT_EQ(a.integrity_check(), "ok");
}

// issue 15 item 2 (c): a commit that fails at the close is reported by close(), naming the rows lost, not
// swallowed. The file system "fills" through RLIMIT_FSIZE (SIGXFSZ ignored: write() fails with EFBIG and
// SQLite reports SQLITE_FULL), set just above what the file holds before the batch's commit.
TEST_F(ArchiveTest, CloseReportsAFailedCommitWithTheRowsLost) {
  const auto path = file("full.db");
  Archive::Options o;
  o.batch_rows = 1000000;  // one batch, committed by close()
  Archive a(path, o);
  RunInfo info;
  a.write_run_info(info);
  a.commit();
  for (std::uint64_t k = 0; k < 2000; ++k) a.insert(make_hk(2, k));
  ASSERT_EQ(a.pending_rows(), 2000u);
  std::uintmax_t on_disk = fs::file_size(path);
  if (fs::exists(path + "-wal")) on_disk = std::max(on_disk, fs::file_size(path + "-wal"));
  struct rlimit before {};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &before), 0);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  struct rlimit tight = before;
  tight.rlim_cur = static_cast<rlim_t>(on_disk + 8192);
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &tight), 0);
  std::string error;
  try {
    a.close();
  } catch (const archive::SqliteError& e) {
    error = e.what();
  }
  ::setrlimit(RLIMIT_FSIZE, &before);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_NE(error.find("2000 rows"), std::string::npos) << error;
  EXPECT_NE(error.find(path), std::string::npos) << error;
  Archive back(path, {Archive::Mode::read_only});
  EXPECT_EQ(back.query("SELECT COUNT(*) FROM housekeeping").rows.at(0).at(0), "0") << "the batch was lost";
  EXPECT_EQ(back.integrity_check(), "ok");
}

TEST_F(ArchiveTest, CloseCommitsAndIsIdempotent) {
  const auto path = file("closed.db");
  {
    Archive a(path);
    for (std::uint64_t k = 0; k < 10; ++k) a.insert(make_hk(2, k));
    a.close();
    a.close();
  }
  Archive back(path, {Archive::Mode::read_only});
  EXPECT_EQ(back.query("SELECT COUNT(*) FROM housekeeping").rows.at(0).at(0), "10");
}

}  // namespace
}  // namespace ffsim::ground
