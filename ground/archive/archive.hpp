#pragma once
// The run archive (DESIGN §6): one SQLite file per run in WAL mode (synchronous NORMAL), run_info, one table
// per archived topic with a UNIQUE key = topic key + step, rows written with INSERT OR IGNORE through
// prepared statements in batched transactions, so a replay after a ground restart changes nothing. After each
// commit the per-source watermarks (watermark.hpp) advance; the ground publishes them as ArchiveWatermark.
// Read side for a restarted ground and the console: epochs, versions, row counts, read-only SELECT queries,
// and per-table digests for the determinism test. Schema and units: README.md, "The run archive".
//
// Thread safety: none; one Archive is used by one thread. Readers in other processes open their own
// (read-only) Archive; WAL lets them read while the ground writes.
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "base/error.hpp"
#include "formation.h"
#include "ground.h"
#include "ground/archive/watermark.hpp"
#include "sim.h"
#include "tm.h"

struct sqlite3;
struct sqlite3_stmt;

namespace ffsim::archive {

// A SQLite call failed; the message names the file, the statement and sqlite3_errmsg.
class SqliteError : public RuntimeError {
 public:
  using RuntimeError::RuntimeError;
};

}  // namespace ffsim::archive

namespace ffsim::ground {

inline constexpr int kArchiveSchemaVersion = 1;  // PRAGMA user_version of the files we write

// A decision or scripted event (ground policy, scenario event, operator request, drop).
struct ArchiveEvent {
  std::uint64_t step = 0;
  double t = 0.0;      // s past epoch
  std::string source;  // "ground", "world", "scenario", "console", "sc-3", ...
  std::string kind;    // "chief_lost", "keep_out", "member_dropped", ...
  std::string detail;  // free text, e.g. "to=3 reason=chief lost"
};

// run_info, written once at start (wall_end at the end). Keys are the member names.
struct RunInfo {
  std::string scenario;   // the scenario YAML as given
  std::string overrides;  // resolved --set overrides, one key=value a line
  std::uint64_t seed = 0;
  std::string git_hash;
  std::string dds_versions;  // e.g. "fastrtps 2.9.1, fastcdr 1.0.26"
  std::uint32_t domain = 0;
  std::uint32_t ground_session = 0;
  bool deterministic = true;
  std::string wall_start;  // ISO-8601 UTC
  std::string wall_end;    // ISO-8601 UTC, empty until the run ends
};

struct QueryResult {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;  // NULL as "NULL", REAL with 17 significant digits
  bool truncated = false;                      // more rows than the limit
};

class Archive {
 public:
  enum class Mode { read_write, read_only };
  struct Options {
    Mode mode = Mode::read_write;
    std::size_t batch_rows = 4096;                         // commit by itself after this many rows
    std::uint8_t spacecraft_parts = part::all_spacecraft;  // parts that make a spacecraft step complete
  };

  // Opens or creates (read_write) the file; creates the schema when missing (idempotent); restores the
  // watermarks committed before. read_only opens with SQLITE_OPEN_READONLY and requires an ffsim archive.
  explicit Archive(const std::string& path);
  Archive(const std::string& path, Options options);
  // Commits an open batch; close() is the way to learn that it failed: the destructor can only log an error
  // with the number of rows lost.
  ~Archive();
  Archive(const Archive&) = delete;
  Archive& operator=(const Archive&) = delete;

  const std::string& path() const { return path_; }
  bool read_only() const { return options_.mode == Mode::read_only; }

  // --- write side (read_write only; a call on a read-only archive throws SqliteError) ---
  void write_run_info(const RunInfo& info);  // every key; replaces earlier values
  void set_run_info(const std::string& key, const std::string& value);

  void insert(const Housekeeping& hk);
  void insert(const NavState& nav);  // a nav_state row, and a range_measurement row per link
  void insert(const TruthState& truth);
  void insert(const TruthFrame& frame);  // a truth_state row per spacecraft
  void insert(const ManeuverReport& maneuver);
  void insert(const ChiefAssignment& assignment);
  void insert(const FormationGuidance& guidance);
  void insert(const StepStatus& status);
  void insert(const ArchiveEvent& event);
  void insert_command(const Command& command, std::uint64_t issued_step);
  void insert_command_ack(const CommandAck& ack);  // status only moves forward (accepted → completed)

  // Commits the open batch (if any), advances and stores the watermarks, and returns every watermark that
  // moved since the previous commit() call (automatic batch commits included).
  std::vector<Watermark> commit();
  std::size_t pending_rows() const { return pending_rows_; }
  // Commits the open batch and closes the file; throws SqliteError (naming the rows lost) when the commit
  // fails. Afterwards only the destructor may be called.
  void close();

  // --- watermarks (committed data only) ---
  std::optional<std::uint64_t> committed_step(std::uint32_t source) const;
  std::vector<Watermark> watermarks() const;

  // --- read side ---
  std::optional<std::uint32_t> max_chief_epoch() const;       // over all formations
  std::optional<std::uint32_t> max_guidance_version() const;  // over all spacecraft
  std::optional<std::uint32_t> max_cmd_id() const;
  std::optional<ChiefAssignment> last_chief_assignment(std::uint32_t formation_id) const;
  std::optional<FormationGuidance> last_guidance(std::uint32_t sc_id) const;
  std::map<std::string, std::int64_t> row_counts() const;  // every table (run_info and watermarks included)
  std::map<std::string, std::string> run_info() const;
  // One read-only statement starting with SELECT, WITH or VALUES (checked with sqlite3_stmt_readonly too);
  // anything else, more than one statement or an SQL error throws InputError. At most `limit` rows (0: all).
  QueryResult query(const std::string& sql, std::size_t limit = 100) const;
  std::string journal_mode() const;
  std::string integrity_check() const;  // "ok" when sound

  // --- determinism ---
  // FNV-1a 64 (hex) over the table's columns and rows ordered by its UNIQUE key; run_info without its wall_*
  // and domain keys. digest_all covers every data table and run_info (not archive_watermark, which is
  // bookkeeping whose path depends on timing).
  std::string table_digest(const std::string& table) const;
  std::map<std::string, std::string> digest_all() const;

  static std::vector<std::string> tables();  // data tables, schema order

 private:
  struct Stmt;
  struct PendingMark;

  void open();
  void create_schema();
  void prepare_statements();
  void restore_watermarks();
  void require_writable(const char* what) const;
  void exec(const std::string& sql) const;
  void begin_if_needed();
  void row_written();
  void commit_batch();
  void release();  // finalizes the statements and closes the handle (idempotent)
  [[noreturn]] void fail(const std::string& what, const std::string& sql) const;
  Stmt& stmt(std::size_t table);

  std::string path_;
  Options options_;
  sqlite3* db_ = nullptr;
  std::vector<std::unique_ptr<Stmt>> inserts_;  // by table index
  std::unique_ptr<Stmt> run_info_stmt_;
  std::unique_ptr<Stmt> ack_stmt_;
  std::unique_ptr<Stmt> watermark_stmt_;
  bool in_batch_ = false;
  std::size_t pending_rows_ = 0;
  std::vector<PendingMark> pending_marks_;
  WatermarkTracker tracker_;
  std::map<std::uint32_t, std::uint64_t> moved_since_commit_;
};

}  // namespace ffsim::ground
