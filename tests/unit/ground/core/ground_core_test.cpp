// Tests of ground/core/ground_core.hpp: every decision of a step on hand-built snapshots of the demo (a PCO,
// DESIGN §5) and the leader-follower scenario. The decisions are discrete, so ids, steps, versions and
// reasons are exact; slot values computed by the core are compared to 1e-9 m or rad (round-off of the
// phasor arithmetic of slots.cpp on 500 m, far below anything the spacecraft resolve).
#include "ground/core/ground_core.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "astro/formation/reference_orbit.hpp"
#include "ground/policy/fuel_policy.hpp"

namespace ffsim::ground {
namespace {

constexpr double kRad = std::numbers::pi / 180.0;

std::string source_dir() {
  const char* d = std::getenv("FFSIM_SOURCE_DIR");
  return d != nullptr ? d : ".";
}

scenario::Scenario load(const std::string& file, const std::vector<std::string>& sets = {}) {
  auto s = scenario::load_scenario(source_dir() + "/scenarios/" + file, sets);
  if (!s) ADD_FAILURE() << s.error().message;
  return s.value_or(scenario::Scenario{});
}

// The demo without formation rotation (α̇ = 0), so slots keep their phase over time.
scenario::Scenario demo(std::vector<std::string> sets = {}) {
  sets.insert(sets.begin(), "ground.fuel_balancing=none");
  return load("demo.yaml", sets);
}

GroundCore core_of(const scenario::Scenario& s, const GroundStart& start = {}) {
  auto c = GroundCore::create(s, start);
  if (!c) ADD_FAILURE() << c.error().message;
  return std::move(*c);
}

double mean_motion(const scenario::Scenario& s) {
  return std::sqrt(s.earth().mu_m3ps2 / std::pow(s.chief.mean.a_m, 3));
}

// A healthy spacecraft at step k: housekeeping and navigation of step k, σ 1 m, its relative state about
// chief 1 (epoch 1) on a PCO of ρ 500 m at phase α (θ = 0), [Alfriend2010] (6.69)–(6.74); the chief at the
// origin without a relative estimate.
SpacecraftTelemetry spacecraft(std::uint32_t id, std::uint64_t k, double fuel_kg,
                               std::optional<double> alpha_deg, double n_radps) {
  SpacecraftTelemetry sc;
  sc.sc_id = id;
  sc.fuel_initial_kg = 5.0;
  sc.isp_s = 60.0;
  HousekeepingTm hk;
  hk.step = k;
  hk.mode = SpacecraftMode::formation_keeping;
  hk.is_chief = !alpha_deg;
  hk.fuel_kg = fuel_kg;
  hk.mass_kg = 95.0 + fuel_kg;
  hk.nav_sigma_pos_m = 1.0;
  hk.chief_id = 1;
  hk.chief_epoch = 1;
  sc.hk = hk;
  NavTm nav;
  nav.step = k;
  nav.t_s = static_cast<double>(k);
  nav.chief_id = 1;
  nav.chief_epoch = 1;
  nav.rel_valid = alpha_deg.has_value();
  if (alpha_deg) {
    const double a = *alpha_deg * kRad, rho = 500.0;
    nav.rel_pos_lvlh_m = astro::Vec3(rho / 2 * std::sin(a), rho * std::cos(a), rho * std::sin(a));
    nav.rel_vel_lvlh_mps = astro::Vec3(rho / 2 * n_radps * std::cos(a), -rho * n_radps * std::sin(a),
                                       rho * n_radps * std::cos(a));
  }
  sc.nav = nav;
  return sc;
}

// The demo formation at decision step k: chief 1, deputies 2, 3, 4 at 0°, 120°, 240°, fuel as given.
FormationSnapshot snapshot(const scenario::Scenario& s, std::uint64_t k,
                           std::vector<double> fuel_kg = {4.9, 4.8, 4.7, 4.6}) {
  FormationSnapshot snap;
  snap.step = k;
  snap.t_s = static_cast<double>(k) * s.dt_s;
  const double n = mean_motion(s);
  snap.spacecraft = {spacecraft(1, k, fuel_kg[0], std::nullopt, n), spacecraft(2, k, fuel_kg[1], 0.0, n),
                     spacecraft(3, k, fuel_kg[2], 120.0, n), spacecraft(4, k, fuel_kg[3], 240.0, n)};
  return snap;
}

const Guidance& guidance_of(const Decisions& d, std::uint32_t sc_id) {
  for (const auto& g : d.guidance)
    if (g.sc_id == sc_id) return g;
  static const Guidance none;
  ADD_FAILURE() << "no guidance for sc " << sc_id;
  return none;
}

TEST(GroundCore, InitialDecisionsAreTheScenariosChiefAndSlots) {
  const auto s = demo();
  const auto core = core_of(s);
  const Decisions d = core.initial();
  ASSERT_EQ(d.chief.size(), 1u);
  EXPECT_EQ(d.chief[0].formation_id, 1u);
  EXPECT_EQ(d.chief[0].epoch, 1u);
  EXPECT_EQ(d.chief[0].chief_id, 1u);
  EXPECT_EQ(d.chief[0].reason, "initial");
  EXPECT_EQ(d.chief[0].effective_step, 0u);
  ASSERT_EQ(d.guidance.size(), 4u);
  const double alpha0[] = {0.0, 0.0, 120.0, 240.0};
  for (std::uint32_t id = 1; id <= 4; ++id) {
    const Guidance& g = d.guidance[id - 1];
    EXPECT_EQ(g.sc_id, id);
    EXPECT_EQ(g.version, 1u);
    EXPECT_EQ(g.effective_step, 0u);
    EXPECT_EQ(g.geometry, GuidanceGeometry::pco);
    EXPECT_EQ(g.slot.rho_m, id == 1 ? 0.0 : 500.0) << "the chief sits at the reference";
    EXPECT_EQ(g.rho_cross_m, g.slot.rho_m) << "PCO: ρ_z = ρ";
    EXPECT_NEAR(g.slot.alpha0_rad, alpha0[id - 1] * kRad, 1e-12);
    EXPECT_EQ(g.slot.alpha_dot_radps, 0.0);
    EXPECT_FALSE(g.virtual_chief);
    EXPECT_EQ(g.ref_mean.a_m, s.chief.mean.a_m);
    EXPECT_EQ(g.ref_mean.i_rad, s.chief.mean.i_rad);
  }
  EXPECT_TRUE(d.log.empty());
  EXPECT_TRUE(d.commands.empty());
  EXPECT_TRUE(d.events.empty());
}

TEST(GroundCore, FormationRotationSetsTheBooksPhaseRateOnEveryDeputy) {
  const auto s = load("demo.yaml");  // fuel_balancing auto: a PCO rotates at (10.52)
  const auto rates = formation_phase_rates({s.chief.mean.a_m, s.chief.mean.e, s.chief.mean.i_rad}, s.earth());
  ASSERT_TRUE(rates);
  const Decisions d = core_of(s).initial();
  ASSERT_EQ(d.guidance.size(), 4u);
  EXPECT_EQ(d.guidance[0].slot.alpha_dot_radps, 0.0) << "the chief has no slot to rotate";
  for (int i = 1; i < 4; ++i) EXPECT_EQ(d.guidance[i].slot.alpha_dot_radps, rates->alpha_dot_radps);
  ASSERT_EQ(d.log.size(), 1u);
  EXPECT_EQ(d.log[0].text.rfind("formation rotation: α̇ = ", 0), 0u) << d.log[0].text;
}

TEST(GroundCore, GcoCrossTrackAmplitudeIsRootThreeHalvesOfRho) {
  const auto s = demo({"formation.geometry=gco"});
  const Decisions d = core_of(s).initial();
  ASSERT_EQ(d.guidance.size(), 4u);
  EXPECT_EQ(d.guidance[1].geometry, GuidanceGeometry::gco);
  EXPECT_EQ(d.guidance[1].slot.rho_m, 500.0);
  EXPECT_NEAR(d.guidance[1].rho_cross_m, 433.01270189221932, 1e-9);  // √3/2 · 500
  EXPECT_EQ(d.guidance[0].rho_cross_m, 0.0);
  EXPECT_EQ(cross_track_amplitude_m(GuidanceGeometry::pco, 500.0), 500.0);
  EXPECT_EQ(cross_track_amplitude_m(GuidanceGeometry::along_track, 0.0), 0.0);
}

TEST(GroundCore, AHealthyFormationDecidesNothing) {
  const auto s = demo();
  auto core = core_of(s);
  const Decisions d = core.decide(snapshot(s, 60), {});
  EXPECT_TRUE(d.chief.empty());
  EXPECT_TRUE(d.guidance.empty());
  EXPECT_TRUE(d.commands.empty());
  EXPECT_TRUE(d.events.empty());
  EXPECT_TRUE(d.answers.empty());
  EXPECT_EQ(core.chief().chief_id, 1u);
  EXPECT_EQ(core.chief().epoch, 1u);
}

TEST(GroundCore, ChiefLostGivesANewChiefAndReexpressesTheSlotsAboutIt) {
  const auto s = demo();
  auto core = core_of(s);
  auto snap = snapshot(s, 120, {4.9, 4.6, 4.8, 4.7});  // sc 3 has the most fuel of the deputies
  snap.spacecraft[0].in_live_set = false;              // the world dropped the chief
  snap.spacecraft[0].nav->abs_valid = false;           // no absolute estimate: the reference stays
  const Decisions d = core.decide(snap, {});
  ASSERT_EQ(d.chief.size(), 1u);
  EXPECT_EQ(d.chief[0].chief_id, 3u);
  EXPECT_EQ(d.chief[0].epoch, 2u);
  EXPECT_EQ(d.chief[0].reason, "chief lost");
  EXPECT_EQ(d.chief[0].decided_step, 120u);
  EXPECT_EQ(d.chief[0].effective_step, 121u);
  EXPECT_EQ(core.chief().chief_id, 3u);
  // Slots of 2, 3, 4 (not the lost chief 1) about sc 3: slot_i − slot_3. 3 at the reference; 2 and 4 at
  // |500 e^{iα} − 500 e^{i120°}| = 500 √3 from it.
  ASSERT_EQ(d.guidance.size(), 3u);
  for (const auto& g : d.guidance) {
    EXPECT_NE(g.sc_id, 1u);
    EXPECT_EQ(g.version, 2u);
    EXPECT_EQ(g.effective_step, 121u);
    EXPECT_TRUE(g.virtual_chief);
    EXPECT_EQ(g.ref_mean.a_m, s.chief.mean.a_m);
    EXPECT_EQ(g.slot.ref_t_s, 0.0);
    EXPECT_EQ(g.rho_cross_m, g.slot.rho_m);
  }
  EXPECT_NEAR(guidance_of(d, 3).slot.rho_m, 0.0, 1e-9);
  EXPECT_NEAR(guidance_of(d, 2).slot.rho_m, 500.0 * std::sqrt(3.0), 1e-9);
  EXPECT_NEAR(guidance_of(d, 4).slot.rho_m, 500.0 * std::sqrt(3.0), 1e-9);
  ASSERT_EQ(d.events.size(), 2u);
  EXPECT_EQ(d.events[0].kind, "chief_assigned");
  EXPECT_EQ(d.events[0].step, 120u);
  EXPECT_EQ(d.events[0].source, "ground");
  EXPECT_EQ(d.events[0].detail.rfind("epoch=2 to=3 from=1 reason=chief lost (", 0), 0u) << d.events[0].detail;
  EXPECT_EQ(d.events[1].kind, "virtual_chief");
  EXPECT_EQ(d.events[1].detail,
            "virtual chief at −slot of sc 3 (ρ 500.0 m, α 120.0°, along-track 0.0 m): 3 slots re-expressed "
            "about sc 3 from step 121");
  // The next step keeps the new chief.
  auto next = snapshot(s, 180, {4.9, 4.6, 4.8, 4.7});
  next.spacecraft[0].in_live_set = false;
  EXPECT_TRUE(core.decide(next, {}).chief.empty());
}

TEST(GroundCore, ChiefLostTakesTheLostChiefsLastAbsoluteEstimateAsTheReference) {
  const auto s = demo();
  auto core = core_of(s);
  auto snap = snapshot(s, 120, {4.9, 4.6, 4.8, 4.7});
  snap.spacecraft[0].participant_present = false;
  // The chief's last absolute estimate: on the reference orbit's circle at t = 100 s.
  const double a = s.chief.mean.a_m, n = mean_motion(s), t = 100.0, i = s.chief.mean.i_rad;
  auto& nav = *snap.spacecraft[0].nav;
  nav.t_s = t;
  nav.abs_valid = true;
  nav.abs_eci.pos_eci_m =
      astro::Vec3(a * std::cos(n * t), a * std::sin(n * t) * std::cos(i), a * std::sin(n * t) * std::sin(i));
  nav.abs_eci.vel_eci_mps =
      a * n * astro::Vec3(-std::sin(n * t), std::cos(n * t) * std::cos(i), std::cos(n * t) * std::sin(i));
  const auto ref = astro::formation::reference_from_state(nav.abs_eci, t, s.earth());
  ASSERT_TRUE(ref);
  const Decisions d = core.decide(snap, {});
  ASSERT_EQ(d.chief.size(), 1u);
  EXPECT_EQ(d.chief[0].chief_id, 3u);
  ASSERT_EQ(d.guidance.size(), 3u);
  for (const auto& g : d.guidance) {
    EXPECT_TRUE(g.virtual_chief);
    EXPECT_EQ(g.slot.ref_t_s, ref->t_epoch_s);
    EXPECT_EQ(g.ref_mean.a_m, ref->mean.a_m);
    EXPECT_EQ(g.ref_mean.raan_rad, ref->mean.raan_rad);
    EXPECT_EQ(g.ref_mean.mean_anomaly_rad, ref->mean.mean_anomaly_rad);
  }
}

TEST(GroundCore, OperatorChiefAssignIsAcceptedAndAnswered) {
  const auto s = demo();
  auto core = core_of(s);
  const std::vector<PendingRequest> requests{{7, 11, "chief assign 4"}};
  const Decisions d = core.decide(snapshot(s, 60), requests);
  ASSERT_EQ(d.chief.size(), 1u);
  EXPECT_EQ(d.chief[0].chief_id, 4u);
  EXPECT_EQ(d.chief[0].epoch, 2u);
  EXPECT_EQ(d.chief[0].reason, "operator request");
  EXPECT_EQ(d.chief[0].effective_step, 61u);
  EXPECT_TRUE(d.guidance.empty()) << "an operator's chief keeps the slots as they are";
  ASSERT_EQ(d.answers.size(), 1u);
  EXPECT_EQ(d.answers[0].console_id, 7u);
  EXPECT_EQ(d.answers[0].request_id, 11u);
  EXPECT_EQ(d.answers[0].status, ReplyStatus::ok);
  EXPECT_EQ(d.answers[0].effective_step, 61u);
  EXPECT_EQ(d.answers[0].text, "sc 4 chief from step 61 (epoch 2)");
  ASSERT_EQ(d.events.size(), 2u);
  EXPECT_EQ(d.events[0].kind, "chief_assigned");
  EXPECT_EQ(d.events[1].source, "console-7");
  EXPECT_EQ(d.events[1].kind, "operator_command");
  EXPECT_EQ(d.events[1].detail, "request=11 'chief assign 4' → ok: sc 4 chief from step 61 (epoch 2)");
}

TEST(GroundCore, OperatorRequestsAreRejectedSayingWhy) {
  const auto s = demo();
  auto core = core_of(s);
  auto snap = snapshot(s, 60);
  snap.spacecraft[3].in_live_set = false;  // sc 4 lost
  const std::vector<PendingRequest> requests{{7, 1, "chief assign 9"},
                                             {7, 2, "mode 9 safe"},
                                             {7, 3, "mode 4 safe"},
                                             {7, 4, "mode 2 fly"},
                                             {7, 5, "warp 9"},
                                             {7, 6, "formation set --phase 1=10"},
                                             {7, 7, "formation set --rho 0"},
                                             {7, 8, "chief assign 1"}};
  const Decisions d = core.decide(snap, requests);
  EXPECT_TRUE(d.chief.empty());
  EXPECT_TRUE(d.guidance.empty());
  EXPECT_TRUE(d.commands.empty());
  const std::vector<std::pair<ReplyStatus, std::string>> want{
      {ReplyStatus::rejected, "sc 9 is unknown"},
      {ReplyStatus::rejected, "sc 9 is not in this formation"},
      {ReplyStatus::rejected, "sc 4 is lost"},
      {ReplyStatus::error, "mode: 'fly' is not safe, keep or standby"},
      {ReplyStatus::error, "unknown command 'warp' (expected chief assign, mode or formation set)"},
      {ReplyStatus::rejected, "formation set --phase: sc 1 has no slot to phase"},
      {ReplyStatus::error, "formation set --rho: 0 m is not positive"},
      {ReplyStatus::rejected, "sc 1 is already chief"}};
  ASSERT_EQ(d.answers.size(), want.size());
  ASSERT_EQ(d.events.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(d.answers[i].request_id, i + 1);
    EXPECT_EQ(d.answers[i].status, want[i].first) << requests[i].text;
    EXPECT_EQ(d.answers[i].text, want[i].second) << requests[i].text;
    EXPECT_EQ(d.answers[i].effective_step, 0u);
    EXPECT_EQ(d.events[i].kind, "operator_command");
    EXPECT_EQ(d.events[i].detail, "request=" + std::to_string(i + 1) + " '" + requests[i].text + "' → " +
                                      (want[i].first == ReplyStatus::error ? "error" : "rejected") + ": " +
                                      want[i].second);
  }
  EXPECT_EQ(core.last_cmd_id(), 0u);
}

TEST(GroundCore, FormationSetIsRejectedForALeaderFollowerFormation) {
  const auto s = load("leader-follower.yaml");
  auto core = core_of(s);
  const std::vector<PendingRequest> requests{{2, 5, "formation set --rho 300"}};
  const Decisions d = core.decide(snapshot(s, 6, {4.9, 4.9, 4.9, 4.9}), requests);  // no chief rotation
  ASSERT_EQ(d.answers.size(), 1u);
  EXPECT_EQ(d.answers[0].status, ReplyStatus::rejected);
  EXPECT_EQ(d.answers[0].text, "formation set: only PCO and GCO slots have ρ, phase and rotation");
  EXPECT_TRUE(d.guidance.empty());
}

TEST(GroundCore, RequestsWithoutADecisionStepAreAnswered) {
  const std::vector<PendingRequest> requests{{3, 8, "mode 2 safe"}, {4, 9, "chief assign 2"}};
  const auto none = GroundCore::answer_undecided(requests, GroundCore::Undecided::no_decision_steps);
  ASSERT_EQ(none.size(), 2u);
  EXPECT_EQ(none[1].console_id, 4u);
  EXPECT_EQ(none[1].request_id, 9u);
  EXPECT_EQ(none[0].status, ReplyStatus::rejected);
  EXPECT_EQ(none[0].effective_step, 0u);
  EXPECT_EQ(none[0].text, "this ground makes no decisions (ground.decision_period_steps is 0)");
  const auto ended = GroundCore::answer_undecided(requests, GroundCore::Undecided::run_ended);
  ASSERT_EQ(ended.size(), 2u);
  EXPECT_EQ(ended[0].status, ReplyStatus::error);
  EXPECT_EQ(ended[0].text, "the run ended before the next decision step");
}

TEST(GroundCore, ModeCommandsTakeTheNextCommandIds) {
  const auto s = demo();
  GroundStart start;
  start.last_cmd_id = 41;  // a resumed ground continues the archive's ids
  auto core = core_of(s, start);
  const std::vector<PendingRequest> requests{
      {1, 1, "mode 2 safe"}, {1, 2, "mode 3 keep"}, {1, 3, "mode 4 standby"}};
  const Decisions d = core.decide(snapshot(s, 240), requests);
  ASSERT_EQ(d.commands.size(), 3u);
  const CommandKind kinds[] = {CommandKind::mode_safe, CommandKind::mode_keep, CommandKind::mode_standby};
  const char* texts[] = {"mode 2 safe", "mode 3 keep", "mode 4 standby"};
  for (std::uint32_t i = 0; i < 3; ++i) {
    EXPECT_EQ(d.commands[i].sc_id, i + 2);
    EXPECT_EQ(d.commands[i].cmd_id, 42 + i);
    EXPECT_EQ(d.commands[i].issued_step, 240u);
    EXPECT_EQ(d.commands[i].effective_step, 241u);
    EXPECT_EQ(d.commands[i].kind, kinds[i]);
    EXPECT_EQ(d.commands[i].text, texts[i]);
  }
  ASSERT_EQ(d.answers.size(), 3u);
  EXPECT_EQ(d.answers[0].text, "command 42: sc 2 mode safe from step 241");
  EXPECT_EQ(d.answers[2].text, "command 44: sc 4 mode standby from step 241");
  EXPECT_EQ(d.answers[2].effective_step, 241u);
  EXPECT_EQ(core.last_cmd_id(), 44u);
}

TEST(GroundCore, FormationSetGivesNewVersionsAndKeepsThePhaseContinuous) {
  const auto s = demo();
  auto core = core_of(s);
  const std::vector<PendingRequest> requests{{1, 1, "formation set --rho 600 --phase 2=90"}};
  const Decisions d = core.decide(snapshot(s, 300), requests);
  ASSERT_EQ(d.answers.size(), 1u);
  EXPECT_EQ(d.answers[0].status, ReplyStatus::ok);
  EXPECT_EQ(d.answers[0].text, "3 slots from step 301");
  ASSERT_EQ(d.guidance.size(), 3u) << "the chief has no slot";
  const double t_e = 301.0;
  const double alpha_e[] = {90.0, 120.0, 240.0};  // set for 2; 3 and 4 as before (α̇ = 0)
  for (std::uint32_t i = 0; i < 3; ++i) {
    const Guidance& g = d.guidance[i];
    EXPECT_EQ(g.sc_id, i + 2);
    EXPECT_EQ(g.version, 2u);
    EXPECT_EQ(g.effective_step, 301u);
    EXPECT_EQ(g.slot.rho_m, 600.0);
    EXPECT_EQ(g.rho_cross_m, 600.0);
    EXPECT_NEAR(g.slot.alpha_at(t_e), alpha_e[i] * kRad, 1e-12);
  }
  EXPECT_EQ(core.guidance().at(2).version, 2u);
  EXPECT_EQ(core.guidance().at(1).version, 1u);
}

TEST(GroundCore, FormationSetRotationOnTurnsTheBooksRateOnWithoutAPhaseJump) {
  const auto s = demo();
  auto core = core_of(s);
  const auto rates = formation_phase_rates({s.chief.mean.a_m, s.chief.mean.e, s.chief.mean.i_rad}, s.earth());
  ASSERT_TRUE(rates);
  const std::vector<PendingRequest> requests{{1, 1, "formation set --rotation on"}};
  const Decisions d = core.decide(snapshot(s, 600), requests);
  ASSERT_EQ(d.guidance.size(), 3u);
  for (std::uint32_t i = 0; i < 3; ++i) {
    EXPECT_EQ(d.guidance[i].slot.alpha_dot_radps, rates->alpha_dot_radps);
    EXPECT_NEAR(d.guidance[i].slot.alpha_at(601.0), (120.0 * i) * kRad, 1e-12) << "phase continuous at k + 1";
  }
  ASSERT_EQ(d.answers.size(), 1u);
  EXPECT_EQ(d.answers[0].text.rfind("3 slots from step 601, α̇ = ", 0), 0u) << d.answers[0].text;
}

TEST(GroundCore, ScriptedCommandsRunAtTheFirstDecisionStepAtOrAfterTheirStep) {
  auto s = demo();
  s.events.clear();
  for (auto [step, text] : {std::pair<std::uint64_t, const char*>{61, "mode 4 keep"},
                            {30, "mode 2 standby"},
                            {60, "mode 3 safe"},
                            {200, "mode 2 keep"}}) {
    scenario::Event e;
    e.step = step;
    e.kind = scenario::EventKind::ground_command;
    e.text = text;
    s.events.push_back(e);
  }
  auto core = core_of(s);
  const Decisions d0 = core.decide(snapshot(s, 0), {});
  EXPECT_TRUE(d0.commands.empty());
  EXPECT_EQ(core.scripted_done(), 0u);
  const Decisions d60 = core.decide(snapshot(s, 60), {});
  ASSERT_EQ(d60.commands.size(), 2u) << "steps 30 and 60, in step order";
  EXPECT_EQ(d60.commands[0].sc_id, 2u);
  EXPECT_EQ(d60.commands[0].cmd_id, 1u);
  EXPECT_EQ(d60.commands[0].kind, CommandKind::mode_standby);
  EXPECT_EQ(d60.commands[1].sc_id, 3u);
  EXPECT_EQ(d60.commands[1].cmd_id, 2u);
  EXPECT_EQ(d60.commands[1].effective_step, 61u);
  EXPECT_TRUE(d60.answers.empty()) << "a scripted command has no console to answer";
  ASSERT_EQ(d60.events.size(), 2u);
  EXPECT_EQ(d60.events[0].source, "ground");
  EXPECT_EQ(d60.events[0].detail,
            "scenario 'mode 2 standby' → ok: command 1: sc 2 mode standby from step 61");
  EXPECT_EQ(core.scripted_done(), 2u);
  const Decisions d120 = core.decide(snapshot(s, 120), {});
  ASSERT_EQ(d120.commands.size(), 1u);
  EXPECT_EQ(d120.commands[0].sc_id, 4u);
  EXPECT_EQ(d120.commands[0].cmd_id, 3u);
  EXPECT_EQ(d120.commands[0].issued_step, 120u);
  EXPECT_TRUE(core.decide(snapshot(s, 180), {}).commands.empty());
  EXPECT_EQ(core.decide(snapshot(s, 240), {}).commands.size(), 1u);
  EXPECT_EQ(core.scripted_done(), 4u);
}

TEST(GroundCore, KeepOutAlertsOnceAndSafesTheClosingSpacecraftOnce) {
  const auto s = demo();
  auto core = core_of(s);
  const auto close_pair = [&](std::uint64_t k) {
    auto snap = snapshot(s, k);
    // sc 2 and 3 at rest 20 m apart on the along-track axis (an equilibrium of CW): inside 50 m now.
    snap.spacecraft[1].nav->rel_pos_lvlh_m = astro::Vec3(0.0, 300.0, 0.0);
    snap.spacecraft[1].nav->rel_vel_lvlh_mps = astro::Vec3::Zero();
    snap.spacecraft[2].nav->rel_pos_lvlh_m = astro::Vec3(0.0, 320.0, 0.0);
    snap.spacecraft[2].nav->rel_vel_lvlh_mps = astro::Vec3::Zero();
    return snap;
  };
  const Decisions d = core.decide(close_pair(60), {});
  ASSERT_EQ(d.events.size(), 1u);
  EXPECT_EQ(d.events[0].kind, "keep_out");
  EXPECT_EQ(d.events[0].step, 60u);
  ASSERT_EQ(d.commands.size(), 1u);
  EXPECT_EQ(d.commands[0].sc_id, 3u) << "equal closure: the higher sc_id";
  EXPECT_EQ(d.commands[0].cmd_id, 1u);
  EXPECT_EQ(d.commands[0].kind, CommandKind::mode_safe);
  EXPECT_EQ(d.commands[0].effective_step, 61u);
  EXPECT_EQ(d.commands[0].text, "mode 3 safe (keep-out 2-3)");
  // Still in alert at the next decision step: no second event, no second command.
  const Decisions again = core.decide(close_pair(120), {});
  EXPECT_TRUE(again.events.empty());
  EXPECT_TRUE(again.commands.empty());
  // Out of alert, then in again: a new event, but sc 3 was safed once already.
  EXPECT_TRUE(core.decide(snapshot(s, 180), {}).events.empty());
  const Decisions back = core.decide(close_pair(240), {});
  EXPECT_EQ(back.events.size(), 1u);
  EXPECT_TRUE(back.commands.empty());
}

TEST(GroundCore, ChiefRotationSwapsTheLeaderInPlace) {
  const auto s = load("leader-follower.yaml");  // chief_rotation, spread threshold 1.5 g
  auto core = core_of(s);
  auto snap = snapshot(s, 60, {4.999, 4.99, 4.995, 4.996});  // sc 2 used most: 10 g vs the chief's 1 g
  for (auto& sc : snap.spacecraft) sc.nav->rel_valid = false;
  const Decisions d = core.decide(snap, {});
  ASSERT_EQ(d.chief.size(), 1u);
  EXPECT_EQ(d.chief[0].chief_id, 2u);
  EXPECT_EQ(d.chief[0].epoch, 2u);
  EXPECT_EQ(d.chief[0].reason, "fuel balance");
  EXPECT_EQ(d.chief[0].effective_step, 61u);
  // Every slot (old chief included) about sc 2 at −200 m: 1 → +200, 2 → 0, 3 → −200, 4 → −400.
  ASSERT_EQ(d.guidance.size(), 4u);
  const double along[] = {200.0, 0.0, -200.0, -400.0};
  for (std::uint32_t i = 0; i < 4; ++i) {
    EXPECT_EQ(d.guidance[i].sc_id, i + 1);
    EXPECT_EQ(d.guidance[i].version, 2u);
    EXPECT_EQ(d.guidance[i].geometry, GuidanceGeometry::along_track);
    EXPECT_FALSE(d.guidance[i].virtual_chief);
    EXPECT_NEAR(d.guidance[i].slot.along_track_m, along[i], 1e-9);
  }
  ASSERT_EQ(d.events.size(), 2u);
  EXPECT_EQ(d.events[0].kind, "chief_assigned");
  EXPECT_EQ(d.events[1].kind, "chief_rotation");
  EXPECT_EQ(d.events[1].detail.rfind("sc 1 → sc 2: ", 0), 0u) << d.events[1].detail;
}

TEST(GroundCore, ChiefRotationOfAPcoIsDeclinedOnceUntilTheReasonChanges) {
  const auto s = demo({"ground.fuel_balancing=chief_rotation"});
  auto core = core_of(s);
  // Spread 0.06 kg > 0.05 kg: candidate sc 2; flying it 500 m to the centre and the chief out costs more.
  const std::vector<double> fuel{4.99, 4.93, 4.95, 4.95};
  const Decisions d = core.decide(snapshot(s, 60, fuel), {});
  EXPECT_TRUE(d.chief.empty());
  ASSERT_EQ(d.events.size(), 1u);
  EXPECT_EQ(d.events[0].kind, "chief_rotation_declined");
  EXPECT_EQ(d.events[0].detail.rfind("swap cost exceeds budget: ", 0), 0u) << d.events[0].detail;
  ASSERT_EQ(d.log.size(), 1u);
  EXPECT_TRUE(d.log[0].warning);
  EXPECT_TRUE(core.decide(snapshot(s, 120, fuel), {}).events.empty()) << "the same decline is archived once";
  // The spread falls within the threshold (no decline), then the swap is declined again: a new event.
  EXPECT_TRUE(core.decide(snapshot(s, 180, {4.99, 4.98, 4.98, 4.98}), {}).events.empty());
  EXPECT_EQ(core.decide(snapshot(s, 240, fuel), {}).events.size(), 1u);
}

TEST(GroundCore, AResumedCoreContinuesEpochsAndVersions) {
  const auto s = demo();
  GroundStart start;
  start.chief = ChiefInForce{1, 5, 1, "operator request", 100, 101};
  for (std::uint32_t id = 1; id <= 4; ++id) {
    Guidance g = core_of(s).guidance().at(id);
    g.version = 7;
    start.guidance[id] = g;
  }
  auto core = core_of(s, start);
  const Decisions init = core.initial();
  EXPECT_EQ(init.chief.at(0).epoch, 5u);
  EXPECT_EQ(init.guidance.at(2).version, 7u);
  auto snap = snapshot(s, 600);
  snap.spacecraft[0].in_live_set = false;
  const Decisions d = core.decide(snap, {});
  ASSERT_EQ(d.chief.size(), 1u);
  EXPECT_EQ(d.chief[0].epoch, 6u);
  ASSERT_FALSE(d.guidance.empty());
  EXPECT_EQ(d.guidance[0].version, 8u);
}

TEST(GroundCore, GroundSessionParsesOrNamesKeyAndValue) {
  EXPECT_EQ(parse_ground_session("1").value_or(0), 1u);
  EXPECT_EQ(parse_ground_session("4294967294").value_or(0), 4294967294u);
  for (const std::string bad : {"", "x", "2x", "-1", " 2", "0", "4294967295", "99999999999"}) {
    const auto r = parse_ground_session(bad);
    ASSERT_FALSE(r) << "'" << bad << "'";
    EXPECT_EQ(r.error().code, ErrorCode::parse_error);
    EXPECT_NE(r.error().message.find("run_info ground_session = '" + bad + "'"), std::string::npos)
        << r.error().message;
  }
}

}  // namespace
}  // namespace ffsim::ground
