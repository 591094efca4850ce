#include "spacecraft/node/intake.hpp"

#include <array>
#include <cmath>
#include <string>

#include <spdlog/spdlog.h>
#include <Eigen/Eigenvalues>

#include "astro/packed_covariance.hpp"

#include "services/bus/reflect/well_formed.hpp"
#include "services/bus/rejection.hpp"

namespace ffsim::fsw {
namespace {
bool from_ground(const bus::SampleOrigin& origin) {
  return bus::spoken_by(origin, bus::ParticipantKind::ground, 0);
}

bool rejected(const char* topic, const std::optional<std::string>& fault, Inbox& in) {
  return bus::count_rejection(topic, fault, in.rejected);
}

std::optional<std::string> no_member(const IntakeLimits& limits, const char* what, std::uint32_t id) {
  if (limits.members.contains(id)) return std::nullopt;
  return std::string(what) + " " + std::to_string(id) + " is no member of the formation";
}

// The navigation takes a valid fix as an orbit state (its LVLH frame needs r × v ≠ 0): one that is no Earth
// orbit at all is refused here, not asserted on there. Generous bounds: from below the surface to past GEO.
std::optional<std::string> no_orbit(const char* what, const std::array<double, 3>& r,
                                    const std::array<double, 3>& v) {
  const double rn = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  const double vn = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  const double h[3] = {r[1] * v[2] - r[2] * v[1], r[2] * v[0] - r[0] * v[2], r[0] * v[1] - r[1] * v[0]};
  const double hn = std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
  if (!(rn >= 6.0e6 && rn <= 1.0e8) || !(vn >= 1.0e3 && vn <= 2.0e4) || !(hn >= 1e-3 * rn * vn))
    return std::string(what) + " |r| = " + std::to_string(rn) + " m, |v| = " + std::to_string(vn) +
           " m/s is no Earth orbit";
  return std::nullopt;
}

// A peer's covariance enters our filters (as the chief's uncertainty, or a relative one): it must be one, i.e.
// symmetric (it is, by packing) and positive definite, with σ below 10^7 m — a zero or negative variance made
// the relative estimator publish NaN (found by fuzz_spacecraft_intake). Every real filter's covariance passes
// with orders of magnitude to spare (the demo's smallest variance is 2·10^-5).
std::optional<std::string> no_covariance(const char* what,
                                         const std::array<double, astro::kPackedCov6>& packed) {
  const astro::Mat6 p = astro::unpack_upper(packed);
  const Eigen::SelfAdjointEigenSolver<astro::Mat6> eig(p, Eigen::EigenvaluesOnly);
  if (eig.info() == Eigen::Success && eig.eigenvalues().minCoeff() > 0.0 &&
      eig.eigenvalues().maxCoeff() <= 1e14)
    return std::nullopt;
  return std::string(what) + " is no positive-definite covariance";
}

// A relative state beyond 10^5 km or 20 km/s is no formation's (the LVLH frames of two Earth orbits).
std::optional<std::string> no_relative_state(const std::array<double, 3>& r, const std::array<double, 3>& v) {
  const double rn = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  const double vn = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (rn <= 1.0e8 && vn <= 2.0e4) return std::nullopt;
  return "relative estimate |r| = " + std::to_string(rn) + " m, |v| = " + std::to_string(vn) +
         " m/s is no formation's";
}

// A range beyond 10^5 km or a range rate beyond 20 km/s is no inter-satellite link's measurement.
template <class Link>
std::optional<std::string> no_link(const Link& l) {
  if (!l.valid() || (l.range_m() >= 0.0 && l.range_m() <= 1.0e8 && std::abs(l.range_rate_mps()) <= 2.0e4))
    return std::nullopt;
  return "link to " + std::to_string(l.to_id()) + ": range " + std::to_string(l.range_m()) + " m, rate " +
         std::to_string(l.range_rate_mps()) + " m/s is no link's";
}

// A peer's range bias and last burn enter our filters: a bias past 10 km or a burn past 1 km/s is no
// spacecraft's (a bias of −3·10^231 m made the relative estimator publish NaN: fuzz_spacecraft_intake).
std::optional<std::string> no_peer_terms(const ffsim::NavState& n) {
  const auto& dv = n.burn_dv_lvlh_mps();
  if (std::abs(n.range_bias_m()) <= 1.0e4 &&
      std::sqrt(dv[0] * dv[0] + dv[1] * dv[1] + dv[2] * dv[2]) <= 1.0e3)
    return std::nullopt;
  return "range bias " + std::to_string(n.range_bias_m()) + " m or burn is no spacecraft's";
}

// A step past the run, or a time that is not the step's (t_k = k·dt): the filters propagate to t, so a time
// far off would hold the step loop (found by fuzz_spacecraft_intake).
std::optional<std::string> past_the_run(const IntakeLimits& limits, std::uint64_t step, double t) {
  if (step >= limits.steps)
    return "step " + std::to_string(step) + " past the run's " + std::to_string(limits.steps) + " steps";
  if (!(std::abs(t - static_cast<double>(step) * limits.dt_s) <= 0.5 * limits.dt_s))
    return "t " + std::to_string(t) + " s is not step " + std::to_string(step) + "'s";
  return std::nullopt;
}
}  // namespace

IntakeLimits IntakeLimits::of(const scenario::FlightSoftwareConfig& cfg) {
  IntakeLimits limits;
  limits.self = cfg.sc_id;
  limits.members.insert(cfg.member_ids.begin(), cfg.member_ids.end());
  limits.members.insert(cfg.sc_id);
  limits.steps = cfg.steps;
  limits.dt_s = cfg.dt_s;
  return limits;
}

void take_sensor_frame(const ffsim::SensorFrame& f, const bus::SampleOrigin& origin,
                       const IntakeLimits& limits, Inbox& in) {
  if (!bus::spoken_by(origin, bus::ParticipantKind::world, 0) || f.sc_id() != limits.self) return;
  auto fault = reflect::ill_formed(f);
  if (!fault) fault = past_the_run(limits, f.step(), f.t());
  if (!fault && f.gnss().valid()) fault = no_orbit("GNSS fix", f.gnss().pos_eci_m(), f.gnss().vel_eci_mps());
  if (!fault && f.gnss().valid()) fault = past_the_run(limits, f.step(), f.gnss().t());  // the fix's own time
  for (const auto id : f.live_ids())
    if (!fault) fault = no_member(limits, "live id", id);
  for (const auto& r : f.ranging()) {
    if (!fault) fault = no_member(limits, "ranging to_id", r.to_id());
    if (!fault) fault = no_link(r);
  }
  if (!fault && f.chief_id() != 0) fault = no_member(limits, "chief_id", f.chief_id());
  if (rejected("sensor frame", fault, in)) return;
  if (f.dropped()) {
    in.dropped = true;
    in.frames.wake();
  } else if (!in.frames.put(limits.self, f.step(), f)) {
    in.frame_again = f.step();  // a step we answered: the world did not get our Actuation (world_node.cpp)
  }
}

void take_chief(const ffsim::ChiefAssignment& a, const bus::SampleOrigin& origin, const IntakeLimits& limits,
                Inbox& in) {
  if (!from_ground(origin)) return;
  auto fault = reflect::ill_formed(a);
  if (!fault) fault = no_member(limits, "chief_id", a.chief_id());
  if (rejected("chief", fault, in)) return;
  std::lock_guard lock(in.mutex);
  in.chiefs[a.epoch()] = a;
}

void take_guidance(const ffsim::FormationGuidance& g, const bus::SampleOrigin& origin,
                   const IntakeLimits& limits, Inbox& in) {
  if (!from_ground(origin) || g.sc_id() != limits.self) return;
  if (rejected("guidance", reflect::ill_formed(g), in)) return;
  std::lock_guard lock(in.mutex);
  in.guidance[g.version()] = g;
}

void take_command(const ffsim::Command& c, const bus::SampleOrigin& origin, const IntakeLimits& limits,
                  Inbox& in) {
  if (!from_ground(origin) || c.sc_id() != limits.self) return void(++in.foreign);
  if (rejected("command", reflect::ill_formed(c), in)) return;
  std::lock_guard lock(in.mutex);
  in.commands.push_back(wire::from_wire(c));
}

void take_nav(const ffsim::NavState& n, const bus::SampleOrigin& origin, const IntakeLimits& limits,
              Inbox& in) {
  if (!bus::spoken_by(origin, bus::ParticipantKind::spacecraft, n.sc_id())) return void(++in.foreign);
  if (n.sc_id() == limits.self) return;  // ours, back from sc/chief
  auto fault = reflect::ill_formed(n);
  if (!fault) fault = no_member(limits, "sc_id", n.sc_id());
  if (!fault) fault = past_the_run(limits, n.step(), n.t());
  if (!fault && n.raw_gnss().valid())
    fault = no_orbit("raw GNSS fix", n.raw_gnss().pos_eci_m(), n.raw_gnss().vel_eci_mps());
  if (!fault && n.raw_gnss().valid()) fault = past_the_run(limits, n.step(), n.raw_gnss().t());
  if (!fault && n.abs_valid()) fault = no_orbit("absolute estimate", n.abs_pos_eci_m(), n.abs_vel_eci_mps());
  if (!fault && n.abs_valid()) fault = no_covariance("absolute covariance", n.abs_cov());
  for (const auto& l : n.links())
    if (!fault) fault = no_link(l);
  if (!fault) fault = no_peer_terms(n);
  if (!fault && n.rel_valid()) fault = no_relative_state(n.rel_pos_lvlh_m(), n.rel_vel_lvlh_mps());
  if (!fault && n.rel_valid()) fault = no_covariance("relative covariance", n.rel_cov());
  if (rejected("nav state", fault, in)) return;
  in.navs.put(n.sc_id(), n.step(), n);
}

}  // namespace ffsim::fsw
