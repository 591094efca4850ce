#include "services/scenario/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include "astro/constants.hpp"
#include "astro/elements/brouwer.hpp"
#include "astro/formation/element_mapping.hpp"
#include "astro/formation/lvlh_formations.hpp"
#include "services/scenario/detail/sections.hpp"
#include "services/scenario/yaml_reader.hpp"

namespace ffsim::scenario {

using detail::Diagnostics;
using detail::MapReader;
using detail::Range;

std::uint64_t Scenario::steps() const {
  if (dt_s <= 0.0) return 0;
  return static_cast<std::uint64_t>(std::llround(duration_s / dt_s));
}

const SpacecraftConfig* Scenario::find(std::uint32_t sc_id) const {
  for (const auto& sc : spacecraft) {
    if (sc.sc_id == sc_id) return &sc;
  }
  return nullptr;
}

astro::EarthConstants Scenario::earth() const {
  return astro::earth_constants_by_name(constants).value_or(astro::kEgm96);
}

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kMinPerigeeAltitude_m = 100e3;

// ---- --set overrides ------------------------------------------------------------------------------------

// "a.b[2].c" or "a.b.2.c" → {"a", "b", "2", "c"}; empty components are an error (returns empty).
std::vector<std::string> split_key_path(const std::string& path) {
  std::vector<std::string> out;
  std::string cur;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const char ch = path[i];
    if (ch == '.' || ch == '[' || ch == ']') {
      if (!cur.empty())
        out.push_back(cur);
      else if (ch == '.' && (i == 0 || path[i - 1] != ']'))
        return {};
      cur.clear();
    } else {
      cur += ch;
    }
  }
  if (cur.empty()) return path.empty() || path.back() != ']' ? std::vector<std::string>{} : out;
  out.push_back(cur);
  return out;
}

bool parse_index(const std::string& s, std::size_t& out) {
  if (s.empty() || s.size() > 9) return false;
  for (const char ch : s) {
    if (ch < '0' || ch > '9') return false;
  }
  out = static_cast<std::size_t>(std::stoul(s));
  return true;
}

// Applies one override to the document; returns the display field path, or records an error.
void apply_override(YAML::Node& root, const std::string& text, Diagnostics& diag) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    diag.error(YAML::Mark::null_mark(), "--set " + text, "expected key.path=value");
    return;
  }
  const std::string key = text.substr(0, eq);
  const std::string value_text = text.substr(eq + 1);
  const auto parts = split_key_path(key);
  if (parts.empty()) {
    diag.error(YAML::Mark::null_mark(), key, "bad key path in --set " + text);
    return;
  }
  YAML::Node value;
  try {
    value = value_text.empty() ? YAML::Node(std::string()) : YAML::Load(value_text);
  } catch (const YAML::Exception& ex) {
    diag.error(YAML::Mark::null_mark(), key, "--set " + text + ": value is not YAML: " + ex.msg);
    return;
  }
  YAML::Node cur;
  cur.reset(root);
  std::string field;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const std::string& part = parts[k];
    const bool last = k + 1 == parts.size();
    if (cur.IsSequence()) {
      std::size_t index = 0;
      if (!parse_index(part, index) || index >= cur.size()) {
        diag.error(YAML::Mark::null_mark(), detail::index_field(field, index),
                   "--set " + text + ": no element " + part + " (the sequence has " +
                       std::to_string(cur.size()) + ")");
        return;
      }
      field = detail::index_field(field, index);
      if (last) {
        cur[index] = value;
      } else {
        YAML::Node next = cur[index];
        cur.reset(next);
      }
      continue;
    }
    if (!cur.IsMap() && !cur.IsNull()) {
      diag.error(YAML::Mark::null_mark(), field, "--set " + text + ": " + field + " is a scalar, not a map");
      return;
    }
    field = detail::join_field(field, part);
    if (last) {
      cur[part] = value;
    } else {
      if (!cur[part] || cur[part].IsNull()) cur[part] = YAML::Node(YAML::NodeType::Map);
      YAML::Node next = cur[part];
      cur.reset(next);
    }
  }
  diag.note_override(field, text);
  // duration_s and duration_orbits are alternatives: an override of one replaces the other.
  if (field == "duration_s") root.remove("duration_orbits");
  if (field == "duration_orbits") root.remove("duration_s");
}

// ---- hardware defaults and per-spacecraft keys -----------------------------------------------------------

void read_hardware(MapReader& r, SpacecraftConfig& sc) {
  r.number("mass_kg", sc.mass_kg, Range::positive());
  r.number("fuel_kg", sc.fuel_kg, Range::non_negative());
  r.number("isp_s", sc.isp_s, Range::positive());
  r.number("max_thrust_n", sc.max_thrust_n, Range::positive());
  r.number("min_impulse_bit_ns", sc.min_impulse_bit_ns, Range::non_negative());
  r.number("cd", sc.cd, Range::positive());
  r.number("area_m2", sc.area_m2, Range::positive());
  r.number("cr", sc.cr, Range::closed(1.0, 2.0));
  double srp_area = 0.0;
  if (r.number("srp_area_m2", srp_area, Range::positive())) sc.srp_area_m2 = srp_area;
  r.number("thruster_magnitude_sigma", sc.thruster_magnitude_sigma, Range::half_open(0.0, 1.0));
  r.angle_deg("thruster_pointing_sigma_deg", sc.thruster_pointing_sigma_rad, Range::closed(0.0, 90.0));
}

struct Located {
  YAML::Mark mark;
  std::string field;
};

// ---- the loader ------------------------------------------------------------------------------------------

class Loader {
 public:
  Loader(std::string file) : diag_(std::move(file)) {}

  Result<Scenario> run(const std::string& text, const std::vector<std::string>& overrides) {
    YAML::Node root;
    try {
      root = YAML::Load(text);
    } catch (const YAML::Exception& ex) {
      return make_error(ErrorCode::parse_error, diag_.file() + ":" + std::to_string(ex.mark.line + 1) +
                                                    ": (document): YAML syntax error: " + ex.msg);
    }
    if (!root.IsMap()) {
      diag_.error(root.Mark(), "(document)", "expected a map of scenario keys");
      return make_error(ErrorCode::parse_error, diag_.text());
    }
    for (const auto& o : overrides) apply_override(root, o, diag_);
    if (!diag_.ok()) return make_error(ErrorCode::parse_error, diag_.text());
    s_.source_path = diag_.file();
    s_.overrides = overrides;

    MapReader top(diag_, root, "");
    read_top(top);
    top.finish();
    if (diag_.ok()) resolve();
    if (!diag_.ok()) return make_error(ErrorCode::parse_error, diag_.text());
    return s_;
  }

 private:
  void read_top(MapReader& top) {
    s_.name = stem(diag_.file());
    top.string("name", s_.name);
    if (top.string("epoch_utc", s_.epoch_utc, true)) {
      auto ep = astro::time::Epoch::parse_iso8601(s_.epoch_utc);
      if (ep &&
          (ep->mjd_day() < astro::time::kFirstModelledMjd || ep->mjd_day() > astro::time::kLastModelledMjd)) {
        top.error("epoch_utc",
                  "epoch '" + s_.epoch_utc +
                      "' is outside 1900-01-01 … 2100-12-31, the span the time models are valid for");
      } else if (ep) {
        s_.epoch = *ep;
      } else {
        top.error("epoch_utc", "bad epoch '" + s_.epoch_utc + "': " + ep.error().message);
      }
    }
    dt_ok_ = top.number("dt_s", s_.dt_s, Range::closed(1e-3, 86400.0), true);
    dt_mark_ = {top.mark_of("dt_s"), "dt_s"};
    const bool has_ds = top.has("duration_s");
    const bool has_do = top.has("duration_orbits");
    if (has_ds && has_do) {
      top.error("duration_orbits", "give either duration_s or duration_orbits, not both");
    } else if (!has_ds && !has_do) {
      diag_.error(top.mark(), "duration_s", "missing required field (give duration_s or duration_orbits)");
    }
    duration_ok_ = top.number("duration_s", s_.duration_s, Range::positive());
    duration_where_ = {top.mark_of("duration_s"), "duration_s"};
    if (top.number("duration_orbits", duration_orbits_, Range::closed(1e-6, 1e5))) {
      duration_where_ = {top.mark_of("duration_orbits"), "duration_orbits"};
      duration_ok_ = true;
    }
    top.uinteger("seed", s_.seed, 0, UINT64_MAX);
    top.one_of("constants", s_.constants, detail::earth_constants_names());
    read_truth(top);
    read_chief(top);
    read_formation(top);
    read_spacecraft(top);
    detail::read_sensors(top, "sensors", s_.sensors);
    detail::read_nav(top, "nav", s_.nav);
    detail::read_control(top, "control", s_.control);
    read_ground(top);
    {
      MapReader l = top.child("lockstep");
      l.number("member_timeout_s", s_.lockstep.member_timeout_s, Range::closed(1e-3, 3600.0));
      l.number("ready_timeout_s", s_.lockstep.ready_timeout_s, Range::closed(1e-3, 3600.0));
      l.finish();
    }
    {
      MapReader r = top.child("recorder");
      r.uinteger("max_steps", s_.recorder.max_steps, 1, UINT64_MAX);
      r.uint32("commit_period_steps", s_.recorder.commit_period_steps, 1, 1000000);
      r.finish();
    }
    read_events(top);
  }

  void read_truth(MapReader& top) {
    MapReader t = top.child("truth");
    std::int64_t deg = s_.truth.zonal_max_degree;
    if (t.integer("zonal_max_degree", deg, 0, 6)) {
      if (deg == 1) t.error("zonal_max_degree", "out of range: 1 (expected 0 for two-body or 2..6)");
      s_.truth.zonal_max_degree = static_cast<int>(deg);
    }
    t.enumeration("drag", s_.truth.drag, detail::drag_names());
    t.number("harris_priester_n", s_.truth.harris_priester_n, Range::closed(2.0, 6.0));
    t.boolean("srp", s_.truth.srp);
    t.enumeration("shadow", s_.truth.shadow, detail::shadow_names());
    t.boolean("sun_third_body", s_.truth.sun_third_body);
    t.boolean("moon_third_body", s_.truth.moon_third_body);
    if (t.string("integrator_preset", s_.truth.integrator_preset) &&
        s_.truth.integrator_preset != "default" && s_.truth.integrator_preset != "precise") {
      t.error("integrator_preset",
              "bad value '" + s_.truth.integrator_preset + "' (expected default|precise)");
    }
    t.finish();
  }

  void read_chief(MapReader& top) {
    if (!top.has("chief")) {
      top.missing("chief");
      top.node("chief");
      return;
    }
    MapReader c = top.child("chief");
    auto& m = s_.chief.mean;
    const auto earth = s_.earth();
    if (c.number("a_m", m.a_m, Range::positive(), true) && m.a_m <= earth.radius_m + kMinPerigeeAltitude_m) {
      c.error("a_m", "out of range: " + detail::format_double(m.a_m) + " m is below 100 km altitude");
    }
    c.number("e", m.e, Range::half_open(0.0, 0.2));
    if (m.a_m * (1.0 - m.e) <= earth.radius_m + kMinPerigeeAltitude_m && m.a_m > 0.0 && m.e > 0.0) {
      c.error("e", "infeasible: perigee below 100 km altitude");
    }
    c.angle_deg("i_deg", m.i_rad, Range::open(0.0, 180.0), true);
    c.angle_deg("raan_deg", m.raan_rad, Range::closed(-360.0, 360.0));
    c.angle_deg("argp_deg", m.argp_rad, Range::closed(-360.0, 360.0));
    c.angle_deg("mean_anomaly_deg", m.mean_anomaly_rad, Range::closed(-360.0, 360.0));
    chief_mark_ = c.mark();
    c.finish();
  }

  void read_formation(MapReader& top) {
    MapReader f = top.child("formation");
    f.enumeration("geometry", s_.formation.geometry, detail::geometry_names());
    f.number("rho_m", s_.formation.rho_m, Range::non_negative());
    f.boolean("no_drift", s_.formation.no_drift);
    formation_mark_ = f.mark();
    f.finish();
  }

  void read_spacecraft(MapReader& top) {
    SpacecraftConfig defaults;
    {
      MapReader d = top.child("spacecraft_defaults");
      read_hardware(d, defaults);
      d.finish();
    }
    const YAML::Node list = top.node("spacecraft");
    const YAML::Mark list_mark = top.mark_of("spacecraft");
    if (!list.IsDefined()) {
      top.missing("spacecraft");
      return;
    }
    if (!list.IsSequence() || list.size() == 0) {
      diag_.error(list_mark, "spacecraft", "expected a non-empty sequence of spacecraft");
      return;
    }
    std::map<std::uint32_t, int> first_line;
    for (std::size_t k = 0; k < list.size(); ++k) {
      const std::string field = detail::index_field("spacecraft", k);
      MapReader r(diag_, list[k], field, list_mark);
      SpacecraftConfig sc = defaults;
      if (r.uint32("sc_id", sc.sc_id, 1, 0x7fffffffu, true)) {
        const auto it = first_line.find(sc.sc_id);
        if (it != first_line.end()) {
          r.error("sc_id", "duplicate sc_id " + std::to_string(sc.sc_id) + " (first at line " +
                               std::to_string(it->second) + ")");
        } else {
          first_line[sc.sc_id] = r.mark_of("sc_id").line + 1;
        }
      }
      sc.name = "sc" + std::to_string(sc.sc_id);
      r.string("name", sc.name);
      read_hardware(r, sc);
      sc_marks_.push_back({r.mark(), field});
      if (sc.fuel_kg >= sc.mass_kg) {
        r.error("fuel_kg", "infeasible: fuel " + detail::format_double(sc.fuel_kg) +
                               " kg is not below mass_kg " + detail::format_double(sc.mass_kg) +
                               " kg (total, fuel included)");
      }
      if (r.has("slot")) {
        MapReader slot = r.child("slot");
        read_slot(slot, sc.slot);
        slot.finish();
        slot_marks_.push_back({slot.mark(), field + ".slot"});
      } else {
        slot_marks_.push_back({r.mark(), field});
      }
      r.finish();
      s_.spacecraft.push_back(sc);
    }
    ids_ok_ = diag_.ok();
    if (top.uint32("initial_chief_id", s_.initial_chief_id, 1, 0x7fffffffu)) {
      if (ids_ok_ && s_.find(s_.initial_chief_id) == nullptr) {
        top.error("initial_chief_id", "no spacecraft has sc_id " + std::to_string(s_.initial_chief_id));
      }
    } else if (!s_.spacecraft.empty()) {
      s_.initial_chief_id =
          std::min_element(s_.spacecraft.begin(), s_.spacecraft.end(), [](const auto& a, const auto& b) {
            return a.sc_id < b.sc_id;
          })->sc_id;
    }
  }

  void read_slot(MapReader& r, Slot& slot) {
    slot.at_reference = false;
    slot.rho_m = s_.formation.rho_m;
    switch (s_.formation.geometry) {
      case Geometry::pco:
      case Geometry::gco:
        r.number("rho_m", slot.rho_m, Range::non_negative());
        r.angle_deg("alpha0_deg", slot.alpha0_rad, Range::closed(-360.0, 360.0), true);
        break;
      case Geometry::along_track:
      case Geometry::in_track:
        r.number("along_track_m", slot.along_track_m, Range::any(), true);
        break;
      case Geometry::explicit_elements: {
        auto& d = slot.delta_mean;
        explicit_da_.push_back(r.number("da_m", d.da_m, Range::any()));
        r.angle_deg("dlambda_deg", d.dlambda_rad, Range::closed(-180.0, 180.0));
        r.angle_deg("di_deg", d.di_rad, Range::closed(-10.0, 10.0));
        r.number("dq1", d.dq1, Range::closed(-0.1, 0.1));
        r.number("dq2", d.dq2, Range::closed(-0.1, 0.1));
        r.angle_deg("draan_deg", d.draan_rad, Range::closed(-10.0, 10.0));
        return;
      }
    }
    explicit_da_.push_back(false);
  }

  void read_ground(MapReader& top) {
    MapReader g = top.child("ground");
    auto& o = s_.ground;
    g.uint32("decision_period_steps", o.decision_period_steps, 1, 100000000);
    g.number("keep_out_m", o.keep_out_m, Range::non_negative());
    g.number("keep_out_horizon_orbits", o.keep_out_horizon_orbits, Range::closed(1e-3, 100.0));
    g.enumeration("restart", o.restart, detail::restart_names());
    g.uint32("housekeeping_stale_steps", o.housekeeping_stale_steps, 1, 100000000);
    g.number("nav_healthy_sigma_m", o.nav_healthy_sigma_m, Range::positive());
    g.enumeration("fuel_balancing", o.fuel_balancing, detail::fuel_balancing_names());
    if (g.has("alpha_dot_deg_per_day")) {
      const YAML::Node n = g.node("alpha_dot_deg_per_day");
      if (!(n.IsScalar() && n.Scalar() == "auto")) {
        try {
          if (!n.IsScalar()) throw YAML::Exception(n.Mark(), "not a scalar");
          const double deg_per_day = n.as<double>();
          if (!std::isfinite(deg_per_day) || std::abs(deg_per_day) > 360.0) {
            g.error("alpha_dot_deg_per_day", "out of range: " + n.Scalar() + " not in [-360, 360] or auto");
          } else {
            o.alpha_dot_radps = deg_per_day * kDeg / 86400.0;
          }
        } catch (const YAML::Exception&) {
          g.error("alpha_dot_deg_per_day", "wrong type: expected a number (deg/day) or auto");
        }
      }
    }
    g.number("chief_rotation_spread_kg", o.chief_rotation_spread_kg, Range::positive());
    g.finish();
  }

  void read_events(MapReader& top) {
    const YAML::Node list = top.node("events");
    const YAML::Mark list_mark = top.mark_of("events");
    if (!list.IsDefined() || list.IsNull()) return;
    if (!list.IsSequence()) {
      diag_.error(list_mark, "events", "expected a sequence of events");
      return;
    }
    for (std::size_t k = 0; k < list.size(); ++k) {
      const std::string field = detail::index_field("events", k);
      MapReader r(diag_, list[k], field, list_mark);
      Event ev;
      r.uinteger("step", ev.step, 0, UINT64_MAX, true);
      const bool kind_ok = r.enumeration("kind", ev.kind, detail::event_kind_names(), true);
      const bool needs_sc = ev.kind != EventKind::ground_command;
      const bool has_sc = r.uint32("sc_id", ev.sc_id, 1, 0x7fffffffu, kind_ok && needs_sc);
      const bool needs_value = ev.kind == EventKind::ranging_bias_step ||
                               ev.kind == EventKind::thruster_stuck || ev.kind == EventKind::thruster_scale;
      Range vr = Range::any();
      if (ev.kind == EventKind::thruster_stuck) vr = Range::closed(0.0, 1.0);
      if (ev.kind == EventKind::thruster_scale) vr = Range::closed(1e-6, 10.0);
      if (ev.kind == EventKind::ranging_bias_step) vr = Range::closed(-1e4, 1e4);
      r.number("value", ev.value, vr, kind_ok && needs_value);
      r.string("text", ev.text, kind_ok && ev.kind == EventKind::ground_command);
      if (kind_ok && ev.kind == EventKind::ground_command && r.has("text") && ev.text.empty()) {
        r.error("text", "empty ground command");
      }
      if (has_sc && ids_ok_ && s_.find(ev.sc_id) == nullptr) {
        r.error("sc_id", "no spacecraft has sc_id " + std::to_string(ev.sc_id));
      }
      event_marks_.push_back({r.mark_of("step"), field + ".step"});
      r.finish();
      s_.events.push_back(ev);
    }
  }

  // ---- cross-field checks and the design
  // --------------------------------------------------------------------

  void resolve() {
    const auto earth = s_.earth();
    const auto& m = s_.chief.mean;
    const double n0 = std::sqrt(earth.mu_m3ps2 / (m.a_m * m.a_m * m.a_m));
    const double period_s = 2.0 * std::numbers::pi / n0;
    if (duration_orbits_ > 0.0 && dt_ok_) {
      const double steps = std::round(duration_orbits_ * period_s / s_.dt_s);
      if (steps < 1.0) {
        diag_.error(duration_where_.mark, duration_where_.field,
                    "out of range: shorter than one step of dt_s");
      }
      s_.duration_s = steps * s_.dt_s;
    } else if (dt_ok_ && duration_ok_) {
      const double ratio = s_.duration_s / s_.dt_s;
      if (std::abs(ratio - std::round(ratio)) > 1e-9 * std::max(1.0, ratio) || std::round(ratio) < 1.0) {
        diag_.error(duration_where_.mark, duration_where_.field,
                    "duration_s " + detail::format_double(s_.duration_s) +
                        " is not a positive multiple of dt_s " + detail::format_double(s_.dt_s));
      }
    }
    const std::uint64_t steps = s_.steps();
    for (std::size_t k = 0; k < s_.events.size(); ++k) {
      if (s_.events[k].step >= steps && steps > 0) {
        diag_.error(event_marks_[k].mark, event_marks_[k].field,
                    "out of range: step " + std::to_string(s_.events[k].step) +
                        " is past the run's last step " + std::to_string(steps - 1));
      }
    }
    std::stable_sort(s_.events.begin(), s_.events.end(),
                     [](const Event& a, const Event& b) { return a.step < b.step; });
    for (std::size_t k = 0; k < s_.spacecraft.size(); ++k) {
      const auto& sc = s_.spacecraft[k];
      if (dt_ok_ && sc.min_impulse_bit_ns > sc.max_thrust_n * s_.dt_s) {
        diag_.error(
            sc_marks_[k].mark, sc_marks_[k].field + ".min_impulse_bit_ns",
            "infeasible: minimum impulse bit " + detail::format_double(sc.min_impulse_bit_ns) +
                " N·s exceeds max_thrust_n × dt_s = " + detail::format_double(sc.max_thrust_n * s_.dt_s));
      }
    }
    if (!diag_.ok()) return;
    design(earth, n0);
  }

  void design(const astro::EarthConstants& earth, double n0) {
    namespace el = astro::elements;
    namespace fm = astro::formation;
    const auto& m = s_.chief.mean;
    auto chief_ns = el::to_nonsingular(m);
    if (!chief_ns) {
      diag_.error(chief_mark_, "chief", "infeasible: " + chief_ns.error().message);
      return;
    }
    for (std::size_t k = 0; k < s_.spacecraft.size(); ++k) {
      auto& sc = s_.spacecraft[k];
      const Located& where = slot_marks_[k];
      fm::DifferentialElements d;
      if (!sc.slot.at_reference) {
        const double rho = sc.slot.rho_m;
        if (rho > 0.01 * m.a_m || std::abs(sc.slot.along_track_m) > 0.05 * m.a_m) {
          diag_.error(where.mark, where.field,
                      "infeasible: the separation is too large for a first-order element design (> 1% of a)");
          continue;
        }
        Result<fm::DifferentialElements> r = d;
        switch (s_.formation.geometry) {
          case Geometry::pco:
            r = fm::pco_elements(rho, sc.slot.alpha0_rad, m.a_m, m.i_rad);
            break;
          case Geometry::gco:
            r = fm::gco_elements(rho, sc.slot.alpha0_rad, m.a_m, m.i_rad);
            break;
          case Geometry::along_track:
            r = fm::along_track_elements(sc.slot.along_track_m, m.a_m);
            break;
          case Geometry::in_track: {
            // Ground-track sharing ([Reid2009] (3.5)): the deputy leads by Δt = dy/(a n) and its node lies
            // ω_e Δt to the west; δλ keeps the along-track offset y = a(δλ + δΩ cos i) = dy.
            fm::DifferentialElements e = fm::along_track_elements(sc.slot.along_track_m, m.a_m);
            e.draan_rad = -earth.omega_radps * sc.slot.along_track_m / (n0 * m.a_m);
            e.dlambda_rad -= e.draan_rad * std::cos(m.i_rad);
            r = e;
            break;
          }
          case Geometry::explicit_elements:
            r = sc.slot.delta_mean;
            break;
        }
        if (!r) {
          diag_.error(where.mark, where.field, "infeasible design: " + r.error().message);
          continue;
        }
        d = *r;
        const bool keep_da = s_.formation.geometry == Geometry::explicit_elements && explicit_da_[k];
        if (s_.formation.no_drift && !keep_da) {
          d = fm::with_no_drift(d, m.a_m, chief_ns->q1, chief_ns->q2, m.i_rad, earth);  // (8.15) via (8.61)
        }
      }
      sc.slot.delta_mean = d;
      auto dtheta = fm::to_delta_theta(*chief_ns, d);
      if (!dtheta) {
        diag_.error(where.mark, where.field, "infeasible design: " + dtheta.error().message);
        continue;
      }
      el::NonsingularElements mean = *chief_ns;
      mean.a_m += (*dtheta)(0);
      mean.theta_rad += (*dtheta)(1);
      mean.i_rad += (*dtheta)(2);
      mean.q1 += (*dtheta)(3);
      mean.q2 += (*dtheta)(4);
      mean.raan_rad += (*dtheta)(5);
      const el::NonsingularElements osc = el::mean_to_osculating(mean, earth);  // App. E
      auto mean_cl = el::to_classical(mean);
      auto osc_cl = el::to_classical(osc);
      auto eci = el::to_state(osc, earth.mu_m3ps2);
      if (!mean_cl || !osc_cl || !eci) {
        const std::string msg = !mean_cl  ? mean_cl.error().message
                                : !osc_cl ? osc_cl.error().message
                                          : eci.error().message;
        diag_.error(where.mark, where.field, "infeasible design: " + msg);
        continue;
      }
      sc.initial_mean = *mean_cl;
      sc.initial_osculating = *osc_cl;
      sc.initial_eci = *eci;
    }
    if (!diag_.ok()) return;
    // Two spacecraft starting inside the keep-out distance cannot be a valid design.
    for (std::size_t a = 0; a < s_.spacecraft.size(); ++a) {
      for (std::size_t b = a + 1; b < s_.spacecraft.size(); ++b) {
        const double sep =
            (s_.spacecraft[a].initial_eci.pos_eci_m - s_.spacecraft[b].initial_eci.pos_eci_m).norm();
        if (sep < s_.ground.keep_out_m) {
          diag_.error(slot_marks_[b].mark, slot_marks_[b].field,
                      "infeasible: starts " + detail::format_double(std::round(sep * 100.0) / 100.0) +
                          " m from sc_id " + std::to_string(s_.spacecraft[a].sc_id) +
                          ", inside ground.keep_out_m " + detail::format_double(s_.ground.keep_out_m));
        }
      }
    }
  }

  static std::string stem(const std::string& path) {
    auto slash = path.find_last_of('/');
    std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
    const auto dot = base.find_last_of('.');
    return dot == std::string::npos || dot == 0 ? base : base.substr(0, dot);
  }

  Diagnostics diag_;
  Scenario s_;
  bool dt_ok_ = false;
  bool duration_ok_ = false;
  bool ids_ok_ = false;
  double duration_orbits_ = 0.0;
  Located dt_mark_;
  Located duration_where_;
  YAML::Mark chief_mark_;
  YAML::Mark formation_mark_;
  std::vector<Located> sc_marks_;
  std::vector<Located> slot_marks_;
  std::vector<Located> event_marks_;
  std::vector<bool> explicit_da_;
};

}  // namespace

Result<Scenario> load_scenario_text(const std::string& yaml_text, const std::string& source_name,
                                    const std::vector<std::string>& set_overrides) {
  Loader loader(source_name);
  return loader.run(yaml_text, set_overrides);
}

Result<Scenario> load_scenario(const std::string& path, const std::vector<std::string>& set_overrides) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return make_error(ErrorCode::io_error, path + ": cannot open the scenario file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return load_scenario_text(ss.str(), path, set_overrides);
}

}  // namespace ffsim::scenario
