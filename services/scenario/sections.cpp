#include "services/scenario/detail/sections.hpp"

#include "astro/constants.hpp"

namespace ffsim::scenario::detail {

std::vector<std::string> earth_constants_names() {
  std::vector<std::string> out;
  for (const auto* c : astro::kAllEarthConstants) out.emplace_back(c->name);
  return out;
}

const std::vector<std::pair<std::string, Geometry>>& geometry_names() {
  static const std::vector<std::pair<std::string, Geometry>> names{{"pco", Geometry::pco},
                                                                   {"gco", Geometry::gco},
                                                                   {"along_track", Geometry::along_track},
                                                                   {"in_track", Geometry::in_track},
                                                                   {"explicit", Geometry::explicit_elements}};
  return names;
}
const std::vector<std::pair<std::string, FilterKind>>& filter_names() {
  static const std::vector<std::pair<std::string, FilterKind>> names{{"ekf", FilterKind::ekf},
                                                                     {"ukf", FilterKind::ukf}};
  return names;
}
const std::vector<std::pair<std::string, PredictionModel>>& prediction_names() {
  static const std::vector<std::pair<std::string, PredictionModel>> names{
      {"hcw", PredictionModel::hcw},
      {"ss_j2", PredictionModel::ss_j2},
      {"nonlinear_j2", PredictionModel::nonlinear_j2}};
  return names;
}
const std::vector<std::pair<std::string, Cooperative>>& cooperative_names() {
  static const std::vector<std::pair<std::string, Cooperative>> names{
      {"auto", Cooperative::automatic}, {"on", Cooperative::on}, {"off", Cooperative::off}};
  return names;
}
const std::vector<std::pair<std::string, ControlLaw>>& control_law_names() {
  static const std::vector<std::pair<std::string, ControlLaw>> names{{"gve", ControlLaw::gve},
                                                                     {"lqr", ControlLaw::lqr}};
  return names;
}
const std::vector<std::pair<std::string, RestartPolicy>>& restart_names() {
  static const std::vector<std::pair<std::string, RestartPolicy>> names{
      {"never", RestartPolicy::never}, {"on-failure", RestartPolicy::on_failure}};
  return names;
}
const std::vector<std::pair<std::string, FuelBalancing>>& fuel_balancing_names() {
  static const std::vector<std::pair<std::string, FuelBalancing>> names{
      {"none", FuelBalancing::none},
      {"formation_rotation", FuelBalancing::formation_rotation},
      {"chief_rotation", FuelBalancing::chief_rotation},
      {"auto", FuelBalancing::automatic}};
  return names;
}
const std::vector<std::pair<std::string, EventKind>>& event_kind_names() {
  static const std::vector<std::pair<std::string, EventKind>> names{
      {"kill_spacecraft", EventKind::kill_spacecraft},
      {"gnss_off", EventKind::gnss_off},
      {"gnss_on", EventKind::gnss_on},
      {"ranging_off", EventKind::ranging_off},
      {"ranging_on", EventKind::ranging_on},
      {"ranging_bias_step", EventKind::ranging_bias_step},
      {"thruster_stuck", EventKind::thruster_stuck},
      {"thruster_scale", EventKind::thruster_scale},
      {"ground_command", EventKind::ground_command}};
  return names;
}
const std::vector<std::pair<std::string, astro::force::DragModel>>& drag_names() {
  static const std::vector<std::pair<std::string, astro::force::DragModel>> names{
      {"none", astro::force::DragModel::none},
      {"exponential", astro::force::DragModel::exponential},
      {"harris_priester", astro::force::DragModel::harris_priester}};
  return names;
}
const std::vector<std::pair<std::string, astro::force::ShadowModel>>& shadow_names() {
  static const std::vector<std::pair<std::string, astro::force::ShadowModel>> names{
      {"conical", astro::force::ShadowModel::conical},
      {"cylindrical", astro::force::ShadowModel::cylindrical},
      {"none", astro::force::ShadowModel::none}};
  return names;
}

namespace {
template <class E>
const char* name_of(const std::vector<std::pair<std::string, E>>& names, E v) {
  for (const auto& [name, value] : names) {
    if (value == v) return name.c_str();
  }
  return "?";
}
}  // namespace

}  // namespace ffsim::scenario::detail

namespace ffsim::scenario {

const char* to_string(Geometry g) { return detail::name_of(detail::geometry_names(), g); }
const char* to_string(FilterKind f) { return detail::name_of(detail::filter_names(), f); }
const char* to_string(PredictionModel p) { return detail::name_of(detail::prediction_names(), p); }
const char* to_string(Cooperative c) { return detail::name_of(detail::cooperative_names(), c); }
const char* to_string(ControlLaw c) { return detail::name_of(detail::control_law_names(), c); }
const char* to_string(RestartPolicy r) { return detail::name_of(detail::restart_names(), r); }
const char* to_string(FuelBalancing f) { return detail::name_of(detail::fuel_balancing_names(), f); }
const char* to_string(EventKind k) { return detail::name_of(detail::event_kind_names(), k); }
const char* to_string(astro::force::DragModel d) { return detail::name_of(detail::drag_names(), d); }
const char* to_string(astro::force::ShadowModel m) { return detail::name_of(detail::shadow_names(), m); }

bool joint_filter_runs(const Nav& nav, std::size_t deputies) {
  return nav.cooperative == Cooperative::on ||
         (nav.cooperative == Cooperative::automatic && deputies <= nav.cooperative_max_deputies);
}
bool reads_every_peer(const Nav& nav, std::size_t deputies) {
  return joint_filter_runs(nav, deputies) || nav.partner_links;
}

}  // namespace ffsim::scenario

namespace ffsim::scenario::detail {

void read_sensors(MapReader& parent, const std::string& key, Sensors& out) {
  MapReader s = parent.child(key);
  {
    MapReader g = s.child("gnss");
    g.boolean("enabled", out.gnss.enabled);
    g.number("white_sigma_m", out.gnss.white_sigma_m, Range::non_negative());
    g.number("white_sigma_vel_mps", out.gnss.white_sigma_vel_mps, Range::non_negative());
    g.number("common_sigma_m", out.gnss.common_sigma_m, Range::non_negative());
    g.number("common_tau_s", out.gnss.common_tau_s, Range::positive());
    g.finish();
  }
  {
    MapReader r = s.child("ranging");
    r.boolean("enabled", out.ranging.enabled);
    r.number("range_sigma_m", out.ranging.range_sigma_m, Range::non_negative());
    r.number("range_bias_m", out.ranging.range_bias_m, Range::any());
    r.number("range_rate_sigma_mps", out.ranging.range_rate_sigma_mps, Range::non_negative());
    r.number("dropout_probability", out.ranging.dropout_probability, Range::half_open(0.0, 1.0));
    r.number("max_range_m", out.ranging.max_range_m, Range::positive());
    r.finish();
  }
  s.finish();
}

void read_nav(MapReader& parent, const std::string& key, Nav& out) {
  MapReader n = parent.child(key);
  n.enumeration("filter", out.filter, filter_names());
  n.enumeration("prediction", out.prediction, prediction_names());
  n.enumeration("cooperative", out.cooperative, cooperative_names());
  n.uint32("cooperative_max_deputies", out.cooperative_max_deputies, 1, 64);
  n.boolean("partner_links", out.partner_links);
  n.number("p0_pos_m", out.p0_pos_m, Range::positive());
  n.number("p0_vel_mps", out.p0_vel_mps, Range::positive());
  n.number("p0_range_bias_m", out.p0_range_bias_m, Range::positive());
  n.number("process_noise_accel_mps2", out.process_noise_accel_mps2, Range::non_negative());
  n.number("process_noise_tau_s", out.process_noise_tau_s, Range::positive());
  n.number("gate_probability", out.gate_probability, Range::open(0.0, 1.0));
  n.number("rereference_inflation", out.rereference_inflation, Range::closed(1.0, 1e6));
  n.uint32("rereference_settle_steps", out.rereference_settle_steps, 0, 1000000);
  n.number("ukf_alpha", out.ukf_alpha, {0.0, 1.0, false, true});
  n.number("ukf_beta", out.ukf_beta, Range::non_negative());
  double kappa = 0.0;
  if (n.number("ukf_kappa", kappa)) out.ukf_kappa = kappa;
  n.finish();
}

void read_control(MapReader& parent, const std::string& key, Control& out) {
  MapReader c = parent.child(key);
  c.boolean("enabled", out.enabled);
  c.enumeration("law", out.law, control_law_names());
  c.number("maintenance_period_orbits", out.maintenance_period_orbits, Range::positive());
  c.number("deadband_m", out.deadband_m, Range::non_negative());
  c.number("lqr_q_pos", out.lqr_q_pos, Range::non_negative());
  c.number("lqr_q_vel", out.lqr_q_vel, Range::non_negative());
  c.number("lqr_r", out.lqr_r, Range::positive());
  c.uint32("lqr_period_steps", out.lqr_period_steps, 1, 100000000);
  c.finish();
}

namespace {
void kv(YAML::Emitter& e, const char* key, double v) {
  e << YAML::Key << key << YAML::Value << format_double(v);
}
void kv(YAML::Emitter& e, const char* key, bool v) {
  e << YAML::Key << key << YAML::Value << (v ? "true" : "false");
}
void kv(YAML::Emitter& e, const char* key, std::uint32_t v) { e << YAML::Key << key << YAML::Value << v; }
void kv(YAML::Emitter& e, const char* key, const char* v) { e << YAML::Key << key << YAML::Value << v; }
}  // namespace

void emit_sensors(YAML::Emitter& e, const Sensors& s) {
  e << YAML::BeginMap;
  e << YAML::Key << "gnss" << YAML::Value << YAML::BeginMap;
  kv(e, "enabled", s.gnss.enabled);
  kv(e, "white_sigma_m", s.gnss.white_sigma_m);
  kv(e, "white_sigma_vel_mps", s.gnss.white_sigma_vel_mps);
  kv(e, "common_sigma_m", s.gnss.common_sigma_m);
  kv(e, "common_tau_s", s.gnss.common_tau_s);
  e << YAML::EndMap;
  e << YAML::Key << "ranging" << YAML::Value << YAML::BeginMap;
  kv(e, "enabled", s.ranging.enabled);
  kv(e, "range_sigma_m", s.ranging.range_sigma_m);
  kv(e, "range_bias_m", s.ranging.range_bias_m);
  kv(e, "range_rate_sigma_mps", s.ranging.range_rate_sigma_mps);
  kv(e, "dropout_probability", s.ranging.dropout_probability);
  kv(e, "max_range_m", s.ranging.max_range_m);
  e << YAML::EndMap;
  e << YAML::EndMap;
}

void emit_nav(YAML::Emitter& e, const Nav& n) {
  e << YAML::BeginMap;
  kv(e, "filter", to_string(n.filter));
  kv(e, "prediction", to_string(n.prediction));
  kv(e, "cooperative", to_string(n.cooperative));
  kv(e, "cooperative_max_deputies", n.cooperative_max_deputies);
  kv(e, "partner_links", n.partner_links);
  kv(e, "p0_pos_m", n.p0_pos_m);
  kv(e, "p0_vel_mps", n.p0_vel_mps);
  kv(e, "p0_range_bias_m", n.p0_range_bias_m);
  kv(e, "process_noise_accel_mps2", n.process_noise_accel_mps2);
  kv(e, "process_noise_tau_s", n.process_noise_tau_s);
  kv(e, "gate_probability", n.gate_probability);
  kv(e, "rereference_inflation", n.rereference_inflation);
  kv(e, "rereference_settle_steps", n.rereference_settle_steps);
  kv(e, "ukf_alpha", n.ukf_alpha);
  kv(e, "ukf_beta", n.ukf_beta);
  if (n.ukf_kappa) kv(e, "ukf_kappa", *n.ukf_kappa);
  e << YAML::EndMap;
}

void emit_control(YAML::Emitter& e, const Control& c) {
  e << YAML::BeginMap;
  kv(e, "enabled", c.enabled);
  kv(e, "law", to_string(c.law));
  kv(e, "maintenance_period_orbits", c.maintenance_period_orbits);
  kv(e, "deadband_m", c.deadband_m);
  kv(e, "lqr_q_pos", c.lqr_q_pos);
  kv(e, "lqr_q_vel", c.lqr_q_vel);
  kv(e, "lqr_r", c.lqr_r);
  kv(e, "lqr_period_steps", c.lqr_period_steps);
  e << YAML::EndMap;
}

}  // namespace ffsim::scenario::detail
