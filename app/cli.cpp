#include "app/cli.hpp"

#include <unistd.h>

#include <map>

#include <spdlog/spdlog.h>

#include "base/error.hpp"

namespace ffsim::cli {
namespace {
std::map<const CLI::App*, Runner>& runners() {
  static std::map<const CLI::App*, Runner> r;
  return r;
}
}  // namespace

void set_runner(CLI::App* command, Runner runner) { runners()[command] = std::move(runner); }

void add_dds_options(CLI::App* command, DdsOptions& options) {
  command->add_option("--domain", options.domain, "DDS domain id (0..100)")->check(CLI::Range(0, 100));
  command->add_option("--qos", options.qos_file, "Fast DDS XML profiles layered over ffsim's QoS table")
      ->check(CLI::ExistingFile);
  command->add_flag("--multi-host", options.multi_host, "allow transports off loopback (multihost profile)");
  command->add_option("--participant-id", options.participant_id, "RTPS participant id (0..119)")
      ->check(CLI::Range(0, 119));
}

int tool_participant_id() { return 100 + static_cast<int>(::getpid() % 20); }

int run_selected(CLI::App& app) {
  const CLI::App* selected = &app;
  for (;;) {
    auto subs = selected->get_subcommands();
    if (subs.empty()) break;
    selected = subs.front();
  }
  auto it = runners().find(selected);
  if (it == runners().end()) {
    std::fprintf(stderr, "%s", selected->help().c_str());
    return kExitBadInput;
  }
  try {
    return it->second();
  } catch (const InputError& e) {
    spdlog::error("{}", e.what());
    return kExitBadInput;
  } catch (const RuntimeError& e) {
    spdlog::error("{}", e.what());
    return kExitFailed;
  }
}

}  // namespace ffsim::cli
