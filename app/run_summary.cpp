#include "app/run_summary.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include <Eigen/Dense>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "astro/formation/lvlh_formations.hpp"
#include "astro/packed_covariance.hpp"
#include "astro/relative/cw.hpp"
#include "ground/archive/archive.hpp"
#include "ground/console/truth_relative.hpp"

namespace ffsim::cli {
namespace {

constexpr double kNees6Lower = 1.2373;  // χ²(6) 2.5 % and 97.5 % quantiles
constexpr double kNees6Upper = 14.449;

struct Key {
  std::uint32_t sc_id;
  std::int64_t step;
  auto operator<=>(const Key&) const = default;
};

double num(const std::string& s) { return s == "NULL" ? std::nan("") : std::stod(s); }

std::map<Key, astro::StateEci> load_truth(const ground::Archive& a) {
  std::map<Key, astro::StateEci> out;
  const auto q = a.query(
      "SELECT sc_id, step, pos_eci_x_m, pos_eci_y_m, pos_eci_z_m, vel_eci_x_mps, vel_eci_y_mps, "
      "vel_eci_z_mps "
      "FROM truth_state",
      0);
  for (const auto& r : q.rows) {
    astro::StateEci s;
    for (int i = 0; i < 3; ++i) {
      s.pos_eci_m[i] = num(r[2 + i]);
      s.vel_eci_mps[i] = num(r[5 + i]);
    }
    out[{static_cast<std::uint32_t>(std::stoul(r[0])), std::stoll(r[1])}] = s;
  }
  return out;
}

struct GuidanceRow {
  std::int64_t effective_step = 0;
  double rho_m = 0.0, alpha0_rad = 0.0, alpha_dot_radps = 0.0, ref_t_s = 0.0, along_track_m = 0.0;
};

// The guidance versions for one spacecraft, by effective step.
std::vector<GuidanceRow> load_guidance(const ground::Archive& a, std::uint32_t sc_id) {
  std::vector<GuidanceRow> out;
  const auto q =
      a.query(fmt::format("SELECT effective_step, rho_m, alpha0_rad, alpha_dot_radps, ref_t, along_track_m "
                          "FROM guidance WHERE sc_id = {} ORDER BY version",
                          sc_id),
              0);
  for (const auto& r : q.rows)
    out.push_back({std::stoll(r[0]), num(r[1]), num(r[2]), num(r[3]), num(r[4]), num(r[5])});
  return out;
}

// ρ_ref(t) of a slot about the chief in force (LVLH position), or nothing for a geometry without a closed
// form here. A PCO/GCO phase advances at the guidance's α̇ (formation rotation, book 8.8 / 10.5); the guidance
// in force wins over the scenario's slot (a new chief re-expresses every slot about itself).
std::optional<astro::Vec3> reference_position(const scenario::Scenario& s,
                                              const scenario::SpacecraftConfig& sc, const GuidanceRow* g,
                                              double n_radps, double t_s) {
  if (g && g->rho_m == 0.0 && g->along_track_m == 0.0) return astro::Vec3::Zero();
  if (!g && sc.slot.at_reference) return astro::Vec3::Zero();
  const double rho = g && g->rho_m > 0 ? g->rho_m : sc.slot.rho_m;
  const double alpha = g ? g->alpha0_rad + g->alpha_dot_radps * (t_s - g->ref_t_s) : sc.slot.alpha0_rad;
  switch (s.formation.geometry) {
    case scenario::Geometry::pco:
      return astro::relative::cw_closed_form(astro::formation::pco_lvlh(rho, alpha, n_radps), n_radps, t_s)
          .head<3>();
    case scenario::Geometry::gco:
      return astro::relative::cw_closed_form(astro::formation::gco_lvlh(rho, alpha, n_radps), n_radps, t_s)
          .head<3>();
    case scenario::Geometry::along_track:
      return astro::Vec3(0.0, g ? g->along_track_m : sc.slot.along_track_m, 0.0);
    default:
      return std::nullopt;
  }
}

astro::Mat6 unpack_cov(const std::vector<std::string>& r, std::size_t first) {
  return astro::unpack_upper_with([&](std::size_t n) { return num(r[first + n]); });
}

std::string cov_columns() {
  std::string c;
  for (int i = 0; i < 6; ++i)
    for (int j = i; j < 6; ++j) c += fmt::format(", rel_cov_{}{}", i, j);
  return c;
}
}  // namespace

std::vector<SpacecraftSummary> summarize_run(const scenario::Scenario& s, const std::string& archive_path,
                                             const SummaryOptions& options) {
  ground::Archive archive(archive_path, {ground::Archive::Mode::read_only});
  const auto earth = s.earth();
  const double n = std::sqrt(earth.mu_m3ps2 / std::pow(s.chief.mean.a_m, 3));
  const double period_s = 2.0 * M_PI / n;
  const double orbits = s.duration_s / period_s;
  const double window_from_s = options.window_from_fraction * s.duration_s;
  const auto truth = load_truth(archive);
  const auto burns = ground::console::BurnTable::load(archive);
  std::vector<SpacecraftSummary> out;
  for (const auto& sc : s.spacecraft) {
    SpacecraftSummary row;
    row.sc_id = sc.sc_id;
    const auto hk = archive.query(
        fmt::format("SELECT role, dv_used_mps, dv_used_l1_mps, fuel_kg FROM housekeeping WHERE sc_id = {} "
                    "ORDER BY step DESC",
                    sc.sc_id),
        1);
    if (!hk.rows.empty()) {
      row.role = hk.rows[0][0] == "1" ? "chief" : "deputy";
      row.dv_used_mps = num(hk.rows[0][1]);
      row.dv_used_l1_mps = num(hk.rows[0][2]);
      row.fuel_left_kg = num(hk.rows[0][3]);
    }
    const auto dvz = archive.query(
        fmt::format("SELECT COALESCE(SUM(ABS(dv_lvlh_z_mps)), 0) FROM maneuver WHERE sc_id = {}", sc.sc_id));
    if (orbits > 0) row.dv_cross_track_per_orbit_mps = num(dvz.rows[0][0]) / orbits;
    row.housekeeping_rows =
        std::stoll(archive.query(fmt::format("SELECT COUNT(*) FROM housekeeping WHERE sc_id = {}", sc.sc_id))
                       .rows[0][0]);
    row.truth_rows = std::stoll(
        archive.query(fmt::format("SELECT COUNT(*) FROM truth_state WHERE sc_id = {}", sc.sc_id)).rows[0][0]);

    const auto guidance = load_guidance(archive, sc.sc_id);
    // NavState(k) is at t_k⁺, after the step's burn: the truth it is compared with has the burn's Δv
    // (ground/console/truth_relative.hpp).
    const auto nav = archive.query(
        fmt::format(
            "SELECT step, t, chief_id, rel_valid, rel_pos_lvlh_x_m, rel_pos_lvlh_y_m, rel_pos_lvlh_z_m, "
            "rel_vel_lvlh_x_mps, rel_vel_lvlh_y_mps, rel_vel_lvlh_z_mps{} FROM nav_state "
            "WHERE sc_id = {} ORDER BY step",
            cov_columns(), sc.sc_id),
        0);
    double nav2 = 0, form2 = 0, form_max = 0;
    std::int64_t nav_n = 0, form_n = 0, form_late_n = 0;
    NavAccuracy w;
    w.from_t_s = window_from_s;
    double pos2 = 0, los2 = 0, vel2 = 0, nees_sum = 0, sigma_sum = 0;
    std::int64_t in_band = 0;
    for (const auto& r : nav.rows) {
      const std::int64_t step = std::stoll(r[0]);
      const double t = num(r[1]);
      const auto chief_id = static_cast<std::uint32_t>(std::stoul(r[2]));
      if (chief_id == sc.sc_id) continue;
      const auto c = truth.find({chief_id, step});
      const auto d = truth.find({sc.sc_id, step});
      if (c == truth.end() || d == truth.end()) continue;
      const astro::Vec6 rel = ground::console::truth_relative_lvlh(
          c->second, d->second, earth, burns.at(sc.sc_id, static_cast<std::uint64_t>(step)));
      if (r[3] == "1") {
        astro::Vec6 est;
        for (int i = 0; i < 6; ++i) est[i] = num(r[4 + i]);
        const astro::Vec6 e = est - rel;
        nav2 += e.head<3>().squaredNorm();
        ++nav_n;
        if (t >= window_from_s) {
          const astro::Mat6 p = unpack_cov(r, 10);
          const double nees = e.dot(p.ldlt().solve(e));
          pos2 += e.head<3>().squaredNorm();
          los2 += std::pow(e.head<3>().dot(rel.head<3>().normalized()), 2);
          vel2 += e.tail<3>().squaredNorm();
          nees_sum += nees;
          in_band += (nees >= kNees6Lower && nees <= kNees6Upper) ? 1 : 0;
          sigma_sum += std::sqrt(p.topLeftCorner<3, 3>().trace());
          ++w.samples;
        }
      }
      const GuidanceRow* g = nullptr;
      for (const auto& gr : guidance)
        if (gr.effective_step <= step) g = &gr;
      if (auto ref = reference_position(s, sc, g, n, t)) {
        const double err = (rel.head<3>() - *ref).norm();
        form2 += err * err;
        ++form_n;
        if (t >= period_s) {
          form_max = std::max(form_max, err);
          ++form_late_n;
        }
      }
    }
    if (nav_n > 0) row.nav_error_rms_m = std::sqrt(nav2 / static_cast<double>(nav_n));
    if (w.samples > 0) {
      const auto k = static_cast<double>(w.samples);
      w.pos_rms_m = std::sqrt(pos2 / k);
      w.los_rms_m = std::sqrt(los2 / k);
      w.vel_rms_mps = std::sqrt(vel2 / k);
      w.nees_mean = nees_sum / k;
      w.nees_in_band = static_cast<double>(in_band) / k;
      w.sigma_pos_mean_m = sigma_sum / k;
      row.nav = w;
    }
    if (form_n > 0) row.formation_error_rms_m = std::sqrt(form2 / static_cast<double>(form_n));
    if (form_late_n > 0) row.formation_error_max_after_first_orbit_m = form_max;
    out.push_back(row);
  }
  return out;
}

StepGaps step_gaps(std::vector<std::int64_t> present, std::int64_t expected) {
  std::sort(present.begin(), present.end());
  present.erase(std::unique(present.begin(), present.end()), present.end());
  StepGaps g;
  std::int64_t next = 0;                                      // the lowest step not yet accounted for
  const auto gap = [&](std::int64_t from, std::int64_t to) {  // [from, to)
    if (to <= from) return;
    if (g.count == 0) g.first = from;
    g.last = to - 1;
    g.count += to - from;
  };
  for (const auto step : present) {
    if (step < 0 || step >= expected) continue;
    gap(next, step);
    next = step + 1;
  }
  gap(next, expected);
  return g;
}

std::vector<SourceLoss> find_losses(const scenario::Scenario& s, const std::string& archive_path,
                                    std::int64_t completed_steps) {
  ground::Archive archive(archive_path, {ground::Archive::Mode::read_only});
  const auto steps_of = [&](const std::string& sql) {
    std::vector<std::int64_t> out;
    for (const auto& r : archive.query(sql, 0).rows) out.push_back(std::stoll(r[0]));
    return out;
  };
  // A dropped spacecraft (event member_dropped, detail "sc=<id> reason=…") has rows up to its drop step.
  std::map<std::uint32_t, std::int64_t> dropped_at;
  for (const auto& r :
       archive.query("SELECT step, detail FROM event WHERE kind = 'member_dropped'", 0).rows) {
    if (!r[1].starts_with("sc=")) continue;
    const auto id = static_cast<std::uint32_t>(std::stoul(r[1].substr(3)));
    const std::int64_t step = std::stoll(r[0]);
    const auto [it, fresh] = dropped_at.try_emplace(id, step);
    if (!fresh) it->second = std::min(it->second, step);
  }
  std::vector<SourceLoss> out;
  const auto check = [&](const std::string& source, std::int64_t expected,
                         const std::vector<std::pair<std::string, std::string>>& tables) {
    SourceLoss loss{source, {}, 0, 0};
    StepGaps all;
    for (const auto& [name, sql] : tables) {
      const auto g = step_gaps(steps_of(sql), expected);
      if (g.count == 0) continue;
      loss.missing.emplace_back(name, g.count);
      all.first = all.count == 0 ? g.first : std::min(all.first, g.first);
      all.last = all.count == 0 ? g.last : std::max(all.last, g.last);
      all.count += g.count;
    }
    if (all.count == 0) return;
    loss.first_step = all.first;
    loss.last_step = all.last;
    out.push_back(std::move(loss));
  };
  for (const auto& sc : s.spacecraft) {
    std::int64_t expected = completed_steps;
    if (const auto it = dropped_at.find(sc.sc_id); it != dropped_at.end())
      expected = std::min(expected, it->second);
    const auto where = fmt::format(" WHERE sc_id = {}", sc.sc_id);
    check(fmt::format("sc {}", sc.sc_id), expected,
          {{"housekeeping", "SELECT step FROM housekeeping" + where},
           {"nav", "SELECT step FROM nav_state" + where},
           {"truth", "SELECT step FROM truth_state" + where}});
  }
  check("world", completed_steps, {{"step_status", "SELECT step FROM step_status"}});
  return out;
}

std::string format_losses(const std::vector<SourceLoss>& losses) {
  std::string t;
  for (const auto& l : losses) {
    std::string what;
    for (const auto& [table, n] : l.missing)
      what += fmt::format("{}{} {}", what.empty() ? "" : ", ", n, table);
    t += fmt::format("LOST: {} samples of {} (steps {}..{})\n", what, l.source, l.first_step, l.last_step);
  }
  return t;
}

std::string losses_json(const std::vector<SourceLoss>& losses) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (const auto& l : losses) {
    nlohmann::ordered_json x;
    x["source"] = l.source;
    for (const auto& [table, n] : l.missing) x["missing"][table] = n;
    x["first_step"] = l.first_step;
    x["last_step"] = l.last_step;
    a.push_back(x);
  }
  return a.dump();
}

std::optional<std::int64_t> last_world_step(const std::string& archive_path) {
  ground::Archive archive(archive_path, {ground::Archive::Mode::read_only});
  const auto q = archive.query("SELECT MAX(step) FROM step_status", 0);
  if (q.rows.empty() || q.rows[0][0] == "NULL") return std::nullopt;
  return std::stoll(q.rows[0][0]);
}

std::string format_summary_table(const std::vector<SpacecraftSummary>& rows) {
  auto opt = [](const std::optional<double>& v) { return v ? fmt::format("{:.3f}", *v) : std::string("-"); };
  std::string t = fmt::format("{:>4} {:<6} {:>11} {:>11} {:>10} {:>11} {:>9} {:>9} {:>6} {:>11} {:>11}\n",
                              "sc", "role", "dv_l2_m/s", "dv_l1_m/s", "fuel_kg", "nav_rms_m", "los_rms_m",
                              "nees", "band", "form_rms_m", "form_max_m");
  for (const auto& r : rows) {
    const bool w = r.nav.has_value();
    t += fmt::format("{:>4} {:<6} {:>11.5f} {:>11.5f} {:>10.5f} {:>11} {:>9} {:>9} {:>6} {:>11} {:>11}\n",
                     r.sc_id, r.role, r.dv_used_mps, r.dv_used_l1_mps, r.fuel_left_kg, opt(r.nav_error_rms_m),
                     w ? fmt::format("{:.3f}", r.nav->los_rms_m) : "-",
                     w ? fmt::format("{:.2f}", r.nav->nees_mean) : "-",
                     w ? fmt::format("{:.2f}", r.nav->nees_in_band) : "-", opt(r.formation_error_rms_m),
                     opt(r.formation_error_max_after_first_orbit_m));
  }
  t +=
      "nav_rms: 3D relative-position error, whole run; los_rms, nees (mean, 6 states) and band (fraction in\n"
      "the 95 % chi2(6) band): the analysis window (last half); form_max: after the first orbit.\n";
  return t;
}

std::string summary_json(const std::vector<SpacecraftSummary>& rows) {
  auto opt = [](const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(); };
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (const auto& r : rows) {
    nlohmann::ordered_json x;
    x["sc_id"] = r.sc_id;
    x["role"] = r.role;
    x["dv_used_mps"] = r.dv_used_mps;
    x["dv_used_l1_mps"] = r.dv_used_l1_mps;
    x["dv_cross_track_per_orbit_mps"] = r.dv_cross_track_per_orbit_mps;
    x["fuel_left_kg"] = r.fuel_left_kg;
    x["nav_error_rms_m"] = opt(r.nav_error_rms_m);
    x["formation_error_rms_m"] = opt(r.formation_error_rms_m);
    x["formation_error_max_after_first_orbit_m"] = opt(r.formation_error_max_after_first_orbit_m);
    x["housekeeping_rows"] = r.housekeeping_rows;
    x["truth_rows"] = r.truth_rows;
    if (r.nav) {
      nlohmann::ordered_json nv;
      nv["from_t_s"] = r.nav->from_t_s;
      nv["samples"] = r.nav->samples;
      nv["pos_rms_m"] = r.nav->pos_rms_m;
      nv["los_rms_m"] = r.nav->los_rms_m;
      nv["vel_rms_mps"] = r.nav->vel_rms_mps;
      nv["nees_mean"] = r.nav->nees_mean;
      nv["nees_in_band"] = r.nav->nees_in_band;
      nv["sigma_pos_mean_m"] = r.nav->sigma_pos_mean_m;
      x["nav"] = nv;
    }
    a.push_back(x);
  }
  return a.dump();
}

}  // namespace ffsim::cli
