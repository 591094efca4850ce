// services/world/core/world_core: the plant on hand-built scenarios (two-body truth, so a Kepler arc is the
// oracle): an impulse enters the truth in the spacecraft's LVLH frame; a dropped spacecraft is neither
// propagated nor ranged to; same inputs give the same outputs bit for bit, whatever the order of the calls
// within a step; scripted events act on the sensors and the thruster.
#include "services/world/core/world_core.hpp"

#include <cmath>
#include <map>
#include <vector>

#include <gtest/gtest.h>

#include "astro/constants.hpp"
#include "astro/elements/kepler_arc.hpp"
#include "astro/force/thrust.hpp"

namespace {
using namespace ffsim;
using astro::Vec3;
using world::ThrustCommand;
using world::WorldCore;

constexpr double kDt = 10.0;
constexpr double kR = 7000e3;

// Circular equatorial orbit at radius r, phase such that the position is +Y_eci and the velocity −X_eci: the
// LVLH triad there is x (radial) = +Y, y (along-track) = −X, z (orbit normal, r × v) = +Z, so a frame mix-up
// shows (LVLH ≠ ECI axes).
astro::StateEci circular(double along_m = 0.0) {
  const double v = std::sqrt(astro::kEgm96.mu_m3ps2 / kR);
  const double phase = along_m / kR;  // ahead along the orbit
  astro::StateEci s;
  s.pos_eci_m = kR * Vec3(-std::sin(phase), std::cos(phase), 0.0);
  s.vel_eci_mps = v * Vec3(-std::cos(phase), -std::sin(phase), 0.0);
  return s;
}

scenario::Scenario two_body_scenario() {
  scenario::Scenario s;
  s.name = "world-core-test";
  s.dt_s = kDt;
  s.duration_s = 10 * kDt;
  s.seed = 7;
  s.truth.zonal_max_degree = 0;  // two-body: the Kepler arc is the truth
  s.truth.drag = astro::force::DragModel::none;
  for (std::uint32_t id : {1u, 2u}) {
    scenario::SpacecraftConfig sc;
    sc.sc_id = id;
    sc.name = "sc" + std::to_string(id);
    sc.initial_eci = circular(id == 1 ? 0.0 : 500.0);  // 500 m apart along-track
    s.spacecraft.push_back(sc);
  }
  return s;
}

std::unique_ptr<WorldCore> make_core(scenario::Scenario&&) = delete;  // the core keeps a reference
std::unique_ptr<WorldCore> make_core(const scenario::Scenario& s) {
  auto core = WorldCore::create(s);
  EXPECT_TRUE(core.has_value()) << (core ? "" : core.error().message);
  return std::move(*core);
}

ThrustCommand impulse(const Vec3& dv_lvlh_mps) {
  ThrustCommand c;
  c.kind = ThrustCommand::Kind::impulse;
  c.dv_lvlh_mps = dv_lvlh_mps;
  return c;
}

const std::vector<std::uint32_t> kBoth{1, 2};

TEST(WorldCore, ImpulseChangesTheTruthVelocityByTheDvInTheSpacecraftLvlh) {
  const auto s = two_body_scenario();
  auto core = make_core(s);
  const astro::StateEci before = core->truth(1).state;
  const Vec3 dv_lvlh(0.01, 0.02, 0.03);
  // LVLH → ECI by hand at circular(0): x = +Y, y = −X, z = +Z.
  const Vec3 dv_eci(-0.02, 0.01, 0.03);
  ASSERT_TRUE(core->advance({{1, impulse(dv_lvlh)}}, kBoth).has_value());

  astro::StateEci kicked = before;
  kicked.vel_eci_mps += dv_eci;
  const auto arc = astro::elements::KeplerArc::create(kicked, astro::kEgm96.mu_m3ps2);
  ASSERT_TRUE(arc.has_value());
  const astro::StateEci expected = arc->at(kDt);
  const auto after = core->truth(1);
  // The integrator's absolute tolerances (default preset: 1e-5 m, 1e-8 m/s) bound its departure from the
  // Kepler arc; a Δv applied in the wrong frame is off by ~|Δv|·dt = 0.37 m and ~0.02 m/s.
  EXPECT_LT((after.state.pos_eci_m - expected.pos_eci_m).norm(), 1e-5);
  EXPECT_LT((after.state.vel_eci_mps - expected.vel_eci_mps).norm(), 1e-8);
  // Mass after the impulse by the rocket equation, exactly (no thruster errors in this scenario).
  EXPECT_EQ(after.mass_kg, astro::force::mass_after_impulse_kg(s.spacecraft[0].mass_kg, dv_lvlh.norm(),
                                                               s.spacecraft[0].isp_s));
  // The other spacecraft coasted.
  const auto coast = astro::elements::KeplerArc::create(circular(500.0), astro::kEgm96.mu_m3ps2)->at(kDt);
  EXPECT_LT((core->truth(2).state.pos_eci_m - coast.pos_eci_m).norm(), 1e-5);
  EXPECT_EQ(core->truth(2).mass_kg, s.spacecraft[1].mass_kg);
}

TEST(WorldCore, DroppedSpacecraftIsNeitherPropagatedNorSensed) {
  const auto s = two_body_scenario();  // outlives the core, which keeps a reference to it
  auto core = make_core(s);
  const auto frozen = core->truth(2);
  const std::vector<std::uint32_t> only_one{1};
  for (int k = 0; k < 3; ++k) {
    const auto sensed = core->sensors(1, only_one);
    EXPECT_TRUE(sensed.links.empty());  // no partner left to range to
    ASSERT_TRUE(core->advance({{2, impulse(Vec3(0.0, 0.1, 0.0))}}, only_one).has_value());
  }
  EXPECT_EQ(core->step(), 3u);
  EXPECT_EQ(core->truth(2).state.pos_eci_m, frozen.state.pos_eci_m);
  EXPECT_EQ(core->truth(2).state.vel_eci_mps, frozen.state.vel_eci_mps);
  EXPECT_EQ(core->truth(2).mass_kg, frozen.mass_kg);  // its command was not executed either
  EXPECT_NE(core->truth(1).state.pos_eci_m, circular().pos_eci_m);
  // While both are live each ranges to the other.
  auto both = make_core(s);
  const auto sensed = both->sensors(1, kBoth);
  ASSERT_EQ(sensed.links.size(), 1u);
  EXPECT_EQ(sensed.links[0].to_id, 2u);
}

TEST(WorldCore, SameInputsGiveTheSameOutputsBitForBitWhateverTheCallOrder) {
  auto s = two_body_scenario();
  s.spacecraft[0].thruster_magnitude_sigma = 0.01;  // thruster noise drawn too
  s.spacecraft[0].thruster_pointing_sigma_rad = 1e-3;
  auto a = make_core(s);
  auto b = make_core(s);
  for (std::uint64_t k = 0; k < 5; ++k) {
    const auto a1 = a->sensors(1, kBoth), a2 = a->sensors(2, kBoth);
    const auto b2 = b->sensors(2, kBoth), b1 = b->sensors(1, kBoth);  // the other order
    for (const auto& [x, y] : {std::pair{&a1, &b1}, std::pair{&a2, &b2}}) {
      EXPECT_EQ(x->gnss.valid, y->gnss.valid);
      EXPECT_EQ(x->gnss.pos_eci_m, y->gnss.pos_eci_m);
      EXPECT_EQ(x->gnss.vel_eci_mps, y->gnss.vel_eci_mps);
      ASSERT_EQ(x->links.size(), y->links.size());
      for (std::size_t i = 0; i < x->links.size(); ++i) {
        EXPECT_EQ(x->links[i].obs.valid, y->links[i].obs.valid);
        EXPECT_EQ(x->links[i].obs.range_m, y->links[i].obs.range_m);
        EXPECT_EQ(x->links[i].obs.range_rate_mps, y->links[i].obs.range_rate_mps);
      }
    }
    const std::map<std::uint32_t, ThrustCommand> cmds{
        {1, impulse(Vec3(0.0, 0.01 * static_cast<double>(k), 0.0))}};
    ASSERT_TRUE(a->advance(cmds, kBoth).has_value());
    ASSERT_TRUE(b->advance(cmds, kBoth).has_value());
    for (std::uint32_t id : kBoth) {
      EXPECT_EQ(a->truth(id).state.pos_eci_m, b->truth(id).state.pos_eci_m);
      EXPECT_EQ(a->truth(id).state.vel_eci_mps, b->truth(id).state.vel_eci_mps);
      EXPECT_EQ(a->truth(id).mass_kg, b->truth(id).mass_kg);
    }
  }
  EXPECT_EQ(a->t_s(), 5 * kDt);
}

TEST(WorldCore, EventsSwitchTheGnssOffAndStickTheThruster) {
  auto s = two_body_scenario();
  s.events.push_back({1, scenario::EventKind::gnss_off, 1, 0.0, ""});
  s.events.push_back({1, scenario::EventKind::thruster_stuck, 1, 0.0, ""});
  s.events.push_back({1, scenario::EventKind::kill_spacecraft, 2, 0.0, ""});  // the node's business
  auto burned = make_core(s);
  auto coasted = make_core(s);
  EXPECT_TRUE(burned->apply_events(0).empty());
  EXPECT_TRUE(burned->sensors(1, kBoth).gnss.valid);
  for (auto* core : {burned.get(), coasted.get()}) ASSERT_TRUE(core->advance({}, kBoth).has_value());
  const auto applied = burned->apply_events(1);
  (void)coasted->apply_events(1);
  ASSERT_EQ(applied.size(), 2u);
  EXPECT_EQ(applied[0].kind, scenario::EventKind::gnss_off);
  EXPECT_EQ(applied[1].kind, scenario::EventKind::thruster_stuck);
  EXPECT_FALSE(burned->sensors(1, kBoth).gnss.valid);
  EXPECT_TRUE(burned->sensors(2, kBoth).gnss.valid);
  ASSERT_TRUE(burned->advance({{1, impulse(Vec3(0.0, 0.1, 0.0))}}, kBoth).has_value());
  ASSERT_TRUE(coasted->advance({}, kBoth).has_value());
  EXPECT_EQ(burned->truth(1).state.vel_eci_mps, coasted->truth(1).state.vel_eci_mps);  // stuck: nothing
  EXPECT_EQ(burned->truth(1).mass_kg, coasted->truth(1).mass_kg);
}

}  // namespace
