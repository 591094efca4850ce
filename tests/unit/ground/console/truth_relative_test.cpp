// ground/console/truth_relative: the truth a relative estimate is compared with, on a hand-built case with a
// burn: the chief's LVLH built by hand (x = r̂, z = ĥ, y = z × x; ω_z = h/r², ω_x = r (a·ẑ)/h with the J2
// acceleration written out, [Alfriend2010] (4.93), (4.98)), the burn's Δv added to ρ̇ at its step only.
#include "ground/console/truth_relative.hpp"

#include <cmath>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "astro/constants.hpp"

namespace {
using namespace ffsim;
using astro::Vec3;
using astro::Vec6;
using ground::console::BurnTable;
using ground::console::truth_relative_lvlh;

// An inclined chief (the J2 ω_x is not zero) and a deputy ~1 km off in all three directions.
astro::StateEci chief() { return {Vec3(4.1e6, -3.2e6, 4.4e6), Vec3(1.9e3, 6.6e3, 3.0e3)}; }
astro::StateEci deputy() {
  return {chief().pos_eci_m + Vec3(600.0, -450.0, 700.0), chief().vel_eci_mps + Vec3(0.4, 0.3, -0.5)};
}

// The oracle: every step written out.
Vec6 by_hand(const astro::StateEci& c, const astro::StateEci& d, const astro::EarthConstants& e) {
  const Vec3 r = c.pos_eci_m, v = c.vel_eci_mps;
  const double rn = r.norm();
  const Vec3 h = r.cross(v);
  const Vec3 x = r / rn, z = h / h.norm(), y = z.cross(x);
  const double k = 1.5 * e.j2() * e.mu_m3ps2 * e.radius_m * e.radius_m / std::pow(rn, 5);
  const double zz = 5.0 * r.z() * r.z() / (rn * rn);
  const Vec3 a = -e.mu_m3ps2 / std::pow(rn, 3) * r -
                 k * Vec3(r.x() * (1.0 - zz), r.y() * (1.0 - zz), r.z() * (3.0 - zz));
  const Vec3 w(rn * a.dot(z) / h.norm(), 0.0, h.norm() / (rn * rn));
  const Vec3 dr = d.pos_eci_m - r, dv = d.vel_eci_mps - v;
  const Vec3 rho(x.dot(dr), y.dot(dr), z.dot(dr));
  const Vec3 rho_dot = Vec3(x.dot(dv), y.dot(dv), z.dot(dv)) - w.cross(rho);
  Vec6 out;
  out << rho, rho_dot;
  return out;
}

TEST(TruthRelative, IsTheChiefLvlhWithItsJ2AngularVelocity) {
  const Vec6 got = truth_relative_lvlh(chief(), deputy(), astro::kEgm96);
  const Vec6 want = by_hand(chief(), deputy(), astro::kEgm96);
  // Rounding of products of ~7e6 m by unit vectors: 1e-9 m and 1e-12 m/s on values of ~1e3 m and ~1 m/s.
  EXPECT_LT((got.head<3>() - want.head<3>()).norm(), 1e-9);
  EXPECT_LT((got.tail<3>() - want.tail<3>()).norm(), 1e-12);
  // The J2 term is not negligible here (it is what distinguishes the convention): ω_x ρ is ~1e-4 m/s.
  astro::EarthConstants no_j2 = astro::kEgm96;
  no_j2.j[2] = 0.0;
  EXPECT_GT((truth_relative_lvlh(chief(), deputy(), no_j2) - got).norm(), 1e-6);
}

TEST(TruthRelative, AtABurnStepTheTruthHasTheBurnsDv) {
  // NavState(k) at t_k⁺ = truth at t_k + the burn: an estimate equal to it has no error, while the truth
  // without the burn is off by exactly |Δv| in velocity and not at all in position.
  BurnTable burns;
  const Vec3 dv(0.01, -0.02, 0.005);
  burns.add(2, 7, 0.5 * dv);
  burns.add(2, 7, 0.5 * dv);  // two maneuvers in the step: summed
  EXPECT_EQ(burns.at(2, 7), dv);
  EXPECT_EQ(burns.at(2, 8), Vec3::Zero());
  EXPECT_EQ(burns.at(3, 7), Vec3::Zero());

  Vec6 estimate = by_hand(chief(), deputy(), astro::kEgm96);
  estimate.tail<3>() += dv;
  const Vec6 err = estimate - truth_relative_lvlh(chief(), deputy(), astro::kEgm96, burns.at(2, 7));
  EXPECT_LT(err.head<3>().norm(), 1e-9);
  EXPECT_LT(err.tail<3>().norm(), 1e-12);
  const Vec6 old_err = estimate - truth_relative_lvlh(chief(), deputy(), astro::kEgm96);
  EXPECT_NEAR(old_err.tail<3>().norm(), dv.norm(), 1e-12);
  EXPECT_LT(old_err.head<3>().norm(), 1e-9);
}

}  // namespace
