#pragma once
// Logging set-up every ffsim process shares (STYLE §7): one default logger named for the process, on stderr,
// level from --log-level or SPDLOG_LEVEL.
#include <string>

namespace CLI {
class App;
}

namespace ffsim {

// --log-level (trace … off) on `app`; SPDLOG_LEVEL is honoured too.
void add_log_level_option(CLI::App& app, std::string& level);
// Makes `name` the default logger; `level` (if not empty) wins over SPDLOG_LEVEL, which wins over info.
void setup_logging(const std::string& name, const std::string& level);

}  // namespace ffsim
