// ffsim: the one executable people type. main() parses the command line and runs the selected subcommand.
#include <CLI/CLI.hpp>

#include "app/cli.hpp"

int main(int argc, char** argv) {
  CLI::App app{"ffsim: formation-flying operations simulator"};
  std::string log_level;
  ffsim::add_log_level_option(app, log_level);
  ffsim::cli::add_all_commands(app);
  app.require_subcommand(1);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? ffsim::kExitOk : ffsim::kExitBadInput;  // help → 0
  }
  ffsim::setup_logging("ffsim", log_level);
  return ffsim::cli::run_selected(app);
}
