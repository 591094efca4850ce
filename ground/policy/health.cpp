#include "ground/policy/health.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/core.h>

#include "base/assert.hpp"

namespace ffsim::ground {

const SpacecraftHealth* HealthReport::find(std::uint32_t sc_id) const {
  for (const auto& h : spacecraft) {
    if (h.sc_id == sc_id) return &h;
  }
  return nullptr;
}

HealthReport assess_health(const FormationSnapshot& snap, const HealthConfig& cfg) {
  FFSIM_ASSERT(cfg.stale_after_steps >= 1, "stale_after_steps = {} must be >= 1", cfg.stale_after_steps);
  FFSIM_ASSERT(cfg.nav_sigma_max_m > 0.0, "nav_sigma_max_m = {} must be > 0", cfg.nav_sigma_max_m);
  HealthReport report;
  report.step = snap.step;
  for (const auto& sc : snap.spacecraft) {
    SpacecraftHealth h;
    h.sc_id = sc.sc_id;
    if (!sc.in_live_set || sc.dropped) {
      h.lost = true;
      h.lost_cause = LostCause::dropped_by_world;
    } else if (!sc.participant_present) {
      h.lost = true;
      h.lost_cause = LostCause::participant_removed;
    }
    // A sample stamped after k cannot be in a step-k snapshot; count it as current rather than wrap around.
    h.steps_since_housekeeping =
        sc.hk ? (sc.hk->step <= snap.step ? snap.step - sc.hk->step : 0) : snap.step + 1;
    h.stale = !h.lost && h.steps_since_housekeeping >= cfg.stale_after_steps;
    const double sigma = sc.hk ? sc.hk->nav_sigma_pos_m : NAN;
    h.nav_healthy = !h.lost && !h.stale && sc.hk && std::isfinite(sigma) && sigma < cfg.nav_sigma_max_m;

    if (h.lost) {
      h.detail = fmt::format(
          "sc {} lost: {}", sc.sc_id,
          h.lost_cause == LostCause::dropped_by_world ? "dropped by the world" : "participant removed");
    } else if (h.stale) {
      h.detail = sc.hk ? fmt::format("sc {} stale: no housekeeping for {} steps (last at step {})", sc.sc_id,
                                     h.steps_since_housekeeping, sc.hk->step)
                       : fmt::format("sc {} stale: no housekeeping yet ({} steps)", sc.sc_id,
                                     h.steps_since_housekeeping);
    } else if (!h.nav_healthy) {
      h.detail = fmt::format("sc {} navigation not healthy: sigma {:.3g} m (limit {:.3g} m)", sc.sc_id, sigma,
                             cfg.nav_sigma_max_m);
    } else {
      h.detail = fmt::format("sc {} healthy: sigma {:.3g} m", sc.sc_id, sigma);
    }
    report.spacecraft.push_back(std::move(h));
  }
  std::sort(report.spacecraft.begin(), report.spacecraft.end(),
            [](const SpacecraftHealth& a, const SpacecraftHealth& b) { return a.sc_id < b.sc_id; });
  return report;
}

}  // namespace ffsim::ground
