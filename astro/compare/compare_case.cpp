#include "astro/compare/compare_case.hpp"

#include <fmt/core.h>

#include <array>
#include <cmath>
#include <memory>
#include <utility>

#include "astro/elements/brouwer.hpp"
#include "astro/frames/lvlh.hpp"
#include "astro/propagation/propagator.hpp"
#include "astro/relative/cw.hpp"
#include "astro/relative/gim_alfriend.hpp"
#include "astro/relative/nonlinear.hpp"
#include "astro/relative/ss_drag.hpp"
#include "astro/relative/ss_j2.hpp"
#include "astro/relative/vadali_j2.hpp"
#include "astro/relative/ya.hpp"

namespace ffsim::astro::compare {
namespace {

using elements::ClassicalElements;
using elements::NonsingularElements;
using relative::ChiefReference;

constexpr std::array<std::string_view, 10> kNames{
    "cw", "ya", "nonlinear", "nonlinear-j2", "ss", "ss-drag", "ss-drag-ecc", "vadali", "ga", "ga-mean"};
constexpr std::array<ModelKind, 10> kKinds{ModelKind::cw,           ModelKind::ya,     ModelKind::nonlinear,
                                           ModelKind::nonlinear_j2, ModelKind::ss,     ModelKind::ss_drag,
                                           ModelKind::ss_drag_ecc,  ModelKind::vadali, ModelKind::ga,
                                           ModelKind::ga_mean};

template <class T>
tl::unexpected<Error> fail(const Result<T>& r, std::string_view context) {
  return tl::unexpected(Error{r.error().code, fmt::format("{}: {}", context, r.error().message)});
}

bool mean_native(ModelKind k) {
  return k == ModelKind::ss || k == ModelKind::ss_drag || k == ModelKind::ss_drag_ecc ||
         k == ModelKind::ga_mean;
}
// Models whose propagate() is a pure flow may be restarted at every sample; the others (SS cross-track
// constants recovered from the initial state, closed forms) are always propagated from t = 0.
bool sequential(ModelKind k) {
  return k == ModelKind::nonlinear || k == ModelKind::nonlinear_j2 || k == ModelKind::vadali ||
         k == ModelKind::ss_drag_ecc;
}

Result<StateEci> state_from_elements(const SpacecraftCase& sc, const EarthConstants& earth) {
  if (sc.init == InitKind::eci) return sc.eci;
  if (sc.init == InitKind::osculating_elements) return elements::to_state(sc.elements, earth.mu_m3ps2);
  auto ns = elements::to_nonsingular(sc.elements);
  if (!ns) return tl::unexpected(ns.error());
  return elements::to_state(elements::mean_to_osculating(*ns, earth), earth.mu_m3ps2);
}

Result<NonsingularElements> mean_of(const StateEci& s, const EarthConstants& earth) {
  auto osc = elements::to_nonsingular(s, earth.mu_m3ps2);
  if (!osc) return tl::unexpected(osc.error());
  return elements::osculating_to_mean(*osc, earth);
}

force::ForceModelConfig force_config(const CompareCase& c, const SpacecraftCase& sc) {
  force::ForceModelConfig f;
  f.earth = c.earth;
  f.zonal_max_degree = c.truth.zonal_degree;
  f.drag = c.truth.drag;
  f.cd_area_over_mass_m2pkg = sc.cd_area_over_mass_m2pkg.value_or(c.truth.cd_area_over_mass_m2pkg);
  f.reference_mass_kg = sc.mass_kg;
  return f;
}

struct Accumulator {
  double max_abs = 0.0, sum_sq = 0.0, last = 0.0;
  int n = 0;
  void add(double v) {
    max_abs = std::max(max_abs, std::abs(v));
    sum_sq += v * v;
    last = v;
    ++n;
  }
  ErrorStats stats() const { return {max_abs, n > 0 ? std::sqrt(sum_sq / n) : 0.0, last}; }
};

double range_of(const Vec6& x) { return x.head<3>().norm(); }
double range_rate_of(const Vec6& x) {
  const double r = x.head<3>().norm();
  return r > 0.0 ? x.head<3>().dot(x.tail<3>()) / r : 0.0;
}

// Everything a model needs about the chief and one deputy at t = 0.
struct Setup {
  const CompareCase* c;
  const force::ForceModel* chief_force;
  StateEci chief0, deputy0;
  double chief_mass_kg;
  Vec6 x0_osc;  // truth osculating LVLH state
  ClassicalElements chief_osc_el;
  NonsingularElements chief_mean, deputy_mean;
  ChiefReference chief_osc_ref, chief_mean_ref;
  double density0_kgpm3, cdam_chief, cdam_deputy;
};

Vec3 chief_perturbation(const Setup& s, double t, const StateEci& chief) {
  return s.chief_force->perturbing_acceleration(t, chief.pos_eci_m, chief.vel_eci_mps, s.chief_mass_kg);
}

// Mean relative LVLH state (two-body frame rate) → osculating LVLH at t.
class MeanMapper {
 public:
  explicit MeanMapper(const Setup& s) : s_(s), chief_(s.chief_mean_ref, true) {}
  Result<Vec6> to_osculating(const Vec6& x_mean, double t) const {
    const EarthConstants& earth = s_.c->earth;
    auto cm = chief_.chief_mean_at(t);
    if (!cm) return fail(cm, "chief mean elements");
    auto cm_eci = elements::to_state(*cm, earth.mu_m3ps2);
    if (!cm_eci) return fail(cm_eci, "chief mean state");
    auto dm = elements::to_nonsingular(frames::lvlh_to_eci(*cm_eci, x_mean), earth.mu_m3ps2);
    if (!dm) return fail(dm, "deputy mean elements");
    auto co = elements::to_state(elements::mean_to_osculating(*cm, earth), earth.mu_m3ps2);
    auto dosc = elements::to_state(elements::mean_to_osculating(*dm, earth), earth.mu_m3ps2);
    if (!co) return fail(co, "chief osculating state");
    if (!dosc) return fail(dosc, "deputy osculating state");
    const Vec3 acc = chief_perturbation(s_, t, *co);
    return frames::eci_to_lvlh(*co, *dosc, &acc);
  }

 private:
  const Setup& s_;
  relative::GimAlfriendModel chief_;  // only its secular J2 propagation of the chief's mean elements is used
};

Result<std::unique_ptr<relative::RelativeModel>> make_model(ModelKind k, const Setup& s) {
  using P = std::unique_ptr<relative::RelativeModel>;
  const EarthConstants& earth = s.c->earth;
  switch (k) {
    case ModelKind::cw:
      return P(std::make_unique<relative::CwModel>(relative::CwModel::from_chief(s.chief_osc_ref)));
    case ModelKind::ya:
      return P(std::make_unique<relative::YaModel>(s.chief_osc_ref));
    case ModelKind::nonlinear:
      return P(std::make_unique<relative::NonlinearKeplerModel>(s.chief_osc_ref));
    case ModelKind::nonlinear_j2:
      return P(std::make_unique<relative::NonlinearJ2Model>(s.chief0, 0.0, earth));
    case ModelKind::ss:
      return P(std::make_unique<relative::SsJ2Model>(s.chief_mean_ref));
    case ModelKind::ss_drag: {
      const double ib = relative::ss_inv_beta(s.density0_kgpm3, s.cdam_chief, s.chief_mean_ref.a_m);
      return P(std::make_unique<relative::SsDragCircularModel>(s.chief_mean_ref, ib));
    }
    case ModelKind::ss_drag_ecc: {
      relative::SsDragEccentricParams p;
      p.inv_beta_chief = relative::ss_inv_beta(s.density0_kgpm3, s.cdam_chief, s.chief_mean_ref.a_m);
      p.inv_beta_deputy = relative::ss_inv_beta(s.density0_kgpm3, s.cdam_deputy, s.chief_mean_ref.a_m);
      return P(std::make_unique<relative::SsDragEccentricModel>(s.chief_mean_ref, p));
    }
    case ModelKind::vadali:
      return P(std::make_unique<relative::VadaliJ2Model>(s.chief_mean_ref));
    case ModelKind::ga:
      return P(std::make_unique<relative::GimAlfriendModel>(s.chief_mean_ref, false));
    case ModelKind::ga_mean:
      return P(std::make_unique<relative::GimAlfriendModel>(s.chief_mean_ref, true));
  }
  return make_error(ErrorCode::invalid_argument, "unknown model");
}

Result<std::vector<Vec6>> predict(ModelKind k, const Setup& s, const std::vector<double>& times) {
  auto model = make_model(k, s);
  if (!model) return tl::unexpected(model.error());
  const EarthConstants& earth = s.c->earth;
  Vec6 x0 = s.x0_osc;
  if (mean_native(k)) {
    auto cm = elements::to_state(s.chief_mean, earth.mu_m3ps2);
    auto dm = elements::to_state(s.deputy_mean, earth.mu_m3ps2);
    if (!cm || !dm) return make_error(ErrorCode::invalid_argument, "mean elements do not map to a state");
    x0 = frames::eci_to_lvlh(*cm, *dm);
  }
  const MeanMapper mapper(s);
  std::vector<Vec6> out;
  out.reserve(times.size());
  Vec6 x = x0;
  double t_prev = 0.0;
  for (const double t : times) {
    auto xt = sequential(k) ? (*model)->propagate(x, t_prev, t) : (*model)->propagate(x0, 0.0, t);
    if (!xt) return fail(xt, fmt::format("{} at t = {} s", model_name(k), t));
    x = *xt;
    t_prev = t;
    if (mean_native(k)) {
      auto osc = mapper.to_osculating(x, t);
      if (!osc) return fail(osc, fmt::format("{}: mean → osculating at t = {} s", model_name(k), t));
      out.push_back(*osc);
    } else {
      out.push_back(x);
    }
  }
  return out;
}

Result<void> check_elements(const ClassicalElements& el, const std::string& where) {
  if (!(el.a_m > 0.0) || !std::isfinite(el.a_m)) {
    return make_error(ErrorCode::invalid_argument, fmt::format("{}.a_m = {}: must be > 0", where, el.a_m));
  }
  if (!(el.e >= 0.0 && el.e < 1.0)) {
    return make_error(ErrorCode::invalid_argument,
                      fmt::format("{}.e = {}: must be in [0, 1) (elliptic orbits only)", where, el.e));
  }
  return {};
}

}  // namespace

std::optional<ModelKind> model_from_name(std::string_view name) {
  for (std::size_t i = 0; i < kNames.size(); ++i) {
    if (kNames[i] == name) return kKinds[i];
  }
  return std::nullopt;
}

std::string_view model_name(ModelKind kind) {
  for (std::size_t i = 0; i < kKinds.size(); ++i) {
    if (kKinds[i] == kind) return kNames[i];
  }
  return "?";
}

std::span<const std::string_view> model_names() { return kNames; }

Result<void> check_case(const CompareCase& c) {
  if (!(c.duration_s > 0.0) || !std::isfinite(c.duration_s)) {
    return make_error(ErrorCode::invalid_argument, fmt::format("duration = {} s: must be > 0", c.duration_s));
  }
  if (!(c.output_step_s > 0.0) || !std::isfinite(c.output_step_s)) {
    return make_error(ErrorCode::invalid_argument,
                      fmt::format("output_step_s = {}: must be > 0", c.output_step_s));
  }
  if (c.truth.zonal_degree < 0 || c.truth.zonal_degree > 6 || c.truth.zonal_degree == 1) {
    return make_error(ErrorCode::invalid_argument,
                      fmt::format("truth.zonal_degree = {}: must be 0 or 2..6", c.truth.zonal_degree));
  }
  if (c.chief.init == InitKind::relative_lvlh) {
    return make_error(ErrorCode::invalid_argument, "chief: needs elements, not a relative state");
  }
  if (c.chief.init != InitKind::eci) {
    if (auto r = check_elements(c.chief.elements, "chief"); !r) return r;
  }
  if (c.deputies.empty()) return make_error(ErrorCode::invalid_argument, "deputies: at least one is needed");
  if (c.models.empty()) return make_error(ErrorCode::invalid_argument, "models: at least one is needed");
  for (std::size_t i = 0; i < c.deputies.size(); ++i) {
    const auto& d = c.deputies[i];
    const std::string where = fmt::format("deputies[{}]", i);
    if (d.init == InitKind::osculating_elements || d.init == InitKind::mean_elements) {
      if (auto r = check_elements(d.elements, where); !r) return r;
    }
    if (!(d.mass_kg > 0.0)) {
      return make_error(ErrorCode::invalid_argument,
                        fmt::format("{}.mass_kg = {}: must be > 0", where, d.mass_kg));
    }
  }
  if (!(c.chief.mass_kg > 0.0)) {
    return make_error(ErrorCode::invalid_argument,
                      fmt::format("chief.mass_kg = {}: must be > 0", c.chief.mass_kg));
  }
  return {};
}

Result<CompareReport> run_compare(const CompareCase& c, const ProgressFn& progress) {
  if (auto ok = check_case(c); !ok) return tl::unexpected(ok.error());
  const EarthConstants& earth = c.earth;
  auto report = [&](double f, std::string_view stage) {
    if (progress) progress(f, stage);
  };

  // Output times t_k = k·Δt, the last one at the duration.
  std::vector<double> times;
  const int steps = static_cast<int>(std::ceil(c.duration_s / c.output_step_s - 1e-9));
  for (int k = 0; k <= steps; ++k) times.push_back(std::min(k * c.output_step_s, c.duration_s));

  // Initial truth states.
  const force::ForceModel chief_force(force_config(c, c.chief), c.epoch);
  auto chief0 = state_from_elements(c.chief, earth);
  if (!chief0) return fail(chief0, "chief");
  const Vec3 acc0 =
      chief_force.perturbing_acceleration(0.0, chief0->pos_eci_m, chief0->vel_eci_mps, c.chief.mass_kg);
  std::vector<StateEci> deputy0;
  std::vector<force::ForceModel> deputy_force;
  for (std::size_t i = 0; i < c.deputies.size(); ++i) {
    const auto& d = c.deputies[i];
    deputy_force.emplace_back(force_config(c, d), c.epoch);
    if (d.init == InitKind::relative_lvlh) {
      deputy0.push_back(frames::lvlh_to_eci(*chief0, d.rel_lvlh, &acc0));
    } else {
      auto s = state_from_elements(d, earth);
      if (!s) return fail(s, fmt::format("deputies[{}]", i));
      deputy0.push_back(*s);
    }
  }

  // Truth: one CVODE integrator per spacecraft.
  propagation::PropagatorConfig pcfg;
  pcfg.tol = c.truth.precise ? propagation::precise_tolerances() : propagation::default_tolerances();
  auto chief_prop = propagation::Propagator::create(chief_force, *chief0, c.chief.mass_kg, 0.0, pcfg);
  if (!chief_prop) return fail(chief_prop, "chief propagator");
  std::vector<std::unique_ptr<propagation::Propagator>> deputy_prop;
  for (std::size_t i = 0; i < deputy0.size(); ++i) {
    auto p = propagation::Propagator::create(deputy_force[i], deputy0[i], c.deputies[i].mass_kg, 0.0, pcfg);
    if (!p) return fail(p, fmt::format("deputies[{}] propagator", i));
    deputy_prop.push_back(std::move(*p));
  }
  std::vector<std::vector<Vec6>> truth(deputy0.size());
  const double n_models = static_cast<double>(c.models.size() * c.deputies.size());
  const double truth_share = 1.0 / (1.0 + n_models);
  for (std::size_t k = 0; k < times.size(); ++k) {
    const double t = times[k];
    auto cs = (*chief_prop)->advance_to(t);
    if (!cs) return fail(cs, fmt::format("truth chief at t = {} s", t));
    const Vec3 acc =
        chief_force.perturbing_acceleration(t, cs->pos_eci_m, cs->vel_eci_mps, (*chief_prop)->mass_kg());
    for (std::size_t i = 0; i < deputy_prop.size(); ++i) {
      auto ds = deputy_prop[i]->advance_to(t);
      if (!ds) return fail(ds, fmt::format("truth deputies[{}] at t = {} s", i, t));
      truth[i].push_back(frames::eci_to_lvlh(*cs, *ds, &acc));
    }
    if (k % 50 == 0)
      report(truth_share * static_cast<double>(k) / static_cast<double>(times.size()), "truth");
  }

  // Models, from the same truth initial condition.
  auto chief_osc_el = elements::to_classical(*chief0, earth.mu_m3ps2);
  if (!chief_osc_el) return fail(chief_osc_el, "chief osculating elements");
  auto chief_mean = mean_of(*chief0, earth);
  if (!chief_mean) return fail(chief_mean, "chief mean elements (Brouwer)");
  auto chief_mean_el = elements::to_classical(*chief_mean);
  if (!chief_mean_el) return fail(chief_mean_el, "chief mean classical elements");

  CompareReport out;
  out.samples = static_cast<int>(times.size());
  out.duration_s = c.duration_s;
  out.truth_range0_m = range_of(truth.front().front());
  int done = 0;
  for (std::size_t i = 0; i < c.deputies.size(); ++i) {
    auto dm = mean_of(deputy0[i], earth);
    if (!dm) return fail(dm, fmt::format("deputies[{}] mean elements (Brouwer)", i));
    Setup s{&c,
            &chief_force,
            *chief0,
            deputy0[i],
            c.chief.mass_kg,
            truth[i].front(),
            *chief_osc_el,
            *chief_mean,
            *dm,
            ChiefReference::from_elements(*chief_osc_el, 0.0, earth),
            ChiefReference::from_elements(*chief_mean_el, 0.0, earth),
            chief_force.density_kgpm3(0.0, chief0->pos_eci_m),
            force_config(c, c.chief).cd_area_over_mass_m2pkg,
            force_config(c, c.deputies[i]).cd_area_over_mass_m2pkg};
    for (const ModelKind k : c.models) {
      report(truth_share + (1.0 - truth_share) * done / n_models, model_name(k));
      auto pred = predict(k, s, times);
      if (!pred) return fail(pred, fmt::format("deputy '{}'", c.deputies[i].name));
      Accumulator ax, ay, az, ar, arr;
      for (std::size_t j = 0; j < times.size(); ++j) {
        const Vec6& m = (*pred)[j];
        const Vec6& tr = truth[i][j];
        ax.add(m(0) - tr(0));
        ay.add(m(1) - tr(1));
        az.add(m(2) - tr(2));
        ar.add(range_of(m) - range_of(tr));
        arr.add(range_rate_of(m) - range_rate_of(tr));
      }
      out.rows.push_back({c.deputies[i].name, std::string(model_name(k)), ax.stats(), ay.stats(), az.stats(),
                          ar.stats(), arr.stats()});
      ++done;
    }
  }
  report(1.0, "done");
  return out;
}

}  // namespace ffsim::astro::compare
