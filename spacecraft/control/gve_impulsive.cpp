#include "spacecraft/control/gve_impulsive.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

#include "astro/elements/brouwer.hpp"
#include "astro/elements/orbital_elements.hpp"
#include "astro/elements/secular.hpp"

namespace ffsim::fsw::control {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

double wrap_pi(double x) { return std::remainder(x, kTwoPi); }
double wrap_2pi(double x) {
  double y = std::fmod(x, kTwoPi);
  if (y < 0.0) y += kTwoPi;
  return y;
}

}  // namespace

SecularPartials secular_partials(double a0, double i0, const astro::EarthConstants& earth) {
  const double mu = earth.mu_m3ps2;
  const double n0 = std::sqrt(mu / (a0 * a0 * a0));
  const double re_a = earth.radius_m / a0;
  const double jj = earth.j2() * re_a * re_a;  // J = J2 (Re/a0)² (Sec. 7.5)
  const auto rates = astro::elements::j2_secular_rates(a0, 0.0, i0, earth);
  SecularPartials p{};
  p.n0_radps = n0;
  p.gamma_spm = std::sqrt(a0 / mu);
  p.lambda_dot_radps = rates.arglat_dot_radps;
  p.argp_dot_radps = rates.argp_dot_radps;
  p.dlambdadot_da = -1.5 * n0 / a0;                       // (8.90)
  p.dlambdadot_di = -6.0 * jj * n0 * std::sin(2.0 * i0);  // (8.90)
  p.draandot_di = 1.5 * jj * n0 * std::sin(i0);           // (8.90)
  return p;
}

Result<DifferentialElements> pco_reference(const PcoSlot& slot, double t_s, double a0, double i0,
                                           const astro::EarthConstants& earth) {
  auto d = astro::formation::pco_elements(slot.rho_m, slot.alpha_at(t_s), a0, i0);  // (10.41a)–(10.41e)
  if (!d) return d;
  d->da_m = astro::formation::no_drift_delta_a_circular(a0, i0, d->di_rad, earth);  // (8.15) → (7.140)
  d->dlambda_rad += slot.along_track_m / a0;  // a leader–follower offset: same orbit, shifted in λ
  return d;
}

Result<MeanRelativeState> mean_relative_state(double t_s, const astro::StateEci& chief_eci,
                                              const astro::StateEci& deputy_eci,
                                              const astro::EarthConstants& earth) {
  namespace el = astro::elements;
  auto mean_of = [&](const astro::StateEci& s) -> Result<el::NonsingularElements> {
    return el::to_nonsingular(s, earth.mu_m3ps2).and_then([&](const el::NonsingularElements& osc) {
      return el::osculating_to_mean(osc, earth);
    });
  };
  auto c = mean_of(chief_eci);
  if (!c) return tl::unexpected(c.error());
  auto d = mean_of(deputy_eci);
  if (!d) return tl::unexpected(d.error());
  MeanRelativeState out;
  const double lam0 = el::mean_argument_of_latitude(*c);
  const double lam1 = el::mean_argument_of_latitude(*d);
  out.chief = ChiefMean{t_s, c->a_m, c->i_rad, lam0, c->q1, c->q2, c->raan_rad};
  out.d.da_m = d->a_m - c->a_m;
  out.d.dlambda_rad = wrap_pi(lam1 - lam0);
  out.d.di_rad = d->i_rad - c->i_rad;
  out.d.dq1 = d->q1 - c->q1;
  out.d.dq2 = d->q2 - c->q2;
  out.d.draan_rad = wrap_pi(d->raan_rad - c->raan_rad);
  return out;
}

Result<TwoImpulsePlan> plan_two_impulse(const ChiefMean& chief, const DifferentialElements& d0,
                                        const DifferentialElements& dt, double arc_s,
                                        const astro::EarthConstants& earth) {
  if (!(arc_s > 0.0) || std::abs(std::sin(chief.i_rad)) < 1e-6) {
    return make_error(ErrorCode::invalid_argument,
                      fmt::format("gve_impulsive.cpp: need arc_s > 0 and a non-equatorial chief (arc {} s, "
                                  "i0 {} rad)",
                                  arc_s, chief.i_rad));
  }
  const auto p = secular_partials(chief.a_m, chief.i_rad, earth);
  const double g = p.gamma_spm, n0 = p.n0_radps, T = arc_s;
  const double si = std::sin(chief.i_rad), cot_i = std::cos(chief.i_rad) / si;
  TwoImpulsePlan plan;
  plan.t0_s = chief.t_s;
  plan.tf_s = chief.t_s + T;
  plan.target = dt;

  // Out-of-plane pair, (10.44)–(10.45): D_i from (10.43c), D_Ω from (10.43e) without the (∂Ω̇/∂i)cosθΔt term.
  const double D_i = dt.di_rad - d0.di_rad;
  const double D_O = si * (dt.draan_rad - d0.draan_rad - T * p.draandot_di * d0.di_rad);
  double th1 = std::atan2(D_O, D_i);
  double sign = 1.0;
  if (th1 < 0.0) th1 += kPi, sign = -1.0;
  if (th1 >= kPi) th1 -= kPi, sign = -1.0;
  const double mag = std::hypot(D_O, D_i) / (2.0 * g);
  const std::array<double, 2> th{th1, th1 + kPi};
  const std::array<double, 2> dvz{sign * mag, -sign * mag};

  // Impulse times: first passage of the chief's mean latitude through θ_j after t0.
  std::array<double, 2> tj{}, dtf{};
  for (int j = 0; j < 2; ++j) {
    tj[j] = chief.t_s + wrap_2pi(th[j] - chief.lambda_rad) / p.lambda_dot_radps;
    dtf[j] = plan.tf_s - tj[j];
  }

  // In-plane 4×4 system in u = [Δv_x1 Δv_y1 Δv_x2 Δv_y2]: (10.43a), (10.43b), (10.43d).
  Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
  Eigen::Vector4d rhs;
  // (10.43a) δa_d − δa(t0) = (2/n0) Σ Δv_yj
  M(0, 1) = M(0, 3) = 2.0 / n0;
  rhs(0) = dt.da_m - d0.da_m;
  // (10.43b) [FIX (2/n0) for the printed (2/γ)]
  double lam_rhs =
      dt.dlambda_rad - d0.dlambda_rad - T * (p.dlambdadot_di * d0.di_rad + p.dlambdadot_da * d0.da_m);
  for (int j = 0; j < 2; ++j) {
    M(1, 2 * j) = -2.0 * g;
    M(1, 2 * j + 1) = (2.0 / n0) * p.dlambdadot_da * dtf[j];
    lam_rhs += g * (cot_i * std::sin(th[j]) - p.dlambdadot_di * std::cos(th[j]) * dtf[j]) * dvz[j];
  }
  rhs(1) = lam_rhs;
  // (10.43d) δq_d(tf) − R(ω̇ Δt_f0) δq(t0) = γ Σ [sin φ  2cos φ; −cos φ  2sin φ][Δv_x; Δv_y], φ = θ + ω̇Δt_f
  const double rot = p.argp_dot_radps * T;
  rhs(2) = dt.dq1 - (std::cos(rot) * d0.dq1 - std::sin(rot) * d0.dq2);
  rhs(3) = dt.dq2 - (std::sin(rot) * d0.dq1 + std::cos(rot) * d0.dq2);
  for (int j = 0; j < 2; ++j) {
    const double phi = th[j] + p.argp_dot_radps * dtf[j];
    M(2, 2 * j) = g * std::sin(phi);
    M(2, 2 * j + 1) = 2.0 * g * std::cos(phi);
    M(3, 2 * j) = -g * std::cos(phi);
    M(3, 2 * j + 1) = 2.0 * g * std::sin(phi);
  }
  // Row scaling (δa in m, the others in rad) before the condition estimate.
  Eigen::Vector4d scale(n0 / 2.0, 1.0 / g, 1.0 / g, 1.0 / g);
  const Eigen::Matrix4d Ms = scale.asDiagonal() * M;
  const Eigen::JacobiSVD<Eigen::Matrix4d> svd(Ms);
  const auto& sv = svd.singularValues();
  plan.condition = sv(3) > 0.0 ? sv(0) / sv(3) : INFINITY;
  if (!(plan.condition < 1e12)) {
    return make_error(
        ErrorCode::infeasible,
        fmt::format("gve_impulsive.cpp: in-plane system (10.43) singular (cond {:.3g})", plan.condition));
  }
  const Eigen::Vector4d u = Ms.fullPivLu().solve(scale.asDiagonal() * rhs);
  for (int j = 0; j < 2; ++j) {
    plan.impulse[j].t_s = tj[j];
    plan.impulse[j].theta_rad = th[j];
    plan.impulse[j].dv_lvlh_mps = astro::Vec3(u(2 * j), u(2 * j + 1), dvz[j]);
  }
  return plan;
}

double TwoImpulseKeeper::to_step(double t_s) const { return std::round(t_s / cfg_.dt_s) * cfg_.dt_s; }

bool TwoImpulseKeeper::replan_due(double t_s) const {
  return !planned_once_ || t_s >= next_replan_s_ - 0.5 * cfg_.dt_s;
}

Result<TwoImpulsePlan> TwoImpulseKeeper::replan(const ChiefMean& chief, const DifferentialElements& current,
                                                const PcoSlot& slot) {
  const auto p = secular_partials(chief.a_m, chief.i_rad, cfg_.earth);
  const double orbit_s = kTwoPi / p.lambda_dot_radps;
  auto target = pco_reference(slot, chief.t_s + orbit_s, chief.a_m, chief.i_rad, cfg_.earth);
  if (!target) return tl::unexpected(target.error());
  auto plan = plan_two_impulse(chief, current, *target, orbit_s, cfg_.earth);
  if (!plan) return plan;
  if (!cfg_.carry_across_replan) {
    dropped_mps_ += carry_.norm();
    carry_.setZero();
    carry_waiting_ = false;
  }
  plan_ = *plan;
  const double t0_step = to_step(chief.t_s);
  for (int j = 0; j < 2; ++j) {
    step_s_[j] = std::max(t0_step, to_step(plan->impulse[j].t_s));
    pending_[j] = true;
  }
  planned_once_ = true;
  next_replan_s_ = chief.t_s + cfg_.replan_every_orbits * orbit_s;
  return plan;
}

std::optional<double> TwoImpulseKeeper::next_burn_step_s() const {
  std::optional<double> t;
  if (carry_waiting_) t = last_step_s_ + cfg_.dt_s;
  for (int j = 0; j < 2; ++j) {
    if (pending_[j] && (!t || step_s_[j] < *t)) t = step_s_[j];
  }
  return t;
}

std::optional<astro::Vec3> TwoImpulseKeeper::burn_at(double t_s, double mass_kg) {
  const double half = 0.5 * cfg_.dt_s;
  bool due = carry_waiting_ && std::abs(t_s - (last_step_s_ + cfg_.dt_s)) < half;
  astro::Vec3 total = astro::Vec3::Zero();
  for (int j = 0; j < 2; ++j) {
    if (pending_[j] && std::abs(t_s - step_s_[j]) < half) {
      total += plan_->impulse[j].dv_lvlh_mps;
      pending_[j] = false;
      due = true;
    }
  }
  if (!due) return std::nullopt;
  total += carry_;
  carry_.setZero();
  carry_waiting_ = false;
  last_step_s_ = t_s;
  if (!executable(cfg_.thruster, mass_kg, total)) {  // below the minimum impulse bit: carried over
    carry_ = total;
    return std::nullopt;
  }
  const double cap = max_dv_per_step_mps(cfg_.thruster, mass_kg, cfg_.dt_s);
  if (total.norm() > cap) {  // longer than one step of thrust: the rest continues at the next step
    const astro::Vec3 exec = total * (cap / total.norm());
    carry_ = total - exec;
    carry_waiting_ = true;
    return exec;
  }
  return total;
}

}  // namespace ffsim::fsw::control
