#include "spacecraft/nav/relative_prediction.hpp"

#include <string>

#include "astro/elements/orbital_elements.hpp"
#include "astro/relative/cw.hpp"
#include "astro/relative/nonlinear.hpp"
#include "astro/relative/ss_j2.hpp"

namespace ffsim::fsw::nav {

Result<PredictionModel> prediction_model_from_name(std::string_view name) {
  if (name == "hcw" || name == "cw") return PredictionModel::hcw;
  if (name == "ss-j2") return PredictionModel::ss_j2;
  if (name == "nonlinear-j2") return PredictionModel::nonlinear_j2;
  return make_error(ErrorCode::invalid_argument, "nav.model: unknown prediction model '" + std::string(name) +
                                                     "' (expected hcw, ss-j2 or nonlinear-j2)");
}

std::string_view to_string(PredictionModel m) {
  switch (m) {
    case PredictionModel::hcw:
      return "hcw";
    case PredictionModel::ss_j2:
      return "ss-j2";
    case PredictionModel::nonlinear_j2:
      return "nonlinear-j2";
  }
  return "?";
}

Result<std::unique_ptr<astro::relative::RelativeModel>> make_relative_model(
    PredictionModel kind, const astro::StateEci& chief_est, double chief_t_s,
    const astro::EarthConstants& earth, double nonlinear_max_step_s) {
  using Ptr = std::unique_ptr<astro::relative::RelativeModel>;
  if (kind == PredictionModel::nonlinear_j2)
    return Ptr(std::make_unique<astro::relative::NonlinearJ2Model>(chief_est, chief_t_s, earth,
                                                                   nonlinear_max_step_s, true));
  const auto el = astro::elements::to_classical(chief_est, earth.mu_m3ps2);
  if (!el) return tl::unexpected(el.error());
  const auto ref = astro::relative::ChiefReference::from_elements(*el, chief_t_s, earth);
  if (kind == PredictionModel::hcw)
    return Ptr(std::make_unique<astro::relative::CwModel>(ref.mean_motion_radps()));
  return Ptr(std::make_unique<astro::relative::SsJ2Model>(ref));
}

}  // namespace ffsim::fsw::nav
