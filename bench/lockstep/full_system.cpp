#include "bench/lockstep/full_system.hpp"

#include <signal.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/core.h>
#include <spdlog/spdlog.h>
#include <sqlite3.h>
#include <yaml-cpp/yaml.h>
#include <nlohmann/json.hpp>

#include "base/error.hpp"
#include "base/exit_codes.hpp"
#include "base/logging.hpp"
#include "base/stop_signals.hpp"
#include "services/scenario/scenario.hpp"

namespace ffsim::bench {
namespace {
namespace fs = std::filesystem;

// The launcher's progress line when its stderr is not a terminal: "progress step=<k+1>/<steps> ...", printed
// after step k for k a multiple of 600 and for the last step (app/run_cmd.cpp).
bool parse_progress(const std::string& line, std::uint64_t& k) {
  unsigned long long done = 0, steps = 0;
  if (std::sscanf(line.c_str(), "progress step=%llu/%llu", &done, &steps) != 2 || done == 0) return false;
  k = done - 1;
  return true;
}

// runs/<id>/run.json of the one run in `runs_dir`.
std::optional<nlohmann::ordered_json> load_run_json(const fs::path& runs_dir) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(runs_dir, ec)) {
    if (!e.is_directory() || e.path().filename().string().starts_with(".")) continue;
    std::ifstream in(e.path() / "run.json");
    if (!in) continue;
    auto j = nlohmann::ordered_json::parse(in, nullptr, false);
    if (j.is_object() && j.contains("pids")) return j;
  }
  return std::nullopt;
}

// The launcher's children left running after the launcher itself is gone (it was SIGKILLed, or it left them):
// by pid, and only when that pid still runs a command line naming our own work directory — no one else's.
void kill_orphans(const std::vector<std::pair<std::string, pid_t>>& members, const std::string& work_dir) {
  for (const auto& [name, pid] : members) {
    std::ifstream in(fmt::format("/proc/{}/cmdline", pid), std::ios::binary);
    const std::string cmdline((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (cmdline.empty() || cmdline.find(work_dir) == std::string::npos) continue;
    spdlog::warn("stopping {} pid={} left behind by ffsim run", name, pid);
    ::kill(pid, SIGKILL);
  }
}

class Db {
 public:
  explicit Db(const std::string& path) {
    if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
      const std::string msg = db_ ? sqlite3_errmsg(db_) : "out of memory";
      sqlite3_close(db_);
      throw RuntimeError(fmt::format("cannot open archive {}: {}", path, msg));
    }
  }
  ~Db() { sqlite3_close(db_); }
  Db(const Db&) = delete;
  Db& operator=(const Db&) = delete;

  double scalar(const std::string& sql) {
    sqlite3_stmt* st = nullptr;
    if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &st, nullptr) != SQLITE_OK)
      throw RuntimeError(fmt::format("archive query '{}': {}", sql, sqlite3_errmsg(db_)));
    double v = 0.0;
    if (sqlite3_step(st) == SQLITE_ROW) v = sqlite3_column_double(st, 0);
    sqlite3_finalize(st);
    return v;
  }

 private:
  sqlite3* db_ = nullptr;
};

// Samples written over the run, per topic. Measured where the archive keeps one row per sample; SensorFrame
// and Actuation (never archived) from the archived live set of every step, one each per live spacecraft;
// GroundStep, ArchiveWatermark and Ready from the protocol (README: decision and commit periods).
// NavState goes to every peer and the ground, or (the deputies read only the chief's, DESIGN §4) the
// chief's to every peer and the ground and a deputy's to the ground alone.
std::vector<TopicCount> count_samples(const std::string& archive, std::uint32_t n, bool every_peer,
                                      std::uint64_t steps, std::uint64_t decision_period,
                                      std::uint64_t commit_period, std::uint64_t& archived_steps) {
  Db db(archive);
  archived_steps = static_cast<std::uint64_t>(db.scalar("SELECT COUNT(*) FROM step_status"));
  const double live = db.scalar("SELECT COALESCE(SUM(json_array_length(live_ids)), 0) FROM step_status");
  const int ni = static_cast<int>(n);
  const auto measured = [](const char* table) { return fmt::format("measured: rows of {}", table); };
  std::vector<TopicCount> t;
  t.push_back({"ffsim/sim/sensors", "world", live, 1, "measured live set: Σ_k |step_status.live_ids|"});
  t.push_back({"ffsim/sim/truth", "world", db.scalar("SELECT COUNT(DISTINCT step) FROM truth_state"), 1,
               "measured: steps of truth_state (one TruthFrame per step)"});
  t.push_back({"ffsim/sim/step_status", "world", static_cast<double>(archived_steps), ni + 1,
               measured("step_status")});
  const double nav_rows = db.scalar("SELECT COUNT(*) FROM nav_state");
  const double chief_rows = db.scalar(
      "SELECT COUNT(*) FROM nav_state n JOIN housekeeping h ON h.sc_id = n.sc_id AND h.step = n.step "
      "WHERE h.role = 1");
  t.push_back({"ffsim/formation/nav (chief)", "spacecraft", chief_rows, ni,
               "measured: rows of nav_state whose housekeeping row has role chief"});
  t.push_back({"ffsim/formation/nav (deputies)", "spacecraft", nav_rows - chief_rows, every_peer ? ni : 1,
               every_peer ? "measured: the other rows of nav_state (every peer reads them)"
                          : "measured: the other rows of nav_state (the ground alone reads them)"});
  t.push_back({"ffsim/tm/housekeeping", "spacecraft", db.scalar("SELECT COUNT(*) FROM housekeeping"), 1,
               measured("housekeeping")});
  t.push_back({"ffsim/tm/maneuver", "spacecraft", db.scalar("SELECT COUNT(*) FROM maneuver"), 1,
               measured("maneuver")});
  t.push_back(
      {"ffsim/sim/actuation", "spacecraft", live, 1, "measured live set: Σ_k |step_status.live_ids|"});
  t.push_back(
      {"ffsim/sim/ground_step", "ground",
       decision_period ? std::ceil(static_cast<double>(steps) / static_cast<double>(decision_period)) : 0.0,
       1, "derived: one per decision step (k % decision_period_steps == 0)"});
  t.push_back({"ffsim/ground/watermark", "ground",
               commit_period
                   ? std::floor(static_cast<double>(steps) / static_cast<double>(commit_period)) * (n + 1)
                   : 0.0,
               0, "derived: about one per source (N spacecraft + world) per commit_period_steps"});
  t.push_back({"ffsim/ground/chief", "ground", db.scalar("SELECT COUNT(*) FROM chief_assignment"), ni + 1,
               measured("chief_assignment")});
  t.push_back({"ffsim/ground/guidance", "ground", db.scalar("SELECT COUNT(*) FROM guidance"), ni + 1,
               measured("guidance")});
  t.push_back({"ffsim/sim/ready", "members", static_cast<double>(n + 1), 1, "derived: once per member"});
  return t;
}

}  // namespace

double FullResult::samples_per_step() const {
  double sum = 0.0;
  for (const auto& t : topics) sum += t.samples;
  return archived_steps ? sum / static_cast<double>(archived_steps) : 0.0;
}

double FullResult::deliveries_per_step() const {
  double sum = 0.0;
  for (const auto& t : topics) sum += t.samples * t.remote_readers;
  return archived_steps ? sum / static_cast<double>(archived_steps) : 0.0;
}

double write_scenario(const std::string& base, std::uint32_t spacecraft, const std::string& path) {
  YAML::Node doc;
  try {
    doc = YAML::LoadFile(base);
  } catch (const YAML::Exception& e) {
    throw InputError(fmt::format("{}: {}", base, e.what()));
  }
  doc["name"] = fmt::format("lockstep-bench-{}", spacecraft);
  doc["dt_s"] = 1;
  doc["nav"]["filter"] = "ekf";
  doc["formation"]["geometry"] = "pco";
  doc["initial_chief_id"] = 1;
  YAML::Node list(YAML::NodeType::Sequence);
  YAML::Node chief;
  chief["sc_id"] = 1;
  chief["name"] = "chief";  // no slot: on the reference orbit
  list.push_back(chief);
  for (std::uint32_t i = 1; i < spacecraft; ++i) {
    YAML::Node d;
    d["sc_id"] = i + 1;
    d["name"] = fmt::format("deputy-{}", i);
    d["slot"]["alpha0_deg"] = 360.0 * (i - 1) / (spacecraft - 1);
    list.push_back(d);
  }
  doc["spacecraft"] = list;
  YAML::Emitter out;
  out << doc;
  std::ofstream f(path);
  f << "# generated by ffsim-lockstep-bench from " << base << "\n" << out.c_str() << "\n";
  if (!f) throw RuntimeError(fmt::format("cannot write {}", path));
  return doc["dt_s"].as<double>();
}

FullResult measure_full_system(const FullRun& run) {
  FullResult r;
  const fs::path dir = run.work_dir;
  const auto scenario = (dir / fmt::format("lockstep-{}.yaml", run.spacecraft)).string();
  r.dt_s = write_scenario(run.base_scenario, run.spacecraft, scenario);
  r.run_steps = run.window_steps + run.tail_steps;
  const auto resolved = scenario::load_scenario(scenario);
  if (!resolved) throw InputError(resolved.error().message);
  const std::uint64_t decision_period = resolved->ground.decision_period_steps;
  const std::uint64_t commit_period = resolved->recorder.commit_period_steps;
  const bool every_peer = scenario::reads_every_peer(resolved->nav, resolved->spacecraft.size() - 1);
  const fs::path runs = dir / "runs";
  fs::create_directories(runs);

  std::vector<Child> children;
  std::vector<std::pair<std::string, pid_t>> members;
  struct Guard {
    std::vector<Child>& c;
    std::vector<std::pair<std::string, pid_t>>& members;
    const std::string& work_dir;
    ~Guard() {
      // SIGTERM makes the launcher stop its own children (it waits for them); what is left after 20 s goes.
      stop_children(c, std::chrono::seconds(20));
      kill_orphans(members, work_dir);
    }
  } guard{children, members, run.work_dir};

  const double cpu0 = children_cpu_s();
  const auto t0 = Clock::now();
  children.push_back(
      spawn_child("ffsim run",
                  {run.ffsim_exe, "--log-level", run.log_level, "run", scenario, "--json", "--set",
                   fmt::format("duration_s={}", static_cast<double>(r.run_steps) * r.dt_s), "--domain",
                   std::to_string(run.domain), "--runs-dir", runs.string()},
                  true, true));
  Child& launcher = children.front();

  std::vector<pid_t> pids;  // the DDS processes in run.json order, then the launcher
  std::vector<Snapshot> marks;
  std::string out_text;
  std::vector<std::string> last_errors;
  std::string archive;
  const std::atomic<bool>& interrupted = ffsim::install_stop_signals();
  const auto deadline = t0 + std::chrono::milliseconds(static_cast<long>(run.timeout_s * 1000));
  while (!reap_exited(children) || launcher.out_fd >= 0 || launcher.err_fd >= 0) {
    for (const auto& line : read_lines(children, std::chrono::milliseconds(20))) {
      if (line.is_stdout) {
        out_text += line.text + "\n";
        continue;
      }
      std::uint64_t k = 0;
      if (!parse_progress(line.text, k)) {
        last_errors.push_back(line.text);
        if (last_errors.size() > 20) last_errors.erase(last_errors.begin());
        spdlog::debug("ffsim run: {}", line.text);
        continue;
      }
      if (pids.empty()) {
        // run.json is written before the first step, so it is complete by the first progress line.
        const auto j = load_run_json(runs);
        if (!j) throw RuntimeError("ffsim run wrote no run.json");
        archive = (*j)["archive"].get<std::string>();
        members.clear();
        for (const auto& [name, pid] : (*j)["pids"].items()) {
          members.emplace_back(name, pid.get<pid_t>());
          r.m.names.push_back(name);
          pids.push_back(pid.get<pid_t>());
        }
        pids.push_back(launcher.pid);
      }
      // Not the last step: its line may come after some member has already left.
      if (k + 1 < r.run_steps) marks.push_back(take_snapshot(k, line.at, pids));
    }
    if (members.empty()) {  // early, so that an orphan could be found even if no step is ever done
      if (const auto j = load_run_json(runs))
        for (const auto& [name, pid] : (*j)["pids"].items()) members.emplace_back(name, pid.get<pid_t>());
    }
    if (interrupted) throw RuntimeError("interrupted");
    if (Clock::now() > deadline) throw RuntimeError(fmt::format("ffsim run exceeded {} s", run.timeout_s));
  }
  r.m.total_wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  r.whole_run_cpu_s = children_cpu_s() - cpu0;
  const int code = exit_code(launcher);
  if (code != 0) {
    std::string tail;
    for (const auto& e : last_errors) tail += "\n  " + e;
    throw RuntimeError(
        fmt::format("ffsim run exited with {} (N = {}); its last lines:{}", code, run.spacecraft, tail));
  }
  std::istringstream out_lines(out_text);
  for (std::string line; std::getline(out_lines, line);) {
    const auto j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_object() && j.contains("wall_s")) r.launcher_wall_s = j["wall_s"].get<double>();
  }
  if (marks.size() < 2)
    throw RuntimeError(
        fmt::format("ffsim run printed {} progress lines inside the run; need 2", marks.size()));
  fill_window(r.m, marks.front(), marks.back());
  const std::size_t li = r.m.names.size();
  if (marks.front().cpu_s[li] && marks.back().cpu_s[li])
    r.launcher_cpu_s = *marks.back().cpu_s[li] - *marks.front().cpu_s[li];
  r.topics = count_samples(archive, run.spacecraft, every_peer, r.run_steps, decision_period, commit_period,
                           r.archived_steps);
  if (r.archived_steps != r.run_steps)
    spdlog::warn("N={}: archive holds {} steps of {}", run.spacecraft, r.archived_steps, r.run_steps);
  return r;
}

}  // namespace ffsim::bench
