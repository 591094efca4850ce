#include "services/world/node/intake.hpp"

#include <cmath>
#include <optional>
#include <string>

#include <spdlog/spdlog.h>

#include "astro/force/thrust.hpp"
#include "services/bus/reflect/well_formed.hpp"
#include "services/bus/rejection.hpp"

namespace ffsim::world {
namespace {
bool from_ground(const bus::SampleOrigin& origin) {
  return bus::spoken_by(origin, bus::ParticipantKind::ground, 0);
}

bool rejected(const char* topic, const std::optional<std::string>& fault, IntakeCounts& counts) {
  return bus::count_rejection(topic, fault, counts.rejected);
}

std::optional<std::string> out_of_range(const IntakeLimits& limits, std::uint32_t sc_id, std::uint64_t step) {
  if (!limits.ids.contains(sc_id))
    return "sc_id " + std::to_string(sc_id) + " is no spacecraft of the scenario";
  if (step >= limits.steps)
    return "step " + std::to_string(step) + " past the run's " + std::to_string(limits.steps) + " steps";
  return std::nullopt;
}
// A plant driven past what its thruster can do fails to integrate (the world would stop): refused here.
std::optional<std::string> beyond_thruster(const ffsim::Actuation& a, const IntakeLimits::Thruster& t) {
  const auto norm = [](const auto& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); };
  if (a.kind() == ffsim::ACTUATION_IMPULSE && !(norm(a.dv_lvlh_mps()) <= t.max_dv_mps))
    return "impulse |dv| " + std::to_string(norm(a.dv_lvlh_mps())) + " m/s beyond the whole fuel load's " +
           std::to_string(t.max_dv_mps);
  if (a.kind() == ffsim::ACTUATION_FINITE && !(norm(a.thrust_lvlh_n()) <= t.max_thrust_n))
    return "thrust " + std::to_string(norm(a.thrust_lvlh_n())) + " N beyond max_thrust_n " +
           std::to_string(t.max_thrust_n);
  if (a.kind() == ffsim::ACTUATION_FINITE && a.duration_s() < 0.0) return std::string("negative duration_s");
  return std::nullopt;
}
}  // namespace

IntakeLimits IntakeLimits::of(const scenario::Scenario& s) {
  IntakeLimits limits;
  for (const auto& sc : s.spacecraft) {
    limits.ids.insert(sc.sc_id);
    limits.thrusters[sc.sc_id] = {
        sc.isp_s * astro::force::kStandardGravity_mps2 * std::log(sc.mass_kg / sc.dry_mass_kg()),
        sc.max_thrust_n};
  }
  limits.steps = s.steps();
  return limits;
}

void take_actuation(const ffsim::Actuation& a, const bus::SampleOrigin& origin, const IntakeLimits& limits,
                    bus::StepBuffer<ffsim::Actuation>& actuations, IntakeCounts& counts) {
  if (!bus::spoken_by(origin, bus::ParticipantKind::spacecraft, a.sc_id())) {
    ++counts.foreign;  // only the participant that announced sc=<id> speaks for it
    return;
  }
  auto fault = reflect::ill_formed(a);
  if (!fault) fault = out_of_range(limits, a.sc_id(), a.step());
  if (!fault && a.kind() > ffsim::ACTUATION_FINITE)
    fault = "kind " + std::to_string(a.kind()) + " is no ACTUATION_*";
  if (!fault && !a.safe_mode()) fault = beyond_thruster(a, limits.thrusters.at(a.sc_id()));
  if (rejected("actuation", fault, counts)) return;
  actuations.put(a.sc_id(), a.step(), a);
}

void take_ground_step(const ffsim::GroundStep& g, const bus::SampleOrigin& origin, const IntakeLimits& limits,
                      bus::StepBuffer<ffsim::GroundStep>& ground_steps, IntakeCounts& counts) {
  if (!from_ground(origin)) return;
  std::optional<std::string> fault;
  if (g.step() >= limits.steps)
    fault = "step " + std::to_string(g.step()) + " past the run's " + std::to_string(limits.steps) + " steps";
  if (rejected("ground_step", fault, counts)) return;
  ground_steps.put(0, g.step(), g);
}

void take_chief(const ffsim::ChiefAssignment& a, const bus::SampleOrigin& origin, const IntakeLimits& limits,
                Decisions& decisions, IntakeCounts& counts) {
  if (!from_ground(origin)) return;
  auto fault = reflect::ill_formed(a);
  if (!fault && !limits.ids.contains(a.chief_id()))
    fault = "chief_id " + std::to_string(a.chief_id()) + " is no spacecraft of the scenario";
  if (rejected("chief", fault, counts)) return;
  decisions.add_chief(a);
}

void take_guidance(const ffsim::FormationGuidance& g, const bus::SampleOrigin& origin,
                   const IntakeLimits& limits, Decisions& decisions, IntakeCounts& counts) {
  if (!from_ground(origin)) return;
  auto fault = reflect::ill_formed(g);
  if (!fault && !limits.ids.contains(g.sc_id()))
    fault = "sc_id " + std::to_string(g.sc_id()) + " is no spacecraft of the scenario";
  if (rejected("guidance", fault, counts)) return;
  decisions.add_guidance(g);
}

}  // namespace ffsim::world
