#pragma once
// Thruster execution (DESIGN §3, §5): the Δv a spacecraft commands in its own LVLH frame, as the thruster
// really delivers it in ECI — magnitude error (1 + σ_m·n₁), pointing error (two small rotations about axes
// normal to the command, σ_p each), and scripted faults (stuck: nothing; scaled: × factor). Pure.
#include <cstdint>

#include "astro/types.hpp"
#include "services/world/core/noise.hpp"

namespace ffsim::world {

struct ThrusterErrors {
  double magnitude_sigma = 0.0;     // fraction of the commanded magnitude (1σ)
  double pointing_sigma_rad = 0.0;  // per axis normal to the commanded direction (1σ)
};

struct ThrusterFault {
  bool stuck = false;  // delivers nothing
  double scale = 1.0;  // delivers scale × the command
};

astro::Vec3 executed_dv_eci(const astro::StateEci& self, const astro::Vec3& dv_lvlh_mps,
                            const ThrusterErrors& errors, const ThrusterFault& fault,
                            const CounterNoise& noise, std::uint32_t sc_id, std::uint64_t step);

}  // namespace ffsim::world
