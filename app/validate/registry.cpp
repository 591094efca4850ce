#include "app/validate/validation.hpp"

namespace ffsim::validation {
std::vector<Case>& registry() {
  static std::vector<Case> cases;  // constructed on first use, so registrars in any order work
  return cases;
}

std::string_view provenance_name(Provenance p) {
  switch (p) {
    case Provenance::printed:
      return "printed";
    case Provenance::figure:
      return "figure";
    case Provenance::recomputed:
      return "recomputed";
    case Provenance::requirement:
      return "requirement";
    case Provenance::unspecified:
      break;
  }
  return "unspecified";
}
}  // namespace ffsim::validation
