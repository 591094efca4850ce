#pragma once
// `ffsim astro forces CASE`: the magnitude of every truth force term (two-body, J2, J3…J6, drag, SRP, Sun,
// Moon) at the chief of a compare case (scenarios/cases/*.yaml), at the epoch and over one orbit of the
// chief's osculating Kepler orbit (360 samples; the ephemerides and the shadow advance with time along it).
// The forces are the case's truth force model (astro/compare truth_force_config, astro/force/force_model.hpp);
// a term the case leaves off is reported as off, with zero magnitude.
#include <string>
#include <vector>

#include "astro/compare/compare_case.hpp"
#include "base/result.hpp"

namespace ffsim::cli {

struct ForceRow {
  std::string name;  // two-body, J2, J3-J6, drag, SRP, Sun, Moon
  bool on = false;
  double at_epoch_mps2 = 0.0;
  double orbit_mean_mps2 = 0.0;
  double orbit_max_mps2 = 0.0;
};

struct ForcesReport {
  std::vector<ForceRow> rows;
  double altitude_m = 0.0;       // |r| − R_e at the epoch
  double sunlit_fraction = 0.0;  // mean ν over the orbit (1 when SRP is off)
  double period_s = 0.0;
};

Result<ForcesReport> force_magnitudes(const astro::compare::CompareCase& c);

}  // namespace ffsim::cli
