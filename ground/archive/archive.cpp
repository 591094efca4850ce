#include "ground/archive/archive.hpp"

#include <fmt/core.h>
#include <spdlog/spdlog.h>
#include <sqlite3.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cstring>
#include <span>
#include <string_view>
#include <utility>

#include "ground/archive/archive_columns.hpp"

namespace ffsim::ground {

using columns::Column;
using columns::SqlType;
using columns::Value;

// ---------------------------------------------------------------------------------------------------------------
// The schema: one row per data table, in schema order; its columns come from the wire type
// (archive_columns.hpp).

namespace {

struct TableDef {
  std::string name;
  std::vector<Column> columns;
  std::vector<std::string> key;  // the UNIQUE key, also the digest's order
};

enum TableIndex : std::size_t {
  kHousekeeping,
  kRange,
  kNav,
  kTruth,
  kManeuver,
  kChief,
  kGuidance,
  kStepStatus,
  kEvent,
  kCommand,
  kTableCount
};

// NavState.links go to range_measurement, one row per link, not into nav_state.
constexpr std::array<std::string_view, 1> kNavSkip = {"links"};
constexpr std::array<std::string_view, 4> kCommandExtra = {"issued_step", "status", "status_step", "reason"};

std::vector<Column> concat(std::vector<Column> a, const std::vector<Column>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

const std::vector<TableDef>& table_defs() {
  static const std::vector<TableDef> defs = [] {
    std::vector<TableDef> t(kTableCount);
    t[kHousekeeping] = {"housekeeping", columns::columns_of<Housekeeping>(), {"sc_id", "step"}};
    t[kRange] = {"range_measurement",
                 concat({{"from_id", SqlType::integer}, {"step", SqlType::integer}, {"t", SqlType::real}},
                        columns::columns_of<RangeLink>()),
                 {"from_id", "step", "to_id"}};
    t[kNav] = {"nav_state", columns::columns_of<NavState>(kNavSkip), {"sc_id", "step"}};
    t[kTruth] = {"truth_state", columns::columns_of<TruthState>(), {"sc_id", "step"}};
    t[kManeuver] = {"maneuver", columns::columns_of<ManeuverReport>(), {"sc_id", "step", "maneuver_id"}};
    t[kChief] = {"chief_assignment", columns::columns_of<ChiefAssignment>(), {"formation_id", "epoch"}};
    t[kGuidance] = {"guidance", columns::columns_of<FormationGuidance>(), {"sc_id", "version"}};
    t[kStepStatus] = {"step_status", columns::columns_of<StepStatus>(), {"step"}};
    t[kEvent] = {"event",
                 {{"step", SqlType::integer},
                  {"t", SqlType::real},
                  {"source", SqlType::text},
                  {"kind", SqlType::text},
                  {"detail", SqlType::text}},
                 {"step", "source", "kind", "detail"}};
    t[kCommand] = {"command",
                   concat(columns::columns_of<Command>(), {{std::string(kCommandExtra[0]), SqlType::integer},
                                                           {std::string(kCommandExtra[1]), SqlType::integer},
                                                           {std::string(kCommandExtra[2]), SqlType::integer},
                                                           {std::string(kCommandExtra[3]), SqlType::text}}),
                   {"sc_id", "cmd_id"}};
    return t;
  }();
  return defs;
}

std::string join_names(const std::vector<std::string>& names, std::string_view sep = ", ") {
  std::string out;
  for (const auto& n : names) {
    if (!out.empty()) out += sep;
    out += n;
  }
  return out;
}

std::string create_sql(const TableDef& t) {
  std::string sql = "CREATE TABLE IF NOT EXISTS " + t.name + " (";
  for (const auto& c : t.columns) {
    sql += c.name + ' ' + std::string(columns::sql_type_name(c.type));
    if (std::find(t.key.begin(), t.key.end(), c.name) != t.key.end()) sql += " NOT NULL";
    sql += ", ";
  }
  sql += "UNIQUE (" + join_names(t.key) + "))";
  return sql;
}

std::string insert_sql(const TableDef& t, std::size_t n_columns) {
  std::string names;
  std::string marks;
  for (std::size_t i = 0; i < n_columns; ++i) {
    if (i) {
      names += ", ";
      marks += ", ";
    }
    names += t.columns[i].name;
    marks += '?';
  }
  return "INSERT OR IGNORE INTO " + t.name + " (" + names + ") VALUES (" + marks + ")";
}

// A command row is filled from two sides: the ground's Command (issued) and the spacecraft's CommandAck.
std::string command_sql(const TableDef& t) {
  const std::size_t n = t.columns.size() - 3;  // Command's fields + issued_step
  std::string sql = insert_sql(t, n);
  sql.replace(0, std::strlen("INSERT OR IGNORE"), "INSERT");
  sql += " ON CONFLICT (sc_id, cmd_id) DO UPDATE SET ";
  bool first = true;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& c = t.columns[i].name;
    if (c == "sc_id" || c == "cmd_id") continue;
    if (!first) sql += ", ";
    first = false;
    sql += c + " = excluded." + c;
  }
  sql += " WHERE command.issued_step IS NULL";
  return sql;
}

constexpr const char* kAckSql =
    "INSERT INTO command (sc_id, cmd_id, status, status_step, reason) VALUES (?, ?, ?, ?, ?) "
    "ON CONFLICT (sc_id, cmd_id) DO UPDATE SET status = excluded.status, status_step = excluded.status_step, "
    "reason = excluded.reason WHERE command.status IS NULL OR excluded.status > command.status";
constexpr const char* kRunInfoSql = "INSERT OR REPLACE INTO run_info (key, value) VALUES (?, ?)";
constexpr const char* kWatermarkSql =
    "INSERT INTO archive_watermark (source, committed_step) VALUES (?, ?) ON CONFLICT (source) DO UPDATE SET "
    "committed_step = excluded.committed_step WHERE excluded.committed_step > "
    "archive_watermark.committed_step";
constexpr std::array<std::string_view, 3> kRunInfoVolatile = {"wall_start", "wall_end", "domain"};

// FNV-1a, 64 bit.
class Fnv1a {
 public:
  void add(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) {
      h_ ^= p[i];
      h_ *= 1099511628211ULL;
    }
  }
  void add_u64(std::uint64_t v) {
    unsigned char b[8];
    for (int i = 0; i < 8; ++i) b[i] = static_cast<unsigned char>(v >> (8 * i));  // little-endian, any host
    add(b, 8);
  }
  void add_text(std::string_view s) {
    add_u64(s.size());
    add(s.data(), s.size());
  }
  std::string hex() const { return fmt::format("{:016x}", h_); }

 private:
  std::uint64_t h_ = 14695981039346656037ULL;
};

bool is_space_or_semicolon(const char* p) {
  for (; *p; ++p) {
    if (!std::isspace(static_cast<unsigned char>(*p)) && *p != ';') return false;
  }
  return true;
}

std::string first_word_upper(const std::string& sql) {
  std::size_t i = 0;
  while (i < sql.size() && (std::isspace(static_cast<unsigned char>(sql[i])) || sql[i] == '(')) ++i;
  std::string w;
  while (i < sql.size() && std::isalpha(static_cast<unsigned char>(sql[i]))) {
    w += static_cast<char>(std::toupper(static_cast<unsigned char>(sql[i])));
    ++i;
  }
  return w;
}

}  // namespace

// ---------------------------------------------------------------------------------------------------------------

struct Archive::Stmt {
  sqlite3_stmt* s = nullptr;
  std::string sql;
  ~Stmt() { sqlite3_finalize(s); }
};

struct Archive::PendingMark {
  enum class Kind { spacecraft, world_status, world_truth } kind;
  std::uint32_t id;
  std::uint64_t step;
  std::uint8_t parts;
  std::vector<std::uint32_t> live;
};

namespace {

// Statement helpers that need the handle and the file name for their messages.
class Bound {
 public:
  explicit Bound(sqlite3_stmt* s) : s_(s) {}
  int bind(int i, const Value& v) {
    return std::visit(
        [&](const auto& x) -> int {
          using T = std::decay_t<decltype(x)>;
          if constexpr (std::is_same_v<T, std::monostate>) {
            return sqlite3_bind_null(s_, i);
          } else if constexpr (std::is_same_v<T, std::int64_t>) {
            return sqlite3_bind_int64(s_, i, x);
          } else if constexpr (std::is_same_v<T, double>) {
            return sqlite3_bind_double(s_, i, x);
          } else {
            return sqlite3_bind_text(s_, i, x.data(), static_cast<int>(x.size()), SQLITE_STATIC);
          }
        },
        v);
  }

 private:
  sqlite3_stmt* s_;
};

Value column_value(sqlite3_stmt* s, int i) {
  switch (sqlite3_column_type(s, i)) {
    case SQLITE_INTEGER:
      return static_cast<std::int64_t>(sqlite3_column_int64(s, i));
    case SQLITE_FLOAT:
      return sqlite3_column_double(s, i);
    case SQLITE_TEXT:
      return std::string(reinterpret_cast<const char*>(sqlite3_column_text(s, i)),
                         static_cast<std::size_t>(sqlite3_column_bytes(s, i)));
    case SQLITE_BLOB:
      return std::string(static_cast<const char*>(sqlite3_column_blob(s, i)),
                         static_cast<std::size_t>(sqlite3_column_bytes(s, i)));
    default:
      return std::monostate{};
  }
}

std::string column_text(sqlite3_stmt* s, int i) {
  switch (sqlite3_column_type(s, i)) {
    case SQLITE_INTEGER:
      return std::to_string(sqlite3_column_int64(s, i));
    case SQLITE_FLOAT:
      return fmt::format("{:.17g}", sqlite3_column_double(s, i));
    case SQLITE_TEXT:
      return std::string(reinterpret_cast<const char*>(sqlite3_column_text(s, i)),
                         static_cast<std::size_t>(sqlite3_column_bytes(s, i)));
    case SQLITE_BLOB:
      return fmt::format("<blob {} bytes>", sqlite3_column_bytes(s, i));
    default:
      return "NULL";
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------------------------------
// Opening and the schema.

Archive::Archive(const std::string& path) : Archive(path, Options{}) {}

Archive::Archive(const std::string& path, Options options)
    : path_(path), options_(options), tracker_(options.spacecraft_parts) {
  try {
    open();
  } catch (...) {
    inserts_.clear();
    run_info_stmt_.reset();
    ack_stmt_.reset();
    watermark_stmt_.reset();
    sqlite3_close_v2(db_);
    throw;
  }
}

Archive::~Archive() {
  // The last resort: the owner should have called close(), which reports a failed commit.
  if (db_ && in_batch_) {
    const std::size_t rows = pending_rows_;
    try {
      commit_batch();
    } catch (const std::exception& e) {  // SQLite rolls the transaction back on close: the rows are lost
      spdlog::error("archive {}: closed without close(): the last batch ({} rows) was not committed: {}",
                    path_, rows, e.what());
    }
  }
  release();
}

void Archive::close() {
  if (!db_) return;
  if (!read_only()) {
    const std::size_t rows = pending_rows_;
    try {
      commit_batch();
    } catch (const std::exception& e) {
      release();  // rolls the open transaction back
      throw archive::SqliteError(
          fmt::format("{}: the last batch ({} rows) was not committed: {}", path_, rows, e.what()));
    }
  }
  release();
}

void Archive::release() {
  if (!db_) return;
  inserts_.clear();
  run_info_stmt_.reset();
  ack_stmt_.reset();
  watermark_stmt_.reset();
  sqlite3_close_v2(db_);
  db_ = nullptr;
  in_batch_ = false;
}

void Archive::fail(const std::string& what, const std::string& sql) const {
  const char* msg = db_ ? sqlite3_errmsg(db_) : "out of memory";
  throw archive::SqliteError(fmt::format("archive {}: {} failed: {}{}", path_, what, msg,
                                         sql.empty() ? std::string() : fmt::format(" [{}]", sql)));
}

void Archive::exec(const std::string& sql) const {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string msg = err ? err : sqlite3_errmsg(db_);
    sqlite3_free(err);
    throw archive::SqliteError(fmt::format("archive {}: {} failed: {}", path_, sql, msg));
  }
}

void Archive::open() {
  const int flags = read_only() ? SQLITE_OPEN_READONLY : (SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  if (sqlite3_open_v2(path_.c_str(), &db_, flags, nullptr) != SQLITE_OK) fail("open", "");
  sqlite3_extended_result_codes(db_, 1);
  sqlite3_busy_timeout(db_, 5000);

  const auto version = [&] {
    sqlite3_stmt* s = nullptr;
    if (sqlite3_prepare_v2(db_, "PRAGMA user_version", -1, &s, nullptr) != SQLITE_OK) fail("prepare", "");
    int v = 0;
    if (sqlite3_step(s) == SQLITE_ROW) v = sqlite3_column_int(s, 0);
    sqlite3_finalize(s);
    return v;
  }();
  if (read_only()) {
    if (version != kArchiveSchemaVersion) {
      throw archive::SqliteError(
          fmt::format("archive {}: not an ffsim archive (user_version {}, expected {})", path_, version,
                      kArchiveSchemaVersion));
    }
  } else {
    if (version != 0 && version != kArchiveSchemaVersion) {
      throw archive::SqliteError(fmt::format("archive {}: schema version {}, this build writes {}", path_,
                                             version, kArchiveSchemaVersion));
    }
    if (journal_mode() != "wal") exec("PRAGMA journal_mode = WAL");
    if (journal_mode() != "wal") {
      throw archive::SqliteError(fmt::format("archive {}: PRAGMA journal_mode = WAL refused", path_));
    }
    exec("PRAGMA synchronous = NORMAL");
    create_schema();
    prepare_statements();
  }
  restore_watermarks();
}

void Archive::create_schema() {
  std::string sql = "BEGIN IMMEDIATE;\n";
  sql += "CREATE TABLE IF NOT EXISTS run_info (key TEXT PRIMARY KEY NOT NULL, value TEXT NOT NULL);\n";
  sql +=
      "CREATE TABLE IF NOT EXISTS archive_watermark (source INTEGER PRIMARY KEY NOT NULL, "
      "committed_step INTEGER NOT NULL);\n";
  for (const auto& t : table_defs()) sql += create_sql(t) + ";\n";
  sql += fmt::format("PRAGMA user_version = {};\nCOMMIT;", kArchiveSchemaVersion);
  try {
    exec(sql);
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

void Archive::prepare_statements() {
  const auto prepare = [&](const std::string& sql) {
    auto st = std::make_unique<Stmt>();
    st->sql = sql;
    if (sqlite3_prepare_v3(db_, sql.c_str(), -1, SQLITE_PREPARE_PERSISTENT, &st->s, nullptr) != SQLITE_OK) {
      fail("prepare", sql);
    }
    return st;
  };
  const auto& defs = table_defs();
  for (std::size_t i = 0; i < defs.size(); ++i) {
    inserts_.push_back(
        prepare(i == kCommand ? command_sql(defs[i]) : insert_sql(defs[i], defs[i].columns.size())));
  }
  ack_stmt_ = prepare(kAckSql);
  run_info_stmt_ = prepare(kRunInfoSql);
  watermark_stmt_ = prepare(kWatermarkSql);
}

void Archive::restore_watermarks() {
  sqlite3_stmt* s = nullptr;
  const char* sql = "SELECT source, committed_step FROM archive_watermark";
  if (sqlite3_prepare_v2(db_, sql, -1, &s, nullptr) != SQLITE_OK) fail("prepare", sql);
  while (sqlite3_step(s) == SQLITE_ROW) {
    tracker_.restore(static_cast<std::uint32_t>(sqlite3_column_int64(s, 0)),
                     static_cast<std::uint64_t>(sqlite3_column_int64(s, 1)));
  }
  sqlite3_finalize(s);
}

std::vector<std::string> Archive::tables() {
  std::vector<std::string> out;
  for (const auto& t : table_defs()) out.push_back(t.name);
  return out;
}

// ---------------------------------------------------------------------------------------------------------------
// Writing.

void Archive::require_writable(const char* what) const {
  if (read_only()) {
    throw archive::SqliteError(fmt::format("archive {}: {}: the archive is open read-only", path_, what));
  }
}

void Archive::begin_if_needed() {
  if (in_batch_) return;
  exec("BEGIN IMMEDIATE");
  in_batch_ = true;
}

Archive::Stmt& Archive::stmt(std::size_t table) { return *inserts_[table]; }

namespace {
// Binds values (1-based), steps to SQLITE_DONE and resets; returns false with the statement reset on failure.
bool run(sqlite3_stmt* s, std::span<const Value> values) {
  Bound b(s);
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (b.bind(static_cast<int>(i + 1), values[i]) != SQLITE_OK) {
      sqlite3_reset(s);
      return false;
    }
  }
  const int rc = sqlite3_step(s);
  sqlite3_reset(s);
  sqlite3_clear_bindings(s);
  return rc == SQLITE_DONE;
}
}  // namespace

void Archive::row_written() {
  if (pending_rows_ >= options_.batch_rows) commit_batch();
}

void Archive::set_run_info(const std::string& key, const std::string& value) {
  require_writable("run_info");
  begin_if_needed();
  const std::array<Value, 2> v = {key, value};
  if (!run(run_info_stmt_->s, v)) fail("run_info " + key, run_info_stmt_->sql);
  ++pending_rows_;
  row_written();
}

void Archive::write_run_info(const RunInfo& info) {
  set_run_info("scenario", info.scenario);
  set_run_info("overrides", info.overrides);
  set_run_info("seed", std::to_string(info.seed));
  set_run_info("git_hash", info.git_hash);
  set_run_info("dds_versions", info.dds_versions);
  set_run_info("domain", std::to_string(info.domain));
  set_run_info("ground_session", std::to_string(info.ground_session));
  set_run_info("deterministic", info.deterministic ? "1" : "0");
  set_run_info("wall_start", info.wall_start);
  set_run_info("wall_end", info.wall_end);
}

#define FFSIM_ARCHIVE_INSERT(TABLE, VALUES)                           \
  do {                                                                \
    if (!run(stmt(TABLE).s, VALUES)) fail("insert", stmt(TABLE).sql); \
  } while (0)

void Archive::insert(const Housekeeping& hk) {
  require_writable("insert housekeeping");
  begin_if_needed();
  std::vector<Value> v;
  v.reserve(table_defs()[kHousekeeping].columns.size());
  columns::append_values(hk, v);
  FFSIM_ARCHIVE_INSERT(kHousekeeping, v);
  pending_marks_.push_back({PendingMark::Kind::spacecraft, hk.sc_id(), hk.step(), part::housekeeping, {}});
  ++pending_rows_;
  row_written();
}

void Archive::insert(const NavState& nav) {
  require_writable("insert nav_state");
  begin_if_needed();
  std::vector<Value> v;
  v.reserve(table_defs()[kNav].columns.size());
  columns::append_values(nav, v, kNavSkip);
  FFSIM_ARCHIVE_INSERT(kNav, v);
  ++pending_rows_;
  for (const auto& link : nav.links()) {
    v.clear();
    v.push_back(std::int64_t{nav.sc_id()});
    v.push_back(static_cast<std::int64_t>(nav.step()));
    v.push_back(nav.t());
    columns::append_values(link, v);
    FFSIM_ARCHIVE_INSERT(kRange, v);
    ++pending_rows_;
  }
  pending_marks_.push_back({PendingMark::Kind::spacecraft, nav.sc_id(), nav.step(), part::nav, {}});
  row_written();
}

void Archive::insert(const TruthState& truth) {
  require_writable("insert truth_state");
  begin_if_needed();
  std::vector<Value> v;
  columns::append_values(truth, v);
  FFSIM_ARCHIVE_INSERT(kTruth, v);
  pending_marks_.push_back({PendingMark::Kind::world_truth, truth.sc_id(), truth.step(), 0, {}});
  ++pending_rows_;
  row_written();
}

void Archive::insert(const TruthFrame& frame) {
  for (const auto& one : frame.spacecraft()) insert(one);
}

void Archive::insert(const StepStatus& status) {
  require_writable("insert step_status");
  begin_if_needed();
  std::vector<Value> v;
  columns::append_values(status, v);
  FFSIM_ARCHIVE_INSERT(kStepStatus, v);
  pending_marks_.push_back({PendingMark::Kind::world_status, WORLD_SOURCE_ID, status.step(), 0,
                            std::vector<std::uint32_t>(status.live_ids().begin(), status.live_ids().end())});
  ++pending_rows_;
  row_written();
}

namespace {
template <class T>
std::vector<Value> values_of(const T& sample) {
  std::vector<Value> v;
  columns::append_values(sample, v);
  return v;
}
}  // namespace

void Archive::insert(const ManeuverReport& maneuver) {
  require_writable("insert maneuver");
  begin_if_needed();
  FFSIM_ARCHIVE_INSERT(kManeuver, values_of(maneuver));
  ++pending_rows_;
  row_written();
}

void Archive::insert(const ChiefAssignment& assignment) {
  require_writable("insert chief_assignment");
  begin_if_needed();
  FFSIM_ARCHIVE_INSERT(kChief, values_of(assignment));
  ++pending_rows_;
  row_written();
}

void Archive::insert(const FormationGuidance& guidance) {
  require_writable("insert guidance");
  begin_if_needed();
  FFSIM_ARCHIVE_INSERT(kGuidance, values_of(guidance));
  ++pending_rows_;
  row_written();
}

void Archive::insert(const ArchiveEvent& event) {
  require_writable("insert event");
  begin_if_needed();
  const std::array<Value, 5> v = {static_cast<std::int64_t>(event.step), event.t, event.source, event.kind,
                                  event.detail};
  FFSIM_ARCHIVE_INSERT(kEvent, v);
  ++pending_rows_;
  row_written();
}

void Archive::insert_command(const Command& command, std::uint64_t issued_step) {
  require_writable("insert command");
  begin_if_needed();
  auto v = values_of(command);
  v.emplace_back(static_cast<std::int64_t>(issued_step));
  FFSIM_ARCHIVE_INSERT(kCommand, v);
  ++pending_rows_;
  row_written();
}

void Archive::insert_command_ack(const CommandAck& ack) {
  require_writable("insert command ack");
  begin_if_needed();
  const std::array<Value, 5> v = {static_cast<std::int64_t>(ack.sc_id()),
                                  static_cast<std::int64_t>(ack.cmd_id()),
                                  static_cast<std::int64_t>(ack.status()),
                                  static_cast<std::int64_t>(ack.step()), ack.reason().to_string()};
  if (!run(ack_stmt_->s, v)) fail("insert", ack_stmt_->sql);
  ++pending_rows_;
  row_written();
}

#undef FFSIM_ARCHIVE_INSERT

void Archive::commit_batch() {
  if (!in_batch_) return;
  for (const auto& m : pending_marks_) {
    switch (m.kind) {
      case PendingMark::Kind::spacecraft:
        tracker_.mark_spacecraft(m.id, m.step, m.parts);
        break;
      case PendingMark::Kind::world_status:
        tracker_.mark_world_status(m.step, m.live);
        break;
      case PendingMark::Kind::world_truth:
        tracker_.mark_world_truth(m.step, m.id);
        break;
    }
  }
  pending_marks_.clear();
  const auto moved = tracker_.advance();
  for (const auto& w : moved) {
    const std::array<Value, 2> v = {static_cast<std::int64_t>(w.source),
                                    static_cast<std::int64_t>(w.committed_step)};
    if (!run(watermark_stmt_->s, v)) fail("store watermark", watermark_stmt_->sql);
  }
  exec("COMMIT");
  in_batch_ = false;
  pending_rows_ = 0;
  for (const auto& w : moved) moved_since_commit_[w.source] = w.committed_step;
}

std::vector<Watermark> Archive::commit() {
  require_writable("commit");
  commit_batch();
  std::vector<Watermark> out;
  for (const auto& [source, step] : moved_since_commit_) out.push_back({source, step});
  moved_since_commit_.clear();
  return out;
}

std::optional<std::uint64_t> Archive::committed_step(std::uint32_t source) const {
  return tracker_.committed_step(source);
}

std::vector<Watermark> Archive::watermarks() const { return tracker_.all(); }

// ---------------------------------------------------------------------------------------------------------------
// Reading.

namespace {
struct Query {
  sqlite3_stmt* s = nullptr;
  ~Query() { sqlite3_finalize(s); }
};
}  // namespace

#define FFSIM_ARCHIVE_PREPARE(Q, SQL) \
  Query Q;                            \
  if (sqlite3_prepare_v2(db_, (SQL).c_str(), -1, &Q.s, nullptr) != SQLITE_OK) fail("prepare", SQL)

namespace {
std::optional<std::int64_t> scalar_of(sqlite3_stmt* s) {
  if (sqlite3_step(s) != SQLITE_ROW || sqlite3_column_type(s, 0) == SQLITE_NULL) return std::nullopt;
  return sqlite3_column_int64(s, 0);
}
}  // namespace

std::optional<std::uint32_t> Archive::max_chief_epoch() const {
  const std::string sql = "SELECT MAX(epoch) FROM chief_assignment";
  FFSIM_ARCHIVE_PREPARE(q, sql);
  const auto v = scalar_of(q.s);
  if (!v) return std::nullopt;
  return static_cast<std::uint32_t>(*v);
}

std::optional<std::uint32_t> Archive::max_guidance_version() const {
  const std::string sql = "SELECT MAX(version) FROM guidance";
  FFSIM_ARCHIVE_PREPARE(q, sql);
  const auto v = scalar_of(q.s);
  if (!v) return std::nullopt;
  return static_cast<std::uint32_t>(*v);
}

std::optional<std::uint32_t> Archive::max_cmd_id() const {
  const std::string sql = "SELECT MAX(cmd_id) FROM command";
  FFSIM_ARCHIVE_PREPARE(q, sql);
  const auto v = scalar_of(q.s);
  if (!v) return std::nullopt;
  return static_cast<std::uint32_t>(*v);
}

namespace {
template <class T>
std::optional<T> read_sample(sqlite3_stmt* s) {
  if (sqlite3_step(s) != SQLITE_ROW) return std::nullopt;
  std::vector<Value> values;
  for (int i = 0; i < sqlite3_column_count(s); ++i) values.push_back(column_value(s, i));
  T sample{};
  columns::assign_values(sample, values);
  return sample;
}

std::string select_columns(const TableDef& t) {
  std::vector<std::string> names;
  for (const auto& c : t.columns) names.push_back(c.name);
  return join_names(names);
}
}  // namespace

std::optional<ChiefAssignment> Archive::last_chief_assignment(std::uint32_t formation_id) const {
  const auto& t = table_defs()[kChief];
  const std::string sql = "SELECT " + select_columns(t) + " FROM chief_assignment WHERE formation_id = ? " +
                          "ORDER BY epoch DESC LIMIT 1";
  FFSIM_ARCHIVE_PREPARE(q, sql);
  sqlite3_bind_int64(q.s, 1, formation_id);
  return read_sample<ChiefAssignment>(q.s);
}

std::optional<FormationGuidance> Archive::last_guidance(std::uint32_t sc_id) const {
  const auto& t = table_defs()[kGuidance];
  const std::string sql =
      "SELECT " + select_columns(t) + " FROM guidance WHERE sc_id = ? ORDER BY version DESC LIMIT 1";
  FFSIM_ARCHIVE_PREPARE(q, sql);
  sqlite3_bind_int64(q.s, 1, sc_id);
  return read_sample<FormationGuidance>(q.s);
}

std::map<std::string, std::int64_t> Archive::row_counts() const {
  std::map<std::string, std::int64_t> out;
  auto names = tables();
  names.push_back("run_info");
  names.push_back("archive_watermark");
  for (const auto& name : names) {
    const std::string sql = "SELECT COUNT(*) FROM " + name;
    FFSIM_ARCHIVE_PREPARE(q, sql);
    out[name] = scalar_of(q.s).value_or(0);
  }
  return out;
}

std::map<std::string, std::string> Archive::run_info() const {
  std::map<std::string, std::string> out;
  const std::string sql = "SELECT key, value FROM run_info";
  FFSIM_ARCHIVE_PREPARE(q, sql);
  while (sqlite3_step(q.s) == SQLITE_ROW) out[column_text(q.s, 0)] = column_text(q.s, 1);
  return out;
}

QueryResult Archive::query(const std::string& sql, std::size_t limit) const {
  const std::string word = first_word_upper(sql);
  if (word != "SELECT" && word != "WITH" && word != "VALUES") {
    throw InputError(fmt::format("archive {}: only SELECT queries are allowed, not '{}'", path_, word));
  }
  Query q;
  const char* tail = nullptr;
  if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &q.s, &tail) != SQLITE_OK) {
    throw InputError(fmt::format("archive {}: {}: {}", path_, sql, sqlite3_errmsg(db_)));
  }
  if (q.s == nullptr) throw InputError(fmt::format("archive {}: empty query", path_));
  if (tail && !is_space_or_semicolon(tail)) {
    throw InputError(fmt::format("archive {}: one statement per query", path_));
  }
  if (!sqlite3_stmt_readonly(q.s)) {
    throw InputError(fmt::format("archive {}: the query would write: {}", path_, sql));
  }
  QueryResult out;
  const int n = sqlite3_column_count(q.s);
  for (int i = 0; i < n; ++i) out.columns.emplace_back(sqlite3_column_name(q.s, i));
  for (;;) {
    const int rc = sqlite3_step(q.s);
    if (rc == SQLITE_DONE) break;
    if (rc != SQLITE_ROW)
      throw InputError(fmt::format("archive {}: {}: {}", path_, sql, sqlite3_errmsg(db_)));
    if (limit != 0 && out.rows.size() == limit) {
      out.truncated = true;
      break;
    }
    std::vector<std::string> row;
    row.reserve(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) row.push_back(column_text(q.s, i));
    out.rows.push_back(std::move(row));
  }
  return out;
}

std::string Archive::journal_mode() const {
  const std::string sql = "PRAGMA journal_mode";
  FFSIM_ARCHIVE_PREPARE(q, sql);
  if (sqlite3_step(q.s) != SQLITE_ROW) fail("step", sql);
  return column_text(q.s, 0);
}

std::string Archive::integrity_check() const {
  const std::string sql = "PRAGMA integrity_check";
  FFSIM_ARCHIVE_PREPARE(q, sql);
  std::string out;
  while (sqlite3_step(q.s) == SQLITE_ROW) {
    if (!out.empty()) out += '\n';
    out += column_text(q.s, 0);
  }
  return out;
}

// ---------------------------------------------------------------------------------------------------------------
// Digests.

std::string Archive::table_digest(const std::string& table) const {
  std::string sql;
  if (table == "run_info") {
    std::vector<std::string> quoted;
    for (const auto k : kRunInfoVolatile) {
      std::string q(1, '\'');
      q.append(k);
      q.push_back('\'');
      quoted.push_back(std::move(q));
    }
    sql = "SELECT key, value FROM run_info WHERE key NOT IN (" + join_names(quoted) + ") ORDER BY key";
  } else {
    const auto& defs = table_defs();
    const auto it =
        std::find_if(defs.begin(), defs.end(), [&](const TableDef& t) { return t.name == table; });
    if (it == defs.end()) throw InputError(fmt::format("archive {}: no table '{}' to digest", path_, table));
    sql = "SELECT " + select_columns(*it) + " FROM " + it->name + " ORDER BY " + join_names(it->key);
  }
  FFSIM_ARCHIVE_PREPARE(q, sql);
  Fnv1a h;
  h.add_text(table);
  const int n = sqlite3_column_count(q.s);
  for (int i = 0; i < n; ++i) h.add_text(sqlite3_column_name(q.s, i));
  int rc = 0;
  while ((rc = sqlite3_step(q.s)) == SQLITE_ROW) {
    for (int i = 0; i < n; ++i) {
      const int type = sqlite3_column_type(q.s, i);
      const auto tag = static_cast<unsigned char>(type);
      h.add(&tag, 1);
      if (type == SQLITE_INTEGER) {
        h.add_u64(static_cast<std::uint64_t>(sqlite3_column_int64(q.s, i)));
      } else if (type == SQLITE_FLOAT) {
        const double d = sqlite3_column_double(q.s, i);
        std::uint64_t bits = 0;
        std::memcpy(&bits, &d, sizeof bits);
        h.add_u64(bits);
      } else if (type != SQLITE_NULL) {
        h.add_text(std::string_view(static_cast<const char*>(sqlite3_column_blob(q.s, i)),
                                    static_cast<std::size_t>(sqlite3_column_bytes(q.s, i))));
      }
    }
  }
  if (rc != SQLITE_DONE) fail("digest", sql);
  return h.hex();
}

std::map<std::string, std::string> Archive::digest_all() const {
  std::map<std::string, std::string> out;
  for (const auto& name : tables()) out[name] = table_digest(name);
  out["run_info"] = table_digest("run_info");
  return out;
}

#undef FFSIM_ARCHIVE_PREPARE

}  // namespace ffsim::ground
