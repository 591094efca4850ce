#include "ground/policy/fuel_policy.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include <fmt/core.h>

#include "astro/elements/secular.hpp"
#include "astro/force/thrust.hpp"
#include "astro/relative/cw.hpp"
#include "ground/policy/chief_policy.hpp"

namespace ffsim::ground {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDegPerDay = 180.0 / kPi * 86400.0;  // rad/s → °/day, for messages
constexpr double kMaxEccentricity = 0.1;

double fuel_for_dv_kg(double mass_kg, double dv_mps, double isp_s) {
  return mass_kg - astro::force::mass_after_impulse_kg(mass_kg, dv_mps, isp_s);  // rocket equation
}

}  // namespace

FuelMethod fuel_balancing_method(FuelBalancing mode, FormationGeometry geometry) {
  switch (mode) {
    case FuelBalancing::none:
      return FuelMethod::none;
    case FuelBalancing::formation_rotation:
      return FuelMethod::formation_rotation;
    case FuelBalancing::chief_rotation:
      return FuelMethod::chief_rotation;
    case FuelBalancing::automatic:
      switch (geometry) {
        case FormationGeometry::pco:
        case FormationGeometry::gco:
          return FuelMethod::formation_rotation;
        case FormationGeometry::along_track:
        case FormationGeometry::in_track:
          return FuelMethod::chief_rotation;
        case FormationGeometry::explicit_elements:
          return FuelMethod::none;
      }
  }
  return FuelMethod::none;
}

// ---- (a) formation rotation -------------------------------------------------------------------------------

Result<PhaseRates> formation_phase_rates(const MeanOrbit& ref, const astro::EarthConstants& earth) {
  if (!(std::isfinite(ref.a_m) && ref.a_m > 0.0) || !(ref.e >= 0.0 && ref.e < kMaxEccentricity) ||
      !(ref.i_rad >= 0.0 && ref.i_rad <= kPi)) {
    return make_error(ErrorCode::invalid_argument,
                      fmt::format("fuel_policy.cpp: formation rotation needs a near-circular mean orbit "
                                  "(a > 0, 0 <= e < {}, 0 <= i <= pi); got a = {} m, e = {}, i = {} rad",
                                  kMaxEccentricity, ref.a_m, ref.e, ref.i_rad));
  }
  const auto sec = astro::elements::j2_secular_rates(ref.a_m, ref.e, ref.i_rad, earth);
  const double p_m = ref.a_m * (1.0 - ref.e * ref.e);
  const double re_p = earth.radius_m / p_m;
  const double s = std::sin(ref.i_rad);
  PhaseRates r;
  r.n_radps = sec.mean_motion_radps;
  r.k_radps = -1.5 * earth.j2() * re_p * re_p * r.n_radps;  // (8.94), with p̄ for ē > 0
  r.argp_dot_radps = sec.argp_dot_radps;                    // = −k(2 − 2.5 sin²i) (8.92), (2.115)
  r.sin2_i = s * s;
  r.alpha_dot_z_ave_radps = 0.5 * r.k_radps * r.sin2_i;                                // (8.98)
  r.alpha_dot_ch8_radps = 16.0 / 17.0 * (r.argp_dot_radps + r.alpha_dot_z_ave_radps);  // (8.118)
  r.alpha_dot_radps = r.alpha_dot_ch8_radps - r.argp_dot_radps;                        // (10.52)
  return r;
}

double satellite_phase_rate_ch8_radps(const PhaseRates& r, double alpha0_rad) {
  const double c = std::cos(alpha0_rad);
  return 16.0 / 17.0 * (r.argp_dot_radps + r.k_radps * r.sin2_i * c * c);  // (8.119)
}

double pco_cost_per_satellite_m2ps4(const PhaseRates& r, double rho_m, double alpha0_rad, double ad) {
  const double rn = rho_m * r.n_radps, k = r.k_radps, s4 = r.sin2_i * r.sin2_i, w = r.argp_dot_radps;
  const double c2 = std::cos(alpha0_rad) * std::cos(alpha0_rad);
  return rn * rn *
         (ad * ad / 8.0 + 2.0 * (ad - w) * (ad - w) + 2.0 * k * k * s4 * c2 -
          4.0 * (ad - w) * k * r.sin2_i * c2);  // (8.115)
}

double pco_cost_formation_m2ps4(const PhaseRates& r, double rho_m, double ad) {
  const double rn = rho_m * r.n_radps, k = r.k_radps, w = r.argp_dot_radps;
  return rn * rn *
         (ad * ad / 8.0 + 2.0 * (ad - w) * (ad - w) + k * k * r.sin2_i * r.sin2_i -
          2.0 * (ad - w) * k * r.sin2_i);  // (8.117)
}

FormationRotationDecision decide_formation_rotation(const MeanOrbit& ref, const astro::EarthConstants& earth,
                                                    double current, const FormationRotationConfig& cfg) {
  FormationRotationDecision d;
  d.alpha_dot_radps = current;
  double target = 0.0;
  if (cfg.alpha_dot_override_radps) {
    target = *cfg.alpha_dot_override_radps;
    d.detail = fmt::format("alpha_dot {:.4f} deg/day from the scenario", target * kDegPerDay);
  } else {
    const auto rates = formation_phase_rates(ref, earth);
    if (!rates) {
      d.reason = "no formation rotation";
      d.detail = rates.error().message;
      return d;
    }
    target = rates->alpha_dot_radps;
    d.detail = fmt::format(
        "alpha_dot {:.4f} deg/day by (10.52) (= (8.118) {:.4f} - argp_dot {:.4f}) at a = {:.1f} km, e = "
        "{:.5f}, "
        "i = {:.4f} deg",
        target * kDegPerDay, rates->alpha_dot_ch8_radps * kDegPerDay, rates->argp_dot_radps * kDegPerDay,
        ref.a_m / 1e3, ref.e, ref.i_rad * 180.0 / kPi);
  }
  if (std::abs(target - current) <= cfg.update_tolerance_radps) {
    d.reason = "rate in force";
    return d;
  }
  d.update = true;
  d.alpha_dot_radps = target;
  d.reason = kReasonFuelBalance;
  return d;
}

// ---- (b) chief rotation -----------------------------------------------------------------------------------

Result<RelocationCost> relocation_cost(const astro::Vec6& x, double n, double step_orbits,
                                       double max_orbits) {
  if (!(n > 0.0) || !(step_orbits > 0.0) || !(max_orbits >= step_orbits)) {
    return make_error(
        ErrorCode::invalid_argument,
        fmt::format("fuel_policy.cpp: relocation_cost needs n > 0 and 0 < step <= max; got n = {}, "
                    "step = {} orbits, max = {} orbits",
                    n, step_orbits, max_orbits));
  }
  const double period = 2.0 * kPi / n;
  const int steps = static_cast<int>(std::floor(max_orbits / step_orbits + 1e-9));
  std::optional<RelocationCost> best;
  for (int j = 1; j <= steps; ++j) {
    const double tf = j * step_orbits * period;
    const auto r = astro::relative::cw_two_impulse_rendezvous(x, n, tf);  // (5.38)–(5.41)
    if (!r) continue;                                                     // singular t_f
    if (!best || r->total_mps() < best->dv_mps) best = RelocationCost{r->total_mps(), tf};
  }
  if (!best) {
    return make_error(ErrorCode::infeasible,
                      "fuel_policy.cpp: every transfer time on the grid is singular for the CW rendezvous");
  }
  return *best;
}

ChiefRotationDecision decide_chief_rotation(const FormationSnapshot& snap, const HealthReport& health,
                                            SwapRelocation relocation, double n_radps,
                                            const ChiefRotationConfig& cfg) {
  ChiefRotationDecision d;
  // Spread of fuel used across the alive, non-stale spacecraft with housekeeping, chief included.
  double used_min = std::numeric_limits<double>::infinity(), used_max = -used_min;
  for (const auto& sc : snap.spacecraft) {
    const SpacecraftHealth* h = health.find(sc.sc_id);
    if (!sc.hk || h == nullptr || h->lost || h->stale) continue;
    used_min = std::min(used_min, sc.fuel_used_kg());
    used_max = std::max(used_max, sc.fuel_used_kg());
  }
  if (used_max < used_min) {
    d.reason = "no fuel telemetry";
    return d;
  }
  d.spread_kg = used_max - used_min;
  if (d.spread_kg <= cfg.spread_threshold_kg) {
    d.reason = "fuel spread within threshold";
    d.detail = fmt::format("fuel-used spread {:.4f} kg <= {:.4f} kg", d.spread_kg, cfg.spread_threshold_kg);
    return d;
  }
  const SpacecraftTelemetry* chief = snap.find(snap.chief_id);
  const SpacecraftHealth* chief_h = health.find(snap.chief_id);
  if (chief == nullptr || !chief->hk || chief_h == nullptr || chief_h->lost) {
    d.reason = "chief not available";
    d.detail = fmt::format("chief sc {} lost or without housekeeping: the chief-lost rule applies first",
                           snap.chief_id);
    return d;
  }
  // Candidate: the chief candidate other than the chief that has used the most fuel; ties → lowest sc_id.
  std::vector<const SpacecraftTelemetry*> candidates;
  for (const auto& sc : snap.spacecraft) {
    if (sc.sc_id != snap.chief_id && !chief_ineligibility(snap, health, sc.sc_id)) candidates.push_back(&sc);
  }
  const SpacecraftTelemetry* cand = nullptr;
  if (!candidates.empty()) {
    double best_used = -std::numeric_limits<double>::infinity();
    for (const auto* sc : candidates) best_used = std::max(best_used, sc->fuel_used_kg());
    for (const auto* sc : candidates) {
      if (sc->fuel_used_kg() >= best_used - cfg.fuel_tie_kg && (cand == nullptr || sc->sc_id < cand->sc_id)) {
        cand = sc;
      }
    }
  }
  if (cand == nullptr) {
    d.reason = kReasonNoCandidate;
    return d;
  }
  d.candidate_id = cand->sc_id;
  d.estimate.saving_kg = cand->fuel_used_kg() - chief->fuel_used_kg();
  if (d.estimate.saving_kg <= cfg.fuel_tie_kg) {
    d.reason = "chief is the heaviest user";
    d.detail = fmt::format("sc {} used {:.4f} kg, chief sc {} {:.4f} kg: a swap would not balance",
                           cand->sc_id, cand->fuel_used_kg(), chief->sc_id, chief->fuel_used_kg());
    return d;
  }
  if (relocation == SwapRelocation::centre_chief) {
    if (!cand->nav || !cand->nav->rel_valid || cand->nav->chief_id != snap.chief_id) {
      d.reason = "candidate without relative estimate";
      d.detail = fmt::format("sc {} has no relative estimate about chief sc {}", cand->sc_id, snap.chief_id);
      return d;
    }
    if (!(cand->isp_s > 0.0) || !(chief->isp_s > 0.0)) {
      d.reason = "swap cost unknown";
      d.detail = fmt::format("I_sp of sc {} or sc {} not given", cand->sc_id, chief->sc_id);
      return d;
    }
    astro::Vec6 x;
    x << cand->nav->rel_pos_lvlh_m, cand->nav->rel_vel_lvlh_mps;
    x = astro::relative::cw_stm(n_radps, snap.t_s - cand->nav->t_s) * x;
    const auto cost = relocation_cost(x, n_radps, cfg.transfer_step_orbits, cfg.max_transfer_orbits);
    if (!cost) {
      d.reason = "swap cost unknown";
      d.detail = cost.error().message;
      return d;
    }
    d.estimate.dv_new_chief_mps = cost->dv_mps;  // candidate: slot → centre
    d.estimate.dv_old_chief_mps = cost->dv_mps;  // old chief: centre → slot, −x by linearity
    d.estimate.transfer_s = cost->transfer_s;
    d.estimate.cost_kg = fuel_for_dv_kg(cand->hk->mass_kg, cost->dv_mps, cand->isp_s) +
                         fuel_for_dv_kg(chief->hk->mass_kg, cost->dv_mps, chief->isp_s);
  }
  const std::string numbers = fmt::format(
      "spread {:.4f} kg > {:.4f} kg; sc {} used {:.4f} kg, chief sc {} {:.4f} kg; saving {:.4f} kg, "
      "swap cost {:.4f} kg (dv {:.4f} + {:.4f} m/s, transfer {:.0f} s), budget {:.2f} x saving",
      d.spread_kg, cfg.spread_threshold_kg, cand->sc_id, cand->fuel_used_kg(), chief->sc_id,
      chief->fuel_used_kg(), d.estimate.saving_kg, d.estimate.cost_kg, d.estimate.dv_new_chief_mps,
      d.estimate.dv_old_chief_mps, d.estimate.transfer_s, cfg.budget_fraction);
  if (d.estimate.cost_kg > cfg.budget_fraction * d.estimate.saving_kg) {
    d.outcome = ChiefRotationOutcome::decline;
    d.reason = kReasonSwapTooCostly;
  } else {
    d.outcome = ChiefRotationOutcome::swap;
    d.reason = kReasonFuelBalance;
  }
  d.detail = numbers;
  return d;
}

}  // namespace ffsim::ground
