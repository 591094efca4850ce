#pragma once
// The case files of `ffsim astro compare` (scenarios/cases/*.yaml) → astro::compare::CompareCase.
// Format: README.md, "Model comparison and validation". Every error names the file, line and column (yaml-cpp
// Mark, 1-based here), the field (a dotted path such as `deputies[0].mean_elements.e`) and the problem; the
// code is parse_error. Unknown keys are errors (a typo must not silently fall back to a default).
#include <string>

#include "astro/compare/compare_case.hpp"
#include "base/result.hpp"

namespace ffsim::cli {

// Parses YAML text; file_name is only used in messages.
Result<astro::compare::CompareCase> parse_compare_case(const std::string& yaml_text,
                                                       const std::string& file_name);
// Reads and parses a file (io_error if it cannot be read).
Result<astro::compare::CompareCase> load_compare_case(const std::string& path);

}  // namespace ffsim::cli
