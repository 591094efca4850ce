#pragma once
// Readers and writers of the scenario sections shared by the scenario file and the flight-software file, and
// the enum name tables. Internal to services/scenario.
#include <yaml-cpp/yaml.h>

#include <string>
#include <utility>
#include <vector>

#include "services/scenario/scenario.hpp"
#include "services/scenario/yaml_reader.hpp"

namespace ffsim::scenario::detail {

using yaml::Diagnostics;
using yaml::format_double;
using yaml::index_field;
using yaml::join_field;
using yaml::MapReader;
using yaml::Range;

// The names of astro's Earth constant sets (astro::kAllEarthConstants), for `constants`.
std::vector<std::string> earth_constants_names();

const std::vector<std::pair<std::string, Geometry>>& geometry_names();
const std::vector<std::pair<std::string, FilterKind>>& filter_names();
const std::vector<std::pair<std::string, PredictionModel>>& prediction_names();
const std::vector<std::pair<std::string, Cooperative>>& cooperative_names();
const std::vector<std::pair<std::string, ControlLaw>>& control_law_names();
const std::vector<std::pair<std::string, RestartPolicy>>& restart_names();
const std::vector<std::pair<std::string, FuelBalancing>>& fuel_balancing_names();
const std::vector<std::pair<std::string, EventKind>>& event_kind_names();
const std::vector<std::pair<std::string, astro::force::DragModel>>& drag_names();
const std::vector<std::pair<std::string, astro::force::ShadowModel>>& shadow_names();

// Read a section from parent key `key` into out (defaults kept for absent keys).
void read_sensors(MapReader& parent, const std::string& key, Sensors& out);
void read_nav(MapReader& parent, const std::string& key, Nav& out);
void read_control(MapReader& parent, const std::string& key, Control& out);

void emit_sensors(YAML::Emitter& e, const Sensors& s);
void emit_nav(YAML::Emitter& e, const Nav& n);
void emit_control(YAML::Emitter& e, const Control& c);

}  // namespace ffsim::scenario::detail
