// `ffsim console` live commands (DESIGN §6): the operator's view of a running formation and its requests to
// the ground, each its own short-lived participant (identity ffsim:console=<pid>, a tool id 100..119).
//
//   status [--json]        one table from the telemetry on the bus: the latest Housekeeping of every
//                          spacecraft (transient-local, so it is there on joining) and the world's live set
//   watch                  status again every --interval seconds (--count N refreshes, 0: until Ctrl-C)
//   chief assign ID        an OperatorRequest to the ground; it is carried out at the ground's next decision
//   mode ID safe|keep|standby   step and answered with an OperatorReply (status, effective step, text)
//   formation set OPTIONS
//   events                 the run's event table, from its archive (live or finished)
//
// The run: --domain N, or the domain of --run ID|DIR, or of the newest run under --runs-dir. The request's
// text is parsed here first with the ground's own parser (ground/policy/operator_command.hpp), so bad input
// is refused with exit code 2 before anything joins the bus. A request the ground refuses exits 1.
#include "app/console_live.hpp"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

#include <fmt/core.h>
#include <spdlog/spdlog.h>
#include <nlohmann/json.hpp>

#include "app/run_discovery.hpp"
#include "base/error.hpp"
#include "ground/console/console_archive.hpp"
#include "ground/console/query_format.hpp"
#include "ground/policy/operator_command.hpp"
#include "services/bus/endpoint.hpp"
#include "services/bus/participant.hpp"

namespace ffsim::cli {
namespace {
using Clock = std::chrono::steady_clock;

struct LiveSource {
  DdsOptions dds;  // dds.domain 0: not given (runs take domains 1…100)
  std::string run;
  std::string runs_dir = "runs";
  double timeout_s = 10.0;
};

void add_live_options(CLI::App* c, LiveSource& s) {
  auto* domain = c->add_option("--domain", s.dds.domain, "the run's DDS domain (default: from its run.json)")
                     ->check(CLI::Range(1, 100));
  auto* run = c->add_option("--run", s.run, "a run: its id under --runs-dir, or its directory (run.json)")
                  ->type_name("ID|DIR");
  domain->excludes(run);
  c->add_option("--runs-dir", s.runs_dir, "where `ffsim run` put its runs; default: the newest run there")
      ->capture_default_str();
  c->add_option("--qos", s.dds.qos_file, "Fast DDS XML profiles layered over ffsim's QoS table")
      ->check(CLI::ExistingFile);
  c->add_flag("--multi-host", s.dds.multi_host, "allow transports off loopback (multihost profile)");
  c->add_option("--timeout", s.timeout_s, "seconds to wait for the run's telemetry or the ground's reply")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
}

std::uint32_t resolve_domain(const LiveSource& s) {
  if (s.dds.domain != 0) return s.dds.domain;
  const RunInfo run = s.run.empty() ? newest_run(s.runs_dir) : find_run(s.runs_dir, s.run);
  if (run.finished) {
    throw InputError(
        fmt::format("run {} has finished ({}); its archive {} answers `ffsim console events` and "
                    "`archive query`",
                    run.id, run.run_json.string(), run.archive));
  }
  spdlog::info("console: run {} on domain {}", run.id, run.domain);
  return run.domain;
}

bus::ParticipantOptions console_participant(const LiveSource& s) {
  bus::ParticipantOptions p;
  p.domain_id = resolve_domain(s);
  p.participant_id = s.dds.participant_id >= 0 ? s.dds.participant_id : tool_participant_id();
  p.identity = {bus::ParticipantKind::console, static_cast<std::uint32_t>(::getpid())};
  p.multi_host = s.dds.multi_host;
  p.qos_file = s.dds.qos_file;
  return p;
}

void print(const std::string& text) {
  std::fputs(text.c_str(), stdout);
  std::fflush(stdout);
}

// ---- status / watch ---------------------------------------------------------------------------------------
struct StatusCmd {
  LiveSource src;
  bool json = false;
  double interval_s = 1.0;
  int count = 0;
};

std::string mode_text(std::uint8_t mode) {  // Housekeeping.mode (MODE_*) in the console's words
  return std::string(ground::mode_name(static_cast<ground::SpacecraftMode>(mode)));
}

// What the bus says now: the latest Housekeeping per spacecraft and the world's last StepStatus.
class FormationView {
 public:
  explicit FormationView(bus::Participant& participant)
      : hk_(
            participant, bus::topic::housekeeping,
            [this](const ffsim::Housekeeping& hk, const bus::SampleOrigin& origin) {
              if (!bus::spoken_by(origin, bus::ParticipantKind::spacecraft, hk.sc_id())) return;
              std::lock_guard lock(mutex_);
              auto& slot = latest_[hk.sc_id()];
              if (!slot || slot->step() <= hk.step()) slot = hk;
              cv_.notify_all();
            },
            // Volatile: the live stream only. As a transient-local late joiner the console first got each
            // writer's 256-sample backlog, and one writer's live samples were seen to lag seconds behind it.
            bus::EndpointOptions{"", bus::QosRow::lockstep}),
        status_(participant, bus::topic::step_status,
                [this](const ffsim::StepStatus& st, const bus::SampleOrigin& origin) {
                  if (!bus::spoken_by(origin, bus::ParticipantKind::world, 0)) return;
                  std::lock_guard lock(mutex_);
                  status_sample_ = st;
                  cv_.notify_all();
                }) {}

  // Waits until a StepStatus came and every live spacecraft has reported its Housekeeping of that step or
  // the one before (samples of different writers arrive in no particular order).
  bool wait_complete(Clock::time_point until) {
    std::unique_lock lock(mutex_);
    return cv_.wait_until(lock, until, [&] {
      if (!status_sample_) return false;
      for (auto id : status_sample_->live_ids()) {
        const auto it = latest_.find(id);
        if (it == latest_.end() || it->second->step() + 1 < status_sample_->step()) return false;
      }
      return true;
    });
  }

  nlohmann::ordered_json snapshot() const {
    std::lock_guard lock(mutex_);
    nlohmann::ordered_json j;
    j["step"] = status_sample_ ? status_sample_->step() : 0;
    j["t_s"] = status_sample_ ? status_sample_->t() : 0.0;
    j["spacecraft"] = nlohmann::ordered_json::array();
    auto rows = latest_;  // dropped before we joined: a row without telemetry
    if (status_sample_)
      for (const auto& d : status_sample_->dropped())
        if (d.kind() == bus::to_wire(bus::ParticipantKind::spacecraft)) rows.try_emplace(d.id());
    for (const auto& [id, hk] : rows) {
      bool live = true;
      if (status_sample_) {
        const auto& ids = status_sample_->live_ids();
        live = std::find(ids.begin(), ids.end(), id) != ids.end();
      }
      nlohmann::ordered_json s;
      s["sc_id"] = id;
      if (!hk) {
        s["state"] = "dropped";
        j["spacecraft"].push_back(s);
        continue;
      }
      s["role"] = hk->role() == ffsim::ROLE_CHIEF ? "chief" : "deputy";
      s["mode"] = mode_text(hk->mode());
      s["state"] = live ? "live" : "dropped";
      s["fuel_kg"] = hk->fuel_kg();
      s["dv_used_mps"] = hk->dv_used_mps();
      s["nav_sigma_pos_m"] = hk->nav_sigma_pos_m();
      s["last_step"] = hk->step();
      s["chief_id"] = hk->chief_id();
      s["chief_epoch"] = hk->chief_epoch();
      s["guidance_version"] = hk->guidance_version();
      s["rejected_count"] = hk->rejected_count();
      j["spacecraft"].push_back(s);
    }
    return j;
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::map<std::uint32_t, std::optional<ffsim::Housekeeping>> latest_;
  std::optional<ffsim::StepStatus> status_sample_;
  bus::Reader<ffsim::Housekeeping> hk_;
  bus::Reader<ffsim::StepStatus> status_;
};

std::string status_table(const nlohmann::ordered_json& j) {
  std::string out =
      fmt::format("step {}  t = {:.1f} s\n", j["step"].get<std::uint64_t>(), j["t_s"].get<double>());
  out += fmt::format("{:>5}  {:<6}  {:<13}  {:<7}  {:>9}  {:>10}  {:>9}  {:>9}\n", "SC", "ROLE", "MODE",
                     "STATE", "FUEL kg", "Δv m/s", "NAV σ m", "LAST STEP");
  for (const auto& s : j["spacecraft"]) {
    if (!s.contains("role")) {
      out += fmt::format("{:>5}  {:<6}  {:<13}  {:<7}  (no telemetry since the console joined)\n",
                         s["sc_id"].get<std::uint32_t>(), "-", "-", s["state"].get<std::string>());
      continue;
    }
    out += fmt::format("{:>5}  {:<6}  {:<13}  {:<7}  {:>9.4f}  {:>10.5f}  {:>9.3f}  {:>9}\n",
                       s["sc_id"].get<std::uint32_t>(), s["role"].get<std::string>(),
                       s["mode"].get<std::string>(), s["state"].get<std::string>(),
                       s["fuel_kg"].get<double>(), s["dv_used_mps"].get<double>(),
                       s["nav_sigma_pos_m"].get<double>(), s["last_step"].get<std::uint64_t>());
  }
  return out;
}

int run_status(const StatusCmd& o, bool watch, const std::atomic<bool>& stop) {
  const auto po = console_participant(o.src);
  bus::Participant participant(po);
  FormationView view(participant);
  const auto wait =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.src.timeout_s));
  if (!view.wait_complete(Clock::now() + wait)) {
    throw RuntimeError(fmt::format("no telemetry from the run on domain {} within {} s (is it running?)",
                                   po.domain_id, o.src.timeout_s));
  }
  const bool tty = ::isatty(STDOUT_FILENO) != 0;
  for (int shown = 0;;) {
    const auto j = view.snapshot();
    if (o.json) {
      print(j.dump() + "\n");
    } else {
      print(std::string(watch && tty ? "\x1b[H\x1b[2J" : "") + status_table(j));
    }
    ++shown;
    if (!watch || (o.count > 0 && shown >= o.count)) break;
    const auto next = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                         std::chrono::duration<double>(o.interval_s));
    while (Clock::now() < next && !stop) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (stop) break;
  }
  return kExitOk;
}

// ---- requests to the ground -------------------------------------------------------------------------------
struct RequestCmd {
  LiveSource src;
  std::vector<std::string> words;  // the command line after the verb's own words
  bool json = false;
};

int run_request(const RequestCmd& o, const std::string& line) {
  const auto parsed = ground::parse_operator_command(line);
  if (!parsed) throw InputError(parsed.error().message);
  const std::string text = ground::to_text(*parsed);
  if (text.size() > 255)
    throw InputError(fmt::format("command too long ({} characters, 255 at most)", text.size()));

  const auto po = console_participant(o.src);
  bus::Participant participant(po);
  const auto console_id = static_cast<std::uint32_t>(::getpid());
  const std::uint32_t request_id = 1;
  std::mutex mutex;
  std::condition_variable cv;
  std::optional<ffsim::OperatorReply> answer;
  bus::Reader<ffsim::OperatorReply> reply_reader(
      participant, bus::topic::console_reply,
      [&](const ffsim::OperatorReply& r, const bus::SampleOrigin& origin) {
        if (!bus::spoken_by(origin, bus::ParticipantKind::ground, 0) || r.console_id() != console_id ||
            r.request_id() != request_id)
          return;
        std::lock_guard lock(mutex);
        answer = r;
        cv.notify_all();
      });
  bus::Writer<ffsim::OperatorRequest> request_writer(participant, bus::topic::console_request);
  const auto wait = std::chrono::milliseconds(static_cast<int>(o.src.timeout_s * 1000));
  // Both are volatile: the ground must hear us and we it before the request goes out.
  if (request_writer.wait_for_matched(1, wait) < 1 || reply_reader.wait_for_matched(1, wait) < 1) {
    throw RuntimeError(
        fmt::format("no ground on domain {} within {} s (is the run going?)", po.domain_id, o.src.timeout_s));
  }
  ffsim::OperatorRequest r;
  r.console_id(console_id);
  r.request_id(request_id);
  r.verb(ground::verb_of(*parsed));
  r.text(text);
  request_writer.write(r);
  std::unique_lock lock(mutex);
  if (!cv.wait_for(lock, wait, [&] { return answer.has_value(); })) {
    throw RuntimeError(fmt::format("no reply from the ground within {} s to '{}'", o.src.timeout_s, text));
  }
  static constexpr const char* kStatus[] = {"ok", "rejected", "error"};
  const char* status = answer->status() < std::size(kStatus) ? kStatus[answer->status()] : "unknown";
  if (o.json) {
    nlohmann::ordered_json j;
    j["request"] = text;
    j["status"] = status;
    j["effective_step"] = answer->effective_step();
    j["text"] = answer->text().to_string();
    print(j.dump() + "\n");
  } else if (answer->status() == ffsim::REPLY_OK) {
    print(fmt::format("{}: ok, effective at step {}: {}\n", text, answer->effective_step(), answer->text()));
  } else {
    print(fmt::format("{}: {}: {}\n", text, status, answer->text()));
  }
  if (answer->status() == ffsim::REPLY_ERROR) return kExitBadInput;
  return answer->status() == ffsim::REPLY_OK ? kExitOk : kExitFailed;
}

std::string joined(const std::string& head, const std::vector<std::string>& words) {
  std::string line = head;
  for (const auto& w : words) line += " " + w;
  return line;
}

// ---- events -----------------------------------------------------------------------------------------------
struct EventsCmd {
  std::string file;
  std::string run;
  std::string runs_dir = "runs";
  std::size_t limit = 0;
  std::string kind;
  bool json = false;
};

int run_events(const EventsCmd& o) {
  std::string path = o.file;
  if (path.empty()) {
    const RunInfo run = o.run.empty() ? newest_run(o.runs_dir) : find_run(o.runs_dir, o.run);
    path = run.archive;
  }
  ground::console::ConsoleArchive archive(path);
  for (char c : o.kind)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_'))
      throw InputError(fmt::format("--kind '{}': an event kind is letters, digits and _", o.kind));
  std::string sql = "SELECT step, t, source, kind, detail FROM event";
  if (!o.kind.empty()) sql += " WHERE kind = '" + o.kind + "'";
  sql += " ORDER BY step, source, kind, detail";
  const auto result = archive.query(sql, {o.limit});
  print(o.json ? ground::console::format_json(result) : ground::console::format_table(result));
  return kExitOk;
}

}  // namespace

void add_console_live_commands(CLI::App* console) {
  static StatusCmd status;
  auto* st = console->add_subcommand("status", "the formation now: role, mode, fuel, Δv, nav σ, last step");
  st->add_flag("--json", status.json, "one JSON object: step, t_s, spacecraft[]");
  add_live_options(st, status.src);
  set_runner(st, [] { return run_status(status, false, install_stop_signals()); });

  static StatusCmd watch;
  auto* w = console->add_subcommand("watch", "status, refreshed (Ctrl-C stops)");
  w->add_option("--interval", watch.interval_s, "seconds between refreshes")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  w->add_option("--count", watch.count, "refreshes, then exit (0: until Ctrl-C)")->capture_default_str();
  w->add_flag("--json", watch.json, "one JSON object per refresh");
  add_live_options(w, watch.src);
  set_runner(w, [] { return run_status(watch, true, install_stop_signals()); });

  auto* chief = console->add_subcommand("chief", "the chief: chief assign ID");
  chief->require_subcommand(1);
  static RequestCmd assign;
  auto* ca = chief->add_subcommand("assign", "make spacecraft ID chief from the ground's next decision step");
  ca->add_option("id", assign.words, "the spacecraft id")->required()->expected(1);
  ca->add_flag("--json", assign.json, "the reply as one JSON object");
  add_live_options(ca, assign.src);
  set_runner(ca, [] { return run_request(assign, joined("chief assign", assign.words)); });

  static RequestCmd mode;
  auto* m = console->add_subcommand("mode", "command a spacecraft's mode: mode ID safe|keep|standby");
  m->add_option("args", mode.words, "ID and safe, keep or standby")->required()->expected(2);
  m->add_flag("--json", mode.json, "the reply as one JSON object");
  add_live_options(m, mode.src);
  set_runner(m, [] { return run_request(mode, joined("mode", mode.words)); });

  auto* formation = console->add_subcommand("formation", "the formation's slots: formation set …");
  formation->require_subcommand(1);
  static RequestCmd fset;
  static std::optional<double> rho_m;
  static std::string rotation;
  static std::vector<std::string> phases;
  auto* fs = formation->add_subcommand(
      "set", "new slots for every deputy from the next decision step (FormationGuidance, version + 1)");
  fs->add_option("--rho", rho_m, "in-plane size ρ, m")->type_name("M");
  fs->add_option("--rotation", rotation, "formation rotation at the book's α̇ (10.52): on or off")
      ->type_name("on|off");
  fs->add_option("--phase", phases, "a deputy's phase α at the effective step, degrees (repeatable)")
      ->type_name("ID=DEG");
  fs->add_flag("--json", fset.json, "the reply as one JSON object");
  add_live_options(fs, fset.src);
  set_runner(fs, [] {
    std::vector<std::string> words;
    if (rho_m) words.insert(words.end(), {"--rho", fmt::format("{}", *rho_m)});
    if (!rotation.empty()) words.insert(words.end(), {"--rotation", rotation});
    for (const auto& p : phases) words.insert(words.end(), {"--phase", p});
    return run_request(fset, joined("formation set", words));
  });

  static EventsCmd events;
  auto* ev = console->add_subcommand("events", "the run's events (archive table event), oldest first");
  auto* file =
      ev->add_option("--file", events.file, "the archive file (SQLite) to read")->type_name("ARCHIVE");
  auto* run = ev->add_option("--run", events.run, "a run: its id under --runs-dir, or its directory")
                  ->type_name("ID|DIR");
  file->excludes(run);
  ev->add_option("--runs-dir", events.runs_dir, "where `ffsim run` put its runs")->capture_default_str();
  ev->add_option("--kind", events.kind, "only this kind (member_dropped, chief_assigned, keep_out, …)");
  ev->add_option("--limit", events.limit, "rows printed at most (0: all)")->capture_default_str();
  ev->add_flag("--json", events.json, "one JSON object: columns, rows, row_count, truncated");
  set_runner(ev, [] { return run_events(events); });
}

}  // namespace ffsim::cli
