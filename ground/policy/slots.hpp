#pragma once
// A spacecraft's slot in the formation as FormationGuidance carries it (DESIGN §3, §5), and the changes the
// ground makes to slots. Pure: no DDS; ground_node.cpp converts to and from FormationGuidance.
//
// A PCO/GCO slot of size ρ and phase α(t) = α0 + α̇ (t − ref_t) is linear in its phasor ρ·e^{iα}: the
// relative orbit (x, y, z) = (ρ/2 sin(θ+α), ρ cos(θ+α), ρ sin(θ+α)) of [Alfriend2010] (6.69)–(6.74), and the
// mean differential elements with the no-drift δa of (8.15), are linear in (ρ cos α, ρ sin α). So the slot of
// spacecraft i about another spacecraft c of the same formation (same α̇) is the PCO/GCO slot of phasor
// ρ_i e^{iα_i} − ρ_c e^{iα_c}; an along-track (leader–follower) slot is an offset, and offsets subtract.
#include <optional>

namespace ffsim::ground {

struct Slot {
  double rho_m = 0.0;          // PCO/GCO size ρ (0: none)
  double along_track_m = 0.0;  // leader–follower offset, + ahead of the reference
  double alpha0_rad = 0.0;     // phase at ref_t_s
  double alpha_dot_radps = 0.0;
  double ref_t_s = 0.0;

  bool at_reference() const { return rho_m == 0.0 && along_track_m == 0.0; }
  double alpha_at(double t_s) const { return alpha0_rad + alpha_dot_radps * (t_s - ref_t_s); }
};

// `slot` about the spacecraft whose slot is `centre` (both about the same reference, same α̇), from t_s on:
// slot − centre. The centre's own slot about itself is at the reference.
Slot slot_about(const Slot& slot, const Slot& centre, double t_s);

// The slot from t_s on with phase rate alpha_dot_radps, its phase at t_s kept, or set to phase_at_t_rad.
Slot with_phase(const Slot& slot, double t_s, double alpha_dot_radps,
                std::optional<double> phase_at_t_rad = {});

// The same slot expressed with its epoch at ref_t_s (α0 moved so that α(t) does not change).
Slot re_epoched(const Slot& slot, double ref_t_s);

}  // namespace ffsim::ground
