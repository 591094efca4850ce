// `ffsim validate [NAME|all] [--json] [--list]`: published results reproduced, printed as "reference vs
// ffsim" tables (DESIGN §7); each row says where its reference comes from (printed / figure / recomputed)
// and why its tolerance is what it is. Cases come from services/validate (self-registering). Exit 1 if any row is out
// of tolerance, 2 for an unknown case name.
#include <fmt/core.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/cli.hpp"
#include "app/validate/validation.hpp"
#include "base/error.hpp"

namespace ffsim::cli {
namespace {

struct ValidateOptions {
  std::string name = "all";
  bool json = false;
  bool list = false;
};

std::vector<const validation::Case*> sorted_cases() {
  std::vector<const validation::Case*> cases;
  for (const auto& c : validation::registry()) cases.push_back(&c);
  std::sort(cases.begin(), cases.end(), [](const auto* a, const auto* b) { return a->name < b->name; });
  return cases;
}

std::string tolerance_text(const validation::Row& r) {
  return r.relative ? fmt::format("{:.3g} rel", r.tolerance) : fmt::format("{:.3g}", r.tolerance);
}

int run_validate(const ValidateOptions& o) {
  const auto cases = sorted_cases();
  if (o.list) {
    for (const auto* c : cases) {
      if (o.json) {
        nlohmann::ordered_json j;
        j["case"] = c->name;
        j["title"] = c->title;
        std::cout << j.dump() << '\n';
      } else {
        fmt::print("{:<20} {}\n", c->name, c->title);
      }
    }
    return kExitOk;
  }
  std::vector<const validation::Case*> selected;
  for (const auto* c : cases) {
    if (o.name == "all" || c->name == o.name) selected.push_back(c);
  }
  if (selected.empty()) {
    std::vector<std::string> names;
    for (const auto* c : cases) names.push_back(c->name);
    throw InputError(
        fmt::format("validate: unknown case '{}'; known cases: {} (or all)", o.name, fmt::join(names, ", ")));
  }
  int rows = 0, failed = 0, failed_cases = 0;
  for (const auto* c : selected) {
    const auto result = c->run();
    int case_failed = 0;
    std::size_t wq = 8, wu = 4;  // column widths from this case's rows
    for (const auto& r : result) {
      wq = std::max(wq, fmt::formatted_size("{}", r.quantity));
      wu = std::max(wu, fmt::formatted_size("{}", r.unit));
    }
    if (!o.json) {
      fmt::print("== {}: {}\n", c->name, c->title);
      fmt::print("{:<{}} {:<{}} {:>18} {:>18} {:>12} {:<4} {:<11}  {}\n", "quantity", wq, "unit", wu,
                 "reference", "ffsim", "tolerance", "pass", "from", "source");
    }
    for (const auto& r : result) {
      const bool pass = r.pass();
      ++rows;
      if (!pass) ++case_failed;
      if (o.json) {
        nlohmann::ordered_json j;
        j["case"] = c->name;
        j["quantity"] = r.quantity;
        j["unit"] = r.unit;
        j["source"] = r.source;
        j["provenance"] = validation::provenance_name(r.provenance);
        j["published"] = r.published;
        j["ffsim"] = r.computed;
        j["tolerance"] = r.tolerance;
        j["relative"] = r.relative;
        j["tolerance_basis"] = r.basis;
        j["pass"] = pass;
        std::cout << j.dump() << '\n';
      } else {
        fmt::print("{:<{}} {:<{}} {:>18.12g} {:>18.12g} {:>12} {:<4} {:<11}  {}\n", r.quantity, wq, r.unit,
                   wu, r.published, r.computed, tolerance_text(r), pass ? "yes" : "NO",
                   validation::provenance_name(r.provenance), r.source);
        if (!r.basis.empty()) fmt::print("{:<{}}   tolerance: {}\n", "", wq, r.basis);
      }
    }
    if (result.empty()) ++case_failed;  // a case that produces nothing is broken
    failed += case_failed;
    if (case_failed > 0) ++failed_cases;
    if (!o.json) fmt::print("\n");
  }
  if (!o.json) {
    fmt::print("{} cases, {} rows, {} out of tolerance{}\n", selected.size(), rows, failed,
               failed_cases > 0 ? fmt::format(" (in {} cases)", failed_cases) : "");
  }
  std::cout.flush();
  return failed > 0 ? kExitFailed : kExitOk;
}

}  // namespace

void add_validate_command(CLI::App& app) {
  static ValidateOptions o;
  auto* v = app.add_subcommand("validate", "published results reproduced: \"published vs ffsim\" tables");
  v->add_option("name", o.name, "case name, or all (default)");
  v->add_flag("--json", o.json, "one JSON object per row on stdout");
  v->add_flag("--list", o.list, "list the cases and exit");
  set_runner(v, [] { return run_validate(o); });
}

}  // namespace ffsim::cli
