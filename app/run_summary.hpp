#pragma once
// The end-of-run analysis of `ffsim run` and `ffsim analyze` (issues: world, spacecraft), from the archive
// alone: per spacecraft its role, Δv used (Σ‖Δv‖₂ and Σ‖Δv‖₁, and the cross-track part per orbit), fuel left;
// per deputy the navigation accuracy (relative estimate vs truth in the chief's LVLH) and the formation error
// ‖ρ_truth − ρ_ref(t)‖ about the chief (ρ_ref from the slot: PCO/GCO by the CW closed form, along-track as a
// fixed offset, phases advancing at the guidance's α̇ when the ground rotates the formation).
// Truth relative states: ground/console/truth_relative.hpp (the filter's LVLH, with the chief's J2 ω_x; the
// step's burn added at a burn step), the same computation as the console's CSV export and plots.
// NEES: (x̂ − x)ᵀ P⁻¹ (x̂ − x) over the 6 kinematic states; the two-sided 95 % band of χ²(6) is
// [1.2373, 14.449].
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "services/scenario/scenario.hpp"

namespace ffsim::cli {

struct NavAccuracy {
  double from_t_s = 0.0;          // analysis window [from_t_s, end]
  std::int64_t samples = 0;       // steps with a valid relative estimate in the window
  double pos_rms_m = 0.0;         // 3D relative position error RMS
  double los_rms_m = 0.0;         // error along the line of sight to the chief
  double vel_rms_mps = 0.0;       // 3D relative velocity error RMS
  double nees_mean = 0.0;         // mean NEES (6 states; consistent: 6)
  double nees_in_band = 0.0;      // fraction of steps with NEES in the 95 % χ²(6) band
  double sigma_pos_mean_m = 0.0;  // mean √trace of the position covariance
};

struct SpacecraftSummary {
  std::uint32_t sc_id = 0;
  std::string role;                           // chief | deputy (at the last step)
  double dv_used_mps = 0.0;                   // Σ‖Δv‖₂ (the book's metric)
  double dv_used_l1_mps = 0.0;                // Σ‖Δv‖₁
  double dv_cross_track_per_orbit_mps = 0.0;  // Σ|Δv_z| per orbit (book 10.47 compares to this)
  double fuel_left_kg = 0.0;
  std::optional<double> nav_error_rms_m;        // deputies: whole run
  std::optional<NavAccuracy> nav;               // deputies: the analysis window
  std::optional<double> formation_error_rms_m;  // deputies: whole run
  std::optional<double> formation_error_max_after_first_orbit_m;
  std::int64_t housekeeping_rows = 0;
  std::int64_t truth_rows = 0;
};

struct SummaryOptions {
  double window_from_fraction = 0.5;  // navigation window: the last half of the run by default
};

// Samples of one source the archive lacks (issue 15: nothing lost silently): per table the steps of
// 0..expected−1 without a row; a spacecraft dropped at step d is expected up to d − 1 only.
struct SourceLoss {
  std::string source;                                         // "sc 2", or "world"
  std::vector<std::pair<std::string, std::int64_t>> missing;  // (table, rows missing), tables with a loss
  std::int64_t first_step = 0, last_step = 0;                 // the missing steps span first..last
};
struct StepGaps {
  std::int64_t count = 0, first = 0, last = 0;
};
// The steps of 0..expected−1 absent from `present` (any order, duplicates ignored).
StepGaps step_gaps(std::vector<std::int64_t> present, std::int64_t expected);
// Every source's losses over steps 0..completed_steps−1 (empty: the archive is whole).
std::vector<SourceLoss> find_losses(const scenario::Scenario& scenario, const std::string& archive_path,
                                    std::int64_t completed_steps);
// "LOST: 10 housekeeping, 10 nav, 10 truth samples of sc 2 (steps 300..309)", one line per source.
std::string format_losses(const std::vector<SourceLoss>& losses);
std::string losses_json(const std::vector<SourceLoss>& losses);  // one JSON array
// The world's last step in the archive (MAX(step_status.step)), if any.
std::optional<std::int64_t> last_world_step(const std::string& archive_path);

std::vector<SpacecraftSummary> summarize_run(const scenario::Scenario& scenario,
                                             const std::string& archive_path,
                                             const SummaryOptions& options = {});
std::string format_summary_table(const std::vector<SpacecraftSummary>& rows);
std::string summary_json(const std::vector<SpacecraftSummary>& rows);  // one JSON array

}  // namespace ffsim::cli
