#pragma once
// The numbers the offline console works on, read from a finished run archive (DESIGN §6) through the
// archive's own read-only query facility (Archive::query, REAL values printed with 17 significant digits, so
// parsing them back is exact): truth, navigation estimates, housekeeping, the chief in force at each step,
// and the run context (scenario epoch, spacecraft names) from run_info.
//
// Frames/units: as archived (README "The run archive"): ECI = EME2000, m, m/s; LVLH of
// astro/frames/lvlh.hpp (x radial, y along-track, z orbit normal); t in s past the scenario epoch.
// Relative truth is truth_relative.hpp's (the chief's LVLH with its J2 ω_x, as `ffsim analyze` has it).
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "astro/constants.hpp"
#include "astro/time/epoch.hpp"
#include "astro/types.hpp"

namespace ffsim::ground {
class Archive;
}

namespace ffsim::ground::console {

struct TruthSample {
  std::uint32_t sc_id = 0;
  std::uint64_t step = 0;
  double t_s = 0.0;
  astro::StateEci eci;  // EME2000, m and m/s
  double mass_kg = 0.0;
};

struct NavSample {
  std::uint32_t sc_id = 0;
  std::uint64_t step = 0;
  double t_s = 0.0;
  bool abs_valid = false;
  astro::StateEci abs;               // onboard absolute estimate, EME2000
  std::array<double, 21> abs_cov{};  // upper triangle of the 6x6 over [x y z vx vy vz], row-major, SI
  bool rel_valid = false;            // false for the chief and before initialisation
  std::uint32_t chief_id = 0;        // reference of the relative estimate
  astro::Vec6 rel_lvlh = astro::Vec6::Zero();  // [ρ; ρ̇] in the chief's LVLH, m and m/s
  std::array<double, 21> rel_cov{};
};

struct HousekeepingSample {
  std::uint32_t sc_id = 0;
  std::uint64_t step = 0;
  double t_s = 0.0;
  int role = 0;  // ROLE_DEPUTY 0, ROLE_CHIEF 1
  double fuel_kg = 0.0;
  double mass_kg = 0.0;
  double dv_used_mps = 0.0;
};

// Truth by sc_id, then step.
using TruthTable = std::map<std::uint32_t, std::map<std::uint64_t, TruthSample>>;

TruthTable load_truth(const Archive& archive);
std::vector<NavSample> load_nav(const Archive& archive);                    // ordered by sc_id, step
std::vector<HousekeepingSample> load_housekeeping(const Archive& archive);  // ordered by sc_id, step

// The chief in force at a step: the chief_assignment of the lowest formation_id with the highest epoch whose
// effective_step ≤ k; before the first assignment (or with none), the spacecraft whose housekeeping reports
// ROLE_CHIEF at k (the lowest such sc_id). A fixed chief can be forced instead.
class ChiefTimeline {
 public:
  static ChiefTimeline load(const Archive& archive);
  static ChiefTimeline fixed(std::uint32_t chief_id);
  std::optional<std::uint32_t> chief_at(std::uint64_t step) const;

 private:
  struct Assignment {
    std::uint32_t epoch;
    std::uint32_t chief_id;
    std::uint64_t effective_step;
  };
  std::optional<std::uint32_t> fixed_;
  std::vector<Assignment> assignments_;              // by epoch
  std::map<std::uint64_t, std::uint32_t> hk_chief_;  // step → lowest sc_id reporting ROLE_CHIEF
};

// Relative truth [ρ; ρ̇] of `deputy` in the LVLH of `chief` at `step` (truth_relative_lvlh, burn_dv_lvlh_mps
// added to ρ̇: pass the deputy's burn of the step to compare with its NavState), if both truth rows exist.
std::optional<astro::Vec6> truth_relative(const TruthTable& truth, std::uint32_t chief_id,
                                          std::uint32_t deputy_id, std::uint64_t step,
                                          const astro::EarthConstants& earth,
                                          const astro::Vec3& burn_dv_lvlh_mps = astro::Vec3::Zero());

// The truth of one spacecraft at one step, if archived.
const TruthSample* find_truth(const TruthTable& truth, std::uint32_t sc_id, std::uint64_t step);

// What run_info says about the run: the scenario epoch (step 0), its name and the spacecraft names. The
// scenario YAML is resolved with its recorded overrides (services/scenario); when it no longer validates,
// epoch_utc and the names are read from the YAML directly (an `epoch_utc=` override applied).
struct RunContext {
  std::optional<astro::time::Epoch> epoch;
  std::string epoch_utc;      // as written in the scenario
  std::string epoch_problem;  // why epoch is empty
  std::string scenario_name;
  std::map<std::uint32_t, std::string> names;   // sc_id → scenario name
  astro::EarthConstants earth = astro::kEgm96;  // the scenario's `constants` (EGM96 when unreadable)

  std::string name_of(std::uint32_t sc_id) const;  // the scenario name, or "sc<id>"
};
RunContext load_run_context(const Archive& archive);

// "YYYY-MM-DDThh:mm:ss.ffffff" (UTC, microseconds, no zone letter: the CCSDS ASCII time code A form used by
// OEM); the epoch is rounded to the microsecond first, so 59.9999996 s prints as the next minute.
std::string format_utc_us(const astro::time::Epoch& epoch);

// Shortest decimal text that reads back as the same double (fmt "{}"); NaN as "nan".
std::string format_double(double v);

}  // namespace ffsim::ground::console
