#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "services/scenario/detail/sections.hpp"
#include "services/scenario/scenario.hpp"
#include "services/scenario/yaml_reader.hpp"

namespace ffsim::scenario {

using detail::format_double;
using detail::MapReader;
using detail::Range;

Result<FlightSoftwareConfig> flight_software_part(const Scenario& s, std::uint32_t sc_id) {
  const SpacecraftConfig* sc = s.find(sc_id);
  if (sc == nullptr) {
    return make_error(
        ErrorCode::invalid_argument,
        s.source_path + ": flight_software_part: no spacecraft has sc_id " + std::to_string(sc_id));
  }
  FlightSoftwareConfig c;
  c.scenario_name = s.name;
  c.sc_id = sc->sc_id;
  c.name = sc->name;
  c.epoch_utc = s.epoch_utc;
  c.epoch = s.epoch;
  c.dt_s = s.dt_s;
  c.steps = s.steps();
  c.seed = s.seed;
  c.constants = s.constants;
  c.initial_chief_id = s.initial_chief_id;
  for (const auto& other : s.spacecraft) c.member_ids.push_back(other.sc_id);
  std::sort(c.member_ids.begin(), c.member_ids.end());
  c.mass_kg = sc->mass_kg;
  c.fuel_kg = sc->fuel_kg;
  c.isp_s = sc->isp_s;
  c.max_thrust_n = sc->max_thrust_n;
  c.min_impulse_bit_ns = sc->min_impulse_bit_ns;
  c.cd = sc->cd;
  c.area_m2 = sc->area_m2;
  c.reference = s.chief;
  c.formation = s.formation;
  c.slot = sc->slot;
  c.sensors = s.sensors;
  c.nav = s.nav;
  c.control = s.control;
  c.member_timeout_s = s.lockstep.member_timeout_s;
  c.ready_timeout_s = s.lockstep.ready_timeout_s;
  c.recorder_max_steps = s.recorder.max_steps;
  return c;
}

namespace {
void kv(YAML::Emitter& e, const char* key, double v) {
  e << YAML::Key << key << YAML::Value << format_double(v);
}
void kvs(YAML::Emitter& e, const char* key, const std::string& v) {
  e << YAML::Key << key << YAML::Value << YAML::DoubleQuoted << v;
}
template <class T>
void kvi(YAML::Emitter& e, const char* key, T v) {
  e << YAML::Key << key << YAML::Value << v;
}
}  // namespace

std::string to_yaml(const FlightSoftwareConfig& c) {
  YAML::Emitter e;
  e << YAML::BeginMap;
  kvs(e, "scenario_name", c.scenario_name);
  kvi(e, "sc_id", c.sc_id);
  kvs(e, "name", c.name);
  kvs(e, "epoch_utc", c.epoch_utc);
  kvi(e, "epoch_mjd_day", c.epoch.mjd_day());
  kv(e, "epoch_seconds_of_day", c.epoch.seconds_of_day());
  kv(e, "dt_s", c.dt_s);
  kvi(e, "steps", c.steps);
  kvi(e, "seed", c.seed);
  kvs(e, "constants", c.constants);
  kvi(e, "initial_chief_id", c.initial_chief_id);
  e << YAML::Key << "member_ids" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (auto id : c.member_ids) e << id;
  e << YAML::EndSeq;
  e << YAML::Key << "hardware" << YAML::Value << YAML::BeginMap;
  kv(e, "mass_kg", c.mass_kg);
  kv(e, "fuel_kg", c.fuel_kg);
  kv(e, "isp_s", c.isp_s);
  kv(e, "max_thrust_n", c.max_thrust_n);
  kv(e, "min_impulse_bit_ns", c.min_impulse_bit_ns);
  kv(e, "cd", c.cd);
  kv(e, "area_m2", c.area_m2);
  e << YAML::EndMap;
  e << YAML::Key << "reference" << YAML::Value << YAML::BeginMap;
  kv(e, "a_m", c.reference.mean.a_m);
  kv(e, "e", c.reference.mean.e);
  kv(e, "i_rad", c.reference.mean.i_rad);
  kv(e, "raan_rad", c.reference.mean.raan_rad);
  kv(e, "argp_rad", c.reference.mean.argp_rad);
  kv(e, "mean_anomaly_rad", c.reference.mean.mean_anomaly_rad);
  e << YAML::EndMap;
  e << YAML::Key << "formation" << YAML::Value << YAML::BeginMap;
  kvi(e, "geometry", to_string(c.formation.geometry));
  kv(e, "rho_m", c.formation.rho_m);
  kvi(e, "no_drift", c.formation.no_drift ? "true" : "false");
  e << YAML::EndMap;
  e << YAML::Key << "slot" << YAML::Value << YAML::BeginMap;
  kvi(e, "at_reference", c.slot.at_reference ? "true" : "false");
  kv(e, "rho_m", c.slot.rho_m);
  kv(e, "alpha0_rad", c.slot.alpha0_rad);
  kv(e, "along_track_m", c.slot.along_track_m);
  kv(e, "da_m", c.slot.delta_mean.da_m);
  kv(e, "dlambda_rad", c.slot.delta_mean.dlambda_rad);
  kv(e, "di_rad", c.slot.delta_mean.di_rad);
  kv(e, "dq1", c.slot.delta_mean.dq1);
  kv(e, "dq2", c.slot.delta_mean.dq2);
  kv(e, "draan_rad", c.slot.delta_mean.draan_rad);
  e << YAML::EndMap;
  e << YAML::Key << "sensors" << YAML::Value;
  detail::emit_sensors(e, c.sensors);
  e << YAML::Key << "nav" << YAML::Value;
  detail::emit_nav(e, c.nav);
  e << YAML::Key << "control" << YAML::Value;
  detail::emit_control(e, c.control);
  kv(e, "member_timeout_s", c.member_timeout_s);
  kv(e, "ready_timeout_s", c.ready_timeout_s);
  kvi(e, "recorder_max_steps", c.recorder_max_steps);
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

Result<FlightSoftwareConfig> from_yaml(const std::string& yaml_text, const std::string& source_name) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& ex) {
    return make_error(ErrorCode::parse_error, source_name + ":" + std::to_string(ex.mark.line + 1) +
                                                  ": (document): YAML syntax error: " + ex.msg);
  }
  detail::Diagnostics diag(source_name);
  FlightSoftwareConfig c;
  MapReader top(diag, root, "");
  top.string("scenario_name", c.scenario_name);
  top.uint32("sc_id", c.sc_id, 1, 0x7fffffffu, true);
  top.string("name", c.name);
  top.string("epoch_utc", c.epoch_utc);
  std::int64_t mjd = 0;
  double sod = 0.0;
  const bool has_mjd =
      top.integer("epoch_mjd_day", mjd, astro::time::kFirstModelledMjd, astro::time::kLastModelledMjd, true);
  const bool has_sod = top.number("epoch_seconds_of_day", sod, Range::half_open(0.0, 86400.0), true);
  if (has_mjd && has_sod) c.epoch = astro::time::Epoch::from_mjd(mjd, sod);
  top.number("dt_s", c.dt_s, Range::positive(), true);
  top.uinteger("steps", c.steps, 0, UINT64_MAX, true);
  top.uinteger("seed", c.seed, 0, UINT64_MAX);
  top.one_of("constants", c.constants, detail::earth_constants_names());  // a typo must not fly EGM96
  top.uint32("initial_chief_id", c.initial_chief_id, 1, 0x7fffffffu, true);
  {
    const YAML::Node ids = top.node("member_ids");
    if (ids.IsSequence()) {
      for (std::size_t k = 0; k < ids.size(); ++k) {
        try {
          c.member_ids.push_back(ids[k].as<std::uint32_t>());
        } catch (const YAML::Exception&) {
          diag.error(ids[k].Mark(), detail::index_field("member_ids", k), "wrong type: expected an sc_id");
        }
      }
    } else {
      diag.error(top.mark_of("member_ids"), "member_ids", "expected a sequence of sc_id");
    }
  }
  {
    MapReader h = top.child("hardware");
    h.number("mass_kg", c.mass_kg, Range::positive());
    h.number("fuel_kg", c.fuel_kg, Range::non_negative());
    h.number("isp_s", c.isp_s, Range::positive());
    h.number("max_thrust_n", c.max_thrust_n, Range::positive());
    h.number("min_impulse_bit_ns", c.min_impulse_bit_ns, Range::non_negative());
    h.number("cd", c.cd, Range::positive());
    h.number("area_m2", c.area_m2, Range::positive());
    h.finish();
  }
  {
    MapReader r = top.child("reference");
    auto& m = c.reference.mean;
    r.number("a_m", m.a_m, Range::positive(), true);
    r.number("e", m.e, Range::half_open(0.0, 1.0));
    r.number("i_rad", m.i_rad);
    r.number("raan_rad", m.raan_rad);
    r.number("argp_rad", m.argp_rad);
    r.number("mean_anomaly_rad", m.mean_anomaly_rad);
    r.finish();
  }
  {
    MapReader f = top.child("formation");
    f.enumeration("geometry", c.formation.geometry, detail::geometry_names());
    f.number("rho_m", c.formation.rho_m, Range::non_negative());
    f.boolean("no_drift", c.formation.no_drift);
    f.finish();
  }
  {
    MapReader s = top.child("slot");
    s.boolean("at_reference", c.slot.at_reference);
    s.number("rho_m", c.slot.rho_m);
    s.number("alpha0_rad", c.slot.alpha0_rad);
    s.number("along_track_m", c.slot.along_track_m);
    s.number("da_m", c.slot.delta_mean.da_m);
    s.number("dlambda_rad", c.slot.delta_mean.dlambda_rad);
    s.number("di_rad", c.slot.delta_mean.di_rad);
    s.number("dq1", c.slot.delta_mean.dq1);
    s.number("dq2", c.slot.delta_mean.dq2);
    s.number("draan_rad", c.slot.delta_mean.draan_rad);
    s.finish();
  }
  detail::read_sensors(top, "sensors", c.sensors);
  detail::read_nav(top, "nav", c.nav);
  detail::read_control(top, "control", c.control);
  top.number("member_timeout_s", c.member_timeout_s, Range::positive());
  top.number("ready_timeout_s", c.ready_timeout_s, Range::positive());
  top.uinteger("recorder_max_steps", c.recorder_max_steps, 1, UINT64_MAX);
  top.finish();
  if (!diag.ok()) return make_error(ErrorCode::parse_error, diag.text());
  return c;
}

Result<void> write_flight_software_file(const std::string& path, const FlightSoftwareConfig& c) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) return make_error(ErrorCode::io_error, path + ": cannot write the flight-software file");
  out << to_yaml(c);
  out.close();
  if (!out) return make_error(ErrorCode::io_error, path + ": write failed");
  return {};
}

Result<FlightSoftwareConfig> read_flight_software_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return make_error(ErrorCode::io_error, path + ": cannot open the flight-software file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return from_yaml(ss.str(), path);
}

}  // namespace ffsim::scenario
