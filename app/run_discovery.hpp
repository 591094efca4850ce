#pragma once
// Finding a run that `ffsim run` started or finished, from its runs/<id>/run.json (written at start with
// the domain, the archive and the pids; rewritten at the end with the exit codes). The console uses it to
// find its archive (offline commands) and its domain (live commands): a run named by id or directory, or,
// when none is named, the newest run under the runs directory.
//
// Every failure is bad input (ffsim::InputError, exit code 2) with a message naming the directory or file
// and the problem: no runs directory, no run under it, no run.json, a run.json that is not JSON or lacks
// "domain" or "archive".
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>

namespace ffsim::cli {

struct RunInfo {
  std::string id;                         // run.json "id" (the directory name when absent)
  std::filesystem::path dir;              // runs/<id>/
  std::filesystem::path run_json;         // runs/<id>/run.json
  std::uint32_t domain = 0;               // the run's DDS domain
  std::string archive;                    // SQLite archive; a relative path is taken from `dir`
  std::string scenario;                   // the scenario file the run was started on (may be empty)
  std::map<std::string, int> pids;        // process name ("ground", "sc-1", "world") → pid
  std::optional<int> launcher_pid;        // the `ffsim run` process
  std::map<std::string, int> exit_codes;  // process name → exit code; filled when the run has ended
  bool finished = false;                  // run.json holds "exit_codes" (written when the run ended)
};

// The run of a directory (runs/<id>/) or of its run.json file.
RunInfo run_info(const std::filesystem::path& path);

// The run whose run.json was written last (modification time; a tie goes to the greater id, ids being
// UTC timestamps) among runs_dir/*/run.json. Directories without a run.json (a run refused before start)
// and hidden ones (.locks) are skipped.
RunInfo newest_run(const std::filesystem::path& runs_dir);

// `--run ID_OR_DIR`: an existing directory or run.json path as given, otherwise runs_dir/<id>.
RunInfo find_run(const std::filesystem::path& runs_dir, const std::string& id_or_dir);

}  // namespace ffsim::cli
