#pragma once
// The near-circular acceptance case of issue 19 item 3, as `ffsim validate near-circular-j2` runs it; the
// shipped scenarios/cases/near-circular-800km-j2.yaml is the same case (tests/unit/app/astro_case_yaml_test.cpp
// checks that they agree).
#include "astro/compare/compare_case.hpp"

namespace ffsim::validation {

// Chief: mean-circular ā = 7178.137 km, ī = 98.6°, Ω̄ = 30°, λ̄ = 90°; deputies: 1 km PCOs from δi (α = 0)
// and δΩ (α = 90°), [Alfriend2010] (6.69)–(6.74), δā for no J2 drift (8.15); mean elements; J2-only truth;
// four days. Models: cw, ss, vadali, ga.
astro::compare::CompareCase near_circular_case();

}  // namespace ffsim::validation
