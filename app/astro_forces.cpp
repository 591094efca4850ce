#include "app/astro_forces.hpp"

#include <algorithm>

#include "astro/elements/kepler_arc.hpp"
#include "astro/force/force_model.hpp"

namespace ffsim::cli {

Result<ForcesReport> force_magnitudes(const astro::compare::CompareCase& c) {
  auto s0 = astro::compare::initial_state(c, c.chief);
  if (!s0) return tl::unexpected(s0.error());
  auto arc = astro::elements::KeplerArc::create(*s0, c.earth.mu_m3ps2);
  if (!arc) return tl::unexpected(arc.error());
  const auto cfg = astro::compare::truth_force_config(c, c.chief);
  const astro::force::ForceModel model(cfg, c.epoch);
  ForcesReport out;
  out.period_s = arc->period_s();
  out.altitude_m = s0->pos_eci_m.norm() - c.earth.radius_m;
  const bool drag_on = cfg.drag != astro::force::DragModel::none && cfg.cd_area_over_mass_m2pkg > 0.0;
  out.rows = {{"two-body", cfg.central_gravity},
              {"J2", cfg.zonal_max_degree >= 2},
              {"J3-J" + std::to_string(std::max(3, cfg.zonal_max_degree)), cfg.zonal_max_degree >= 3},
              {"drag", drag_on},
              {"SRP", cfg.srp && cfg.cr_area_over_mass_m2pkg > 0.0},
              {"Sun", cfg.sun_gravity},
              {"Moon", cfg.moon_gravity}};
  constexpr int kSamples = 360;
  double nu_sum = 0.0;
  for (int k = 0; k < kSamples; ++k) {
    const double t = out.period_s * k / kSamples;
    const astro::StateEci s = k == 0 ? *s0 : arc->at(t);
    const auto f = model.terms(t, s.pos_eci_m, s.vel_eci_mps, c.chief.mass_kg);
    const astro::Vec3* terms[] = {&f.two_body, &f.j2, &f.higher_zonals, &f.drag, &f.srp, &f.sun, &f.moon};
    for (std::size_t i = 0; i < out.rows.size(); ++i) {
      const double m = terms[i]->norm();
      if (k == 0) out.rows[i].at_epoch_mps2 = m;
      out.rows[i].orbit_mean_mps2 += m / kSamples;
      out.rows[i].orbit_max_mps2 = std::max(out.rows[i].orbit_max_mps2, m);
    }
    nu_sum += f.shadow_nu;
  }
  out.sunlit_fraction = nu_sum / kSamples;
  return out;
}

}  // namespace ffsim::cli
