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

// Where a row's reference value comes from (issue 15 item 4).
enum class Provenance {
  unspecified,  // a row that does not say fails
  printed,      // printed in the source: `source` names the page, equation, table or example
  figure,       // read off a plot: the tolerance is (at least) the reading uncertainty
  recomputed,   // an independent computation, named in `source`
  requirement,  // not a published value: an acceptance bound of ours (named), reference 0 = a perfect model
};
std::string_view provenance_name(Provenance p);

struct Row {
  std::string quantity;  // what is compared, e.g. "Δv per year, phase 0°"
  std::string unit;      // e.g. "m/s/yr"
  std::string source;    // e.g. "[Alfriend2010] Sec. 10.5.3 text by Fig. 10.19"
  double published = 0;  // the reference value (printed, read off a figure or recomputed: `provenance`)
  double computed = 0;
  double tolerance = 0;  // allowed |computed − published|, relative to |published| when `relative`
  bool relative = true;
  Provenance provenance = Provenance::unspecified;
  std::string basis;  // why this tolerance: the source's precision (+ the model difference, said)
  bool pass() const {
    const double err = std::abs(computed - published);
    return provenance != Provenance::unspecified && std::isfinite(computed) &&
           err <= (relative ? tolerance * std::abs(published) : tolerance);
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
