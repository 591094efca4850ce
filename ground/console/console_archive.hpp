#pragma once
// The operator console's offline commands on a finished run archive (DESIGN §6: "the console reads the
// archive (status history, CSV and CCSDS OEM export, PNG plots)"): read-only SQL queries, CSV export of
// tables and of truth/estimate series, CCSDS OEM 2.0 export of truth and the onboard absolute estimate, and
// PNG plots through gnuplot. The `ffsim console` CLI and the live (DDS) commands sit on top of this class.
//
// Every method reports bad input (a missing file, a file that is not an ffsim archive, an unknown table or
// dataset, bad SQL, an unusable output path) as ffsim::InputError (exit code 2) with a message naming the
// file and the problem; failures of the environment (a write error, gnuplot missing or failing) as
// ffsim::RuntimeError (exit code 1).
//
// Frames/units: ECI = EME2000, m and m/s in CSV (the archive's units, named in each column); km and km/s in
// OEM; LVLH of astro/frames/lvlh.hpp (x radial, y along-track, z orbit normal) about the chief; t in s past
// the scenario epoch (run_info.scenario `epoch_utc`, overrides applied).
//
// Thread safety: none; one ConsoleArchive per thread (each holds its own read-only SQLite connection).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ground/archive/archive.hpp"
#include "ground/console/archive_data.hpp"

namespace ffsim::ground::console {

// ---- query ---------------------------------------------------------------------------------------------
struct QueryOptions {
  std::size_t limit = 100;  // rows returned at most; 0: all (QueryResult::truncated says when more exist)
};

// ---- CSV -----------------------------------------------------------------------------------------------
// Datasets (one <name>.csv each, header row first, RFC 4180 quoting, CRLF records):
//   <table>    any archive table as stored (Archive::tables(), run_info, archive_watermark): every column in
//              schema order, rows by the table's UNIQUE key; NULL is an empty field, REAL the shortest
//              decimal that reads back as the same double.
//   truth      per sc_id and step (truth_state): t, epoch_utc, truth pos/vel ECI [m, m/s], mass_kg, and the
//              truth relative state in the LVLH of the chief in force (chief_assignment; CsvOptions::chief_id
//              fixes one): chief_id, rel_pos_lvlh_{x,y,z}_m, rel_vel_lvlh_{x,y,z}_mps (empty when the chief
//              or its truth is unknown).
//   nav        per sc_id and step (nav_state) the onboard estimates against the truth:
//              relative (about the estimate's own chief_id, its LVLH): est_rel_*, true_rel_*, err_rel_* =
//              est − true, err_rel_pos_m / err_rel_vel_mps (norms), sigma_rel_* (sqrt of the covariance
//              diagonal); empty when rel_valid = 0 or a truth row is missing;
//              absolute (ECI): est_abs_*, err_abs_*, err_abs_pos_m / err_abs_vel_mps, sigma_abs_*; empty when
//              abs_valid = 0.
//   all        every dataset above.
struct CsvOptions {
  std::vector<std::string> datasets;      // names above; at least one
  std::string out_dir;                    // created when missing
  std::vector<std::uint32_t> sc_ids;      // truth and nav: only these spacecraft (empty: all)
  std::optional<std::uint32_t> chief_id;  // truth: a fixed LVLH reference instead of the chief in force
  bool crlf = true;                       // RFC 4180 record separator; false: LF
};

struct CsvFile {
  std::string dataset;
  std::string path;
  std::size_t rows = 0;  // data rows, header not counted
};

struct CsvExport {
  std::vector<CsvFile> files;  // in the order requested
};

// ---- OEM -----------------------------------------------------------------------------------------------
// One CCSDS OEM 2.0 KVN file (oem.hpp): header CCSDS_OEM_VERS = 2.0, CREATION_DATE, ORIGINATOR; then per
// spacecraft (ascending sc_id) and per source one segment: META with a COMMENT naming the source, OBJECT_NAME
// (the scenario's spacecraft name), OBJECT_ID ("FFSIM-<sc_id>"), CENTER_NAME = EARTH, REF_FRAME = EME2000,
// TIME_SYSTEM = UTC, START_TIME/STOP_TIME = first/last data epoch; one data line per archived step
// ("epoch x y z vx vy vz", km and km/s, epoch = scenario epoch + t to the microsecond). Sources:
//   truth         truth_state (the world's truth);
//   nav_estimate  nav_state's onboard absolute estimate (abs_pos_eci_m, abs_vel_eci_mps), steps with
//                 abs_valid = 1 only; with `covariance`, a COVARIANCE section per data line from abs_cov
//                 (COV_REF_FRAME = EME2000, km², km²/s, km²/s²). A spacecraft without any valid absolute
//                 estimate gets its truth segment only, and OemExport::notes says so.
enum class OemSource { truth, nav_estimate };
std::string_view to_string(OemSource source);       // "truth", "nav"
OemSource parse_oem_source(std::string_view name);  // InputError for another name

struct OemOptions {
  std::string path;  // the .oem file written (its directory must exist)
  std::vector<OemSource> sources = {OemSource::truth, OemSource::nav_estimate};
  std::vector<std::uint32_t> sc_ids;  // empty: every spacecraft with truth or nav rows
  std::string originator = "FFSIM";
  std::string creation_date;  // empty: now (UTC)
  bool covariance = false;
};

struct OemSegmentInfo {
  std::uint32_t sc_id = 0;
  OemSource source = OemSource::truth;
  std::string object_name;
  std::size_t lines = 0;
  std::string start_time;
  std::string stop_time;
};

struct OemExport {
  std::string path;
  std::vector<OemSegmentInfo> segments;  // in file order
  std::vector<std::string> notes;  // e.g. "sc 3: nav_state holds no valid absolute estimate; truth only"
};

// ---- plots ---------------------------------------------------------------------------------------------
// PNG files written by gnuplot (a child process on a generated script and data files in a private temporary
// directory, removed afterwards):
//   relative_trajectory  rel_traj_lvlh.png: truth positions of each deputy in the LVLH of the chief in force
//                        (or PlotOptions::chief_id): x–y, z–y, z–x projections and a 3D view, in m.
//   nav_error            nav_error.png: per deputy, relative navigation error (nav_state rel_* − truth mapped
//                        to the estimate's chief LVLH) vs time: Δx, Δy, Δz [m] and ‖Δρ̇‖ [m/s].
//   fuel                 fuel.png: fuel_kg per spacecraft vs time (housekeeping).
// A plot with no data is skipped and named in PlotExport::notes.
enum class PlotKind { relative_trajectory, nav_error, fuel };
std::string_view to_string(PlotKind kind);        // "rel-traj", "nav-error", "fuel"
PlotKind parse_plot_kind(std::string_view name);  // InputError for another name

struct PlotOptions {
  std::string out_dir;  // created when missing
  std::vector<PlotKind> kinds = {PlotKind::relative_trajectory, PlotKind::nav_error, PlotKind::fuel};
  std::vector<std::uint32_t> sc_ids;      // only these spacecraft (empty: all)
  std::optional<std::uint32_t> chief_id;  // relative_trajectory: a fixed LVLH reference
  std::string gnuplot = "gnuplot";        // executable, looked up on PATH
  std::string terminal = "pngcairo";      // or "png" (libgd)
  int width_px = 1280;
  int height_px = 960;
  bool keep_work_dir = false;  // keep the generated script and data (PlotExport::work_dir)
};

struct PlotExport {
  std::vector<std::string> files;  // PNGs written
  std::vector<std::string> notes;  // plots skipped and why
  std::string work_dir;            // when kept
};

// ---- the archive ---------------------------------------------------------------------------------------
class ConsoleArchive {
 public:
  // Opens the file read-only (SQLITE_OPEN_READONLY, PRAGMA user_version checked, the data tables present).
  explicit ConsoleArchive(const std::string& path);
  ~ConsoleArchive();
  ConsoleArchive(const ConsoleArchive&) = delete;
  ConsoleArchive& operator=(const ConsoleArchive&) = delete;

  const std::string& path() const;
  const Archive& archive() const { return *archive_; }  // row_counts(), run_info(), …
  const RunContext& context() const { return context_; }

  // One read-only statement (SELECT, WITH or VALUES; Archive::query checks the first word, that it is a
  // single statement and sqlite3_stmt_readonly, on a connection opened read-only). InputError otherwise or
  // for bad SQL. Print it with format_table / format_json (query_format.hpp).
  QueryResult query(const std::string& sql, const QueryOptions& options = {}) const;

  static std::vector<std::string> csv_datasets();  // every name export_csv takes (without "all")
  CsvExport export_csv(const CsvOptions& options) const;
  OemExport export_oem(const OemOptions& options) const;
  PlotExport plot(const PlotOptions& options) const;

 private:
  std::vector<std::uint32_t> select_ids(const std::vector<std::uint32_t>& wanted, const char* what) const;
  CsvFile write_table_csv(const std::string& table, const std::string& path, bool crlf) const;
  CsvFile write_truth_csv(const CsvOptions& o, const std::string& path) const;
  CsvFile write_nav_csv(const CsvOptions& o, const std::string& path) const;

  std::unique_ptr<Archive> archive_;
  RunContext context_;
};

}  // namespace ffsim::ground::console
