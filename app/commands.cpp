// The one list of `ffsim` subcommands (DESIGN §1). Each later issue adds its add_<name>_command here.
#include "app/cli.hpp"

namespace ffsim::cli {

void add_topic_command(CLI::App& app);
void add_astro_command(CLI::App& app);
void add_validate_command(CLI::App& app);
void add_run_command(CLI::App& app);
void add_analyze_command(CLI::App& app);
void add_console_command(CLI::App& app);

void add_all_commands(CLI::App& app) {
  add_run_command(app);
  add_analyze_command(app);
  add_console_command(app);
  add_topic_command(app);
  add_astro_command(app);
  add_validate_command(app);
}

}  // namespace ffsim::cli
