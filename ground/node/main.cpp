// ffsim-ground: the ground segment of one run (DESIGN §1, §6). Started by `ffsim run`.
#include <fstream>
#include <sstream>

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include "base/error.hpp"
#include "base/exit_codes.hpp"
#include "base/logging.hpp"
#include "base/stop_signals.hpp"
#include "base/teardown_deadline.hpp"
#include "ground/node/ground_node.hpp"

int main(int argc, char** argv) {
  CLI::App app{"ffsim-ground: archive, health and decisions of an ffsim run"};
  std::string scenario_path, log_level;
  std::vector<std::string> sets;
  ffsim::ground::GroundNodeOptions o;
  app.add_option("--scenario", scenario_path, "scenario YAML")->required()->check(CLI::ExistingFile);
  app.add_option("--set", sets, "key.path=value override (as given to ffsim run)");
  app.add_option("--archive", o.archive_path, "SQLite archive to write")->required();
  app.add_option("--domain", o.domain_id, "DDS domain")->check(CLI::Range(0, 100));
  app.add_option("--qos", o.qos_file, "Fast DDS XML profiles over the QoS table")->check(CLI::ExistingFile);
  app.add_flag("--multi-host", o.multi_host, "allow transports off loopback");
  app.add_option("--git-hash", o.git_hash, "recorded in run_info");
  app.add_option("--participant-id", o.participant_id, "RTPS participant id (default 1)")
      ->check(CLI::Range(0, 119));
  app.add_flag("--resume", o.resume,
               "continue --archive as the next ground session, joining the run in flight (after a crash)");
  ffsim::add_log_level_option(app, log_level);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  ffsim::setup_logging("ground", log_level);
  const std::atomic<bool>& stop = ffsim::install_stop_signals();
  auto scenario = ffsim::scenario::load_scenario(scenario_path, sets);
  if (!scenario) {
    spdlog::error("{}", scenario.error().message);
    return 2;
  }
  std::ifstream in(scenario_path);
  std::stringstream text;
  text << in.rdbuf();
  o.scenario_text = text.str();
  const auto outcome = ffsim::run_with_teardown_deadline(
      [&](ffsim::TeardownDeadline& deadline) {
        o.on_loop_end = [&](int code) { deadline.arm(code); };
        try {
          const auto summary = ffsim::ground::run_ground(*scenario, o, stop);
          spdlog::info("ground done last_step={} final={}", summary.last_step, summary.final_step_seen);
          return summary.complete() ? 0 : 1;
        } catch (const ffsim::RuntimeError& e) {
          spdlog::error("{}", e.what());
          return 1;
        }
      },
      ffsim::kTeardownLimit);
  return ffsim::exit_code_after_teardown(outcome);
}
