#include "app/validate/validation.hpp"

namespace ffsim::validation {
std::vector<Case>& registry() {
  static std::vector<Case> cases;  // constructed on first use, so registrars in any order work
  return cases;
}
}  // namespace ffsim::validation
