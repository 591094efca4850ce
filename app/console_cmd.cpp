// `ffsim console`: the operator console (DESIGN §6). Here its offline commands on a run's archive, through
// ground/console (ConsoleArchive): `archive query`, `export csv`, `export oem` and `plot`. The live commands
// (status, watch, chief assign, formation set, mode, events) are in console_live.cpp; both find their run
// through run_discovery.hpp.
//
// The archive: `--file PATH`; `--run ID_OR_DIR` (runs/<id>/run.json's "archive", runs under --runs-dir);
// neither: the newest run under --runs-dir. Bad input (a missing archive, no runs, an unknown dataset, bad
// SQL, a writing statement) is an InputError: exit code 2, the message naming the file and the problem.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include <fmt/core.h>
#include <spdlog/spdlog.h>
#include <nlohmann/json.hpp>

#include "app/cli.hpp"
#include "app/console_live.hpp"
#include "app/run_discovery.hpp"
#include "base/error.hpp"
#include "ground/console/console_archive.hpp"
#include "ground/console/query_format.hpp"

namespace ffsim::cli {
namespace {
namespace fs = std::filesystem;
namespace gc = ffsim::ground::console;

// Which archive a command reads.
struct ArchiveSource {
  std::string file;
  std::string run;
  std::string runs_dir = "runs";
};

struct QueryCmd {
  ArchiveSource src;
  std::string sql;
  std::size_t limit = 100;
  bool json = false;
};

struct CsvCmd {
  ArchiveSource src;
  std::vector<std::string> datasets;
  std::string out_dir;
  std::vector<std::uint32_t> sc_ids;
  std::optional<std::uint32_t> chief_id;
  bool lf = false;
  bool json = false;
};

struct OemCmd {
  ArchiveSource src;
  std::string out;
  std::vector<std::string> sources;
  std::vector<std::uint32_t> sc_ids;
  bool covariance = false;
  std::string originator = "FFSIM";
  bool json = false;
};

struct PlotCmd {
  ArchiveSource src;
  std::string out_dir;
  std::vector<std::string> kinds;
  std::vector<std::uint32_t> sc_ids;
  std::optional<std::uint32_t> chief_id;
  int width_px = 1280;
  int height_px = 960;
  std::string terminal = "pngcairo";
  bool json = false;
};

void add_archive_options(CLI::App* c, ArchiveSource& s) {
  auto* file = c->add_option("--file", s.file, "the archive file (SQLite) to read")->type_name("ARCHIVE");
  auto* run = c->add_option("--run", s.run, "a run: its id under --runs-dir, or its directory (run.json)")
                  ->type_name("ID|DIR");
  file->excludes(run);
  c->add_option("--runs-dir", s.runs_dir,
                "where `ffsim run` put its runs; with neither --file nor --run, the newest run "
                "there is read")
      ->capture_default_str();
}

// --sc 1 --sc 2, or --sc 1,2.
void add_sc_option(CLI::App* c, std::vector<std::uint32_t>& ids) {
  c->add_option("--sc", ids, "only these spacecraft (sc_id; repeat or comma-separate)")
      ->type_name("ID")
      ->expected(1)
      ->take_all()
      ->delimiter(',');
}

std::unique_ptr<gc::ConsoleArchive> open_archive(const ArchiveSource& s) {
  if (!s.file.empty()) {
    std::error_code ec;
    if (fs::is_directory(s.file, ec)) {
      throw InputError(
          fmt::format("--file {}: is a directory; name the archive file, or use --run {}", s.file, s.file));
    }
    return std::make_unique<gc::ConsoleArchive>(s.file);
  }
  const RunInfo run = s.run.empty() ? newest_run(s.runs_dir) : find_run(s.runs_dir, s.run);
  spdlog::info("console: run {} archive={}{}", run.id, run.archive, run.finished ? "" : " (not finished)");
  try {
    return std::make_unique<gc::ConsoleArchive>(run.archive);
  } catch (const InputError& e) {
    throw InputError(fmt::format("run {} ({}): {}", run.id, run.run_json.string(), e.what()));
  }
}

void print(const std::string& text) { std::fputs(text.c_str(), stdout); }

void print_notes(const std::vector<std::string>& notes) {
  for (const auto& n : notes) print(fmt::format("note: {}\n", n));
}

int run_query(const QueryCmd& o) {
  const auto archive = open_archive(o.src);
  const auto result = archive->query(o.sql, {o.limit});
  print(o.json ? gc::format_json(result) : gc::format_table(result));
  return kExitOk;
}

int run_export_csv(const CsvCmd& o) {
  const auto archive = open_archive(o.src);
  gc::CsvOptions opt;
  opt.datasets = o.datasets.empty() ? std::vector<std::string>{"all"} : o.datasets;
  opt.out_dir = o.out_dir;
  opt.sc_ids = o.sc_ids;
  opt.chief_id = o.chief_id;
  opt.crlf = !o.lf;
  const auto out = archive->export_csv(opt);
  if (o.json) {
    nlohmann::ordered_json j;
    j["archive"] = archive->path();
    j["files"] = nlohmann::ordered_json::array();
    for (const auto& f : out.files)
      j["files"].push_back({{"dataset", f.dataset}, {"path", f.path}, {"rows", f.rows}});
    print(j.dump() + "\n");
    return kExitOk;
  }
  std::size_t name_w = 0, path_w = 0;
  for (const auto& f : out.files) {
    name_w = std::max(name_w, f.dataset.size());
    path_w = std::max(path_w, f.path.size());
  }
  for (const auto& f : out.files)
    print(fmt::format("{:<{}}  {:<{}}  {:>7} rows\n", f.dataset, name_w, f.path, path_w, f.rows));
  print(fmt::format("{} file{} written to {}\n", out.files.size(), out.files.size() == 1 ? "" : "s",
                    o.out_dir));
  return kExitOk;
}

// Names → values, each once, in the order given; parse() throws InputError on an unknown name, so the
// values are checked before the archive is opened.
template <class Parse>
auto parse_unique(const std::vector<std::string>& names, Parse parse) {
  std::vector<decltype(parse(names.front()))> out;
  for (const auto& name : names) {
    const auto v = parse(name);
    if (std::find(out.begin(), out.end(), v) == out.end()) out.push_back(v);
  }
  return out;
}

int run_export_oem(const OemCmd& o) {
  gc::OemOptions opt;
  if (!o.sources.empty()) opt.sources = parse_unique(o.sources, gc::parse_oem_source);
  const auto archive = open_archive(o.src);
  opt.path = o.out;
  opt.sc_ids = o.sc_ids;
  opt.covariance = o.covariance;
  opt.originator = o.originator;
  const auto out = archive->export_oem(opt);
  if (o.json) {
    nlohmann::ordered_json j;
    j["archive"] = archive->path();
    j["path"] = out.path;
    j["segments"] = nlohmann::ordered_json::array();
    for (const auto& s : out.segments) {
      j["segments"].push_back({{"sc_id", s.sc_id},
                               {"source", gc::to_string(s.source)},
                               {"object_name", s.object_name},
                               {"lines", s.lines},
                               {"start_time", s.start_time},
                               {"stop_time", s.stop_time}});
    }
    j["notes"] = out.notes;
    print(j.dump() + "\n");
    return kExitOk;
  }
  for (const auto& s : out.segments) {
    print(fmt::format("sc {:<3} {:<5}  {:<12}  {:>6} lines  {} .. {}\n", s.sc_id, gc::to_string(s.source),
                      s.object_name, s.lines, s.start_time, s.stop_time));
  }
  print_notes(out.notes);
  print(fmt::format("{} segment{} written to {}\n", out.segments.size(), out.segments.size() == 1 ? "" : "s",
                    out.path));
  return kExitOk;
}

int run_plot(const PlotCmd& o) {
  gc::PlotOptions opt;
  if (!o.kinds.empty()) opt.kinds = parse_unique(o.kinds, gc::parse_plot_kind);
  const auto archive = open_archive(o.src);
  opt.out_dir = o.out_dir;
  opt.sc_ids = o.sc_ids;
  opt.chief_id = o.chief_id;
  opt.width_px = o.width_px;
  opt.height_px = o.height_px;
  opt.terminal = o.terminal;
  const auto out = archive->plot(opt);
  if (o.json) {
    nlohmann::ordered_json j;
    j["archive"] = archive->path();
    j["files"] = out.files;
    j["notes"] = out.notes;
    print(j.dump() + "\n");
    return kExitOk;
  }
  for (const auto& f : out.files) print(f + "\n");
  print_notes(out.notes);
  print(fmt::format("{} plot{} written to {}\n", out.files.size(), out.files.size() == 1 ? "" : "s",
                    o.out_dir));
  return kExitOk;
}
}  // namespace

void add_console_command(CLI::App& app) {
  auto* console =
      app.add_subcommand("console",
                         "the operator console: a live run (status, watch, chief, mode, formation) "
                         "and a run's archive (events, query, export, plot)");
  console->require_subcommand(1);
  console->footer(
      "The archive: --file PATH, or --run ID|DIR (runs/<id>/run.json), or by default the newest run under "
      "--runs-dir.\nThe live commands find the run's domain the same way (or --domain N) and need it "
      "running.");
  add_console_live_commands(console);

  // ---- archive query
  auto* archive = console->add_subcommand("archive", "read a run's archive");
  archive->require_subcommand(1);
  static QueryCmd query;
  auto* q =
      archive->add_subcommand("query", "one read-only SQL statement (SELECT, WITH, VALUES) on the archive");
  q->add_option("sql", query.sql,
                "the statement, e.g. \"SELECT sc_id, COUNT(*) FROM truth_state GROUP BY 1\"")
      ->required();
  q->add_option("--limit", query.limit, "rows printed at most (0: all)")
      ->capture_default_str()
      ->type_name("N");
  q->add_flag("--json", query.json, "one JSON object: columns, rows, row_count, truncated");
  add_archive_options(q, query.src);
  set_runner(q, [] { return run_query(query); });

  // ---- export csv | oem
  auto* exp = console->add_subcommand("export", "export a run's archive (CSV tables and series, CCSDS OEM)");
  exp->require_subcommand(1);
  static CsvCmd csv;
  auto* c = exp->add_subcommand("csv", "one <dataset>.csv per dataset (RFC 4180, header row first)");
  c->add_option("datasets", csv.datasets,
                "truth, nav, any archive table (housekeeping, nav_state, ...) or all (default: all)");
  c->add_option("--out", csv.out_dir, "output directory (created when missing)")
      ->required()
      ->type_name("DIR");
  add_sc_option(c, csv.sc_ids);
  c->add_option("--chief", csv.chief_id,
                "truth: relative states about this sc_id instead of the chief in force")
      ->type_name("ID");
  c->add_flag("--lf", csv.lf, "end records with LF instead of CRLF");
  c->add_flag("--json", csv.json, "list the files written as one JSON object");
  add_archive_options(c, csv.src);
  set_runner(c, [] { return run_export_csv(csv); });

  static OemCmd oem;
  auto* o =
      exp->add_subcommand("oem", "CCSDS OEM 2.0 (KVN) ephemeris: one segment per spacecraft and source");
  o->add_option("--out", oem.out, "the .oem file written (its directory must exist)")
      ->required()
      ->type_name("FILE");
  o->add_option("--source", oem.sources, "truth or nav (onboard absolute estimate); default both")
      ->type_name("SOURCE")
      ->expected(1)
      ->take_all()
      ->delimiter(',');
  add_sc_option(o, oem.sc_ids);
  o->add_flag("--covariance", oem.covariance, "nav: a COVARIANCE section from the onboard covariance");
  o->add_option("--originator", oem.originator, "ORIGINATOR of the header")->capture_default_str();
  o->add_flag("--json", oem.json, "list the segments written as one JSON object");
  add_archive_options(o, oem.src);
  set_runner(o, [] { return run_export_oem(oem); });

  // ---- plot
  static PlotCmd plot;
  auto* p = console->add_subcommand("plot", "PNG plots of a run (gnuplot): rel-traj, nav-error, fuel");
  p->add_option("--out", plot.out_dir, "output directory (created when missing)")
      ->required()
      ->type_name("DIR");
  p->add_option("--kind", plot.kinds, "rel-traj, nav-error or fuel; default all three")
      ->type_name("KIND")
      ->expected(1)
      ->take_all()
      ->delimiter(',');
  add_sc_option(p, plot.sc_ids);
  p->add_option("--chief", plot.chief_id,
                "rel-traj: positions about this sc_id instead of the chief in force")
      ->type_name("ID");
  p->add_option("--width", plot.width_px, "image width in px")
      ->capture_default_str()
      ->check(CLI::Range(16, 10000));
  p->add_option("--height", plot.height_px, "image height in px")
      ->capture_default_str()
      ->check(CLI::Range(16, 10000));
  p->add_option("--terminal", plot.terminal, "gnuplot terminal: pngcairo or png")
      ->capture_default_str()
      ->check(CLI::IsMember({"pngcairo", "png"}));
  p->add_flag("--json", plot.json, "list the files written as one JSON object");
  add_archive_options(p, plot.src);
  set_runner(p, [] { return run_plot(plot); });
}

}  // namespace ffsim::cli
