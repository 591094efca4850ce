// ConsoleArchive::plot: PNG files through gnuplot (console_archive.hpp, "plots").
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include "base/error.hpp"
#include "ground/console/console_archive.hpp"
#include "ground/console/detail/output.hpp"
#include "ground/console/gnuplot.hpp"
#include "ground/console/truth_relative.hpp"

namespace ffsim::ground::console {

namespace fs = std::filesystem;

namespace {

struct TimeAxis {
  double scale = 1.0;
  std::string label = "t [s]";
};

TimeAxis time_axis(double t_max_s) {
  if (t_max_s > 4 * 3600.0) return {1.0 / 3600.0, "t [h]"};
  if (t_max_s > 2 * 3600.0) return {1.0 / 60.0, "t [min]"};
  return {};
}

struct Series {
  std::uint32_t sc_id = 0;
  std::string file;  // gnuplot data file, absolute path
};

std::string plot_list(const std::vector<Series>& series, const RunContext& ctx, const std::string& using_spec,
                      const std::string& style = "lines") {
  std::string out;
  for (const auto& s : series) {
    if (!out.empty()) out += ", \\\n     ";
    out += fmt::format("{} using {} with {} lw 1.5 title {}", gnuplot_quote(s.file), using_spec, style,
                       gnuplot_quote(fmt::format("{} ({})", ctx.name_of(s.sc_id), s.sc_id)));
  }
  return out;
}

std::string preamble(const PlotOptions& o, const fs::path& png) {
  return fmt::format(
      "set terminal {} size {},{} noenhanced font ',10'\nset output {}\nset grid\nset key box opaque\n",
      o.terminal, o.width_px, o.height_px, gnuplot_quote(png.string()));
}

}  // namespace

PlotExport ConsoleArchive::plot(const PlotOptions& o) const {
  if (o.kinds.empty()) throw InputError("plot: no plot selected (rel-traj, nav-error, fuel)");
  if (o.width_px < 16 || o.height_px < 16) throw InputError("plot: image size below 16 px");
  if (!find_on_path(o.gnuplot)) {
    throw RuntimeError(
        fmt::format("plot: '{}' not found on PATH (Debian: apt-get install gnuplot-nox)", o.gnuplot));
  }
  const auto ids = select_ids(o.sc_ids, "plot");
  detail::make_dir(o.out_dir, "plot");
  const fs::path out_dir = fs::absolute(o.out_dir);

  TempDir work("ffsim-plot-");
  PlotExport result;
  if (o.keep_work_dir) {
    work.keep();
    result.work_dir = work.path().string();
  }
  const std::string title_prefix =
      context_.scenario_name.empty() ? std::string("ffsim") : "ffsim " + context_.scenario_name;

  const auto write_data = [&](const std::string& name, const std::string& text) {
    const fs::path p = work.path() / name;
    auto f = detail::open_output(p, "plot");
    f << text;
    detail::close_output(f, p, "plot");
    return p.string();
  };
  const auto render = [&](PlotKind kind, const std::string& png_name, const std::string& body) {
    const fs::path png = out_dir / png_name;
    const fs::path script = work.path() / (std::string(to_string(kind)) + ".gp");
    auto f = detail::open_output(script, "plot");
    f << preamble(o, png) << body;
    detail::close_output(f, script, "plot");
    std::error_code ec;
    fs::remove(png, ec);
    run_gnuplot(o.gnuplot, script);
    if (!fs::exists(png) || fs::file_size(png) == 0) {
      throw RuntimeError(
          fmt::format("plot: gnuplot ran on {} but wrote no {}", script.string(), png.string()));
    }
    result.files.push_back(png.string());
  };

  std::optional<TruthTable> truth;
  const auto get_truth = [&]() -> const TruthTable& {
    if (!truth) truth = load_truth(*archive_);
    return *truth;
  };

  for (const PlotKind kind : o.kinds) {
    switch (kind) {
      case PlotKind::relative_trajectory: {
        const TruthTable& tt = get_truth();
        const ChiefTimeline chiefs =
            o.chief_id ? ChiefTimeline::fixed(*o.chief_id) : ChiefTimeline::load(*archive_);
        std::vector<Series> series;
        for (const auto sc_id : ids) {
          const auto it = tt.find(sc_id);
          if (it == tt.end()) continue;
          std::string text = "# t_s x_m y_m z_m (truth, chief LVLH)\n";
          std::size_t points = 0;
          std::optional<std::uint32_t> last_chief;
          std::optional<std::uint64_t> last_step;
          for (const auto& [step, s] : it->second) {
            const auto chief = chiefs.chief_at(step);
            if (!chief || *chief == sc_id) continue;
            const auto rel = truth_relative(tt, *chief, sc_id, step, context_.earth);
            if (!rel || !rel->allFinite()) continue;
            if (points && (chief != last_chief || !last_step || step != *last_step + 1)) text += '\n';
            text += fmt::format("{} {} {} {}\n", format_double(s.t_s), format_double((*rel)[0]),
                                format_double((*rel)[1]), format_double((*rel)[2]));
            last_chief = chief;
            last_step = step;
            ++points;
          }
          if (points) series.push_back({sc_id, write_data(fmt::format("rel_{}.dat", sc_id), text)});
        }
        if (series.empty()) {
          result.notes.push_back("rel-traj: no deputy with truth relative to a known chief; not plotted");
          break;
        }
        const std::string chief_dat = write_data("chief.dat", "0 0 0 0\n");
        const auto with_chief = [&](const std::string& spec) {
          return plot_list(series, context_, spec) + ", \\\n     " + gnuplot_quote(chief_dat) + " using " +
                 spec + " with points pt 7 ps 1.5 lc rgb 'black' title 'chief'";
        };
        std::string body = fmt::format(
            "set multiplot layout 2,2 title {}\nset size ratio -1\n",
            gnuplot_quote(fmt::format("{}: truth relative positions in the chief's LVLH{}", title_prefix,
                                      o.chief_id ? fmt::format(" (chief fixed: sc {})", *o.chief_id)
                                                 : std::string(" (chief in force)"))));
        body += "set xlabel 'y along-track [m]'\nset ylabel 'x radial [m]'\nplot " + with_chief("3:2") + "\n";
        body += "set xlabel 'y along-track [m]'\nset ylabel 'z cross-track [m]'\nplot " + with_chief("3:4") +
                "\n";
        body += "set xlabel 'x radial [m]'\nset ylabel 'z cross-track [m]'\nplot " + with_chief("2:4") + "\n";
        body +=
            "set size noratio\nset view equal xyz\nset xlabel 'x [m]'\nset ylabel 'y [m]'\nset zlabel 'z "
            "[m]'\n";
        body += "splot " + with_chief("2:3:4") + "\nunset multiplot\n";
        render(kind, "rel_traj_lvlh.png", body);
        break;
      }
      case PlotKind::nav_error: {
        const TruthTable& tt = get_truth();
        std::map<std::uint32_t, std::string> text;
        std::map<std::uint32_t, std::size_t> points;
        std::map<std::uint32_t, std::uint64_t> last_step;
        double t_max = 0.0;
        struct Point {
          std::uint32_t sc_id;
          std::uint64_t step;
          double t;
          astro::Vec6 err;
        };
        std::vector<Point> pts;
        const BurnTable burns = BurnTable::load(*archive_);
        for (const auto& n : load_nav(*archive_)) {
          if (!n.rel_valid || n.chief_id == n.sc_id || !detail::contains(ids, n.sc_id)) continue;
          // NavState(k) is at t_k⁺: the truth it is compared with has the step's burn (truth_relative.hpp).
          const auto t =
              truth_relative(tt, n.chief_id, n.sc_id, n.step, context_.earth, burns.at(n.sc_id, n.step));
          if (!t) continue;
          const astro::Vec6 err = n.rel_lvlh - *t;
          if (!err.allFinite() || !std::isfinite(n.t_s)) continue;
          pts.push_back({n.sc_id, n.step, n.t_s, err});
          t_max = std::max(t_max, n.t_s);
        }
        if (pts.empty()) {
          result.notes.push_back("nav-error: no valid relative estimate with truth; not plotted");
          break;
        }
        const TimeAxis axis = time_axis(t_max);
        for (const auto& p : pts) {
          auto& s = text[p.sc_id];
          if (s.empty()) s = "# t dx_m dy_m dz_m |dv|_mps (estimate - truth, chief LVLH)\n";
          if (points[p.sc_id] && p.step != last_step[p.sc_id] + 1) s += '\n';
          s += fmt::format("{} {} {} {} {}\n", format_double(p.t * axis.scale), format_double(p.err[0]),
                           format_double(p.err[1]), format_double(p.err[2]),
                           format_double(p.err.tail<3>().norm()));
          last_step[p.sc_id] = p.step;
          ++points[p.sc_id];
        }
        std::vector<Series> series;
        for (const auto& [sc_id, s] : text) {
          series.push_back({sc_id, write_data(fmt::format("nav_{}.dat", sc_id), s)});
        }
        std::string body = fmt::format(
            "set multiplot layout 2,2 title {}\nset xlabel {}\n",
            gnuplot_quote(title_prefix + ": relative navigation error (estimate - truth, chief LVLH)"),
            gnuplot_quote(axis.label));
        body += "set ylabel 'radial error x [m]'\nplot " + plot_list(series, context_, "1:2") + "\n";
        body += "set ylabel 'along-track error y [m]'\nplot " + plot_list(series, context_, "1:3") + "\n";
        body += "set ylabel 'cross-track error z [m]'\nplot " + plot_list(series, context_, "1:4") + "\n";
        body += "set ylabel 'velocity error norm [m/s]'\nplot " + plot_list(series, context_, "1:5") + "\n";
        body += "unset multiplot\n";
        render(kind, "nav_error.png", body);
        break;
      }
      case PlotKind::fuel: {
        const auto hk = load_housekeeping(*archive_);
        double t_max = 0.0;
        for (const auto& h : hk) {
          if (std::isfinite(h.t_s)) t_max = std::max(t_max, h.t_s);
        }
        const TimeAxis axis = time_axis(t_max);
        std::map<std::uint32_t, std::string> text;
        std::map<std::uint32_t, std::size_t> points;
        std::map<std::uint32_t, std::uint64_t> last_step;
        for (const auto& h : hk) {
          if (!detail::contains(ids, h.sc_id) || !std::isfinite(h.fuel_kg) || !std::isfinite(h.t_s)) continue;
          auto& s = text[h.sc_id];
          if (s.empty()) s = "# t fuel_kg\n";
          if (points[h.sc_id] && h.step != last_step[h.sc_id] + 1) s += '\n';
          s += fmt::format("{} {}\n", format_double(h.t_s * axis.scale), format_double(h.fuel_kg));
          last_step[h.sc_id] = h.step;
          ++points[h.sc_id];
        }
        if (text.empty()) {
          result.notes.push_back("fuel: no housekeeping rows; not plotted");
          break;
        }
        std::vector<Series> series;
        for (const auto& [sc_id, s] : text) {
          series.push_back({sc_id, write_data(fmt::format("fuel_{}.dat", sc_id), s)});
        }
        std::string body = fmt::format("set title {}\nset xlabel {}\nset ylabel 'fuel left [kg]'\n",
                                       gnuplot_quote(title_prefix + ": fuel per spacecraft (housekeeping)"),
                                       gnuplot_quote(axis.label));
        body += "plot " + plot_list(series, context_, "1:2") + "\n";
        render(kind, "fuel.png", body);
        break;
      }
    }
  }
  return result;
}

}  // namespace ffsim::ground::console
