#include "ground/console/archive_data.hpp"

#include <fmt/core.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <string_view>

#include "ground/archive/archive.hpp"
#include "ground/console/truth_relative.hpp"
#include "services/scenario/scenario.hpp"
#include "services/scenario/yaml_reader.hpp"

namespace ffsim::ground::console {
namespace {

using Row = std::vector<std::string>;

// A REAL or INTEGER cell as printed by Archive::query; NULL (or anything unparsable) → NaN.
double num(const std::string& s) {
  if (s.empty() || s == "NULL") return std::numeric_limits<double>::quiet_NaN();
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || *end != '\0') return std::numeric_limits<double>::quiet_NaN();
  return v;
}

std::uint64_t unsigned_of(const std::string& s) {
  if (s.empty() || s == "NULL") return 0;
  return std::strtoull(s.c_str(), nullptr, 10);
}

std::uint32_t id_of(const std::string& s) { return static_cast<std::uint32_t>(unsigned_of(s)); }

bool flag_of(const std::string& s) { return s == "1"; }

std::string cov_columns(const char* base) {
  std::string out;
  for (int i = 0; i < 6; ++i) {
    for (int j = i; j < 6; ++j) out += fmt::format(", {}_cov_{}{}", base, i, j);
  }
  return out;
}

std::vector<Row> all_rows(const Archive& archive, const std::string& sql) {
  return archive.query(sql, 0).rows;
}

void read_state(const Row& r, std::size_t first, astro::StateEci& s) {
  for (int i = 0; i < 3; ++i) {
    s.pos_eci_m[i] = num(r[first + static_cast<std::size_t>(i)]);
    s.vel_eci_mps[i] = num(r[first + 3 + static_cast<std::size_t>(i)]);
  }
}

void read_cov(const Row& r, std::size_t first, std::array<double, 21>& cov) {
  for (std::size_t i = 0; i < cov.size(); ++i) cov[i] = num(r[first + i]);
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!line.empty()) out.push_back(line);
  }
  return out;
}

}  // namespace

TruthTable load_truth(const Archive& archive) {
  TruthTable out;
  const auto rows = all_rows(archive,
                             "SELECT sc_id, step, t, pos_eci_x_m, pos_eci_y_m, pos_eci_z_m, vel_eci_x_mps, "
                             "vel_eci_y_mps, vel_eci_z_mps, mass_kg FROM truth_state ORDER BY sc_id, step");
  for (const auto& r : rows) {
    TruthSample s;
    s.sc_id = id_of(r[0]);
    s.step = unsigned_of(r[1]);
    s.t_s = num(r[2]);
    read_state(r, 3, s.eci);
    s.mass_kg = num(r[9]);
    out[s.sc_id][s.step] = s;
  }
  return out;
}

std::vector<NavSample> load_nav(const Archive& archive) {
  const std::string sql = fmt::format(
      "SELECT sc_id, step, t, abs_valid, abs_pos_eci_x_m, abs_pos_eci_y_m, abs_pos_eci_z_m, "
      "abs_vel_eci_x_mps, "
      "abs_vel_eci_y_mps, abs_vel_eci_z_mps{}, rel_valid, chief_id, rel_pos_lvlh_x_m, rel_pos_lvlh_y_m, "
      "rel_pos_lvlh_z_m, rel_vel_lvlh_x_mps, rel_vel_lvlh_y_mps, rel_vel_lvlh_z_mps{} FROM nav_state "
      "ORDER BY sc_id, step",
      cov_columns("abs"), cov_columns("rel"));
  std::vector<NavSample> out;
  for (const auto& r : all_rows(archive, sql)) {
    NavSample n;
    n.sc_id = id_of(r[0]);
    n.step = unsigned_of(r[1]);
    n.t_s = num(r[2]);
    n.abs_valid = flag_of(r[3]);
    read_state(r, 4, n.abs);
    read_cov(r, 10, n.abs_cov);
    n.rel_valid = flag_of(r[31]);
    n.chief_id = id_of(r[32]);
    for (std::size_t i = 0; i < 6; ++i) n.rel_lvlh[static_cast<Eigen::Index>(i)] = num(r[33 + i]);
    read_cov(r, 39, n.rel_cov);
    out.push_back(n);
  }
  return out;
}

std::vector<HousekeepingSample> load_housekeeping(const Archive& archive) {
  std::vector<HousekeepingSample> out;
  const auto rows = all_rows(
      archive,
      "SELECT sc_id, step, t, role, fuel_kg, mass_kg, dv_used_mps FROM housekeeping ORDER BY sc_id, step");
  for (const auto& r : rows) {
    HousekeepingSample h;
    h.sc_id = id_of(r[0]);
    h.step = unsigned_of(r[1]);
    h.t_s = num(r[2]);
    h.role = static_cast<int>(unsigned_of(r[3]));
    h.fuel_kg = num(r[4]);
    h.mass_kg = num(r[5]);
    h.dv_used_mps = num(r[6]);
    out.push_back(h);
  }
  return out;
}

ChiefTimeline ChiefTimeline::load(const Archive& archive) {
  ChiefTimeline t;
  const auto rows =
      all_rows(archive,
               "SELECT epoch, chief_id, effective_step FROM chief_assignment WHERE formation_id = "
               "(SELECT MIN(formation_id) FROM chief_assignment) ORDER BY epoch");
  for (const auto& r : rows) t.assignments_.push_back({id_of(r[0]), id_of(r[1]), unsigned_of(r[2])});
  const auto hk = all_rows(archive, "SELECT step, MIN(sc_id) FROM housekeeping WHERE role = 1 GROUP BY step");
  for (const auto& r : hk) t.hk_chief_[unsigned_of(r[0])] = id_of(r[1]);
  return t;
}

ChiefTimeline ChiefTimeline::fixed(std::uint32_t chief_id) {
  ChiefTimeline t;
  t.fixed_ = chief_id;
  return t;
}

std::optional<std::uint32_t> ChiefTimeline::chief_at(std::uint64_t step) const {
  if (fixed_) return fixed_;
  std::optional<std::uint32_t> chief;
  for (const auto& a : assignments_) {  // by epoch: the last one in effect wins
    if (a.effective_step <= step) chief = a.chief_id;
  }
  if (chief) return chief;
  const auto it = hk_chief_.find(step);
  if (it != hk_chief_.end()) return it->second;
  return std::nullopt;
}

const TruthSample* find_truth(const TruthTable& truth, std::uint32_t sc_id, std::uint64_t step) {
  const auto sc = truth.find(sc_id);
  if (sc == truth.end()) return nullptr;
  const auto row = sc->second.find(step);
  return row == sc->second.end() ? nullptr : &row->second;
}

std::optional<astro::Vec6> truth_relative(const TruthTable& truth, std::uint32_t chief_id,
                                          std::uint32_t deputy_id, std::uint64_t step,
                                          const astro::EarthConstants& earth,
                                          const astro::Vec3& burn_dv_lvlh_mps) {
  const TruthSample* chief = find_truth(truth, chief_id, step);
  const TruthSample* deputy = find_truth(truth, deputy_id, step);
  if (chief == nullptr || deputy == nullptr) return std::nullopt;
  return truth_relative_lvlh(chief->eci, deputy->eci, earth, burn_dv_lvlh_mps);
}

std::string RunContext::name_of(std::uint32_t sc_id) const {
  const auto it = names.find(sc_id);
  return it == names.end() ? fmt::format("sc{}", sc_id) : it->second;
}

RunContext load_run_context(const Archive& archive) {
  RunContext ctx;
  const auto info = archive.run_info();
  const auto scenario = info.find("scenario");
  if (scenario == info.end() || scenario->second.empty()) {
    ctx.epoch_problem = fmt::format("archive {}: run_info has no scenario (so no epoch_utc)", archive.path());
    return ctx;
  }
  std::vector<std::string> overrides;
  if (const auto o = info.find("overrides"); o != info.end()) overrides = split_lines(o->second);

  const std::string source = archive.path() + ":run_info.scenario";
  if (const auto s = scenario::load_scenario_text(scenario->second, source, overrides)) {
    ctx.epoch = s->epoch;
    ctx.epoch_utc = s->epoch_utc;
    ctx.scenario_name = s->name;
    ctx.earth = s->earth();
    for (const auto& sc : s->spacecraft) ctx.names[sc.sc_id] = sc.name;
    return ctx;
  } else {
    ctx.epoch_problem = s.error().message;
  }

  // The scenario no longer validates (an older archive?): take epoch_utc, the constants and the names as
  // written, through the one YAML reader; the keys not asked for are not errors here (no finish()).
  YAML::Node root;
  try {
    root = YAML::Load(scenario->second);
  } catch (const YAML::Exception& e) {
    ctx.epoch_problem = fmt::format("{}: not YAML: {}", source, e.what());
    return ctx;
  }
  scenario::yaml::Diagnostics diag(source);
  scenario::yaml::MapReader top(diag, root, "");
  top.string("name", ctx.scenario_name);
  top.string("epoch_utc", ctx.epoch_utc);
  std::string constants;
  if (top.string("constants", constants)) {
    if (const auto c = astro::earth_constants_by_name(constants)) ctx.earth = *c;
  }
  for (const auto& line : overrides) {
    constexpr std::string_view key = "epoch_utc=";
    if (line.rfind(key, 0) != 0) continue;
    try {
      ctx.epoch_utc = YAML::Load(line.substr(key.size())).as<std::string>();
    } catch (const YAML::Exception& e) {
      ctx.epoch_problem = fmt::format("{}: --set {}: not YAML: {}", source, line, e.what());
      return ctx;
    }
  }
  if (const YAML::Node list = top.node("spacecraft"); list.IsSequence()) {
    for (std::size_t k = 0; k < list.size(); ++k) {
      scenario::yaml::MapReader sc(diag, list[k], scenario::yaml::index_field("spacecraft", k));
      std::uint32_t id = 0;
      if (!sc.uint32("sc_id", id, 0, UINT32_MAX, true)) continue;
      std::string name = fmt::format("sc{}", id);
      sc.string("name", name);
      ctx.names[id] = name;
    }
  }
  if (ctx.epoch_utc.empty()) {
    ctx.epoch_problem = fmt::format("{}: no epoch_utc", source);
    return ctx;
  }
  if (auto ep = astro::time::Epoch::parse_iso8601(ctx.epoch_utc)) {
    ctx.epoch = *ep;
    ctx.epoch_problem.clear();
  } else {
    ctx.epoch_problem = fmt::format("{}: epoch_utc: {}", source, ep.error().message);
  }
  return ctx;
}

std::string format_utc_us(const astro::time::Epoch& epoch) {
  constexpr std::int64_t kUsPerDay = 86'400'000'000;
  std::int64_t day = epoch.mjd_day();
  auto us = static_cast<std::int64_t>(std::llround(epoch.seconds_of_day() * 1e6));
  if (us >= kUsPerDay) {
    us -= kUsPerDay;
    ++day;
  }
  const auto cal = astro::time::Epoch::from_mjd(day, 0.0).to_calendar();
  const std::int64_t s = us / 1'000'000;
  return fmt::format("{:04}-{:02}-{:02}T{:02}:{:02}:{:02}.{:06}", cal.year, cal.month, cal.day, s / 3600,
                     (s / 60) % 60, s % 60, us % 1'000'000);
}

std::string format_double(double v) {
  if (std::isnan(v)) return "nan";
  return fmt::format("{}", v);
}

}  // namespace ffsim::ground::console
