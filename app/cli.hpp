#pragma once
// The `ffsim` command registry (DESIGN §1, STYLE §8): every subcommand is a <name>_cmd.cpp exposing
// add_<name>_command(CLI::App&), listed once in commands.cpp. A subcommand registers the function that runs
// it.
#include <cstdint>
#include <functional>
#include <string>

#include <CLI/CLI.hpp>

#include "base/exit_codes.hpp"
#include "base/logging.hpp"
#include "base/stop_signals.hpp"

namespace ffsim::cli {

using Runner = std::function<int()>;

// Registers what runs when `command` is the selected (deepest) subcommand.
void set_runner(CLI::App* command, Runner runner);

// Options shared by the DDS subcommands.
struct DdsOptions {
  std::uint32_t domain = 0;
  std::string qos_file;
  bool multi_host = false;
  int participant_id = -1;  // -1: a tool id chosen from 100..119
};
void add_dds_options(CLI::App* command, DdsOptions& options);

void add_all_commands(CLI::App& app);
// Runs the selected subcommand: InputError → 2, other RuntimeError → 1, otherwise what the runner returns.
int run_selected(CLI::App& app);

// A participant id for a short-lived tool (topic list/echo, console), in 100..119, from the process id.
int tool_participant_id();

}  // namespace ffsim::cli
