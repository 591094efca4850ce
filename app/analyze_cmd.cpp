// `ffsim analyze ARCHIVE`: the end-of-run analysis (run_summary.hpp) of a finished archive, its scenario
// rebuilt from run_info (the scenario text and the --set overrides the run used).
#include <cstdio>
#include <filesystem>
#include <sstream>

#include <fmt/core.h>

#include "app/cli.hpp"
#include "app/run_summary.hpp"
#include "base/error.hpp"
#include "ground/archive/archive.hpp"
#include "services/scenario/scenario.hpp"

namespace ffsim::cli {
namespace {
struct AnalyzeOptions {
  std::string archive;
  double window_from_fraction = 0.5;
  bool json = false;
};

int analyze(const AnalyzeOptions& o) {
  if (!std::filesystem::exists(o.archive)) throw InputError(fmt::format("{}: no such archive", o.archive));
  std::string text, overrides;
  try {
    const ground::Archive a(o.archive, {ground::Archive::Mode::read_only});
    const auto q = a.query("SELECT key, value FROM run_info WHERE key IN ('scenario', 'overrides')", 0);
    for (const auto& r : q.rows) (r[0] == "scenario" ? text : overrides) = r[1];
  } catch (const std::exception& e) {
    throw InputError(fmt::format("{}: not an ffsim archive ({})", o.archive, e.what()));
  }
  if (text.empty()) throw InputError(fmt::format("{}: run_info holds no scenario", o.archive));
  std::vector<std::string> sets;
  std::istringstream lines(overrides);
  for (std::string line; std::getline(lines, line);)
    if (!line.empty()) sets.push_back(line);
  auto s = scenario::load_scenario_text(text, o.archive + ":run_info.scenario", sets);
  if (!s) throw InputError(s.error().message);
  const auto rows = summarize_run(*s, o.archive, {o.window_from_fraction});
  if (o.json)
    std::printf("%s\n", summary_json(rows).c_str());
  else
    std::printf("%s", format_summary_table(rows).c_str());
  return kExitOk;
}
}  // namespace

void add_analyze_command(CLI::App& app) {
  static AnalyzeOptions o;
  auto* c =
      app.add_subcommand("analyze", "navigation, formation and fuel figures of a finished run's archive");
  c->add_option("archive", o.archive, "SQLite archive of a run")->required();
  c->add_option("--window-from", o.window_from_fraction,
                "navigation window starts at this fraction of the run (default 0.5: the last half)")
      ->check(CLI::Range(0.0, 1.0));
  c->add_flag("--json", o.json, "machine-readable output");
  set_runner(c, [] { return analyze(o); });
}

}  // namespace ffsim::cli
