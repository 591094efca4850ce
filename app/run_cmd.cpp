// `ffsim run SCENARIO`: the launcher (DESIGN §1). Validates the scenario (exit 2 before anything starts),
// picks a domain, starts ffsim-world, ffsim-ground and one ffsim-spacecraft per spacecraft — each its own
// process and DDS participant — writes runs/<id>/run.json, shows progress, supervises, and prints the summary
// table.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <thread>

#include <fmt/core.h>
#include <spdlog/spdlog.h>
#include <nlohmann/json.hpp>

#include "app/cli.hpp"
#include "app/run_summary.hpp"
#include "base/error.hpp"
#include "ground/archive/archive.hpp"
#include "services/scenario/scenario.hpp"

namespace ffsim::cli {
namespace {
namespace fs = std::filesystem;

struct RunOptions {
  std::string scenario;
  std::vector<std::string> sets;
  int domain = -1;
  std::string archive;
  std::string runs_dir = "runs";
  double realtime = 0.0;
  std::string qos_file;
  bool multi_host = false;
  bool json = false;
  std::size_t spacecraft_per_process = 1;
};

struct Child {
  std::string name;
  pid_t pid = -1;
  int status = 0;
  bool exited = false;
  int out_fd = -1;  // world only: its progress lines
};

fs::path self_dir() { return fs::read_symlink("/proc/self/exe").parent_path(); }

// The lowest domain in 1..100 whose lock file we can hold for the run (so parallel runs never share one).
int acquire_domain(const fs::path& lock_dir, int wanted, int& lock_fd) {
  fs::create_directories(lock_dir);
  for (int d = wanted > 0 ? wanted : 1; d <= (wanted > 0 ? wanted : 100); ++d) {
    const auto path = lock_dir / fmt::format("domain-{}.lock", d);
    const int fd = ::open(path.c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0644);
    if (fd < 0) continue;
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0) {
      lock_fd = fd;
      return d;
    }
    ::close(fd);
  }
  throw InputError(wanted > 0 ? fmt::format("domain {} is in use by another run", wanted)
                              : std::string("no free domain in 1..100"));
}

Child spawn(const std::string& name, const std::vector<std::string>& argv, bool capture_stdout) {
  int pipefd[2] = {-1, -1};
  if (capture_stdout && ::pipe2(pipefd, O_CLOEXEC) != 0) throw RuntimeError("pipe failed");
  const pid_t pid = ::fork();
  if (pid < 0) throw RuntimeError(fmt::format("cannot start {}: {}", name, std::strerror(errno)));
  if (pid == 0) {
    if (capture_stdout) ::dup2(pipefd[1], STDOUT_FILENO);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execv(args[0], args.data());
    std::fprintf(stderr, "ffsim run: cannot exec %s: %s\n", args[0], std::strerror(errno));
    ::_exit(127);
  }
  Child c{name, pid};
  if (capture_stdout) {
    ::close(pipefd[1]);
    c.out_fd = pipefd[0];
  }
  return c;
}

std::string run_id() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y%m%dT%H%M%SZ", &tm);
  return fmt::format("{}-{}", buf, ::getpid());
}

void progress_line(bool tty, std::uint64_t step, std::uint64_t steps, double t, double wall_s, double dt) {
  const double frac = steps ? static_cast<double>(step + 1) / static_cast<double>(steps) : 1.0;
  const double sps = wall_s > 0 ? static_cast<double>(step + 1) / wall_s : 0.0;
  if (tty) {
    const int width = 30;
    const int filled = static_cast<int>(frac * width);
    std::fprintf(stderr, "\r[%s%s] %5.1f%%  t=%9.1f s  %7.1f steps/s  RTF %8.1f",
                 std::string(filled, '#').c_str(), std::string(width - filled, '.').c_str(), 100.0 * frac, t,
                 sps, sps * dt);
  } else if (step % 600 == 0 || step + 1 == steps) {
    std::fprintf(stderr, "progress step=%llu/%llu t=%.1f steps_per_s=%.1f rtf=%.1f\n",
                 static_cast<unsigned long long>(step + 1), static_cast<unsigned long long>(steps), t, sps,
                 sps * dt);
  }
}

int run(const RunOptions& o) {
  auto loaded = scenario::load_scenario(o.scenario, o.sets);
  if (!loaded) throw InputError(loaded.error().message);
  const scenario::Scenario& s = *loaded;
  if (s.spacecraft.size() > 117)
    throw InputError("at most 117 spacecraft per domain (participant ids 2..118)");
  if (o.spacecraft_per_process > 1) {
    for (const auto& e : s.events)
      if (e.kind == scenario::EventKind::kill_spacecraft)
        throw InputError(fmt::format(
            "{}: a kill_spacecraft event needs one spacecraft per process (the world kills the process "
            "that hosts it): drop --spacecraft-per-process {} or the event",
            o.scenario, o.spacecraft_per_process));
  }

  const fs::path runs = o.runs_dir;
  int lock_fd = -1;
  const int domain = acquire_domain(runs / ".locks", o.domain, lock_fd);
  const std::string id = run_id();
  const fs::path dir = runs / id;
  fs::create_directories(dir);
  const std::string archive = o.archive.empty() ? (dir / "archive.db").string() : o.archive;
  if (fs::exists(archive)) throw InputError(fmt::format("--archive {} exists already", archive));

  const fs::path bin = self_dir();
  std::vector<std::string> common = {"--domain", std::to_string(domain)};
  if (!o.qos_file.empty()) common.insert(common.end(), {"--qos", o.qos_file});
  if (o.multi_host) common.push_back("--multi-host");
  std::vector<std::string> scenario_args = {"--scenario", o.scenario};
  for (const auto& set : o.sets) scenario_args.insert(scenario_args.end(), {"--set", set});
  // The children's --log-level takes the option's names; spdlog calls "warn" "warning".
  std::string level = spdlog::level::to_string_view(spdlog::get_level()).data();
  if (level == "warning") level = "warn";

  const std::atomic<bool>& interrupted = install_stop_signals();
  std::vector<Child> children;
  auto argv_of = [&](const std::string& exe, std::vector<std::string> extra) {
    std::vector<std::string> a = {(bin / exe).string()};
    a.insert(a.end(), extra.begin(), extra.end());
    a.insert(a.end(), common.begin(), common.end());
    a.insert(a.end(), {"--log-level", level == "info" ? "warn" : level});
    return a;
  };
  auto ground_args = scenario_args;
  ground_args.insert(ground_args.end(), {"--archive", archive});
  children.push_back(spawn("ground", argv_of("ffsim-ground", ground_args), false));
  // Spacecraft processes: K flight-software parts each (K = --spacecraft-per-process), one participant per
  // spacecraft either way.
  int participant_id = 2;
  std::vector<std::string> group_args;
  std::string group_name;
  std::size_t in_group = 0;
  for (std::size_t i = 0; i < s.spacecraft.size(); ++i) {
    const auto& sc = s.spacecraft[i];
    auto part = scenario::flight_software_part(s, sc.sc_id);
    if (!part) throw RuntimeError(part.error().message);
    const auto fsw = dir / fmt::format("fsw-{}.yaml", sc.sc_id);
    if (auto w = scenario::write_flight_software_file(fsw.string(), *part); !w)
      throw RuntimeError(w.error().message);
    group_args.insert(group_args.end(),
                      {"--fsw", fsw.string(), "--participant-id", std::to_string(participant_id++)});
    group_name += (group_name.empty() ? "sc-" : "+") + std::to_string(sc.sc_id);
    if (++in_group == o.spacecraft_per_process || i + 1 == s.spacecraft.size()) {
      children.push_back(spawn(group_name, argv_of("ffsim-spacecraft", group_args), false));
      group_args.clear();
      group_name.clear();
      in_group = 0;
    }
  }
  {
    auto a = scenario_args;
    a.push_back("--progress");
    if (o.realtime > 0) a.insert(a.end(), {"--realtime", std::to_string(o.realtime)});
    children.push_back(spawn("world", argv_of("ffsim-world", a), true));
  }

  nlohmann::ordered_json run_json;
  run_json["id"] = id;
  run_json["scenario"] = fs::absolute(o.scenario).string();
  run_json["overrides"] = o.sets;
  run_json["domain"] = domain;
  run_json["archive"] = fs::absolute(archive).string();
  for (const auto& c : children) run_json["pids"][c.name] = c.pid;
  run_json["launcher_pid"] = ::getpid();
  std::ofstream(dir / "run.json") << run_json.dump(2) << '\n';
  spdlog::info("run {} domain={} processes={} archive={}", id, domain, children.size(), archive);

  const bool tty = ::isatty(STDERR_FILENO) && !o.json;
  Child& world = children.back();
  std::string buffer;
  const auto wall0 = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point world_done{};
  bool terminated = false, force_killed = false;
  // ground.restart: on-failure (DESIGN §6): a ground that dies while the world runs is started again once, with
  // --resume, after its old participant's lease has expired everywhere (2 s lease, 0.5 s announcements):
  // before that, a participant announcing ffsim:ground=0 is taken for an impostor (services/bus).
  int ground_restarts = 0;
  bool ground_restart_due = false;
  std::chrono::steady_clock::time_point ground_restart_at{};
  std::vector<int> ground_failures;  // exit codes of the grounds that were restarted
  std::chrono::steady_clock::time_point terminated_at{};
  std::optional<std::uint64_t> last_progress_step;  // the last step the world reported done
  // SIGTERM to every member still running; one that has not exited 5 s later is SIGKILLed (a process can hang
  // inside Fast DDS's participant teardown, seen after a peer vanished mid-run), so `ffsim run` always ends.
  const auto terminate_all = [&] {
    for (auto& c : children)
      if (!c.exited) ::kill(c.pid, SIGTERM);
    terminated = true;
    terminated_at = std::chrono::steady_clock::now();
  };
  auto all_exited = [&] {
    for (const auto& c : children)
      if (!c.exited) return false;
    return true;
  };
  while (!all_exited()) {
    if (interrupted && !terminated) {
      spdlog::warn("interrupted: stopping every process");
      terminate_all();
    }
    if (terminated && !force_killed &&
        std::chrono::steady_clock::now() - terminated_at > std::chrono::seconds(5)) {
      for (auto& c : children) {
        if (c.exited) continue;
        spdlog::error("process {} (pid {}) did not stop 5 s after SIGTERM: killed", c.name, c.pid);
        ::kill(c.pid, SIGKILL);
      }
      force_killed = true;
    }
    if (world.out_fd >= 0) {
      pollfd p{world.out_fd, POLLIN, 0};
      if (::poll(&p, 1, 50) > 0) {
        char chunk[4096];
        const ssize_t got = ::read(world.out_fd, chunk, sizeof chunk);
        if (got <= 0) {
          ::close(world.out_fd);
          world.out_fd = -1;
        } else {
          buffer.append(chunk, static_cast<std::size_t>(got));
          std::size_t nl;
          while ((nl = buffer.find('\n')) != std::string::npos) {
            const auto line = buffer.substr(0, nl);
            buffer.erase(0, nl + 1);
            try {
              const auto j = nlohmann::json::parse(line);
              const double wall =
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
              last_progress_step = j["step"].get<std::uint64_t>();
              progress_line(tty, *last_progress_step, j["steps"].get<std::uint64_t>(), j["t"].get<double>(),
                            wall, s.dt_s);
            } catch (const nlohmann::json::exception&) {
            }
          }
        }
      }
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    for (auto& c : children) {
      if (c.exited) continue;
      if (::waitpid(c.pid, &c.status, WNOHANG) == c.pid) {
        c.exited = true;
        if (&c == &world) {
          world_done = std::chrono::steady_clock::now();
          const bool ok = WIFEXITED(c.status) && WEXITSTATUS(c.status) == 0;
          if (!ok) {
            // Said first (issue 15): the members still waiting for its next step can only be stopped now.
            std::string archived = "none";
            try {
              if (fs::exists(archive))
                if (const auto a = last_world_step(archive)) archived = std::to_string(*a);
            } catch (const std::exception& e) {
              archived = fmt::format("unreadable ({})", e.what());
            }
            spdlog::error(
                "the world (pid {}) {} after step {}; the archive's last world step is {}: stopping the run",
                c.pid,
                WIFSIGNALED(c.status)
                    ? fmt::format("died of signal {} ({})", WTERMSIG(c.status), strsignal(WTERMSIG(c.status)))
                    : fmt::format("failed with exit {}", WEXITSTATUS(c.status)),
                last_progress_step ? std::to_string(*last_progress_step) : std::string("none"), archived);
            if (!terminated) terminate_all();
          }
        }
        const bool failed_ground = c.name == "ground" && !(WIFEXITED(c.status) && WEXITSTATUS(c.status) == 0);
        if (failed_ground && !world.exited && !terminated && ground_restarts == 0 &&
            s.ground.restart == scenario::RestartPolicy::on_failure) {
          spdlog::warn("ground (pid {}) died ({}): restarting it with --resume in 4 s", c.pid,
                       WIFSIGNALED(c.status) ? fmt::format("signal {}", WTERMSIG(c.status))
                                             : fmt::format("exit {}", WEXITSTATUS(c.status)));
          ground_restart_due = true;
          ground_restart_at = std::chrono::steady_clock::now() + std::chrono::seconds(4);
        }
      }
    }
    if (ground_restart_due && (world.exited || terminated)) {
      spdlog::warn("the run ended before the ground could be restarted");
      ground_restart_due = false;
    }
    if (ground_restart_due && std::chrono::steady_clock::now() >= ground_restart_at) {
      ground_restart_due = false;
      Child& ground = children.front();
      ground_failures.push_back(WIFEXITED(ground.status) ? WEXITSTATUS(ground.status)
                                                         : 128 + WTERMSIG(ground.status));
      // A fresh participant id: the dead ground's shared-memory port can stay wedged (seen: the resumed
      // ground on id 1 matched but received no data). 2 + N is the first id no member holds (tools: 100…119).
      auto a = ground_args;
      const int resumed_id = 2 + static_cast<int>(s.spacecraft.size());
      a.insert(a.end(),
               {"--resume", "--participant-id", std::to_string(resumed_id < 100 ? resumed_id : 119)});
      ground = spawn("ground", argv_of("ffsim-ground", a), false);
      ++ground_restarts;
      run_json["pids"]["ground"] = ground.pid;
      run_json["ground_restarts"] = ground_restarts;
      std::ofstream(dir / "run.json") << run_json.dump(2) << '\n';
      spdlog::warn("ground restarted: pid {}", ground.pid);
    }
    // Members still running 15 s after the world ended are stopped.
    if (world.exited && !terminated &&
        std::chrono::steady_clock::now() - world_done > std::chrono::seconds(15)) {
      terminate_all();
    }
  }
  if (tty) std::fprintf(stderr, "\n");
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();

  std::set<std::uint32_t> killed_by_event;
  for (const auto& e : s.events)
    if (e.kind == scenario::EventKind::kill_spacecraft) killed_by_event.insert(e.sc_id);
  bool failed = interrupted.load();
  nlohmann::ordered_json exits;
  for (const auto& c : children) {
    const bool killed = WIFSIGNALED(c.status);
    const int code = WIFEXITED(c.status) ? WEXITSTATUS(c.status) : 128 + WTERMSIG(c.status);
    exits[c.name] = code;
    const bool expected_kill =
        c.name.starts_with("sc-") && killed &&
        killed_by_event.contains(static_cast<std::uint32_t>(std::stoul(c.name.substr(3))));
    if (code != 0 && !expected_kill) {
      failed = true;
      spdlog::error("process {} (pid {}) exited with {}", c.name, c.pid, code);
    }
  }
  run_json["exit_codes"] = exits;
  if (!ground_failures.empty()) run_json["ground_failures"] = ground_failures;
  run_json["wall_s"] = wall_s;

  // The steps the world completed (its last progress line, or the archive's last StepStatus), and what of them
  // the archive lacks (issue 15: nothing lost silently): a line per source, run.json "lost", an archived event.
  std::int64_t completed = last_progress_step ? static_cast<std::int64_t>(*last_progress_step) + 1 : 0;
  std::vector<SourceLoss> losses;
  if (fs::exists(archive)) {
    try {
      if (const auto a = last_world_step(archive)) completed = std::max(completed, *a + 1);
      losses = find_losses(s, archive, completed);
    } catch (const std::exception& e) {
      failed = true;
      spdlog::error("archive {} unreadable after the run: {}", archive, e.what());
      run_json["archive_error"] = e.what();
    }
  } else {
    failed = true;
    spdlog::error("no archive at {}", archive);
  }
  run_json["steps_completed"] = completed;
  if (!losses.empty()) {
    failed = true;
    run_json["lost"] = nlohmann::ordered_json::parse(losses_json(losses));
    std::string text = format_losses(losses);
    for (std::size_t at = 0, nl; (nl = text.find('\n', at)) != std::string::npos; at = nl + 1)
      spdlog::error("{}", text.substr(at, nl - at));
    try {
      ground::Archive a(archive);
      for (const auto& l : losses) {
        std::string detail = format_losses({l});
        detail.pop_back();
        a.insert(ground::ArchiveEvent{static_cast<std::uint64_t>(l.first_step),
                                      static_cast<double>(l.first_step) * s.dt_s, "run", "samples_lost",
                                      detail.substr(std::string("LOST: ").size())});
      }
      a.close();
    } catch (const std::exception& e) {
      spdlog::error("the losses could not be archived as events: {}", e.what());
    }
  }
  std::ofstream(dir / "run.json") << run_json.dump(2) << '\n';

  if (fs::exists(archive) && !run_json.contains("archive_error")) {
    const auto rows = summarize_run(s, archive);
    if (o.json) {
      nlohmann::ordered_json j;
      j["run"] = id;
      j["archive"] = archive;
      j["wall_s"] = wall_s;
      j["steps"] = completed;
      j["spacecraft"] = nlohmann::ordered_json::parse(summary_json(rows));
      j["lost"] = nlohmann::ordered_json::parse(losses_json(losses));
      std::printf("%s\n", j.dump().c_str());
    } else {
      std::printf("%s%s", format_summary_table(rows).c_str(), format_losses(losses).c_str());
      std::printf("archive: %s\nrun: %s (%.1f s wall, %lld of %llu steps, real-time factor %.1f)\n",
                  archive.c_str(), (dir / "run.json").c_str(), wall_s, static_cast<long long>(completed),
                  static_cast<unsigned long long>(s.steps()),
                  wall_s > 0 ? static_cast<double>(completed) * s.dt_s / wall_s : 0.0);
    }
  }
  ::close(lock_fd);
  return failed ? kExitFailed : kExitOk;
}
}  // namespace

void add_run_command(CLI::App& app) {
  static RunOptions o;
  auto* r = app.add_subcommand("run", "run a scenario: world, one process per spacecraft, ground");
  r->add_option("scenario", o.scenario, "scenario YAML, e.g. scenarios/demo.yaml")->required();
  r->add_option("--set", o.sets, "override a scenario key: key.path=value (repeatable)");
  r->add_option("--domain", o.domain, "DDS domain (default: the lowest free one in 1..100)")
      ->check(CLI::Range(0, 100));
  r->add_option("--archive", o.archive, "SQLite archive to write (default runs/<id>/archive.db)");
  r->add_option("--runs-dir", o.runs_dir, "where runs/<id>/ go");
  r->add_option("--realtime", o.realtime, "pace the run at R × real time (the barrier is kept)")
      ->check(CLI::PositiveNumber);
  r->add_option("--spacecraft-per-process", o.spacecraft_per_process,
                "host K spacecraft participants in one process (large swarms; default 1)")
      ->check(CLI::PositiveNumber);
  r->add_option("--qos", o.qos_file, "Fast DDS XML profiles over the QoS table")->check(CLI::ExistingFile);
  r->add_flag("--multi-host", o.multi_host, "allow transports off loopback");
  r->add_flag("--json", o.json, "the summary as one JSON object on stdout; no progress bar");
  set_runner(r, [] { return run(o); });
}

}  // namespace ffsim::cli
