#include "app/astro_case_yaml.hpp"

#include <fmt/core.h>
#include <fmt/ranges.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <initializer_list>
#include <numbers>
#include <optional>
#include <sstream>
#include <string_view>

#include "astro/constants.hpp"
#include "astro/elements/anomaly.hpp"

namespace ffsim::cli {
namespace {

using astro::compare::CompareCase;
using astro::compare::InitKind;
using astro::compare::SpacecraftCase;

constexpr double kDeg = std::numbers::pi / 180.0;

struct ParseFailure {
  std::string message;
};

class CaseParser {
 public:
  explicit CaseParser(std::string file) : file_(std::move(file)) {}

  CompareCase parse(const YAML::Node& root) {
    expect_map(root, "(top level)");
    check_keys(root, "",
               {"name", "title", "source", "epoch", "constants", "truth", "chief", "deputies", "models",
                "duration_s", "duration_orbits", "output_step_s", "init", "elements_are"});
    CompareCase c;
    c.name = get_string(required(root, "name", ""), "name");
    if (auto n = root["title"]) c.title = get_string(n, "title");
    if (auto n = root["source"]) c.source = get_string(n, "source");
    if (auto n = root["epoch"]) {
      auto e = astro::time::Epoch::parse_iso8601(get_string(n, "epoch"));
      if (!e) fail(n, "epoch", e.error().message);
      c.epoch = *e;
    }
    if (auto n = root["constants"]) c.earth = parse_constants(n);
    parse_truth(required(root, "truth", ""), c);
    if (auto n = root["init"]) c.start = parse_start(n, "init");
    if (auto n = root["elements_are"]) {
      const std::string v = get_string(n, "elements_are");
      if (v == "mean") {
        c.elements_are = astro::compare::ElementConvention::mean;
      } else if (v == "osculating") {
        c.elements_are = astro::compare::ElementConvention::osculating;
      } else {
        fail(n, "elements_are", fmt::format("'{}': expected mean or osculating", v));
      }
    }
    elements_are_ = c.elements_are;
    c.chief = parse_spacecraft(required(root, "chief", ""), "chief", false);
    const YAML::Node deps = required(root, "deputies", "");
    if (!deps.IsSequence() || deps.size() == 0)
      fail(deps, "deputies", "expected a non-empty list of deputies");
    for (std::size_t i = 0; i < deps.size(); ++i) {
      auto d = parse_spacecraft(deps[i], fmt::format("deputies[{}]", i), true);
      if (d.name.empty()) d.name = fmt::format("deputy-{}", i + 1);
      c.deputies.push_back(std::move(d));
    }
    parse_models(required(root, "models", ""), c);
    const YAML::Node ds = root["duration_s"], dorb = root["duration_orbits"];
    if (ds && dorb) fail(dorb, "duration_orbits", "give duration_s or duration_orbits, not both");
    if (!ds && !dorb) fail(root, "duration_s", "missing field (or duration_orbits)");
    if (ds) {
      c.duration_s = get_double(ds, "duration_s");
      if (!(c.duration_s > 0.0)) fail(ds, "duration_s", fmt::format("{} s: must be > 0", c.duration_s));
    } else {
      const double orbits = get_double(dorb, "duration_orbits");
      if (!(orbits > 0.0)) fail(dorb, "duration_orbits", fmt::format("{}: must be > 0", orbits));
      const double a = chief_semimajor_axis(c);
      if (!(a > 0.0)) fail(dorb, "duration_orbits", "the chief's orbit is not elliptic");
      c.duration_s = orbits * 2.0 * std::numbers::pi * std::sqrt(a * a * a / c.earth.mu_m3ps2);
    }
    const YAML::Node step = required(root, "output_step_s", "");
    c.output_step_s = get_double(step, "output_step_s");
    if (!(c.output_step_s > 0.0)) {
      fail(step, "output_step_s", fmt::format("{} s: must be > 0", c.output_step_s));
    }
    return c;
  }

 private:
  [[noreturn]] void fail(const YAML::Node& at, std::string_view field, std::string_view problem) const {
    const YAML::Mark m = at.IsDefined() ? at.Mark() : YAML::Mark::null_mark();
    if (m.is_null()) throw ParseFailure{fmt::format("{}: {}: {}", file_, field, problem)};
    throw ParseFailure{fmt::format("{}:{}:{}: {}: {}", file_, m.line + 1, m.column + 1, field, problem)};
  }

  static std::string join(std::string_view path, std::string_view key) {
    return path.empty() ? std::string(key) : fmt::format("{}.{}", path, key);
  }

  void expect_map(const YAML::Node& n, std::string_view path) const {
    if (!n.IsMap()) fail(n, path, "expected a mapping of key: value");
  }

  void check_keys(const YAML::Node& n, std::string_view path,
                  std::initializer_list<std::string_view> allowed) {
    for (const auto& kv : n) {
      const std::string key = kv.first.as<std::string>();
      bool ok = false;
      for (auto a : allowed) ok = ok || a == key;
      if (!ok) {
        fail(kv.first, join(path, key),
             fmt::format("unknown key (allowed here: {})", fmt::join(allowed, ", ")));
      }
    }
  }

  YAML::Node required(const YAML::Node& map, std::string_view key, std::string_view path) const {
    YAML::Node n = map[std::string(key)];
    if (!n) fail(map, join(path, key), "missing field");
    return n;
  }

  std::string get_string(const YAML::Node& n, std::string_view field) const {
    if (!n.IsScalar()) fail(n, field, "expected a string");
    return n.as<std::string>();
  }

  double get_double(const YAML::Node& n, std::string_view field) const {
    if (!n.IsScalar()) fail(n, field, "expected a number");
    try {
      const double v = n.as<double>();
      if (!std::isfinite(v)) fail(n, field, fmt::format("'{}' is not a finite number", n.Scalar()));
      return v;
    } catch (const YAML::BadConversion&) {
      fail(n, field, fmt::format("expected a number, got '{}'", n.Scalar()));
    }
  }

  int get_int(const YAML::Node& n, std::string_view field) const {
    if (!n.IsScalar()) fail(n, field, "expected an integer");
    try {
      return n.as<int>();
    } catch (const YAML::BadConversion&) {
      fail(n, field, fmt::format("expected an integer, got '{}'", n.Scalar()));
    }
  }

  astro::Vec3 get_vec3(const YAML::Node& n, std::string_view field) const {
    if (!n.IsSequence() || n.size() != 3) fail(n, field, "expected a list of 3 numbers [x, y, z]");
    astro::Vec3 v;
    for (std::size_t k = 0; k < 3; ++k)
      v(static_cast<int>(k)) = get_double(n[k], fmt::format("{}[{}]", field, k));
    return v;
  }

  astro::EarthConstants parse_constants(const YAML::Node& n) {
    auto by_name = [&](const YAML::Node& at, std::string_view field) {
      const std::string name = get_string(at, field);
      auto c = astro::earth_constants_by_name(name);
      if (!c) {
        std::vector<std::string_view> names;
        for (const auto* k : astro::kAllEarthConstants) names.push_back(k->name);
        fail(at, field, fmt::format("unknown constants set '{}' (known: {})", name, fmt::join(names, ", ")));
      }
      return *c;
    };
    if (n.IsScalar()) return by_name(n, "constants");
    expect_map(n, "constants");
    check_keys(n, "constants", {"base", "mu_m3ps2", "radius_m", "j2", "j3", "j4", "j5", "j6", "omega_radps"});
    astro::EarthConstants c = by_name(required(n, "base", "constants"), "constants.base");
    if (auto v = n["mu_m3ps2"]) c.mu_m3ps2 = get_double(v, "constants.mu_m3ps2");
    if (auto v = n["radius_m"]) c.radius_m = get_double(v, "constants.radius_m");
    if (auto v = n["omega_radps"]) c.omega_radps = get_double(v, "constants.omega_radps");
    for (int k = 2; k <= 6; ++k) {
      const std::string key = fmt::format("j{}", k);
      if (auto v = n[key]) c.j[static_cast<std::size_t>(k)] = get_double(v, "constants." + key);
    }
    if (!(c.mu_m3ps2 > 0.0)) fail(n, "constants.mu_m3ps2", "must be > 0");
    if (!(c.radius_m > 0.0)) fail(n, "constants.radius_m", "must be > 0");
    c.name = "custom";
    return c;
  }

  void parse_truth(const YAML::Node& n, CompareCase& c) {
    expect_map(n, "truth");
    check_keys(n, "truth", {"zonal_degree", "drag", "cd_area_over_mass_m2pkg", "preset"});
    const YAML::Node z = required(n, "zonal_degree", "truth");
    c.truth.zonal_degree = get_int(z, "truth.zonal_degree");
    if (c.truth.zonal_degree < 0 || c.truth.zonal_degree == 1 || c.truth.zonal_degree > 6) {
      fail(z, "truth.zonal_degree", fmt::format("{}: must be 0 (two-body) or 2..6", c.truth.zonal_degree));
    }
    if (auto d = n["drag"]) {
      const std::string s = get_string(d, "truth.drag");
      if (s == "none") {
        c.truth.drag = astro::force::DragModel::none;
      } else if (s == "exponential") {
        c.truth.drag = astro::force::DragModel::exponential;
      } else if (s == "harris-priester") {
        c.truth.drag = astro::force::DragModel::harris_priester;
      } else {
        fail(d, "truth.drag", fmt::format("unknown drag model '{}' (none, exponential, harris-priester)", s));
      }
    }
    if (auto v = n["cd_area_over_mass_m2pkg"]) {
      c.truth.cd_area_over_mass_m2pkg = get_double(v, "truth.cd_area_over_mass_m2pkg");
      if (c.truth.cd_area_over_mass_m2pkg < 0.0) fail(v, "truth.cd_area_over_mass_m2pkg", "must be ≥ 0");
    }
    if (auto p = n["preset"]) {
      const std::string s = get_string(p, "truth.preset");
      if (s != "default" && s != "precise") {
        fail(p, "truth.preset", fmt::format("unknown preset '{}' (default, precise)", s));
      }
      c.truth.precise = s == "precise";
    }
  }

  astro::elements::ClassicalElements parse_elements(const YAML::Node& n, const std::string& path) {
    expect_map(n, path);
    check_keys(n, path,
               {"a_m", "e", "i_deg", "raan_deg", "argp_deg", "mean_anomaly_deg", "true_anomaly_deg"});
    astro::elements::ClassicalElements el;
    const YAML::Node a = required(n, "a_m", path), e = required(n, "e", path);
    el.a_m = get_double(a, join(path, "a_m"));
    if (!(el.a_m > 0.0)) fail(a, join(path, "a_m"), fmt::format("{} m: must be > 0", el.a_m));
    el.e = get_double(e, join(path, "e"));
    if (!(el.e >= 0.0 && el.e < 1.0)) {
      fail(e, join(path, "e"), fmt::format("{}: must be in [0, 1) (elliptic orbits only)", el.e));
    }
    el.i_rad = get_double(required(n, "i_deg", path), join(path, "i_deg")) * kDeg;
    if (auto v = n["raan_deg"]) el.raan_rad = get_double(v, join(path, "raan_deg")) * kDeg;
    if (auto v = n["argp_deg"]) el.argp_rad = get_double(v, join(path, "argp_deg")) * kDeg;
    const YAML::Node m = n["mean_anomaly_deg"], f = n["true_anomaly_deg"];
    if (m && f)
      fail(f, join(path, "true_anomaly_deg"), "give mean_anomaly_deg or true_anomaly_deg, not both");
    if (m) el.mean_anomaly_rad = get_double(m, join(path, "mean_anomaly_deg")) * kDeg;
    if (f)
      el.mean_anomaly_rad =
          astro::elements::mean_from_true(get_double(f, join(path, "true_anomaly_deg")) * kDeg, el.e);
    return el;
  }

  astro::compare::ModelStart parse_start(const YAML::Node& n, std::string_view field) const {
    const std::string v = get_string(n, field);
    if (v == "elements") return astro::compare::ModelStart::elements;
    if (v == "state") return astro::compare::ModelStart::state;
    fail(n, field, fmt::format("'{}': expected elements or state", v));
  }

  void check_convention(const YAML::Node& at, std::string_view field,
                        astro::compare::ElementConvention given) const {
    if (elements_are_ && *elements_are_ != given) {
      fail(at, field,
           fmt::format("the case says elements_are: {}", astro::compare::convention_name(*elements_are_)));
    }
  }

  void parse_pos_vel(const YAML::Node& n, const std::string& path, astro::Vec3& pos, astro::Vec3& vel) {
    expect_map(n, path);
    check_keys(n, path, {"pos_m", "vel_mps"});
    pos = get_vec3(required(n, "pos_m", path), join(path, "pos_m"));
    vel = get_vec3(required(n, "vel_mps", path), join(path, "vel_mps"));
  }

  SpacecraftCase parse_spacecraft(const YAML::Node& n, const std::string& path, bool deputy) {
    expect_map(n, path);
    if (deputy) {
      check_keys(n, path,
                 {"name", "mass_kg", "cd_area_over_mass_m2pkg", "osculating_elements", "mean_elements", "eci",
                  "relative_lvlh", "elements", "init"});
    } else {
      check_keys(n, path,
                 {"name", "mass_kg", "cd_area_over_mass_m2pkg", "osculating_elements", "mean_elements", "eci",
                  "elements"});
    }
    SpacecraftCase sc;
    if (auto v = n["name"]) sc.name = get_string(v, join(path, "name"));
    if (auto v = n["mass_kg"]) {
      sc.mass_kg = get_double(v, join(path, "mass_kg"));
      if (!(sc.mass_kg > 0.0)) fail(v, join(path, "mass_kg"), "must be > 0");
    }
    if (auto v = n["cd_area_over_mass_m2pkg"]) {
      sc.cd_area_over_mass_m2pkg = get_double(v, join(path, "cd_area_over_mass_m2pkg"));
      if (*sc.cd_area_over_mass_m2pkg < 0.0) fail(v, join(path, "cd_area_over_mass_m2pkg"), "must be ≥ 0");
    }
    if (auto v = n["init"]) sc.start = parse_start(v, join(path, "init"));
    int given = 0;
    if (auto v = n["elements"]) {
      // `elements:` takes its convention from the case's elements_are; it is never guessed.
      if (!elements_are_) {
        fail(v, join(path, "elements"),
             "say which elements these are: elements_are: mean|osculating (or use mean_elements or "
             "osculating_elements)");
      }
      sc.init = *elements_are_ == astro::compare::ElementConvention::mean ? InitKind::mean_elements
                                                                          : InitKind::osculating_elements;
      sc.elements = parse_elements(v, join(path, "elements"));
      ++given;
    }
    if (auto v = n["osculating_elements"]) {
      check_convention(v, join(path, "osculating_elements"), astro::compare::ElementConvention::osculating);
      sc.init = InitKind::osculating_elements;
      sc.elements = parse_elements(v, join(path, "osculating_elements"));
      ++given;
    }
    if (auto v = n["mean_elements"]) {
      check_convention(v, join(path, "mean_elements"), astro::compare::ElementConvention::mean);
      sc.init = InitKind::mean_elements;
      sc.elements = parse_elements(v, join(path, "mean_elements"));
      ++given;
    }
    if (auto v = n["eci"]) {
      sc.init = InitKind::eci;
      parse_pos_vel(v, join(path, "eci"), sc.eci.pos_eci_m, sc.eci.vel_eci_mps);
      ++given;
    }
    if (auto v = n["relative_lvlh"]) {
      sc.init = InitKind::relative_lvlh;
      astro::Vec3 p, w;
      parse_pos_vel(v, join(path, "relative_lvlh"), p, w);
      sc.rel_lvlh << p, w;
      ++given;
    }
    const char* choices = deputy ? "elements, osculating_elements, mean_elements, eci or relative_lvlh"
                                 : "elements, osculating_elements, mean_elements or eci";
    if (given == 0) fail(n, path, fmt::format("missing field: the initial state ({})", choices));
    if (given > 1) fail(n, path, fmt::format("give exactly one initial state ({})", choices));
    return sc;
  }

  void parse_models(const YAML::Node& n, CompareCase& c) {
    if (!n.IsSequence() || n.size() == 0) fail(n, "models", "expected a non-empty list of model names");
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string field = fmt::format("models[{}]", i);
      const std::string name = get_string(n[i], field);
      auto k = astro::compare::model_from_name(name);
      if (!k) {
        fail(n[i], field,
             fmt::format("unknown model '{}' (known: {})", name,
                         fmt::join(astro::compare::model_names(), ", ")));
      }
      c.models.push_back(*k);
    }
  }

  double chief_semimajor_axis(const CompareCase& c) const {
    if (c.chief.init != InitKind::eci) return c.chief.elements.a_m;
    const double r = c.chief.eci.pos_eci_m.norm(), v2 = c.chief.eci.vel_eci_mps.squaredNorm();
    return 1.0 / (2.0 / r - v2 / c.earth.mu_m3ps2);  // vis-viva
  }

  std::string file_;
  std::optional<astro::compare::ElementConvention> elements_are_;
};

}  // namespace

Result<CompareCase> parse_compare_case(const std::string& yaml_text, const std::string& file_name) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    return make_error(ErrorCode::parse_error, fmt::format("{}:{}:{}: YAML syntax: {}", file_name,
                                                          e.mark.line + 1, e.mark.column + 1, e.msg));
  }
  try {
    CompareCase c = CaseParser(file_name).parse(root);
    if (auto ok = astro::compare::check_case(c); !ok) {
      return make_error(ErrorCode::parse_error, fmt::format("{}: {}", file_name, ok.error().message));
    }
    return c;
  } catch (const ParseFailure& f) {
    return make_error(ErrorCode::parse_error, f.message);
  } catch (const YAML::Exception& e) {
    return make_error(ErrorCode::parse_error, fmt::format("{}: {}", file_name, e.what()));
  }
}

Result<CompareCase> load_compare_case(const std::string& path) {
  std::ifstream in(path);
  if (!in) return make_error(ErrorCode::io_error, fmt::format("{}: cannot open the case file", path));
  std::ostringstream text;
  text << in.rdbuf();
  return parse_compare_case(text.str(), path);
}

}  // namespace ffsim::cli
