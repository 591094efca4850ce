#include "ground/console/console_archive.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "astro/packed_covariance.hpp"
#include "base/error.hpp"
#include "ground/console/csv.hpp"
#include "ground/console/detail/output.hpp"
#include "ground/console/oem.hpp"
#include "ground/console/truth_relative.hpp"

namespace ffsim::ground::console {

namespace fs = std::filesystem;

namespace {

constexpr double kKmPerM = 1e-3;
constexpr double kKm2PerM2 = 1e-6;
constexpr std::size_t kCsvPageRows = 10000;

std::vector<std::string> bookkeeping_tables() { return {"run_info", "archive_watermark"}; }

std::vector<std::string> every_table() {
  auto t = Archive::tables();
  for (auto& b : bookkeeping_tables()) t.push_back(std::move(b));
  return t;
}

std::string join(const std::vector<std::string>& names, std::string_view sep = ", ") {
  std::string out;
  for (const auto& n : names) {
    if (!out.empty()) out += sep;
    out += n;
  }
  return out;
}

std::string quote_identifier(const std::string& name) {
  std::string out = "\"";
  for (const char c : name) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + '"';
}

std::string quote_literal(const std::string& text) {
  std::string out = "'";
  for (const char c : text) {
    if (c == '\'') out += '\'';
    out += c;
  }
  return out + '\'';
}

bool finite(const astro::StateEci& s) { return s.pos_eci_m.allFinite() && s.vel_eci_mps.allFinite(); }

std::string now_utc() {
  using namespace std::chrono;
  const auto us = duration_cast<microseconds>(system_clock::now().time_since_epoch()).count();
  constexpr std::int64_t kMjdOfUnixEpoch = 40587;
  constexpr std::int64_t kUsPerDay = 86'400'000'000;
  const std::int64_t days = us / kUsPerDay;
  const double sod = static_cast<double>(us % kUsPerDay) * 1e-6;
  return format_utc_us(astro::time::Epoch::from_mjd(kMjdOfUnixEpoch + days, sod));
}

// Empty text for a missing value (NaN or absent), else the shortest exact decimal.
std::string cell(double v) { return std::isfinite(v) ? format_double(v) : std::string(); }

void put3(std::vector<std::string>& row, const astro::Vec3& v) {
  for (int i = 0; i < 3; ++i) row.push_back(cell(v[i]));
}
void put_empty(std::vector<std::string>& row, std::size_t n) { row.insert(row.end(), n, std::string()); }

void names3(std::vector<std::string>& header, const std::string& stem, const std::string& unit) {
  for (const char axis : {'x', 'y', 'z'}) header.push_back(fmt::format("{}_{}_{}", stem, axis, unit));
}

}  // namespace

// ---- names ---------------------------------------------------------------------------------------------

std::string_view to_string(OemSource source) {
  switch (source) {
    case OemSource::truth:
      return "truth";
    case OemSource::nav_estimate:
      return "nav";
  }
  return "?";
}

OemSource parse_oem_source(std::string_view name) {
  if (name == "truth") return OemSource::truth;
  if (name == "nav" || name == "nav_estimate") return OemSource::nav_estimate;
  throw InputError(fmt::format("export oem: unknown source '{}' (truth, nav)", name));
}

std::string_view to_string(PlotKind kind) {
  switch (kind) {
    case PlotKind::relative_trajectory:
      return "rel-traj";
    case PlotKind::nav_error:
      return "nav-error";
    case PlotKind::fuel:
      return "fuel";
  }
  return "?";
}

PlotKind parse_plot_kind(std::string_view name) {
  if (name == "rel-traj" || name == "relative_trajectory") return PlotKind::relative_trajectory;
  if (name == "nav-error" || name == "nav_error") return PlotKind::nav_error;
  if (name == "fuel") return PlotKind::fuel;
  throw InputError(fmt::format("plot: unknown plot '{}' (rel-traj, nav-error, fuel)", name));
}

// ---- opening -------------------------------------------------------------------------------------------

ConsoleArchive::ConsoleArchive(const std::string& path) {
  std::error_code ec;
  const auto st = fs::status(path, ec);
  if (!fs::exists(st)) throw InputError(fmt::format("archive {}: no such file", path));
  if (fs::is_directory(st))
    throw InputError(fmt::format("archive {}: is a directory, not an archive file", path));
  try {
    archive_ = std::make_unique<Archive>(path, Archive::Options{Archive::Mode::read_only});
  } catch (const archive::SqliteError& e) {
    const std::string what = e.what();
    throw InputError(what.find("not an ffsim archive") != std::string::npos
                         ? what
                         : fmt::format("{} (not an ffsim archive)", what));
  }
  std::set<std::string> present;
  try {
    for (const auto& r : archive_->query("SELECT name FROM sqlite_master WHERE type = 'table'", 0).rows) {
      present.insert(r[0]);
    }
  } catch (const InputError& e) {
    throw InputError(fmt::format("{} (not an ffsim archive)", e.what()));
  }
  for (const auto& t : every_table()) {
    if (!present.count(t))
      throw InputError(fmt::format("archive {}: not an ffsim archive: no table {}", path, t));
  }
  context_ = load_run_context(*archive_);
}

ConsoleArchive::~ConsoleArchive() = default;

const std::string& ConsoleArchive::path() const { return archive_->path(); }

QueryResult ConsoleArchive::query(const std::string& sql, const QueryOptions& options) const {
  return archive_->query(sql, options.limit);
}

std::vector<std::uint32_t> ConsoleArchive::select_ids(const std::vector<std::uint32_t>& wanted_ids,
                                                      const char* what) const {
  std::vector<std::uint32_t> all;
  for (const auto& r : archive_
                           ->query("SELECT sc_id FROM truth_state UNION SELECT sc_id FROM nav_state UNION "
                                   "SELECT sc_id FROM housekeeping ORDER BY 1",
                                   0)
                           .rows) {
    all.push_back(static_cast<std::uint32_t>(std::stoul(r[0])));
  }
  if (wanted_ids.empty()) return all;
  std::vector<std::string> listed;
  for (const auto id : all) listed.push_back(std::to_string(id));
  for (const auto id : wanted_ids) {
    if (!detail::contains(all, id)) {
      throw InputError(fmt::format("{}: archive {} holds no spacecraft with sc_id {} (archived: {})", what,
                                   path(), id, listed.empty() ? std::string("none") : join(listed)));
    }
  }
  std::vector<std::uint32_t> out = wanted_ids;
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// ---- CSV -----------------------------------------------------------------------------------------------

std::vector<std::string> ConsoleArchive::csv_datasets() {
  std::vector<std::string> out = {"truth", "nav"};
  for (auto& t : every_table()) out.push_back(std::move(t));
  return out;
}

CsvExport ConsoleArchive::export_csv(const CsvOptions& o) const {
  const auto known = csv_datasets();
  std::vector<std::string> sets;
  for (const auto& d : o.datasets) {
    if (d == "all") {
      sets.insert(sets.end(), known.begin(), known.end());
    } else if (std::find(known.begin(), known.end(), d) != known.end()) {
      sets.push_back(d);
    } else {
      throw InputError(fmt::format("export csv: archive {}: unknown table or dataset '{}' (one of: all, {})",
                                   path(), d, join(known)));
    }
  }
  if (sets.empty()) {
    throw InputError(fmt::format("export csv: archive {}: name a table or dataset (one of: all, {})", path(),
                                 join(known)));
  }
  {  // each once, in the order first named
    std::vector<std::string> unique;
    for (const auto& s : sets) {
      if (std::find(unique.begin(), unique.end(), s) == unique.end()) unique.push_back(s);
    }
    sets = std::move(unique);
  }
  if (!o.sc_ids.empty()) select_ids(o.sc_ids, "export csv");
  detail::make_dir(o.out_dir, "export csv");
  CsvExport out;
  for (const auto& s : sets) {
    const std::string file = (fs::path(o.out_dir) / (s + ".csv")).string();
    if (s == "truth") {
      out.files.push_back(write_truth_csv(o, file));
    } else if (s == "nav") {
      out.files.push_back(write_nav_csv(o, file));
    } else {
      out.files.push_back(write_table_csv(s, file, o.crlf));
    }
  }
  return out;
}

CsvFile ConsoleArchive::write_table_csv(const std::string& table, const std::string& file, bool crlf) const {
  const std::string from = quote_identifier(table);
  const auto columns = archive_->query("SELECT * FROM " + from + " LIMIT 0", 0).columns;
  // The table's UNIQUE key (the archive's digest order), from SQLite's own index list.
  std::string order = "rowid";
  const auto idx =
      archive_->query("SELECT name FROM pragma_index_list(" + quote_literal(table) +
                          ") WHERE \"unique\" = 1 AND origin IN ('u', 'pk') ORDER BY seq DESC LIMIT 1",
                      0);
  if (!idx.rows.empty()) {
    const auto key = archive_->query(
        "SELECT name FROM pragma_index_info(" + quote_literal(idx.rows[0][0]) + ") ORDER BY seqno", 0);
    std::vector<std::string> names;
    for (const auto& r : key.rows) names.push_back(quote_identifier(r[0]));
    if (!names.empty()) order = join(names);
  }
  std::string select;
  for (const auto& c : columns) {
    if (!select.empty()) select += ", ";
    select += quote_identifier(c) + ", typeof(" + quote_identifier(c) + ")";
  }

  auto out = detail::open_output(file, "export csv");
  CsvWriter csv(out, crlf);
  csv.row(columns);
  CsvFile info{table, file, 0};
  for (std::size_t offset = 0;; offset += kCsvPageRows) {
    const auto page = archive_->query(fmt::format("SELECT {} FROM {} ORDER BY {} LIMIT {} OFFSET {}", select,
                                                  from, order, kCsvPageRows, offset),
                                      0);
    for (const auto& r : page.rows) {
      std::vector<std::string> fields;
      fields.reserve(columns.size());
      for (std::size_t c = 0; c < columns.size(); ++c) {
        const std::string& value = r[2 * c];
        const std::string& type = r[2 * c + 1];
        if (type == "null") {
          fields.emplace_back();
        } else if (type == "real") {
          fields.push_back(format_double(std::strtod(value.c_str(), nullptr)));  // 17 digits → shortest exact
        } else {
          fields.push_back(value);
        }
      }
      csv.row(fields);
      ++info.rows;
    }
    if (page.rows.size() < kCsvPageRows) break;
  }
  detail::close_output(out, file, "export csv");
  return info;
}

CsvFile ConsoleArchive::write_truth_csv(const CsvOptions& o, const std::string& file) const {
  const TruthTable truth = load_truth(*archive_);
  const ChiefTimeline chiefs =
      o.chief_id ? ChiefTimeline::fixed(*o.chief_id) : ChiefTimeline::load(*archive_);
  std::vector<std::string> header = {"sc_id", "step", "t", "epoch_utc"};
  names3(header, "pos_eci", "m");
  names3(header, "vel_eci", "mps");
  header.push_back("mass_kg");
  header.push_back("chief_id");
  names3(header, "rel_pos_lvlh", "m");
  names3(header, "rel_vel_lvlh", "mps");

  auto out = detail::open_output(file, "export csv");
  CsvWriter csv(out, o.crlf);
  csv.row(header);
  CsvFile info{"truth", file, 0};
  for (const auto& [sc_id, rows] : truth) {
    if (!o.sc_ids.empty() && !detail::contains(o.sc_ids, sc_id)) continue;
    for (const auto& [step, s] : rows) {
      std::vector<std::string> r = {
          std::to_string(sc_id), std::to_string(step), cell(s.t_s),
          context_.epoch ? format_utc_us(context_.epoch->plus_seconds(s.t_s)) + 'Z' : std::string()};
      put3(r, s.eci.pos_eci_m);
      put3(r, s.eci.vel_eci_mps);
      r.push_back(cell(s.mass_kg));
      const auto chief = chiefs.chief_at(step);
      const auto rel = chief ? truth_relative(truth, *chief, sc_id, step, context_.earth) : std::nullopt;
      r.push_back(chief ? std::to_string(*chief) : std::string());
      if (rel) {
        put3(r, rel->head<3>());
        put3(r, rel->tail<3>());
      } else {
        put_empty(r, 6);
      }
      csv.row(r);
      ++info.rows;
    }
  }
  detail::close_output(out, file, "export csv");
  return info;
}

CsvFile ConsoleArchive::write_nav_csv(const CsvOptions& o, const std::string& file) const {
  const TruthTable truth = load_truth(*archive_);
  const BurnTable burns = BurnTable::load(*archive_);
  const auto nav = load_nav(*archive_);
  std::vector<std::string> header = {"sc_id", "step", "t", "epoch_utc", "rel_valid", "chief_id"};
  names3(header, "est_rel_pos_lvlh", "m");
  names3(header, "est_rel_vel_lvlh", "mps");
  names3(header, "true_rel_pos_lvlh", "m");
  names3(header, "true_rel_vel_lvlh", "mps");
  names3(header, "err_rel_pos_lvlh", "m");
  names3(header, "err_rel_vel_lvlh", "mps");
  header.push_back("err_rel_pos_m");
  header.push_back("err_rel_vel_mps");
  names3(header, "sigma_rel_pos_lvlh", "m");
  names3(header, "sigma_rel_vel_lvlh", "mps");
  header.push_back("abs_valid");
  names3(header, "est_abs_pos_eci", "m");
  names3(header, "est_abs_vel_eci", "mps");
  names3(header, "err_abs_pos_eci", "m");
  names3(header, "err_abs_vel_eci", "mps");
  header.push_back("err_abs_pos_m");
  header.push_back("err_abs_vel_mps");
  names3(header, "sigma_abs_pos_eci", "m");
  names3(header, "sigma_abs_vel_eci", "mps");

  const auto sigmas = [](const std::array<double, 21>& cov, std::size_t first) {
    astro::Vec3 s;
    for (std::size_t i = 0; i < 3; ++i)
      s[static_cast<Eigen::Index>(i)] = std::sqrt(cov[astro::packed_upper_index(first + i, first + i)]);
    return s;
  };

  auto out = detail::open_output(file, "export csv");
  CsvWriter csv(out, o.crlf);
  csv.row(header);
  CsvFile info{"nav", file, 0};
  for (const auto& n : nav) {
    if (!o.sc_ids.empty() && !detail::contains(o.sc_ids, n.sc_id)) continue;
    std::vector<std::string> r = {
        std::to_string(n.sc_id),
        std::to_string(n.step),
        cell(n.t_s),
        context_.epoch ? format_utc_us(context_.epoch->plus_seconds(n.t_s)) + 'Z' : std::string(),
        n.rel_valid ? "1" : "0",
        std::to_string(n.chief_id)};
    if (n.rel_valid) {
      put3(r, n.rel_lvlh.head<3>());
      put3(r, n.rel_lvlh.tail<3>());
      // NavState(k) is at t_k⁺: the truth it is compared with has the step's burn (truth_relative.hpp).
      if (const auto t =
              truth_relative(truth, n.chief_id, n.sc_id, n.step, context_.earth, burns.at(n.sc_id, n.step))) {
        const astro::Vec6 err = n.rel_lvlh - *t;
        put3(r, t->head<3>());
        put3(r, t->tail<3>());
        put3(r, err.head<3>());
        put3(r, err.tail<3>());
        r.push_back(cell(err.head<3>().norm()));
        r.push_back(cell(err.tail<3>().norm()));
      } else {
        put_empty(r, 14);
      }
      put3(r, sigmas(n.rel_cov, 0));
      put3(r, sigmas(n.rel_cov, 3));
    } else {
      put_empty(r, 26);  // 6 estimate + 14 truth and error + 6 σ
    }
    r.push_back(n.abs_valid ? "1" : "0");
    if (n.abs_valid) {
      put3(r, n.abs.pos_eci_m);
      put3(r, n.abs.vel_eci_mps);
      if (const TruthSample* t = find_truth(truth, n.sc_id, n.step)) {
        const astro::Vec3 dp = n.abs.pos_eci_m - t->eci.pos_eci_m;
        const astro::Vec3 dv = n.abs.vel_eci_mps - t->eci.vel_eci_mps;
        put3(r, dp);
        put3(r, dv);
        r.push_back(cell(dp.norm()));
        r.push_back(cell(dv.norm()));
      } else {
        put_empty(r, 8);
      }
      put3(r, sigmas(n.abs_cov, 0));
      put3(r, sigmas(n.abs_cov, 3));
    } else {
      put_empty(r, 20);
    }
    csv.row(r);
    ++info.rows;
  }
  detail::close_output(out, file, "export csv");
  return info;
}

// ---- OEM -----------------------------------------------------------------------------------------------

OemExport ConsoleArchive::export_oem(const OemOptions& o) const {
  if (o.path.empty()) throw InputError("export oem: no output file given");
  if (o.sources.empty()) throw InputError("export oem: no source (truth, nav) selected");
  if (!context_.epoch) {
    throw InputError(fmt::format("export oem: archive {}: no scenario epoch to date the ephemeris: {}",
                                 path(), context_.epoch_problem));
  }
  const auto ids = select_ids(o.sc_ids, "export oem");
  const auto& epoch0 = *context_.epoch;
  const auto date = [&](double t_s) { return format_utc_us(epoch0.plus_seconds(t_s)); };

  const bool want_truth = std::find(o.sources.begin(), o.sources.end(), OemSource::truth) != o.sources.end();
  const bool want_nav =
      std::find(o.sources.begin(), o.sources.end(), OemSource::nav_estimate) != o.sources.end();
  const TruthTable truth = want_truth ? load_truth(*archive_) : TruthTable{};
  std::map<std::uint32_t, std::vector<NavSample>> nav;
  std::size_t nav_rows = 0;
  if (want_nav) {
    for (auto& n : load_nav(*archive_)) {
      ++nav_rows;
      if (n.abs_valid && finite(n.abs)) nav[n.sc_id].push_back(n);
    }
  }

  OemMessage m;
  m.comments.push_back(fmt::format("ffsim run archive {}", fs::path(path()).filename().string()));
  if (!context_.scenario_name.empty()) m.comments.push_back("scenario " + context_.scenario_name);
  m.comments.push_back(fmt::format("t = 0 s at {} UTC (scenario epoch_utc); one data line per archived step",
                                   format_utc_us(epoch0)));
  m.header.emplace_back("CREATION_DATE", o.creation_date.empty() ? now_utc() : o.creation_date);
  m.header.emplace_back("ORIGINATOR", o.originator);

  OemExport result;
  result.path = o.path;
  const auto add_segment = [&](std::uint32_t sc_id, OemSource source, std::vector<std::string> comments,
                               std::vector<OemDataLine> data, std::vector<OemCovariance> cov) {
    OemSegment seg;
    seg.comments = std::move(comments);
    seg.meta = {{"OBJECT_NAME", context_.name_of(sc_id)},
                {"OBJECT_ID", fmt::format("FFSIM-{}", sc_id)},
                {"CENTER_NAME", "EARTH"},
                {"REF_FRAME", "EME2000"},
                {"TIME_SYSTEM", "UTC"},
                {"START_TIME", data.front().epoch},
                {"STOP_TIME", data.back().epoch}};
    seg.data = std::move(data);
    seg.covariance = std::move(cov);
    result.segments.push_back({sc_id, source, context_.name_of(sc_id), seg.data.size(),
                               seg.data.front().epoch, seg.data.back().epoch});
    m.segments.push_back(std::move(seg));
  };
  const auto line_of = [&](double t_s, const astro::StateEci& s) {
    OemDataLine d;
    d.epoch = date(t_s);
    for (int i = 0; i < 3; ++i) {
      d.state[static_cast<std::size_t>(i)] = s.pos_eci_m[i] * kKmPerM;
      d.state[static_cast<std::size_t>(i) + 3] = s.vel_eci_mps[i] * kKmPerM;
    }
    return d;
  };

  for (const auto sc_id : ids) {
    if (want_truth) {
      std::vector<OemDataLine> data;
      std::size_t skipped = 0;
      if (const auto it = truth.find(sc_id); it != truth.end()) {
        for (const auto& [step, s] : it->second) {
          if (!finite(s.eci) || !std::isfinite(s.t_s)) {
            ++skipped;
            continue;
          }
          data.push_back(line_of(s.t_s, s.eci));
        }
      }
      if (skipped)
        result.notes.push_back(fmt::format("sc {}: {} truth rows with NULL values left out", sc_id, skipped));
      if (data.empty()) {
        result.notes.push_back(fmt::format("sc {}: no truth_state rows; no truth segment", sc_id));
      } else {
        add_segment(sc_id, OemSource::truth, {"source = truth (ffsim-world TruthState, truth_state table)"},
                    std::move(data), {});
      }
    }
    if (want_nav) {
      const auto it = nav.find(sc_id);
      if (it == nav.end()) {
        result.notes.push_back(
            nav_rows == 0
                ? fmt::format("sc {}: the archive has no nav_state rows; no estimate segment", sc_id)
                : fmt::format("sc {}: nav_state holds no valid absolute estimate (abs_valid = 0); {}", sc_id,
                              want_truth ? "truth only" : "no estimate segment"));
        continue;
      }
      std::vector<OemDataLine> data;
      std::vector<OemCovariance> cov;
      for (const auto& n : it->second) {
        data.push_back(line_of(n.t_s, n.abs));
        if (o.covariance) {
          OemCovariance c;
          c.epoch = data.back().epoch;
          c.ref_frame = "EME2000";
          std::size_t k = 0;
          for (std::size_t i = 0; i < 6; ++i) {
            for (std::size_t j = 0; j <= i; ++j)
              c.lower[k++] = n.abs_cov[astro::packed_upper_index(j, i)] * kKm2PerM2;
          }
          cov.push_back(c);
        }
      }
      add_segment(sc_id, OemSource::nav_estimate,
                  {"source = onboard absolute navigation estimate (NavState abs_pos_eci_m, abs_vel_eci_mps; "
                   "steps with abs_valid = 1)"},
                  std::move(data), std::move(cov));
    }
  }
  if (m.segments.empty()) {
    throw InputError(
        fmt::format("export oem: archive {}: nothing to export (no truth_state or valid nav_state rows{})",
                    path(), ids.empty() ? ", no spacecraft" : ""));
  }
  const fs::path file(o.path);
  auto out = detail::open_output(file, "export oem");
  out << write_oem(m);
  detail::close_output(out, file, "export oem");
  return result;
}

}  // namespace ffsim::ground::console
