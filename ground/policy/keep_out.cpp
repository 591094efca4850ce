#include "ground/policy/keep_out.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/core.h>

#include "astro/relative/cw.hpp"
#include "base/assert.hpp"

namespace ffsim::ground {
namespace {

using astro::Mat6;
using astro::Vec3;
using astro::Vec6;

constexpr int kSubSamples = 64;  // rescan of an uncertified interval (header, "Minimum search")

// The common sample grid t_k = k·h, k = 0…intervals, h = horizon / intervals, with Φ(t_k) of (5.16).
struct Grid {
  double n_radps = 0.0;
  double h_s = 0.0;
  std::vector<Mat6> phi;
  double t(std::size_t k) const { return static_cast<double>(k) * h_s; }
};

Grid make_grid(double n_radps, double horizon_s, const KeepOutConfig& cfg) {
  const double period_s = 2.0 * std::numbers::pi / n_radps;
  const int intervals =
      std::max(1, static_cast<int>(std::ceil(horizon_s / period_s * cfg.samples_per_orbit)));
  Grid g;
  g.n_radps = n_radps;
  g.h_s = horizon_s / intervals;
  g.phi.reserve(intervals + 1);
  for (int k = 0; k <= intervals; ++k) g.phi.push_back(astro::relative::cw_stm(n_radps, k * g.h_s));
  return g;
}

std::vector<Vec6> trajectory(const Grid& g, const Vec6& x0) {
  std::vector<Vec6> out;
  out.reserve(g.phi.size());
  for (const auto& p : g.phi) out.push_back(p * x0);
  return out;
}

double range_rate_product(const Vec6& d) { return d.head<3>().dot(d.tail<3>()); }  // g = r·ṙ

// Bisection on g over [lo, hi] with g(lo) < 0 ≤ g(hi): the local minimum of |r|² inside.
double refine_minimum(const Vec6& dx0, double n, double lo, double hi, double tol_s) {
  while (hi - lo > tol_s) {
    const double mid = 0.5 * (lo + hi);
    if (range_rate_product(astro::relative::cw_stm(n, mid) * dx0) < 0.0) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

// v_s·û_s→o for both spacecraft of a pair at one time (0 if they coincide).
std::pair<double, double> closure_rates(const Vec6& a, const Vec6& b) {
  const Vec3 los = b.head<3>() - a.head<3>();
  const double d = los.norm();
  if (d < 1e-9) return {0.0, 0.0};
  const Vec3 u = los / d;
  return {a.tail<3>().dot(u), -b.tail<3>().dot(u)};
}

ClosestApproach approach_on_grid(const Grid& g, const std::vector<Vec6>& ta, const std::vector<Vec6>& tb,
                                 const KeepOutConfig& cfg) {
  const double n = g.n_radps;
  const std::size_t last = g.phi.size() - 1;
  const Vec6 dx0 = tb[0] - ta[0];

  // Sampled relative motion and the curvature bound M ≥ max|d²|r|²/dt²| = 2 max(|ṙ|² + r·r̈).
  const Mat6 a_sys = astro::relative::cw_system_matrix(n);  // (5.13)
  std::vector<double> f(last + 1), gdot(last + 1);
  double v2_max = 0.0, r_max = 0.0, acc_max = 0.0;
  for (std::size_t k = 0; k <= last; ++k) {
    const Vec6 d = tb[k] - ta[k];
    f[k] = d.head<3>().squaredNorm();
    gdot[k] = range_rate_product(d);
    v2_max = std::max(v2_max, d.tail<3>().squaredNorm());
    r_max = std::max(r_max, d.head<3>().norm());
    acc_max = std::max(acc_max, (a_sys * d).tail<3>().norm());
  }
  const double m_bound = 1.1 * 2.0 * (v2_max + r_max * acc_max);
  const double keep_out2 = cfg.keep_out_m * cfg.keep_out_m;

  // Candidates in time order: t = 0, the bracketed minima, t = horizon; the first smallest wins.
  double best_t = 0.0, best_f = f[0];
  const auto consider = [&](double t, double fv) {
    if (fv < best_f) {
      best_f = fv;
      best_t = t;
    }
  };
  for (std::size_t k = 0; k < last; ++k) {
    const double t0 = g.t(k), t1 = g.t(k + 1);
    if (gdot[k] < 0.0 && gdot[k + 1] >= 0.0) {
      const double t = refine_minimum(dx0, n, t0, t1, cfg.tca_tolerance_s);
      consider(t, (astro::relative::cw_stm(n, t) * dx0).head<3>().squaredNorm());
    } else if (std::min(f[k], f[k + 1]) - m_bound * g.h_s * g.h_s / 4.0 < keep_out2) {
      // Uncertified: a dip could hide between the samples. Rescan the interval finely.
      double prev_t = t0, prev_g = gdot[k];
      for (int j = 1; j <= kSubSamples; ++j) {
        const double t = t0 + (t1 - t0) * j / kSubSamples;
        const double gj = range_rate_product(astro::relative::cw_stm(n, t) * dx0);
        if (prev_g < 0.0 && gj >= 0.0) {
          const double tm = refine_minimum(dx0, n, prev_t, t, cfg.tca_tolerance_s);
          consider(tm, (astro::relative::cw_stm(n, tm) * dx0).head<3>().squaredNorm());
        }
        prev_t = t;
        prev_g = gj;
      }
    }
  }
  consider(g.t(last), f[last]);

  ClosestApproach out;
  out.separation_now_m = std::sqrt(f[0]);
  out.min_separation_m = std::sqrt(best_f);
  out.time_to_ca_s = best_t;

  // Closures: trapezoid of v_s·û_s→o from 0 to the TCA (on the grid, then the partial last interval).
  std::pair<double, double> prev = closure_rates(ta[0], tb[0]);
  double t_prev = 0.0;
  for (std::size_t k = 1; k <= last && g.t(k) <= best_t; ++k) {
    const auto cur = closure_rates(ta[k], tb[k]);
    out.closure_a_m += 0.5 * (prev.first + cur.first) * (g.t(k) - t_prev);
    out.closure_b_m += 0.5 * (prev.second + cur.second) * (g.t(k) - t_prev);
    prev = cur;
    t_prev = g.t(k);
  }
  if (best_t > t_prev) {
    const Mat6 p = astro::relative::cw_stm(n, best_t);
    const auto cur = closure_rates(p * ta[0], p * tb[0]);
    out.closure_a_m += 0.5 * (prev.first + cur.first) * (best_t - t_prev);
    out.closure_b_m += 0.5 * (prev.second + cur.second) * (best_t - t_prev);
  }
  return out;
}

void check_config(double n_radps, double horizon_s, const KeepOutConfig& cfg) {
  FFSIM_ASSERT(n_radps > 0.0 && std::isfinite(n_radps), "n_radps = {} must be > 0", n_radps);
  FFSIM_ASSERT(horizon_s > 0.0 && std::isfinite(horizon_s), "horizon = {} s must be > 0", horizon_s);
  FFSIM_ASSERT(cfg.samples_per_orbit >= 16, "samples_per_orbit = {} must be >= 16", cfg.samples_per_orbit);
  FFSIM_ASSERT(cfg.tca_tolerance_s > 0.0, "tca_tolerance_s = {} must be > 0", cfg.tca_tolerance_s);
}

}  // namespace

ClosestApproach closest_approach(const Vec6& a_lvlh, const Vec6& b_lvlh, double n_radps, double horizon_s,
                                 const KeepOutConfig& cfg) {
  check_config(n_radps, horizon_s, cfg);
  const Grid g = make_grid(n_radps, horizon_s, cfg);
  return approach_on_grid(g, trajectory(g, a_lvlh), trajectory(g, b_lvlh), cfg);
}

std::uint32_t closing_spacecraft(std::uint32_t sc_a, std::uint32_t sc_b, const ClosestApproach& ca,
                                 std::uint32_t chief_id, double closure_tie_m) {
  if (sc_a == chief_id) return sc_b;
  if (sc_b == chief_id) return sc_a;
  if (std::abs(ca.closure_a_m - ca.closure_b_m) <= closure_tie_m) return std::max(sc_a, sc_b);
  return ca.closure_a_m > ca.closure_b_m ? sc_a : sc_b;
}

KeepOutReport monitor_keep_out(const FormationSnapshot& snap, const HealthReport& health, double n_radps,
                               const KeepOutConfig& cfg) {
  const double horizon_s = cfg.horizon_orbits * 2.0 * std::numbers::pi / n_radps;
  check_config(n_radps, horizon_s, cfg);

  struct Tracked {
    std::uint32_t sc_id;
    Vec6 x_lvlh;  // at t_k
  };
  std::vector<Tracked> tracked;
  KeepOutReport report;
  std::vector<const SpacecraftTelemetry*> ordered;
  for (const auto& sc : snap.spacecraft) ordered.push_back(&sc);
  std::sort(ordered.begin(), ordered.end(), [](auto* a, auto* b) { return a->sc_id < b->sc_id; });
  for (const SpacecraftTelemetry* sc : ordered) {
    const SpacecraftHealth* h = health.find(sc->sc_id);
    if (h == nullptr || h->lost) continue;
    if (sc->sc_id == snap.chief_id) {
      tracked.push_back({sc->sc_id, Vec6::Zero()});  // the chief: the origin of its own LVLH frame
    } else if (sc->nav && sc->nav->rel_valid && sc->nav->chief_id == snap.chief_id) {
      Vec6 x;
      x << sc->nav->rel_pos_lvlh_m, sc->nav->rel_vel_lvlh_mps;
      tracked.push_back({sc->sc_id, astro::relative::cw_stm(n_radps, snap.t_s - sc->nav->t_s) * x});
    } else {
      report.unmonitored.push_back(sc->sc_id);
      continue;
    }
    report.monitored.push_back(sc->sc_id);
  }
  if (tracked.size() < 2) return report;

  const Grid g = make_grid(n_radps, horizon_s, cfg);
  std::vector<std::vector<Vec6>> traj;
  traj.reserve(tracked.size());
  for (const auto& t : tracked) traj.push_back(trajectory(g, t.x_lvlh));

  for (std::size_t i = 0; i < tracked.size(); ++i) {
    for (std::size_t j = i + 1; j < tracked.size(); ++j) {
      const ClosestApproach ca = approach_on_grid(g, traj[i], traj[j], cfg);
      if (ca.min_separation_m >= cfg.keep_out_m) continue;
      KeepOutAlert a;
      a.sc_a = tracked[i].sc_id;
      a.sc_b = tracked[j].sc_id;
      a.separation_now_m = ca.separation_now_m;
      a.min_separation_m = ca.min_separation_m;
      a.time_to_ca_s = ca.time_to_ca_s;
      a.tca_t_s = snap.t_s + ca.time_to_ca_s;
      a.closure_a_m = ca.closure_a_m;
      a.closure_b_m = ca.closure_b_m;
      a.closing_id = closing_spacecraft(a.sc_a, a.sc_b, ca, snap.chief_id, cfg.closure_tie_m);
      a.detail = fmt::format(
          "keep-out sc {}-sc {}: predicted {:.1f} m < {:.1f} m at t={:.1f} s (in {:.1f} s, now {:.1f} m); "
          "sc {} closing (closed {:.1f} m vs {:.1f} m)",
          a.sc_a, a.sc_b, a.min_separation_m, cfg.keep_out_m, a.tca_t_s, a.time_to_ca_s, a.separation_now_m,
          a.closing_id, a.closing_id == a.sc_a ? a.closure_a_m : a.closure_b_m,
          a.closing_id == a.sc_a ? a.closure_b_m : a.closure_a_m);
      report.alerts.push_back(std::move(a));
    }
  }
  std::stable_sort(report.alerts.begin(), report.alerts.end(),
                   [](const KeepOutAlert& x, const KeepOutAlert& y) { return x.tca_t_s < y.tca_t_s; });
  return report;
}

}  // namespace ffsim::ground
