#pragma once
// The truth a relative navigation estimate is measured against, one computation for `ffsim analyze`
// (app/run_summary), the console's CSV export and its plots:
//  - the deputy's truth relative to the chief's truth in the chief's LVLH (astro/frames/lvlh.hpp), with the
//    frame's angular velocity including ω_x from the chief's J2 acceleration (astro/relative/nonlinear.hpp
//    j2_gravity_eci), the LVLH the onboard filter uses, so a velocity error is not a frame-convention
//    artefact;
//  - NavState(k) is the estimate at t_k⁺, after the step's burn, while truth_state(k) is at t_k, before it:
//    the burn's Δv (the deputy's own LVLH, which is the chief's to |ρ|/r) is added to the true relative
//    velocity of that step.
// Error = estimate − truth. Frames/units: LVLH [ρ; ρ̇], m and m/s; ECI (EME2000) in.
#include <cstdint>
#include <map>
#include <utility>

#include "astro/constants.hpp"
#include "astro/types.hpp"

namespace ffsim::ground {
class Archive;
}

namespace ffsim::ground::console {

// [ρ; ρ̇] of `deputy` in the chief's LVLH at t_k, plus burn_dv_lvlh_mps on ρ̇ (zero: no burn, or the truth
// at t_k itself).
astro::Vec6 truth_relative_lvlh(const astro::StateEci& chief, const astro::StateEci& deputy,
                                const astro::EarthConstants& earth,
                                const astro::Vec3& burn_dv_lvlh_mps = astro::Vec3::Zero());

// The Δv each spacecraft executed at t_k⁺ (own LVLH), summed over the maneuver rows of the step.
class BurnTable {
 public:
  static BurnTable load(const Archive& archive);  // maneuver table, in (sc_id, step, maneuver_id) order
  void add(std::uint32_t sc_id, std::uint64_t step, const astro::Vec3& dv_lvlh_mps);
  astro::Vec3 at(std::uint32_t sc_id, std::uint64_t step) const;  // zero without a burn

 private:
  std::map<std::pair<std::uint32_t, std::uint64_t>, astro::Vec3> dv_;
};

}  // namespace ffsim::ground::console
