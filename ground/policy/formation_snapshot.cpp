#include "ground/policy/formation_snapshot.hpp"

namespace ffsim::ground {

const SpacecraftTelemetry* FormationSnapshot::find(std::uint32_t sc_id) const {
  for (const auto& sc : spacecraft) {
    if (sc.sc_id == sc_id) return &sc;
  }
  return nullptr;
}

}  // namespace ffsim::ground
