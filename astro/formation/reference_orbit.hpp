#pragma once
// The formation reference orbit (DESIGN §5): a Brouwer mean orbit at an epoch, carried forward with the
// first- order J2 secular rates of [Alfriend2010] (2.115) (astro/elements/secular.hpp): ā, ē, ī constant; Ω̄,
// ω̄, M̄ linear in time. It is the chief's mean orbit at the start and, once the chief is lost, the virtual
// chief the formation keeps its slots about (FormationGuidance.ref_*, virtual_chief). Osculating states come
// from the mean ones through App. E (astro/elements/brouwer.hpp). Valid: near-circular orbits away from the
// critical inclination (those of Brouwer's theory); drag and the higher zonals are not in the model, so a
// real spacecraft drifts from it (that is what keeping corrects).
#include "astro/constants.hpp"
#include "astro/elements/orbital_elements.hpp"
#include "astro/types.hpp"
#include "base/result.hpp"

namespace ffsim::astro::formation {

struct ReferenceOrbit {
  elements::ClassicalElements mean;  // Brouwer mean elements at t_epoch_s
  double t_epoch_s = 0.0;            // seconds past the scenario epoch
};

// The mean elements at t_s.
elements::ClassicalElements reference_mean_at(const ReferenceOrbit& ref, double t_s,
                                              const EarthConstants& earth);

// The osculating ECI state at t_s (mean → osculating, App. E).
Result<StateEci> reference_state_at(const ReferenceOrbit& ref, double t_s, const EarthConstants& earth);

// The reference whose mean orbit at t_s is that of the osculating state `eci` (osculating → mean, App. E).
Result<ReferenceOrbit> reference_from_state(const StateEci& eci, double t_s, const EarthConstants& earth);

}  // namespace ffsim::astro::formation
