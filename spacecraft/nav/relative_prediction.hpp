#pragma once
// Selectable prediction models of the relative filter, built from astro's RelativeModel (DESIGN §5).
// Source: HCW — [Alfriend2010] Sec. 5.1, STM (5.16) (astro/relative/cw.hpp); SS-J2 — Schweighart–Sedwick as
//   in [Reid2009] (astro/relative/ss_j2.hpp); nonlinear J2 — [Alfriend2010] Sec. 4.7, both spacecraft
//   integrated in ECI with (4.93) and differenced in the chief's LVLH (astro/relative/nonlinear.hpp).
// The chief reference comes from the chief's published absolute estimate at its epoch t_s (osculating
//   elements; CW uses n = √(μ/a³), SS its a and i as the reference radius and inclination — an approximation
//   of the mean reference these models are written for, adequate over one filter step). The EKF propagates
//   the mean with propagate() (3.59) and the covariance with stm(); the UKF maps each sigma point with
//   propagate().
// Frame/units: LVLH of astro/frames/lvlh.hpp, [x y z ẋ ẏ ż] in m, m/s; times in s past the scenario epoch.
#include <memory>
#include <string_view>

#include "astro/constants.hpp"
#include "astro/relative/relative_model.hpp"
#include "astro/types.hpp"
#include "base/result.hpp"

namespace ffsim::fsw::nav {

enum class PredictionModel { hcw, ss_j2, nonlinear_j2 };

// "hcw" (or "cw"), "ss-j2", "nonlinear-j2"; anything else is invalid_argument.
Result<PredictionModel> prediction_model_from_name(std::string_view name);
std::string_view to_string(PredictionModel m);

Result<std::unique_ptr<astro::relative::RelativeModel>> make_relative_model(
    PredictionModel kind, const astro::StateEci& chief_est, double chief_t_s,
    const astro::EarthConstants& earth, double nonlinear_max_step_s = 2.0);

}  // namespace ffsim::fsw::nav
