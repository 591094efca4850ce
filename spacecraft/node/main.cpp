// ffsim-spacecraft: the flight software of one spacecraft, its own DDS participant (DESIGN §1). Started by
// `ffsim run` with the spacecraft's flight-software part of the scenario only. For large swarms one process
// may host several spacecraft (`ffsim run --spacecraft-per-process K`): `--fsw` and `--participant-id` are
// then repeated, and each spacecraft runs in its own thread with its own participant — the wire sees K
// independent participants, exactly as with K processes.

#include <algorithm>
#include <mutex>
#include <thread>
#include <vector>

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include "base/error.hpp"
#include "base/exit_codes.hpp"
#include "base/logging.hpp"
#include "base/stop_signals.hpp"
#include "base/teardown_deadline.hpp"
#include "spacecraft/node/spacecraft_node.hpp"

namespace {
// Exit-code precedence when several spacecraft share a process: a failure (1) over a drop (3) over bad input
// (2) over a clean end (0).
int rank(int code) {
  switch (code) {
    case 0:
      return 0;
    case 2:
      return 1;
    case 3:
      return 2;
    default:
      return 3;
  }
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"ffsim-spacecraft: onboard navigation, control, fuel and modes of one spacecraft"};
  std::vector<std::string> fsw_paths;
  std::vector<int> participant_ids;
  std::string log_level;
  ffsim::fsw::SpacecraftNodeOptions o;
  bool no_ground = false;
  app.add_option("--fsw", fsw_paths, "flight-software configuration (written by ffsim run); repeatable")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--domain", o.domain_id, "DDS domain")->check(CLI::Range(0, 100));
  app.add_option("--participant-id", participant_ids, "RTPS participant id, one per --fsw")
      ->check(CLI::Range(2, 118));
  app.add_option("--qos", o.qos_file, "Fast DDS XML profiles over the QoS table")->check(CLI::ExistingFile);
  app.add_flag("--multi-host", o.multi_host, "allow transports off loopback");
  app.add_flag("--no-ground", no_ground, "run without a ground segment");
  ffsim::add_log_level_option(app, log_level);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  o.expect_ground = !no_ground;
  std::vector<ffsim::scenario::FlightSoftwareConfig> cfgs;
  std::string name = "sc";
  for (const auto& path : fsw_paths) {
    auto cfg = ffsim::scenario::read_flight_software_file(path);
    if (!cfg) {
      ffsim::setup_logging(name, log_level);
      spdlog::error("{}", cfg.error().message);
      return 2;
    }
    name += fmt::format("-{}", cfg->sc_id);
    cfgs.push_back(*cfg);
  }
  ffsim::setup_logging(name, log_level);
  if (participant_ids.empty()) participant_ids.push_back(o.participant_id);
  if (participant_ids.size() != cfgs.size()) {
    spdlog::error("--participant-id given {} times for {} --fsw files: give one per spacecraft",
                  participant_ids.size(), cfgs.size());
    return 2;
  }
  const std::atomic<bool>& stop = ffsim::install_stop_signals();
  // Once every spacecraft's step loop is done, the DDS teardown gets kTeardownLimit
  // (base/teardown_deadline.hpp): the process then leaves with the code it would have had instead of hanging.
  const auto outcome = ffsim::run_with_teardown_deadline(
      [&](ffsim::TeardownDeadline& deadline) {
        std::vector<int> codes(cfgs.size(), 1);
        std::mutex ended_mutex;
        std::size_t ended = 0;
        int ended_code = 0;
        o.on_loop_end = [&](int code) {
          std::lock_guard lock(ended_mutex);
          if (rank(code) > rank(ended_code)) ended_code = code;
          if (++ended == cfgs.size()) deadline.arm(ended_code);
        };
        auto run_one = [&](std::size_t i) {
          auto opts = o;
          opts.participant_id = participant_ids[i];
          try {
            codes[i] = ffsim::fsw::run_spacecraft(cfgs[i], opts, stop);
          } catch (const ffsim::RuntimeError& e) {
            spdlog::error("sc {}: {}", cfgs[i].sc_id, e.what());
            codes[i] = 1;
          }
        };
        if (cfgs.size() == 1) {
          run_one(0);
        } else {
          std::vector<std::thread> threads;
          for (std::size_t i = 0; i < cfgs.size(); ++i) threads.emplace_back(run_one, i);
          for (auto& t : threads) t.join();
        }
        return *std::max_element(codes.begin(), codes.end(), [](int a, int b) { return rank(a) < rank(b); });
      },
      ffsim::kTeardownLimit);
  return ffsim::exit_code_after_teardown(outcome);
}
