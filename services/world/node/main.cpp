// ffsim-world: the plant and the clock of one run (DESIGN §1, §4). Started by `ffsim run`.

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include "base/error.hpp"
#include "base/exit_codes.hpp"
#include "base/logging.hpp"
#include "base/stop_signals.hpp"
#include "base/teardown_deadline.hpp"
#include "services/world/node/world_node.hpp"

int main(int argc, char** argv) {
  CLI::App app{"ffsim-world: truth, sensors and the lockstep clock of an ffsim run"};
  std::string scenario_path, log_level;
  std::vector<std::string> sets;
  ffsim::world::WorldNodeOptions o;
  bool no_ground = false;
  app.add_option("--scenario", scenario_path, "scenario YAML")->required()->check(CLI::ExistingFile);
  app.add_option("--set", sets, "key.path=value override (as given to ffsim run)");
  app.add_option("--domain", o.domain_id, "DDS domain")->check(CLI::Range(0, 100));
  app.add_option("--qos", o.qos_file, "Fast DDS XML profiles over the QoS table")->check(CLI::ExistingFile);
  app.add_flag("--multi-host", o.multi_host, "allow transports off loopback");
  app.add_flag("--no-ground", no_ground, "run without a ground segment");
  app.add_option("--realtime", o.realtime_factor, "pace: step k starts at wall k·dt/R")
      ->check(CLI::PositiveNumber);
  app.add_flag("--progress", o.progress, "progress lines (JSON) on stdout");
  ffsim::add_log_level_option(app, log_level);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  ffsim::setup_logging("world", log_level);
  o.expect_ground = !no_ground;
  const std::atomic<bool>& stop = ffsim::install_stop_signals();
  auto scenario = ffsim::scenario::load_scenario(scenario_path, sets);
  if (!scenario) {
    spdlog::error("{}", scenario.error().message);
    return 2;
  }
  // The code main returns, also the one armed for the DDS teardown (base/teardown_deadline.hpp).
  const auto outcome = ffsim::run_with_teardown_deadline(
      [&](ffsim::TeardownDeadline& deadline) {
        o.on_loop_end = [&](int code) { deadline.arm(code); };
        try {
          const auto summary = ffsim::world::run_world(*scenario, o, stop);
          spdlog::info("world done steps={} deterministic={} dropped={}", summary.steps_done,
                       summary.deterministic, summary.dropped.size());
          return stop || !summary.delivered ? 1 : 0;
        } catch (const ffsim::RuntimeError& e) {
          spdlog::error("{}", e.what());
          return 1;
        }
      },
      ffsim::kTeardownLimit);
  return ffsim::exit_code_after_teardown(outcome);
}
