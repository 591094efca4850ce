// `ffsim astro compare CASE.yaml [--json]`: relative-motion models against a numerical truth (issue 3 item
// 7). `ffsim astro forces CASE.yaml [--json]`: the magnitude of every truth force term at the case's chief
// (issue 19 item 4; app/astro_forces.hpp). The case format is documented in README.md, "Model comparison and validation"; the work is done by
// astro/compare (pure), the case file is read by astro_case_yaml.cpp. Bad input (any case-file error) → exit
// 2 with file:line, field, problem.
#include <fmt/core.h>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "app/astro_case_yaml.hpp"
#include "app/astro_forces.hpp"
#include "app/cli.hpp"
#include "astro/compare/compare_case.hpp"
#include "base/error.hpp"

namespace ffsim::cli {
namespace {

struct CompareOptions {
  std::string case_file;
  bool json = false;
};

nlohmann::ordered_json stats_json(const astro::compare::ErrorStats& s) {
  nlohmann::ordered_json j;
  j["max"] = s.max_abs;
  j["rms"] = s.rms;
  j["final"] = s.final_value;
  return j;
}

std::string drag_name(astro::force::DragModel d) {
  switch (d) {
    case astro::force::DragModel::none:
      return "none";
    case astro::force::DragModel::exponential:
      return "exponential";
    case astro::force::DragModel::harris_priester:
      return "harris-priester";
  }
  return "?";
}

void print_table(const astro::compare::CompareCase& c, const astro::compare::CompareReport& r) {
  fmt::print("case {}{}{}\n", c.name, c.title.empty() ? "" : ": ", c.title);
  if (!c.source.empty()) fmt::print("source: {}\n", c.source);
  fmt::print(
      "truth: constants {}, zonal degree {}, drag {}, preset {}; {} samples over {:.0f} s ({:.2f} h)\n",
      c.earth.name, c.truth.zonal_degree, drag_name(c.truth.drag), c.truth.precise ? "precise" : "default",
      r.samples, r.duration_s, r.duration_s / 3600.0);
  if (c.truth.srp || c.truth.sun_third_body || c.truth.moon_third_body) {
    fmt::print("truth also: {}{}{}\n", c.truth.srp ? "SRP " : "", c.truth.sun_third_body ? "Sun " : "",
               c.truth.moon_third_body ? "Moon" : "");
  }
  if (c.elements_are) {
    fmt::print("elements_are: {} (stated by the case)\n", astro::compare::convention_name(*c.elements_are));
  }
  for (const auto& d : r.starts) {
    fmt::print("start {}: given as {}; init {}{}{}\n", d.deputy, d.given, astro::compare::start_name(d.start),
               d.mean_from.empty() ? "" : "; mean elements ", d.mean_from);
  }
  fmt::print("errors = model − truth in the chief's osculating LVLH; max |e|, RMS, final (signed)\n");
  fmt::print("{:<12} {:<13} {:<22}|{:^32}|{:^32}|{:^32}|{:^32}|{:^32}\n", "", "", "", "radial x [m]",
             "along-track y [m]", "cross-track z [m]", "range [m]", "range-rate [mm/s]");
  fmt::print("{:<12} {:<13} {:<22}", "deputy", "model", "init");
  for (int q = 0; q < 5; ++q) fmt::print("|{:>10} {:>10} {:>10}", "max", "rms", "final");
  fmt::print("\n");
  for (const auto& m : r.rows) {
    fmt::print("{:<12} {:<13} {:<22}", m.deputy, m.model, m.init);
    auto cols = [](const astro::compare::ErrorStats& s, double scale) {
      fmt::print("|{:>10.4g} {:>10.4g} {:>10.4g}", s.max_abs * scale, s.rms * scale, s.final_value * scale);
    };
    cols(m.radial_m, 1.0);
    cols(m.along_m, 1.0);
    cols(m.cross_m, 1.0);
    cols(m.range_m, 1.0);
    cols(m.range_rate_mps, 1e3);
    fmt::print("\n");
  }
}

int run_compare_command(const CompareOptions& o) {
  auto parsed = load_compare_case(o.case_file);
  if (!parsed) throw InputError(parsed.error().message);
  const auto& c = *parsed;
  spdlog::info("astro compare case={} deputies={} models={} duration_s={:.0f}", c.name, c.deputies.size(),
               c.models.size(), c.duration_s);
  std::string last_stage;
  auto report = astro::compare::run_compare(c, [&](double f, std::string_view stage) {
    if (stage != last_stage) {
      spdlog::info("astro compare stage={} done={:.0f}%", stage, 100.0 * f);
      last_stage = std::string(stage);
    }
  });
  if (!report) {
    spdlog::error("astro compare {}: {}", o.case_file, report.error().message);
    return kExitFailed;
  }
  if (o.json) {
    for (const auto& m : report->rows) {
      nlohmann::ordered_json j;
      j["case"] = c.name;
      j["deputy"] = m.deputy;
      j["model"] = m.model;
      j["start"] = std::string(astro::compare::start_name(m.start));
      j["init"] = m.init;
      if (c.elements_are) j["elements_are"] = std::string(astro::compare::convention_name(*c.elements_are));
      j["samples"] = report->samples;
      j["duration_s"] = report->duration_s;
      j["radial_m"] = stats_json(m.radial_m);
      j["along_m"] = stats_json(m.along_m);
      j["cross_m"] = stats_json(m.cross_m);
      j["range_m"] = stats_json(m.range_m);
      j["range_rate_mps"] = stats_json(m.range_rate_mps);
      std::cout << j.dump() << '\n';
    }
  } else {
    print_table(c, *report);
  }
  std::cout.flush();
  return kExitOk;
}

int run_forces_command(const CompareOptions& o) {
  auto parsed = load_compare_case(o.case_file);
  if (!parsed) throw InputError(parsed.error().message);
  const auto& c = *parsed;
  auto report = force_magnitudes(c);
  if (!report) {
    spdlog::error("astro forces {}: {}", o.case_file, report.error().message);
    return kExitFailed;
  }
  const double two_body = report->rows.front().at_epoch_mps2;
  if (o.json) {
    nlohmann::ordered_json j;
    j["case"] = c.name;
    j["epoch"] = c.epoch.to_iso8601();
    j["altitude_m"] = report->altitude_m;
    j["period_s"] = report->period_s;
    j["sunlit_fraction"] = report->sunlit_fraction;
    auto& rows = j["forces"] = nlohmann::ordered_json::array();
    for (const auto& r : report->rows) {
      nlohmann::ordered_json x;
      x["force"] = r.name;
      x["on"] = r.on;
      x["at_epoch_mps2"] = r.at_epoch_mps2;
      x["orbit_mean_mps2"] = r.orbit_mean_mps2;
      x["orbit_max_mps2"] = r.orbit_max_mps2;
      rows.push_back(x);
    }
    std::cout << j.dump() << '\n';
  } else {
    fmt::print("case {}: chief {} at {:.1f} km altitude, epoch {}, period {:.1f} s, sunlit fraction {:.3f}\n",
               c.name, c.chief.name.empty() ? "chief" : c.chief.name, report->altitude_m / 1e3,
               c.epoch.to_iso8601(), report->period_s, report->sunlit_fraction);
    fmt::print("|a| in m/s², at the epoch and over one osculating Kepler orbit (360 samples)\n");
    fmt::print("{:<10} {:<4} {:>12} {:>12} {:>12} {:>12}\n", "force", "in", "at epoch", "orbit mean",
               "orbit max", "/two-body");
    for (const auto& r : report->rows) {
      fmt::print("{:<10} {:<4} {:>12.4e} {:>12.4e} {:>12.4e} {:>12.3e}\n", r.name, r.on ? "on" : "off",
                 r.at_epoch_mps2, r.orbit_mean_mps2, r.orbit_max_mps2,
                 two_body > 0.0 ? r.at_epoch_mps2 / two_body : 0.0);
    }
  }
  std::cout.flush();
  return kExitOk;
}

}  // namespace

void add_astro_command(CLI::App& app) {
  auto* astro = app.add_subcommand("astro", "astrodynamics model tools");
  astro->require_subcommand(1);

  static CompareOptions compare;
  auto* c = astro->add_subcommand(
      "compare",
      "relative-motion models against a numerical truth, from a case file (scenarios/cases/*.yaml)");
  c->add_option("case", compare.case_file,
                "case file (YAML; format: README.md, Model comparison and validation)")
      ->required();
  c->add_flag("--json", compare.json, "one JSON object per (deputy, model) on stdout");
  set_runner(c, [] { return run_compare_command(compare); });

  static CompareOptions forces;
  auto* f = astro->add_subcommand(
      "forces",
      "magnitude of every truth force term (two-body, J2, J3-J6, drag, SRP, Sun, Moon) at a case's chief");
  f->add_option("case", forces.case_file, "case file (YAML; the `ffsim astro compare` format)")->required();
  f->add_flag("--json", forces.json, "one JSON object on stdout");
  set_runner(f, [] { return run_forces_command(forces); });
}

}  // namespace ffsim::cli
