#pragma once
// The [Reid2009] TECSAS 300 km drag case of `ffsim validate reid-drag`, also run from its case file by
// tests/validation/shipped_cases_test.cpp.
#include <vector>

#include "astro/compare/compare_case.hpp"
#include "base/result.hpp"

namespace ffsim::validation {

// The same as scenarios/cases/reid-tecsas-300km-drag.yaml (the test checks they agree).
astro::compare::CompareCase reid_tecsas_case();

// The truth's in-plane drag signature over the case's duration (digest seed-000-reid-drag.md §4.B metrics):
// drift = one-orbit mean of the LVLH Δy, last orbit minus first; shrink = half the peak-to-peak Δx of the
// last orbit over the first's, minus 1.
struct DriftShrink {
  double drift_m = 0.0;
  double shrink = 0.0;
};
// The chief and the first deputy of `c` under its truth force model (CVODE precise), once per entry of
// `deputy_area_factor` (the deputy's C_D·A/m times the factor), sampled every `step_s`.
Result<std::vector<DriftShrink>> truth_drift_shrink(const astro::compare::CompareCase& c,
                                                    const std::vector<double>& deputy_area_factor,
                                                    double step_s = 20.0);

}  // namespace ffsim::validation
