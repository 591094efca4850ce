#pragma once
// `ffsim console` live commands (status, watch, chief assign, mode, formation set, events): console_live.cpp.
#include <CLI/CLI.hpp>

#include "app/cli.hpp"

namespace ffsim::cli {

void add_console_live_commands(CLI::App* console);

}  // namespace ffsim::cli
