#pragma once
// `ffsim validate`: published results reproduced, printed as "published vs ffsim" tables (DESIGN §7).
// A case lives in its own .cpp and registers itself with FFSIM_VALIDATION_CASE; the library is an OBJECT
// library so that every case's registrar is linked. Tests assert the same rows (pass() on each).
#include <cmath>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace ffsim::validation {

struct Row {
  std::string quantity;  // what is compared, e.g. "Δv per year, phase 0°"
  std::string unit;      // e.g. "m/s/yr"
  std::string source;    // e.g. "[Alfriend2010] Sec. 10.5, digest AC10-12"
  double published = 0;
  double computed = 0;
  double tolerance = 0;  // allowed |computed − published|, relative to |published| when `relative`
  bool relative = true;
  bool pass() const {
    const double err = std::abs(computed - published);
    return std::isfinite(computed) && err <= (relative ? tolerance * std::abs(published) : tolerance);
  }
};

struct Case {
  std::string name;   // e.g. "ch10-maintenance"
  std::string title;  // one line
  std::function<std::vector<Row>()> run;
};

std::vector<Case>& registry();

struct Registrar {
  Registrar(std::string name, std::string title, std::function<std::vector<Row>()> run) {
    registry().push_back({std::move(name), std::move(title), std::move(run)});
  }
};

}  // namespace ffsim::validation

#define FFSIM_VALIDATION_CONCAT_(a, b) a##b
#define FFSIM_VALIDATION_CONCAT(a, b) FFSIM_VALIDATION_CONCAT_(a, b)
#define FFSIM_VALIDATION_CASE(name, title, fn)                                                            \
  static const ::ffsim::validation::Registrar FFSIM_VALIDATION_CONCAT(ffsim_validation_case_, __LINE__) { \
    name, title, fn                                                                                       \
  }
