#include "ground/console/truth_relative.hpp"

#include <cmath>
#include <string>

#include "astro/frames/lvlh.hpp"
#include "astro/relative/nonlinear.hpp"
#include "ground/archive/archive.hpp"

namespace ffsim::ground::console {

astro::Vec6 truth_relative_lvlh(const astro::StateEci& chief, const astro::StateEci& deputy,
                                const astro::EarthConstants& earth, const astro::Vec3& burn_dv_lvlh_mps) {
  const astro::Vec3 chief_acc = astro::relative::j2_gravity_eci(chief.pos_eci_m, earth);
  astro::Vec6 rel = astro::frames::eci_to_lvlh(chief, deputy, &chief_acc);
  rel.tail<3>() += burn_dv_lvlh_mps;
  return rel;
}

BurnTable BurnTable::load(const Archive& archive) {
  const auto num = [](const std::string& s) { return s == "NULL" ? std::nan("") : std::stod(s); };
  BurnTable out;
  const auto q = archive.query(
      "SELECT sc_id, step, dv_lvlh_x_mps, dv_lvlh_y_mps, dv_lvlh_z_mps FROM maneuver "
      "ORDER BY sc_id, step, maneuver_id",
      0);
  for (const auto& r : q.rows) {
    out.add(static_cast<std::uint32_t>(std::stoul(r[0])), std::stoull(r[1]),
            astro::Vec3(num(r[2]), num(r[3]), num(r[4])));
  }
  return out;
}

void BurnTable::add(std::uint32_t sc_id, std::uint64_t step, const astro::Vec3& dv_lvlh_mps) {
  auto [it, fresh] = dv_.try_emplace({sc_id, step}, astro::Vec3::Zero());
  it->second += dv_lvlh_mps;
}

astro::Vec3 BurnTable::at(std::uint32_t sc_id, std::uint64_t step) const {
  const auto it = dv_.find({sc_id, step});
  return it == dv_.end() ? astro::Vec3::Zero() : it->second;
}

}  // namespace ffsim::ground::console
