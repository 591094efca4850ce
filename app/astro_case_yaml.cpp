#include "app/astro_case_yaml.hpp"

#include <fmt/core.h>
#include <fmt/ranges.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "astro/constants.hpp"
#include "astro/elements/anomaly.hpp"
#include "services/scenario/yaml_reader.hpp"

namespace ffsim::cli {
namespace {

using astro::compare::CompareCase;
using astro::compare::InitKind;
using astro::compare::SpacecraftCase;
using scenario::yaml::Diagnostics;
using scenario::yaml::MapReader;
using scenario::yaml::Range;

constexpr double kDeg = std::numbers::pi / 180.0;

std::vector<std::string> constants_names() {
  std::vector<std::string> out;
  for (const auto* c : astro::kAllEarthConstants) out.emplace_back(c->name);
  return out;
}

astro::Vec3 vec(const double (&v)[3]) { return {v[0], v[1], v[2]}; }

// `constants`: a set's name, or {base: NAME, mu_m3ps2, radius_m, j2..j6, omega_radps} over that set.
astro::EarthConstants read_constants(MapReader& top) {
  const YAML::Node n = top.node("constants");
  if (!n.IsDefined()) return astro::kEgm96;
  const auto by_name = [](const std::string& name) { return *astro::earth_constants_by_name(name); };
  if (n.IsScalar()) {
    std::string name = "egm96";
    // node() above marked the key; one_of reads the same scalar again.
    return top.one_of("constants", name, constants_names()) ? by_name(name) : astro::kEgm96;
  }
  MapReader m(top.diagnostics(), n, "constants", top.mark_of("constants"));
  std::string base = "egm96";
  m.one_of("base", base, constants_names(), true);
  astro::EarthConstants c = by_name(base);
  m.number("mu_m3ps2", c.mu_m3ps2, Range::positive());
  m.number("radius_m", c.radius_m, Range::positive());
  m.number("omega_radps", c.omega_radps);
  for (std::size_t k = 2; k <= 6; ++k) m.number(fmt::format("j{}", k), c.j[k]);
  m.finish();
  c.name = "custom";
  return c;
}

void read_truth(MapReader& top, CompareCase& c) {
  if (!top.has("truth")) return top.missing("truth");
  MapReader t = top.child("truth");
  std::int64_t z = c.truth.zonal_degree;
  if (t.integer("zonal_degree", z, INT64_MIN, INT64_MAX, true)) {
    if (z < 0 || z == 1 || z > 6) t.error("zonal_degree", fmt::format("{}: must be 0 (two-body) or 2..6", z));
    c.truth.zonal_degree = static_cast<int>(z);
  }
  t.enumeration("drag", c.truth.drag,
                {{"none", astro::force::DragModel::none},
                 {"exponential", astro::force::DragModel::exponential},
                 {"harris-priester", astro::force::DragModel::harris_priester}});
  t.number("cd_area_over_mass_m2pkg", c.truth.cd_area_over_mass_m2pkg, Range::non_negative());
  std::string preset = "default";
  if (t.one_of("preset", preset, {"default", "precise"})) c.truth.precise = preset == "precise";
  t.boolean("srp", c.truth.srp);
  t.enumeration("shadow", c.truth.shadow,
                {{"conical", astro::force::ShadowModel::conical},
                 {"cylindrical", astro::force::ShadowModel::cylindrical},
                 {"none", astro::force::ShadowModel::none}});
  t.number("cr_area_over_mass_m2pkg", c.truth.cr_area_over_mass_m2pkg, Range::non_negative());
  t.boolean("sun_third_body", c.truth.sun_third_body);
  t.boolean("moon_third_body", c.truth.moon_third_body);
  t.finish();
}

astro::elements::ClassicalElements read_elements(MapReader& m) {
  astro::elements::ClassicalElements el;
  m.number("a_m", el.a_m, Range::positive(), true);
  m.number("e", el.e, Range::half_open(0.0, 1.0), true);  // elliptic orbits only
  m.angle_deg("i_deg", el.i_rad, Range::any(), true);
  m.angle_deg("raan_deg", el.raan_rad);
  m.angle_deg("argp_deg", el.argp_rad);
  if (m.has("mean_anomaly_deg") && m.has("true_anomaly_deg"))
    m.error("true_anomaly_deg", "give mean_anomaly_deg or true_anomaly_deg, not both");
  m.angle_deg("mean_anomaly_deg", el.mean_anomaly_rad);
  double f = 0.0;
  if (m.angle_deg("true_anomaly_deg", f)) el.mean_anomaly_rad = astro::elements::mean_from_true(f, el.e);
  m.finish();
  return el;
}

void read_pos_vel(MapReader& m, astro::Vec3& pos, astro::Vec3& vel) {
  double p[3] = {0, 0, 0}, v[3] = {0, 0, 0};
  m.vec3("pos_m", p, true);
  m.vec3("vel_mps", v, true);
  m.finish();
  pos = vec(p);
  vel = vec(v);
}

// `init: elements|state` (a case's default or one deputy's).
std::optional<astro::compare::ModelStart> read_start(MapReader& m) {
  std::string v;
  if (!m.one_of("init", v, {"elements", "state"})) return std::nullopt;
  return v == "elements" ? astro::compare::ModelStart::elements : astro::compare::ModelStart::state;
}

// elements_are: the convention of every `elements:` of the case, never guessed; when stated, a spacecraft
// given in the other convention's key is an error.
SpacecraftCase read_spacecraft(MapReader& s, bool deputy,
                               std::optional<astro::compare::ElementConvention> elements_are) {
  using astro::compare::ElementConvention;
  SpacecraftCase sc;
  s.string("name", sc.name);
  s.number("mass_kg", sc.mass_kg, Range::positive());
  double cda = 0.0;
  if (s.number("cd_area_over_mass_m2pkg", cda, Range::non_negative())) sc.cd_area_over_mass_m2pkg = cda;
  double cra = 0.0;
  if (s.number("cr_area_over_mass_m2pkg", cra, Range::non_negative())) sc.cr_area_over_mass_m2pkg = cra;
  if (deputy) {
    if (auto start = read_start(s)) sc.start = *start;
  }
  const auto check_convention = [&](const std::string& key, ElementConvention given) {
    if (elements_are && *elements_are != given)
      s.error(key,
              fmt::format("the case says elements_are: {}", astro::compare::convention_name(*elements_are)));
  };
  std::vector<std::string> kinds = {"elements", "osculating_elements", "mean_elements", "eci"};
  if (deputy) kinds.push_back("relative_lvlh");
  int given = 0;
  for (const auto& k : kinds) given += s.has(k) ? 1 : 0;
  const std::string choices = fmt::format("{}", fmt::join(kinds, ", "));
  if (given == 0)
    s.diagnostics().error(s.mark(), s.path(), "missing required field: the initial state (" + choices + ")");
  if (given > 1)
    s.diagnostics().error(s.mark(), s.path(), "give exactly one initial state (" + choices + ")");
  if (s.has("elements")) {
    if (!elements_are) {
      s.error("elements",
              "say which elements these are: elements_are: mean|osculating (or use mean_elements or "
              "osculating_elements)");
    }
    sc.init =
        elements_are == ElementConvention::mean ? InitKind::mean_elements : InitKind::osculating_elements;
    auto m = s.child("elements");
    sc.elements = read_elements(m);
  }
  if (s.has("osculating_elements")) {
    check_convention("osculating_elements", ElementConvention::osculating);
    sc.init = InitKind::osculating_elements;
    auto m = s.child("osculating_elements");
    sc.elements = read_elements(m);
  }
  if (s.has("mean_elements")) {
    check_convention("mean_elements", ElementConvention::mean);
    sc.init = InitKind::mean_elements;
    auto m = s.child("mean_elements");
    sc.elements = read_elements(m);
  }
  if (s.has("eci")) {
    sc.init = InitKind::eci;
    auto m = s.child("eci");
    read_pos_vel(m, sc.eci.pos_eci_m, sc.eci.vel_eci_mps);
  }
  if (deputy && s.has("relative_lvlh")) {
    sc.init = InitKind::relative_lvlh;
    astro::Vec3 p, w;
    auto m = s.child("relative_lvlh");
    read_pos_vel(m, p, w);
    sc.rel_lvlh << p, w;
  }
  s.finish();
  return sc;
}

double chief_semimajor_axis(const CompareCase& c) {
  if (c.chief.init != InitKind::eci) return c.chief.elements.a_m;
  const double r = c.chief.eci.pos_eci_m.norm(), v2 = c.chief.eci.vel_eci_mps.squaredNorm();
  return 1.0 / (2.0 / r - v2 / c.earth.mu_m3ps2);  // vis-viva
}

CompareCase read_case(Diagnostics& diag, const YAML::Node& root) {
  CompareCase c;
  MapReader top(diag, root, "");
  top.string("name", c.name, true);
  top.string("title", c.title);
  top.string("source", c.source);
  std::string epoch;
  if (top.string("epoch", epoch)) {
    if (auto e = astro::time::Epoch::parse_iso8601(epoch)) {
      c.epoch = *e;
    } else {
      top.error("epoch", e.error().message);
    }
  }
  c.earth = read_constants(top);
  read_truth(top, c);
  if (auto start = read_start(top)) c.start = *start;
  std::string convention;
  if (top.one_of("elements_are", convention, {"mean", "osculating"})) {
    c.elements_are = convention == "mean" ? astro::compare::ElementConvention::mean
                                          : astro::compare::ElementConvention::osculating;
  }
  if (top.has("chief")) {
    auto m = top.child("chief");
    c.chief = read_spacecraft(m, false, c.elements_are);
  } else {
    top.missing("chief");
  }
  const YAML::Node deps = top.node("deputies");
  if (!deps.IsDefined()) {
    top.missing("deputies");
  } else if (!deps.IsSequence() || deps.size() == 0) {
    top.error("deputies", "expected a non-empty list of deputies");
  } else {
    for (std::size_t i = 0; i < deps.size(); ++i) {
      MapReader m(diag, deps[i], fmt::format("deputies[{}]", i), deps.Mark());
      auto d = read_spacecraft(m, true, c.elements_are);
      if (d.name.empty()) d.name = fmt::format("deputy-{}", i + 1);
      c.deputies.push_back(std::move(d));
    }
  }
  const YAML::Node models = top.node("models");
  if (!models.IsDefined()) {
    top.missing("models");
  } else if (!models.IsSequence() || models.size() == 0) {
    top.error("models", "expected a non-empty list of model names");
  } else {
    for (std::size_t i = 0; i < models.size(); ++i) {
      const std::string field = fmt::format("models[{}]", i);
      if (!models[i].IsScalar()) {
        diag.error(models[i].Mark(), field, "wrong type: expected a model name");
        continue;
      }
      if (auto k = astro::compare::model_from_name(models[i].Scalar())) {
        c.models.push_back(*k);
      } else {
        diag.error(models[i].Mark(), field,
                   fmt::format("unknown model '{}' (known: {})", models[i].Scalar(),
                               fmt::join(astro::compare::model_names(), ", ")));
      }
    }
  }
  if (top.has("duration_s") && top.has("duration_orbits"))
    top.error("duration_orbits", "give duration_s or duration_orbits, not both");
  if (!top.has("duration_s") && !top.has("duration_orbits"))
    diag.error(top.mark(), "duration_s", "missing required field (or duration_orbits)");
  top.number("duration_s", c.duration_s, Range::positive());
  double orbits = 0.0;
  if (top.number("duration_orbits", orbits, Range::positive()) && diag.ok()) {
    const double a = chief_semimajor_axis(c);
    if (!(a > 0.0)) {
      top.error("duration_orbits", "the chief's orbit is not elliptic");
    } else {
      c.duration_s = orbits * 2.0 * std::numbers::pi * std::sqrt(a * a * a / c.earth.mu_m3ps2);
    }
  }
  top.number("output_step_s", c.output_step_s, Range::positive(), true);
  top.finish();
  return c;
}

}  // namespace

Result<CompareCase> parse_compare_case(const std::string& yaml_text, const std::string& file_name) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    return make_error(ErrorCode::parse_error, fmt::format("{}:{}: (document): YAML syntax error: {}",
                                                          file_name, e.mark.line + 1, e.msg));
  }
  Diagnostics diag(file_name);
  CompareCase c = read_case(diag, root);
  if (!diag.ok()) return make_error(ErrorCode::parse_error, diag.text());
  if (auto ok = astro::compare::check_case(c); !ok) {
    return make_error(ErrorCode::parse_error, fmt::format("{}: {}", file_name, ok.error().message));
  }
  return c;
}

Result<CompareCase> load_compare_case(const std::string& path) {
  std::ifstream in(path);
  if (!in) return make_error(ErrorCode::io_error, fmt::format("{}: cannot open the case file", path));
  std::ostringstream text;
  text << in.rdbuf();
  return parse_compare_case(text.str(), path);
}

}  // namespace ffsim::cli
