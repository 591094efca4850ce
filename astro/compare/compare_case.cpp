#include "astro/compare/compare_case.hpp"

#include <fmt/core.h>

#include <array>
#include <cmath>
#include <memory>
#include <numbers>
#include <utility>

#include "astro/elements/brouwer.hpp"
#include "astro/formation/element_mapping.hpp"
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

bool element_given(InitKind k) { return k == InitKind::osculating_elements || k == InitKind::mean_elements; }

// Models with an element form (issue 19 item 1): ga from δæ, the others from δǣ.
bool has_element_form(ModelKind k) { return k == ModelKind::ga || k == ModelKind::vadali || mean_native(k); }

double wrap_pi(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

// æ_d − æ_c = [δa δθ δi δq1 δq2 δΩ] (m, rad, –), angles wrapped to (−π, π].
Vec6 element_difference(const NonsingularElements& d, const NonsingularElements& c) {
  Vec6 v;
  v << d.a_m - c.a_m, wrap_pi(d.theta_rad - c.theta_rad), d.i_rad - c.i_rad, d.q1 - c.q1, d.q2 - c.q2,
      wrap_pi(d.raan_rad - c.raan_rad);
  return v;
}

// Osculating and Brouwer-mean nonsingular elements of a spacecraft at t0: the given ones exactly, the other
// kind through App. E (mean → osculating) or its inverse; a state-given spacecraft from its state.
struct ElementPair {
  NonsingularElements osc, mean;
  bool mean_given = false;
};

Result<ElementPair> element_pair(const SpacecraftCase& sc, const StateEci& state0,
                                 const EarthConstants& earth) {
  ElementPair p;
  if (element_given(sc.init)) {
    auto ns = elements::to_nonsingular(sc.elements);
    if (!ns) return tl::unexpected(ns.error());
    if (sc.init == InitKind::mean_elements) {
      p.mean = *ns;
      p.osc = elements::mean_to_osculating(*ns, earth);
      p.mean_given = true;
      return p;
    }
    p.osc = *ns;
  } else {
    auto ns = elements::to_nonsingular(state0, earth.mu_m3ps2);
    if (!ns) return tl::unexpected(ns.error());
    p.osc = *ns;
  }
  auto m = elements::osculating_to_mean(p.osc, earth);
  if (!m) return tl::unexpected(m.error());
  p.mean = *m;
  return p;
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
  f.srp = c.truth.srp;
  f.shadow = c.truth.shadow;
  f.cr_area_over_mass_m2pkg = sc.cr_area_over_mass_m2pkg.value_or(c.truth.cr_area_over_mass_m2pkg);
  f.sun_gravity = c.truth.sun_third_body;
  f.moon_gravity = c.truth.moon_third_body;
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
  // Element start (nullopt: state start): δæ, δǣ at t0 and where δǣ came from.
  std::optional<Vec6> d_osc, d_mean;
  bool mean_given = false;
};

Vec3 chief_perturbation(const Setup& s, double t, const StateEci& chief) {
  return s.chief_force->perturbing_acceleration(t, chief.pos_eci_m, chief.vel_eci_mps, s.chief_mass_kg);
}

// Mean relative LVLH state → osculating LVLH at t. The mean state's frame rate is two-body (the SS family)
// or, with j2_frame, that of the J2 acceleration at the mean chief (ga-mean: GimAlfriendModel's convention).
class MeanMapper {
 public:
  MeanMapper(const Setup& s, bool j2_frame) : s_(s), j2_frame_(j2_frame), chief_(s.chief_mean_ref, true) {}
  Result<Vec6> to_osculating(const Vec6& x_mean, double t) const {
    const EarthConstants& earth = s_.c->earth;
    auto cm = chief_.chief_mean_at(t);
    if (!cm) return fail(cm, "chief mean elements");
    auto cm_eci = elements::to_state(*cm, earth.mu_m3ps2);
    if (!cm_eci) return fail(cm_eci, "chief mean state");
    const Vec3 acc_j2 = relative::j2_gravity_eci(cm_eci->pos_eci_m, earth);
    auto dm = elements::to_nonsingular(frames::lvlh_to_eci(*cm_eci, x_mean, j2_frame_ ? &acc_j2 : nullptr),
                                       earth.mu_m3ps2);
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
  bool j2_frame_;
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
      return P(std::make_unique<relative::SsJ2Model>(relative::ss_reference_from_mean(s.chief_mean_ref)));
    case ModelKind::ss_drag: {
      const double ib = relative::ss_inv_beta(s.density0_kgpm3, s.cdam_chief, s.chief_mean_ref.a_m);
      return P(std::make_unique<relative::SsDragCircularModel>(
          relative::ss_reference_from_mean(s.chief_mean_ref), ib));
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

// Which start model k has for this deputy, and how its initial condition was built.
std::string init_detail(ModelKind k, const Setup& s) {
  if (!s.d_osc || !has_element_form(k)) return "state";
  if (k == ModelKind::ga) return "δæ osc, D(t0)";
  const char* from = s.mean_given ? "" : " (from osc)";
  if (k == ModelKind::ga_mean) return fmt::format("δǣ mean{}", from);
  if (k == ModelKind::vadali) return fmt::format("ΣDδǣ mean{}", from);
  if (k == ModelKind::ss || k == ModelKind::ss_drag) return fmt::format("Σ̄δǣ+SS ẏ0 mean{}", from);
  return fmt::format("Σ̄δǣ mean{}", from);
}

Result<std::vector<Vec6>> predict(ModelKind k, const Setup& s, const std::vector<double>& times) {
  const EarthConstants& earth = s.c->earth;
  const bool from_elements = s.d_osc.has_value() && has_element_form(k);
  const MeanMapper mapper(s, k == ModelKind::ga_mean);
  std::vector<Vec6> out;
  out.reserve(times.size());
  if (from_elements && (k == ModelKind::ga || k == ModelKind::ga_mean)) {
    // The geometric method itself: x(t) = Σ(t) D(t) φ̄(t, t0) D⁻¹(t0) δæ(t0), or Σ̄(t) φ̄(t, t0) δǣ(t0).
    const relative::GimAlfriendModel ga(s.chief_mean_ref, k == ModelKind::ga_mean);
    for (const double t : times) {
      Result<Vec6> x =
          k == ModelKind::ga
              ? ga.propagate_elements(*s.d_osc, 0.0, t)
              : ga.element_jacobian(0.0, t).map([&](const Mat6& j) { return Vec6(j * *s.d_mean); });
      if (!x) return fail(x, fmt::format("{} at t = {} s", model_name(k), t));
      if (k == ModelKind::ga) {
        out.push_back(*x);
        continue;
      }
      auto osc = mapper.to_osculating(*x, t);
      if (!osc) return fail(osc, fmt::format("{}: mean → osculating at t = {} s", model_name(k), t));
      out.push_back(*osc);
    }
    return out;
  }
  auto model = make_model(k, s);
  if (!model) return tl::unexpected(model.error());
  Vec6 x0 = s.x0_osc;
  if (from_elements && k == ModelKind::vadali) {
    // x0 = Σ(t0) D(t0) δǣ(t0): the osculating LVLH state, J2 frame rate, to first order in δǣ.
    auto j = relative::GimAlfriendModel(s.chief_mean_ref, false).element_jacobian(0.0, 0.0);
    if (!j) return fail(j, "vadali: Σ(t0) D(t0)");
    x0 = *j * *s.d_mean;
  } else if (from_elements) {
    // Σ̄(t0): the chief-mean LVLH (two-body frame rate, as MeanMapper reads it) per unit δǣ.
    auto j = formation::lvlh_from_delta_elements_matrix(s.chief_mean, earth.mu_m3ps2);
    if (!j) return fail(j, fmt::format("{}: Σ̄(t0)", model_name(k)));
    x0 = *j * *s.d_mean;
    if (k == ModelKind::ss || k == ModelKind::ss_drag) {
      const auto ref = relative::ss_reference_from_mean(s.chief_mean_ref);
      x0 = relative::ss_start_from_mean_lvlh(x0, (*s.d_mean)(0),
                                             relative::ss_constants(ref.a_m, ref.i_rad, ref.earth));
    }
  } else if (mean_native(k)) {
    auto cm = elements::to_state(s.chief_mean, earth.mu_m3ps2);
    auto dm = elements::to_state(s.deputy_mean, earth.mu_m3ps2);
    if (!cm || !dm) return make_error(ErrorCode::invalid_argument, "mean elements do not map to a state");
    const Vec3 acc_j2 = relative::j2_gravity_eci(cm->pos_eci_m, earth);
    x0 = frames::eci_to_lvlh(*cm, *dm, k == ModelKind::ga_mean ? &acc_j2 : nullptr);
  }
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

std::string_view start_name(ModelStart st) { return st == ModelStart::elements ? "elements" : "state"; }

std::string_view convention_name(ElementConvention cv) {
  return cv == ElementConvention::mean ? "mean" : "osculating";
}

ModelStart start_of(const CompareCase& c, const SpacecraftCase& d) {
  return d.start.value_or(c.start.value_or(element_given(d.init) ? ModelStart::elements : ModelStart::state));
}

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
    if (start_of(c, d) == ModelStart::elements && !element_given(d.init)) {
      return make_error(ErrorCode::invalid_argument,
                        fmt::format("{}: init = elements needs the deputy in mean_elements or "
                                    "osculating_elements (it is given as a state)",
                                    where));
    }
  }
  if (c.elements_are) {
    const InitKind want =
        *c.elements_are == ElementConvention::mean ? InitKind::mean_elements : InitKind::osculating_elements;
    auto check = [&](const SpacecraftCase& sc, const std::string& where) -> Result<void> {
      if (element_given(sc.init) && sc.init != want) {
        return make_error(ErrorCode::invalid_argument,
                          fmt::format("{}: given in {} elements, but the case says elements_are: {}", where,
                                      sc.init == InitKind::mean_elements ? "mean" : "osculating",
                                      convention_name(*c.elements_are)));
      }
      return {};
    };
    if (auto r = check(c.chief, "chief"); !r) return r;
    for (std::size_t i = 0; i < c.deputies.size(); ++i) {
      if (auto r = check(c.deputies[i], fmt::format("deputies[{}]", i)); !r) return r;
    }
  }
  if (!(c.chief.mass_kg > 0.0)) {
    return make_error(ErrorCode::invalid_argument,
                      fmt::format("chief.mass_kg = {}: must be > 0", c.chief.mass_kg));
  }
  return {};
}

force::ForceModelConfig truth_force_config(const CompareCase& c, const SpacecraftCase& sc) {
  return force_config(c, sc);
}

Result<StateEci> initial_state(const CompareCase& c, const SpacecraftCase& sc) {
  if (sc.init == InitKind::relative_lvlh)
    return make_error(ErrorCode::invalid_argument, fmt::format("{}: given relative to the chief", sc.name));
  return state_from_elements(sc, c.earth);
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

  // Models. The chief's reference elements: the given ones where the case gives elements.
  auto chief_pair = element_pair(c.chief, *chief0, earth);
  if (!chief_pair) return fail(chief_pair, "chief mean elements (Brouwer)");
  auto chief_osc_el = elements::to_classical(*chief0, earth.mu_m3ps2);
  if (!chief_osc_el) return fail(chief_osc_el, "chief osculating elements");
  const NonsingularElements chief_mean = chief_pair->mean;
  auto chief_mean_el = elements::to_classical(chief_mean);
  if (!chief_mean_el) return fail(chief_mean_el, "chief mean classical elements");

  CompareReport out;
  out.samples = static_cast<int>(times.size());
  out.duration_s = c.duration_s;
  out.truth_range0_m = range_of(truth.front().front());
  int done = 0;
  for (std::size_t i = 0; i < c.deputies.size(); ++i) {
    const auto& dep = c.deputies[i];
    auto dm = mean_of(deputy0[i], earth);
    if (!dm) return fail(dm, fmt::format("deputies[{}] mean elements (Brouwer)", i));
    Setup s{&c,
            &chief_force,
            *chief0,
            deputy0[i],
            c.chief.mass_kg,
            truth[i].front(),
            *chief_osc_el,
            chief_mean,
            *dm,
            ChiefReference::from_elements(*chief_osc_el, 0.0, earth),
            ChiefReference::from_elements(*chief_mean_el, 0.0, earth),
            chief_force.density_kgpm3(0.0, chief0->pos_eci_m),
            force_config(c, c.chief).cd_area_over_mass_m2pkg,
            force_config(c, dep).cd_area_over_mass_m2pkg,
            std::nullopt,
            std::nullopt,
            false};
    const ModelStart start = start_of(c, dep);
    DeputyStart ds{dep.name, start, "", ""};
    switch (dep.init) {
      case InitKind::mean_elements:
        ds.given = "mean elements";
        break;
      case InitKind::osculating_elements:
        ds.given = "osculating elements";
        break;
      case InitKind::eci:
        ds.given = "eci state";
        break;
      case InitKind::relative_lvlh:
        ds.given = "relative lvlh state";
        break;
    }
    if (start == ModelStart::elements) {
      auto dp = element_pair(dep, deputy0[i], earth);
      if (!dp) return fail(dp, fmt::format("deputies[{}] elements", i));
      s.d_osc = element_difference(dp->osc, chief_pair->osc);
      s.d_mean = element_difference(dp->mean, chief_pair->mean);
      s.mean_given = dp->mean_given && chief_pair->mean_given;
      ds.mean_from = s.mean_given ? "as given" : "Brouwer inverse of the osculating elements";
    }
    out.starts.push_back(ds);
    for (const ModelKind k : c.models) {
      report(truth_share + (1.0 - truth_share) * done / n_models, model_name(k));
      auto pred = predict(k, s, times);
      if (!pred) return fail(pred, fmt::format("deputy '{}'", dep.name));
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
      const bool el = s.d_osc.has_value() && has_element_form(k);
      out.rows.push_back({dep.name, std::string(model_name(k)), el ? ModelStart::elements : ModelStart::state,
                          init_detail(k, s), ax.stats(), ay.stats(), az.stats(), ar.stats(), arr.stats()});
      ++done;
    }
  }
  report(1.0, "done");
  return out;
}

}  // namespace ffsim::astro::compare
