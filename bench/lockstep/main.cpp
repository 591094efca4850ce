// ffsim-lockstep-bench: how close the full system comes to the bare cost of its lockstep (DESIGN §4, §7:
// a benchmark is a program that prints ratios measured side by side in one run). For each N it runs
//   full    — `ffsim run` on a scenario of N spacecraft generated from scenarios/demo.yaml (dt = 1 s, EKF,
//             archive on): world + ground + N spacecraft = N + 2 DDS processes;
//   barrier — N + 2 processes of this executable in hidden modes doing nothing but the barrier (barrier.hpp),
// one after the other on the same domain, and prints steps/s, real-time factor, DDS samples per step, CPU per
// step per process and the full/barrier ratio, against the targets (reported, not asserted).
// Every DDS process must run in a private network namespace: run it through tests/support/isolated.sh.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <fmt/core.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "base/error.hpp"
#include "base/exit_codes.hpp"
#include "base/logging.hpp"
#include "base/stop_signals.hpp"
#include "bench/lockstep/barrier.hpp"
#include "bench/lockstep/full_system.hpp"

namespace {
namespace fs = std::filesystem;
using namespace ffsim::bench;

constexpr std::uint64_t kLauncherProgressPeriod = 600;  // run_cmd.cpp: a progress line every 600 steps

struct Options {
  std::vector<std::uint32_t> spacecraft{2, 4, 8, 16};
  std::uint64_t steps = 600;
  std::uint64_t barrier_steps = 3000;
  int rounds = 3;  // full, barrier, full, barrier, …: the machine's speed drifts by ±15 % over seconds
  std::uint32_t domain = 42;
  std::string ffsim_exe;
  std::string scenario = std::string(FFSIM_SOURCE_DIR) + "/scenarios/demo.yaml";
  double timeout_s = 900.0;
  bool json = false;
  bool keep_temp = false;
  std::string log_level = "info";
  // hidden child modes
  bool barrier_world = false;
  bool barrier_member = false;
  ffsim::bench::BarrierProcessOptions child;
};

struct Row {
  std::uint32_t n = 0;
  std::optional<FullResult> full;
  std::optional<Measurement> barrier;
  std::vector<std::string> errors;
  std::vector<double> round_ratios;  // every round's full/barrier; the row shows the median round
  int processes() const { return static_cast<int>(n) + 2; }
  std::optional<double> ratio() const {
    if (!full || !barrier || barrier->steps_per_s() <= 0) return std::nullopt;
    return full->m.steps_per_s() / barrier->steps_per_s();
  }
};

struct Target {
  std::string name;
  std::optional<double> value;
  double threshold;
  bool met() const { return value && *value >= threshold; }
};

std::vector<Target> targets(const std::vector<Row>& rows) {
  auto rtf_at = [&](std::uint32_t n) -> std::optional<double> {
    for (const auto& r : rows)
      if (r.n == n && r.full) return r.full->m.steps_per_s() * r.full->dt_s;
    return std::nullopt;
  };
  std::vector<Target> t{{"RTF >= 250 at N = 4", rtf_at(4), 250.0}, {"RTF >= 100 at N = 8", rtf_at(8), 100.0}};
  for (const auto& r : rows)
    t.push_back({fmt::format("full >= 0.25 x barrier at N = {}", r.n), r.ratio(), 0.25});
  return t;
}

nlohmann::ordered_json measurement_json(const Measurement& m) {
  nlohmann::ordered_json j;
  j["steps_per_s"] = m.steps_per_s();
  j["window_steps"] = m.window_steps;
  j["window_wall_s"] = m.window_wall_s;
  j["cpu_us_per_step_per_process"] = m.cpu_us_per_step_per_process();
  j["cpu_complete"] = m.cpu_complete;
  for (std::size_t i = 0; i < m.names.size(); ++i)
    j["cpu_us_per_step"][m.names[i]] =
        m.window_steps ? 1e6 * m.cpu_s[i] / static_cast<double>(m.window_steps) : 0.0;
  j["total_wall_s"] = m.total_wall_s;
  return j;
}

nlohmann::ordered_json row_json(const Row& r) {
  nlohmann::ordered_json j;
  j["n"] = r.n;
  j["processes"] = r.processes();
  if (r.full) {
    auto f = measurement_json(r.full->m);
    f["rtf"] = r.full->m.steps_per_s() * r.full->dt_s;
    f["samples_per_step"] = r.full->samples_per_step();
    f["deliveries_per_step"] = r.full->deliveries_per_step();
    const double w = static_cast<double>(r.full->m.window_steps);
    f["launcher_cpu_us_per_step"] = w > 0 ? 1e6 * r.full->launcher_cpu_s / w : 0.0;
    f["whole_run_cpu_s"] = r.full->whole_run_cpu_s;
    f["launcher_wall_s"] = r.full->launcher_wall_s;
    f["run_steps"] = r.full->run_steps;
    f["archived_steps"] = r.full->archived_steps;
    for (const auto& t : r.full->topics) {
      nlohmann::ordered_json x;
      x["topic"] = t.topic;
      x["writer"] = t.writer;
      x["samples"] = t.samples;
      x["per_step"] = r.full->archived_steps ? t.samples / static_cast<double>(r.full->archived_steps) : 0.0;
      x["remote_readers"] = t.remote_readers;
      x["how"] = t.how;
      f["topics"].push_back(x);
    }
    j["full"] = f;
  } else {
    j["full"] = nullptr;
  }
  if (r.barrier) {
    auto b = measurement_json(*r.barrier);
    b["rtf"] = r.barrier->steps_per_s();  // dt = 1 s
    b["samples_per_step"] = r.n + 2;      // one StepStatus + one GroundStep per member
    b["deliveries_per_step"] = 2 * (r.n + 1);
    j["barrier"] = b;
  } else {
    j["barrier"] = nullptr;
  }
  const auto ratio = r.ratio();
  j["full_to_barrier"] = ratio ? nlohmann::ordered_json(*ratio) : nlohmann::ordered_json();
  j["round_ratios"] = r.round_ratios;
  j["errors"] = r.errors;
  return j;
}

// The 1-minute load average: other work on the machine competes for the same CPUs.
double load_average() {
  double l[1] = {0.0};
  return ::getloadavg(l, 1) == 1 ? l[0] : -1.0;
}

void print_table(const Options& o, const std::vector<Row>& rows, double wall_s, double load_before,
                 double load_after) {
  std::printf("ffsim-lockstep-bench: full system (ffsim run: dt = 1 s, EKF, archive on) vs bare barrier\n");
  std::printf("(same process count, one smallest sample each way per step), alternating, %d round(s) per N\n",
              o.rounds);
  std::printf("domain %u, %ld CPUs; 1-min load average %.2f before (other work on the machine), %.2f after\n",
              o.domain, ::sysconf(_SC_NPROCESSORS_ONLN), load_before, load_after);
  std::printf("(this benchmark's own threads count in it too)\n\n");
  std::printf("%3s %6s %9s %8s %13s %17s %13s %18s %9s\n", "", "", "full", "", "full", "full", "barrier",
              "barrier", "");
  std::printf("%3s %6s %9s %8s %13s %17s %13s %18s %9s\n", "N", "procs", "steps/s", "RTF", "samples/step",
              "CPU us/step/proc", "steps/s", "CPU us/step/proc", "ratio");
  for (const auto& r : rows) {
    auto num = [](bool ok, double v, const char* f) {
      return ok ? fmt::format(fmt::runtime(f), v) : std::string("-");
    };
    const bool f = r.full.has_value(), b = r.barrier.has_value();
    const auto ratio = r.ratio();
    std::printf("%3u %6d %9s %8s %13s %17s %13s %18s %9s\n", r.n, r.processes(),
                num(f, f ? r.full->m.steps_per_s() : 0, "{:.1f}").c_str(),
                num(f, f ? r.full->m.steps_per_s() * r.full->dt_s : 0, "{:.1f}").c_str(),
                num(f, f ? r.full->samples_per_step() : 0, "{:.2f}").c_str(),
                num(f, f ? r.full->m.cpu_us_per_step_per_process() : 0, "{:.0f}").c_str(),
                num(b, b ? r.barrier->steps_per_s() : 0, "{:.1f}").c_str(),
                num(b, b ? r.barrier->cpu_us_per_step_per_process() : 0, "{:.0f}").c_str(),
                num(ratio.has_value(), ratio.value_or(0), "{:.3f}").c_str());
  }
  for (const auto& r : rows) {
    std::string all;
    for (const double x : r.round_ratios) all += fmt::format("{}{:.3f}", all.empty() ? "" : ", ", x);
    if (!all.empty())
      std::printf("N = %u: ratio of each round %s (the row is the median round)\n", r.n, all.c_str());
  }
  for (const auto& r : rows)
    for (const auto& e : r.errors) std::printf("N = %u failed: %s\n", r.n, e.c_str());
  std::printf("\ntargets (reported, not asserted):\n");
  for (const auto& t : targets(rows)) {
    const std::string verdict =
        t.value ? fmt::format("{:9.3f}  {}", *t.value, t.met() ? "met" : "NOT met") : "not measured";
    std::printf("  %-34s %s\n", t.name.c_str(), verdict.c_str());
  }
  static const char* const kNotes[] = {
      "how measured:",
      "  steps/s  window between the progress lines of step 0 and step W (full: the launcher's",
      "           lines, W = --steps; barrier: its world's lines, W = --barrier-steps), timed on",
      "           arrival here: start-up, Ready handshake, shut-down are outside. RTF = steps/s x dt",
      "  samples  DDS samples written per step by all processes, from the run's archive: rows of",
      "           truth (steps), step_status, nav, housekeeping, maneuver, chief and",
      "           guidance; SensorFrame and Actuation one per live spacecraft",
      "           per step (archived live sets); GroundStep, watermark, Ready derived from the",
      "           protocol. Barrier: N + 2 by construction",
      "  CPU      utime + stime (all threads) of every DDS process from /proc/<pid>/stat at both",
      "           ends of the window, summed / (window steps x processes); the `ffsim run`",
      "           launcher itself is not counted (it is in --json)",
      "  ratio    full steps/s / barrier steps/s of one round (a full run, then a barrier run);",
      "           --rounds of them per N, the row is the median round",
  };
  std::printf("\n");
  for (const char* line : kNotes) std::printf("%s\n", line);
  std::printf("\nbenchmark wall time: %.1f s\n", wall_s);
}

// One round for N: the full system, then the bare barrier, on the same domain.
Row measure_round(const Options& o, const fs::path& self, std::uint32_t n, int round,
                  const std::atomic<bool>& interrupted) {
  Row row;
  row.n = n;
  TempDir tmp("ffsim-lockstep-bench");
  if (o.keep_temp) tmp.keep();
  try {
    FullRun run;
    run.ffsim_exe = o.ffsim_exe;
    run.base_scenario = o.scenario;
    run.work_dir = tmp.path();
    run.spacecraft = n;
    run.domain = o.domain;
    run.window_steps = o.steps;
    run.timeout_s = o.timeout_s;
    run.log_level = "info";  // the launcher passes warn on to its children ("warn" would become "warning")
    spdlog::info("N={} round {}/{} full system: ffsim run, {} + 30 steps", n, round, o.rounds, o.steps);
    row.full = measure_full_system(run);
    spdlog::info("N={} full system: {:.1f} steps/s, {:.0f} us CPU/step/process", n, row.full->m.steps_per_s(),
                 row.full->m.cpu_us_per_step_per_process());
  } catch (const ffsim::RuntimeError& e) {
    row.errors.push_back(fmt::format("full system: {}", e.what()));
    spdlog::error("N={} full system: {}", n, e.what());
  }
  if (!interrupted) {
    try {
      BarrierRun run;
      run.spacecraft = n;
      run.domain = o.domain;
      run.window_steps = o.barrier_steps;
      run.timeout_s = o.timeout_s;
      spdlog::info("N={} round {}/{} barrier: {} processes, {} + 30 steps", n, round, o.rounds, n + 2,
                   o.barrier_steps);
      row.barrier = measure_barrier(self.string(), run);
      spdlog::info("N={} barrier: {:.1f} steps/s, {:.0f} us CPU/step/process", n, row.barrier->steps_per_s(),
                   row.barrier->cpu_us_per_step_per_process());
    } catch (const ffsim::RuntimeError& e) {
      row.errors.push_back(fmt::format("barrier: {}", e.what()));
      spdlog::error("N={} barrier: {}", n, e.what());
    }
  }
  if (o.keep_temp) spdlog::info("kept {}", tmp.path());
  return row;
}

int run_benchmark(Options& o) {
  if (const char* iso = std::getenv("FFSIM_ISOLATED"); !iso || std::string(iso) != "1") {
    spdlog::error("not in a private network namespace: run it as tests/support/isolated.sh {} ...",
                  fs::read_symlink("/proc/self/exe").string());
    return ffsim::kExitBadInput;
  }
  const fs::path self = fs::read_symlink("/proc/self/exe");
  if (o.ffsim_exe.empty()) o.ffsim_exe = (self.parent_path().parent_path() / "bin" / "ffsim").string();
  if (!fs::exists(o.ffsim_exe)) {
    spdlog::error("no ffsim executable at {} (build the ffsim target, or give --ffsim)", o.ffsim_exe);
    return ffsim::kExitBadInput;
  }
  if (!fs::exists(o.scenario)) {
    spdlog::error("no scenario {}", o.scenario);
    return ffsim::kExitBadInput;
  }
  if (o.steps == 0 || o.steps % kLauncherProgressPeriod != 0) {
    spdlog::error("--steps must be a positive multiple of {} (the launcher's progress period)",
                  kLauncherProgressPeriod);
    return ffsim::kExitBadInput;
  }
  for (const auto n : o.spacecraft) {
    if (n < 1 || n > 32) {
      spdlog::error("--spacecraft {}: 1..32 (ranging partners per spacecraft are at most 32)", n);
      return ffsim::kExitBadInput;
    }
  }
  const std::atomic<bool>& interrupted = ffsim::install_stop_signals();
  const auto t0 = std::chrono::steady_clock::now();
  const double load_before = load_average();
  std::vector<Row> rows;
  for (const auto n : o.spacecraft) {
    if (interrupted) break;
    std::vector<Row> rounds;
    for (int round = 1; round <= o.rounds && !interrupted; ++round) {
      rounds.push_back(measure_round(o, self, n, round, interrupted));
      if (!rounds.back().errors.empty()) break;
    }
    // The row is the round with the median ratio; every round's ratio is printed with it.
    std::vector<std::size_t> order;
    std::vector<double> ratios;
    for (std::size_t i = 0; i < rounds.size(); ++i) {
      if (const auto r = rounds[i].ratio()) {
        order.push_back(i);
        ratios.push_back(*r);
      }
    }
    std::sort(order.begin(), order.end(),
              [&](auto a, auto b) { return *rounds[a].ratio() < *rounds[b].ratio(); });
    Row row = order.empty() ? std::move(rounds.back()) : std::move(rounds[order[order.size() / 2]]);
    for (const auto& r : rounds)  // the chosen round's own errors moved with it
      row.errors.insert(row.errors.end(), r.errors.begin(), r.errors.end());
    row.round_ratios = ratios;
    rows.push_back(std::move(row));
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double load_after = load_average();
  bool failed = interrupted.load();
  for (const auto& r : rows) failed = failed || !r.errors.empty();
  if (o.json) {
    nlohmann::ordered_json j;
    j["benchmark"] = "ffsim-lockstep-bench";
    j["dt_s"] = 1.0;
    j["filter"] = "ekf";
    j["archive"] = true;
    j["steps"] = o.steps;
    j["barrier_steps"] = o.barrier_steps;
    j["domain"] = o.domain;
    j["cpus"] = ::sysconf(_SC_NPROCESSORS_ONLN);
    j["load_average_before"] = load_before;
    j["load_average_after"] = load_after;
    for (const auto& r : rows) j["rows"].push_back(row_json(r));
    for (const auto& t : targets(rows)) {
      nlohmann::ordered_json x;
      x["target"] = t.name;
      x["threshold"] = t.threshold;
      x["value"] = t.value ? nlohmann::ordered_json(*t.value) : nlohmann::ordered_json();
      x["met"] = t.value ? nlohmann::ordered_json(t.met()) : nlohmann::ordered_json();
      j["targets"].push_back(x);
    }
    j["wall_s"] = wall_s;
    std::printf("%s\n", j.dump().c_str());
  } else {
    print_table(o, rows, wall_s, load_before, load_after);
  }
  return failed ? ffsim::kExitFailed : ffsim::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "ffsim-lockstep-bench: the full system (`ffsim run`, N spacecraft from scenarios/demo.yaml, dt = 1 s, "
      "EKF,\n"
      "archive on) against a bare lockstep barrier with the same N + 2 DDS processes, for each N, side by "
      "side.\n"
      "Prints steps/s, real-time factor, DDS samples/step, CPU us/step/process, barrier steps/s and the "
      "ratio, and\n"
      "whether the issue's targets are met (RTF >= 250 at N = 4, >= 100 at N = 8, full >= 0.25 x barrier).\n"
      "Every DDS process must run in a private network namespace, so run it through isolated.sh:\n"
      "  tests/support/isolated.sh build/bench/ffsim-lockstep-bench [--spacecraft 2,4] [--json]\n"
      "(it refuses to start unless FFSIM_ISOLATED=1, which isolated.sh sets). Exit: 0 every run measured, 1 "
      "a run\n"
      "failed, 2 bad input."};
  Options o;
  app.add_option("--spacecraft", o.spacecraft, "N values, comma separated")
      ->delimiter(',')
      ->capture_default_str();
  app.add_option("--steps", o.steps, "measured steps of each full run (multiple of 600)")
      ->capture_default_str();
  app.add_option(
         "--rounds", o.rounds,
         "rounds of (full, barrier) per N; the median round by ratio is reported, every ratio printed")
      ->check(CLI::Range(1, 15))
      ->capture_default_str();
  app.add_option("--barrier-steps", o.barrier_steps, "measured steps of each barrier run")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--domain", o.domain, "DDS domain of every run (they run one after the other)")
      ->check(CLI::Range(0, 100))
      ->capture_default_str();
  app.add_option("--ffsim", o.ffsim_exe, "the ffsim executable (default: ../bin/ffsim beside this program)");
  app.add_option("--scenario", o.scenario, "base scenario")->capture_default_str();
  app.add_option("--timeout-s", o.timeout_s, "bound on each run, s")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_flag("--json", o.json, "one JSON object on stdout instead of the table");
  app.add_flag("--keep-temp", o.keep_temp, "keep the generated scenarios and run archives");
  ffsim::add_log_level_option(app, o.log_level);
  // Hidden: the barrier's child processes (an empty group hides an option from --help).
  app.add_flag("--barrier-world", o.barrier_world)->group("");
  app.add_flag("--barrier-member", o.barrier_member)->group("");
  app.add_option("--barrier-spacecraft", o.child.spacecraft)->group("");
  app.add_option("--run-steps", o.child.steps)->group("");
  app.add_option("--window-steps", o.child.window_steps)->group("");
  app.add_option("--kind", o.child.kind)->group("");
  app.add_option("--id", o.child.id)->group("");
  app.add_option("--participant-id", o.child.participant_id)->group("");
  app.add_option("--member-timeout-s", o.child.timeout_s)->group("");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (o.barrier_world || o.barrier_member) {
    o.child.domain = o.domain;
    const std::string name =
        o.barrier_world ? "barrier-world" : fmt::format("barrier-{}-{}", o.child.kind, o.child.id);
    ffsim::setup_logging(name, o.log_level == "info" ? "warn" : o.log_level);
    try {
      return o.barrier_world ? run_barrier_world(o.child) : run_barrier_member(o.child);
    } catch (const ffsim::RuntimeError& e) {
      spdlog::error("{}", e.what());
      return 1;
    }
  }
  ffsim::setup_logging("lockstep-bench", o.log_level);
  try {
    return run_benchmark(o);
  } catch (const ffsim::InputError& e) {
    spdlog::error("{}", e.what());
    return 2;
  } catch (const ffsim::RuntimeError& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
