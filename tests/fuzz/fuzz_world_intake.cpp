// libFuzzer target: the world's sample handlers (services/world/node/intake.*) on arbitrary samples
// (tests/fuzz/sample_input.hpp: CDR bytes through fastddsgen's decoder, or fields picked directly), driving a
// WorldCore of scenarios/demo.yaml the way run_world's step loop does (world_node.cpp): SensorFrames and
// truth out, the step's Actuations in (wire::from_wire), core.advance. Whatever a sample holds, the world
// either acts on it or rejects it (counted); it never crashes, and the plant stays finite.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>

#include "services/scenario/scenario.hpp"
#include "services/world/core/world_core.hpp"
#include "services/world/node/intake.hpp"
#include "services/world/node/wire.hpp"
#include "tests/fuzz/demo_run.hpp"
#include "tests/fuzz/sample_input.hpp"

namespace {
using namespace ffsim;

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "fuzz_world_intake: %s\n", what);
  std::abort();
}

constexpr int kMaxSteps = 6;  // core steps per input (each integrates the plant over dt)
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto& demo = fuzz::demo_run();
  const auto& s = demo.s;
  auto created = world::WorldCore::create(s);
  if (!created) fail(created.error().message.c_str());
  world::WorldCore& core = **created;
  const auto limits = world::IntakeLimits::of(s);
  const std::uint32_t max_id = *limits.ids.rbegin();
  world::IntakeCounts counts;
  world::Decisions decisions;
  bus::StepBuffer<ffsim::Actuation> actuations;
  bus::StepBuffer<ffsim::GroundStep> ground_steps;
  const bus::PeerIdentity ground{bus::ParticipantKind::ground, 0};
  std::vector<std::uint32_t> live = core.ids();
  int steps = 0;
  // The ready handshake holds the ground's initial decisions before step 0 (wait_for_members).
  world::take_chief(demo.chief, {{}, ground}, limits, decisions, counts);
  for (const auto& [id, g] : demo.guidance) world::take_guidance(g, {{}, ground}, limits, decisions, counts);
  if (counts.rejected != 0) fail("the ground's initial decisions are rejected");

  fuzz::Records records(data, size);
  while (const auto r = records.next()) {
    const std::uint64_t k = core.step();
    switch ((r->selector & 0x7f) % 5) {
      case 0: {
        const std::uint32_t id = demo.ids[r->origin % demo.ids.size()];
        ffsim::Actuation t = demo.actuations[k % fuzz::DemoRun::kSteps].at(id);
        t.step(k);
        t.t(core.t_s());
        if (r->origin & 1) {  // a burn, which the demo's first steps have none of
          t.kind(r->origin & 2 ? ffsim::ACTUATION_IMPULSE : ffsim::ACTUATION_FINITE);
          t.dv_lvlh_mps({0.01, -0.02, 0.005});
          t.thrust_lvlh_n({0.05, 0.0, -0.05});
          t.duration_s(0.5);
        }
        if (const auto a = fuzz::sample_of(*r, t, max_id, limits.steps))
          world::take_actuation(*a, fuzz::origin_of(*r, {bus::ParticipantKind::spacecraft, a->sc_id()}),
                                limits, actuations, counts);
        break;
      }
      case 1: {
        ffsim::GroundStep t;
        t.step(k);
        if (const auto g = fuzz::sample_of(*r, t, max_id, limits.steps))
          world::take_ground_step(*g, fuzz::origin_of(*r, ground), limits, ground_steps, counts);
        break;
      }
      case 2: {
        ffsim::ChiefAssignment t = demo.chief;
        t.epoch(t.epoch() + 1);
        t.decided_step(k);
        t.effective_step(k + 1);
        if (const auto a = fuzz::sample_of(*r, t, max_id, limits.steps))
          world::take_chief(*a, fuzz::origin_of(*r, ground), limits, decisions, counts);
        break;
      }
      case 3: {
        ffsim::FormationGuidance t = demo.guidance.begin()->second;
        t.version(t.version() + 1);
        t.effective_step(k + 1);
        if (const auto g = fuzz::sample_of(*r, t, max_id, limits.steps))
          world::take_guidance(*g, fuzz::origin_of(*r, ground), limits, decisions, counts);
        break;
      }
      default: {  // one step of run_world's loop, its Actuations as gathered so far
        if (steps++ >= kMaxSteps || k >= s.steps()) break;
        (void)core.apply_events(k);
        const auto chief = decisions.chief_at(k, s.initial_chief_id);
        for (auto id : live) {
          const world::wire::FrameStamp stamp{k, core.t_s(), chief.first, chief.second,
                                              decisions.guidance_version_at(id, k)};
          const ffsim::SensorFrame f = world::wire::to_wire(core.sensors(id, live), stamp, live);
          const ffsim::TruthState truth = world::wire::to_wire(core.truth(id), k, core.t_s());
          for (int i = 0; i < 3; ++i)
            if (!std::isfinite(truth.pos_eci_m()[i]) || !std::isfinite(truth.vel_eci_mps()[i]))
              fail("the plant's state is not finite");
          if (f.ranging().size() > ffsim::MAX_LINKS) fail("SensorFrame ranging over MAX_LINKS");
        }
        const auto gathered =
            actuations.wait_for_all(live, k, bus::StepBuffer<ffsim::Actuation>::Clock::now());
        std::map<std::uint32_t, world::ThrustCommand> commands;
        for (const auto& [id, a] : gathered.samples) commands[id] = world::wire::from_wire(a);
        if (const auto adv = core.advance(commands, live); !adv) fail(adv.error().message.c_str());
        actuations.drop_before(k + 1);
        (void)ground_steps.try_get(0, k);
        break;
      }
    }
  }
  return 0;
}
