#include "app/run_discovery.hpp"

#include <fstream>
#include <sstream>
#include <system_error>
#include <vector>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "base/error.hpp"

namespace ffsim::cli {
namespace fs = std::filesystem;

namespace {
constexpr const char* kRunJson = "run.json";

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(fmt::format("{}: cannot be read", file.string()));
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::map<std::string, int> int_map(const nlohmann::json& j, const char* key, const fs::path& file) {
  std::map<std::string, int> out;
  if (!j.contains(key)) return out;
  const auto& m = j.at(key);
  if (!m.is_object()) throw InputError(fmt::format("{}: \"{}\" is not an object", file.string(), key));
  for (const auto& [name, value] : m.items()) {
    if (!value.is_number_integer())
      throw InputError(fmt::format("{}: \"{}\".\"{}\" is not an integer", file.string(), key, name));
    out[name] = value.get<int>();
  }
  return out;
}
}  // namespace

RunInfo run_info(const fs::path& path) {
  std::error_code ec;
  const bool is_dir = fs::is_directory(path, ec);
  const fs::path file = is_dir ? path / kRunJson : path;
  if (!fs::is_regular_file(file, ec)) {
    throw InputError(is_dir
                         ? fmt::format("{}: no run.json (not a run directory of `ffsim run`)", path.string())
                         : fmt::format("{}: no such run directory or run.json", path.string()));
  }
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_text(file));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("{}: not a run.json: {}", file.string(), e.what()));
  }
  if (!j.is_object()) throw InputError(fmt::format("{}: not a run.json: not a JSON object", file.string()));

  RunInfo r;
  r.run_json = file;
  r.dir = file.parent_path();
  if (r.dir.empty()) r.dir = ".";
  r.id = j.value("id", std::string());
  if (r.id.empty()) r.id = fs::absolute(r.dir).lexically_normal().filename().string();
  if (!j.contains("domain") || !j.at("domain").is_number_unsigned())
    throw InputError(fmt::format("{}: no \"domain\" (a non-negative integer)", file.string()));
  r.domain = j.at("domain").get<std::uint32_t>();
  if (!j.contains("archive") || !j.at("archive").is_string() || j.at("archive").get<std::string>().empty())
    throw InputError(fmt::format("{}: no \"archive\" (the path of the run's archive)", file.string()));
  const fs::path archive = j.at("archive").get<std::string>();
  r.archive = (archive.is_absolute() ? archive : r.dir / archive).string();
  if (j.contains("scenario") && j.at("scenario").is_string())
    r.scenario = j.at("scenario").get<std::string>();
  r.pids = int_map(j, "pids", file);
  if (j.contains("launcher_pid") && j.at("launcher_pid").is_number_integer())
    r.launcher_pid = j.at("launcher_pid").get<int>();
  r.finished = j.contains("exit_codes");
  r.exit_codes = int_map(j, "exit_codes", file);
  return r;
}

RunInfo newest_run(const fs::path& runs_dir) {
  std::error_code ec;
  if (!fs::is_directory(runs_dir, ec)) {
    throw InputError(
        fmt::format("{}: no runs directory (start a run with `ffsim run`, or name one with "
                    "--runs-dir, --run or --file)",
                    runs_dir.string()));
  }
  struct Candidate {
    fs::file_time_type mtime;
    std::string id;
    fs::path dir;
  };
  std::vector<Candidate> found;
  fs::directory_iterator it(runs_dir, ec);
  if (ec) throw InputError(fmt::format("{}: cannot be listed: {}", runs_dir.string(), ec.message()));
  for (const auto& e : it) {
    std::error_code entry_ec;
    const std::string name = e.path().filename().string();
    if (name.starts_with(".") || !e.is_directory(entry_ec)) continue;
    const fs::path file = e.path() / kRunJson;
    if (!fs::is_regular_file(file, entry_ec)) continue;  // no run.json: a run refused before it started
    const auto mtime = fs::last_write_time(file, entry_ec);
    if (entry_ec) continue;
    found.push_back({mtime, name, e.path()});
  }
  if (found.empty()) {
    throw InputError(fmt::format("{}: no runs found (no {}/*/run.json; start one with `ffsim run`)",
                                 runs_dir.string(), runs_dir.string()));
  }
  const Candidate* newest = &found.front();
  for (const auto& c : found) {
    if (c.mtime > newest->mtime || (c.mtime == newest->mtime && c.id > newest->id)) newest = &c;
  }
  return run_info(newest->dir);
}

RunInfo find_run(const fs::path& runs_dir, const std::string& id_or_dir) {
  if (id_or_dir.empty()) throw InputError("--run: empty run id");
  std::error_code ec;
  const fs::path given = id_or_dir;
  if (fs::exists(given, ec)) return run_info(given);
  const fs::path dir = runs_dir / id_or_dir;
  if (fs::is_directory(dir, ec)) return run_info(dir);
  throw InputError(
      fmt::format("--run {}: no such run (neither a directory nor {})", id_or_dir, dir.string()));
}

}  // namespace ffsim::cli
