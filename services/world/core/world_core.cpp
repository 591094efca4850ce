#include "services/world/core/world_core.hpp"

#include <algorithm>

#include <fmt/core.h>

#include "astro/force/thrust.hpp"
#include "astro/frames/lvlh.hpp"

namespace ffsim::world {
namespace prop = astro::propagation;

WorldCore::WorldCore(const scenario::Scenario& scenario)
    : scenario_(scenario), noise_(scenario.seed), common_gnss_(scenario.sensors.gnss, scenario.dt_s) {}

Result<std::unique_ptr<WorldCore>> WorldCore::create(const scenario::Scenario& scenario) {
  std::unique_ptr<WorldCore> core(new WorldCore(scenario));
  prop::PropagatorConfig pc;
  pc.tol =
      scenario.truth.integrator_preset == "precise" ? prop::precise_tolerances() : prop::default_tolerances();
  for (const auto& sc : scenario.spacecraft) {
    astro::force::ForceModelConfig fc;
    fc.earth = scenario.earth();
    fc.zonal_max_degree = scenario.truth.zonal_max_degree;
    fc.drag = scenario.truth.drag;
    fc.harris_priester_n = scenario.truth.harris_priester_n;
    fc.cd_area_over_mass_m2pkg = sc.cd * sc.area_m2 / sc.mass_kg;
    fc.reference_mass_kg = sc.mass_kg;  // drag (and SRP) scale with the current truth mass
    fc.srp = scenario.truth.srp;
    fc.cr_area_over_mass_m2pkg = sc.cr * sc.srp_area() / sc.mass_kg;
    fc.shadow = scenario.truth.shadow;
    fc.sun_gravity = scenario.truth.sun_third_body;
    fc.moon_gravity = scenario.truth.moon_third_body;
    Body body;
    body.config = &sc;
    body.model = std::make_unique<astro::force::ForceModel>(fc, scenario.epoch);
    auto p = prop::Propagator::create(*body.model, sc.initial_eci, sc.mass_kg, 0.0, pc);
    if (!p)
      return make_error(p.error().code,
                        fmt::format("truth of spacecraft {}: {}", sc.sc_id, p.error().message));
    body.propagator = std::move(*p);
    body.range_bias_m = scenario.sensors.ranging.range_bias_m;
    core->ids_.push_back(sc.sc_id);
    core->bodies_.emplace(sc.sc_id, std::move(body));
  }
  std::sort(core->ids_.begin(), core->ids_.end());
  return core;
}

std::vector<scenario::Event> WorldCore::apply_events(std::uint64_t step) {
  std::vector<scenario::Event> applied;
  for (const auto& e : scenario_.events) {
    if (e.step != step) continue;
    auto it = bodies_.find(e.sc_id);
    if (it == bodies_.end()) continue;
    Body& b = it->second;
    using K = scenario::EventKind;
    switch (e.kind) {
      case K::gnss_off:
        b.gnss_on = false;
        break;
      case K::gnss_on:
        b.gnss_on = true;
        break;
      case K::ranging_off:
        b.ranging_on = false;
        break;
      case K::ranging_on:
        b.ranging_on = true;
        break;
      case K::ranging_bias_step:
        b.range_bias_m += e.value;
        break;
      case K::thruster_stuck:
        b.fault.stuck = true;
        break;
      case K::thruster_scale:
        b.fault.scale = e.value;
        break;
      case K::kill_spacecraft:
      case K::ground_command:
        continue;  // the node's and the ground's business
    }
    applied.push_back(e);
  }
  return applied;
}

TruthOutput WorldCore::truth(std::uint32_t sc_id) const {
  const Body& b = bodies_.at(sc_id);
  return {sc_id, b.propagator->state(), b.propagator->mass_kg()};
}

SensorOutput WorldCore::sensors(std::uint32_t sc_id, const std::vector<std::uint32_t>& live) {
  Body& b = bodies_.at(sc_id);
  SensorOutput out;
  out.sc_id = sc_id;
  const auto& common = common_gnss_.at(step_, noise_);
  if (b.gnss_on && scenario_.sensors.gnss.enabled) {
    out.gnss = gnss_fix(b.propagator->state(), common, scenario_.sensors.gnss, noise_, sc_id, step_);
  }
  for (auto partner : live) {
    if (partner == sc_id) continue;
    LinkObservation link{partner, {}};
    if (b.ranging_on && scenario_.sensors.ranging.enabled) {
      link.obs = range_observation(b.propagator->state(), bodies_.at(partner).propagator->state(),
                                   b.range_bias_m, scenario_.sensors.ranging, noise_, sc_id, partner, step_);
    }
    out.links.push_back(link);
  }
  return out;
}

Result<void> WorldCore::advance(const std::map<std::uint32_t, ThrustCommand>& commands,
                                const std::vector<std::uint32_t>& live) {
  const double t_next = static_cast<double>(step_ + 1) * scenario_.dt_s;
  for (auto id : live) {
    Body& b = bodies_.at(id);
    const auto& cfg = *b.config;
    if (auto it = commands.find(id); it != commands.end() && !b.fault.stuck) {
      const ThrustCommand& cmd = it->second;
      const ThrusterErrors errors{cfg.thruster_magnitude_sigma, cfg.thruster_pointing_sigma_rad};
      if (cmd.kind == ThrustCommand::Kind::impulse) {
        const astro::Vec3 dv_eci =
            executed_dv_eci(b.propagator->state(), cmd.dv_lvlh_mps, errors, b.fault, noise_, id, step_);
        if (dv_eci.squaredNorm() > 0.0) {
          if (auto r = b.propagator->apply_impulse(dv_eci, cfg.isp_s); !r) return r;
        }
      } else if (cmd.kind == ThrustCommand::Kind::finite && cmd.duration_s > 0.0) {
        astro::force::ThrustArc arc;
        arc.t_start_s = t_s_;
        arc.t_end_s = t_s_ + std::min(cmd.duration_s, scenario_.dt_s);
        arc.value = b.fault.scale * cmd.thrust_lvlh_n;
        arc.spec = astro::force::ThrustSpec::force_n;
        arc.frame = astro::force::ThrustFrame::lvlh;
        arc.isp_s = cfg.isp_s;
        if (auto r = b.propagator->add_thrust(arc); !r) return r;
      }
    }
    if (auto r = b.propagator->advance_to(t_next); !r) {
      return make_error(r.error().code,
                        fmt::format("truth of spacecraft {} at step {}: {}", id, step_, r.error().message));
    }
  }
  ++step_;
  t_s_ = t_next;
  return {};
}

}  // namespace ffsim::world
