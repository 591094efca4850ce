// libFuzzer target: a spacecraft's sample handlers (spacecraft/node/intake.*) on arbitrary samples
// (tests/fuzz/sample_input.hpp: CDR bytes through fastddsgen's decoder, or fields picked directly), driving a
// FlightCore of scenarios/demo.yaml the way run_spacecraft's step loop does (spacecraft_node.cpp): the step's
// SensorFrame and the decisions it names, the peers' NavState of the step before, the commands received,
// then core.step and the samples it writes. Whatever a sample holds, the flight software acts on it or
// rejects it (counted); it never crashes, and what it writes is well formed (reflect::ill_formed).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "services/bus/reflect/well_formed.hpp"
#include "spacecraft/core/flight_core.hpp"
#include "spacecraft/node/intake.hpp"
#include "spacecraft/wire/wire.hpp"
#include "tests/fuzz/demo_run.hpp"
#include "tests/fuzz/sample_input.hpp"

namespace {
using namespace ffsim;

[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "fuzz_spacecraft_intake: %s\n", what.c_str());
  std::abort();
}

template <class T>
void check_written(const char* topic, const T& x) {
  if (const auto fault = reflect::ill_formed(x))
    fail(std::string("writes an ill-formed ") + topic + ": " + *fault);
}

constexpr int kMaxSteps = 8;
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto& demo = fuzz::demo_run();
  // The spacecraft under test: the chief (1) or a deputy, by the input's length.
  const std::uint32_t self = demo.ids[size % demo.ids.size()];
  auto part = scenario::flight_software_part(demo.s, self);
  if (!part) fail(part.error().message);
  const scenario::FlightSoftwareConfig& cfg = *part;
  fsw::FlightCore core(cfg);
  const auto limits = fsw::IntakeLimits::of(cfg);
  const std::uint32_t max_id = *limits.members.rbegin();
  fsw::Inbox inbox;
  const bus::PeerIdentity world{bus::ParticipantKind::world, 0};
  const bus::PeerIdentity ground{bus::ParticipantKind::ground, 0};
  // Transient-local: the ground's initial decisions are there before the first frame.
  fsw::take_chief(demo.chief, {{}, ground}, limits, inbox);
  if (demo.guidance.count(self)) fsw::take_guidance(demo.guidance.at(self), {{}, ground}, limits, inbox);
  if (inbox.rejected != 0) fail("the ground's initial decisions are rejected");

  std::uint64_t k = 0;
  int steps = 0;
  fuzz::Records records(data, size);
  while (const auto r = records.next()) {
    const std::uint64_t kt = k % fuzz::DemoRun::kSteps;
    switch ((r->selector & 0x7f) % 6) {
      case 0: {
        ffsim::SensorFrame t = demo.frames[kt].at(self);
        t.step(k);
        if (const auto f = fuzz::sample_of(*r, t, max_id, cfg.steps))
          fsw::take_sensor_frame(*f, fuzz::origin_of(*r, world), limits, inbox);
        break;
      }
      case 1: {
        const std::uint32_t peer = demo.ids[r->origin % demo.ids.size()];
        ffsim::NavState t = demo.navs[k == 0 ? 0 : (k - 1) % fuzz::DemoRun::kSteps].at(peer);
        t.step(k == 0 ? 0 : k - 1);
        if (const auto n = fuzz::sample_of(*r, t, max_id, cfg.steps))
          fsw::take_nav(*n, fuzz::origin_of(*r, {bus::ParticipantKind::spacecraft, n->sc_id()}), limits,
                        inbox);
        break;
      }
      case 2: {
        ffsim::ChiefAssignment t = demo.chief;
        t.epoch(t.epoch() + 1);
        t.chief_id(demo.ids[r->origin % demo.ids.size()]);
        t.effective_step(k + 1);
        if (const auto a = fuzz::sample_of(*r, t, max_id, cfg.steps))
          fsw::take_chief(*a, fuzz::origin_of(*r, ground), limits, inbox);
        break;
      }
      case 3: {
        ffsim::FormationGuidance t =
            demo.guidance.count(self) ? demo.guidance.at(self) : demo.guidance.begin()->second;
        t.sc_id(self);
        t.version(t.version() + 1);
        t.effective_step(k + 1);
        if (const auto g = fuzz::sample_of(*r, t, max_id, cfg.steps))
          fsw::take_guidance(*g, fuzz::origin_of(*r, ground), limits, inbox);
        break;
      }
      case 4: {
        ffsim::Command t;
        t.sc_id(self);
        t.cmd_id(1 + r->origin);
        t.effective_step(k + 1);
        t.kind(static_cast<std::uint8_t>(r->origin % 4));
        t.text("mode standby");
        if (const auto c = fuzz::sample_of(*r, t, max_id, cfg.steps))
          fsw::take_command(*c, fuzz::origin_of(*r, ground), limits, inbox);
        break;
      }
      default: {  // one step of run_spacecraft's loop
        if (steps++ >= kMaxSteps || k >= cfg.steps) break;
        const auto now = bus::StepBuffer<ffsim::SensorFrame>::Clock::now();
        const std::uint32_t self_id[] = {self};
        const auto got_frame =
            inbox.frames.wait_for_all(self_id, k, now, [&](std::uint32_t) { return inbox.dropped.load(); });
        if (got_frame.samples.empty()) break;  // the node waits (bounded), then exits: the world is gone
        const ffsim::SensorFrame& frame = got_frame.samples.front().second;
        const auto decided = inbox.wait_for_decisions(frame, now);
        if (!decided) break;  // the node waits (bounded), then exits: never arrived
        fsw::StepInputs in;
        in.chief = fsw::wire::from_wire(frame, decided->chief);
        const std::uint32_t chief_id = fsw::resolve_chief(in.chief);
        std::vector<fsw::PeerReport> reports;
        if (k > 0) {
          const auto wait_for = core.peers_to_wait_for(frame.live_ids(), chief_id);
          const auto got = inbox.navs.wait_for_all(wait_for, k - 1, now);
          for (const auto& [id, n] : got.samples) reports.push_back(fsw::wire::from_wire(n));
          inbox.navs.drop_before(k - 1);
        }
        const std::vector<fsw::GroundCommand> commands = inbox.take_commands();
        in.k = k;
        in.t_s = frame.t();
        in.own = fsw::wire::from_wire(frame);
        in.peers = reports;
        if (decided->guidance) in.guidance = fsw::wire::from_wire(*decided->guidance);
        in.commands = commands;
        in.dropped = inbox.dropped.load();
        auto out = core.step(in);
        if (!out) return 0;  // a core's refusal (e.g. no chief estimate yet): the node logs it and exits 1
        const fsw::wire::Stamp stamp{self, k, frame.t()};
        for (const auto& a : out->acks) check_written("CommandAck", fsw::wire::to_wire(a, self));
        check_written("NavState", fsw::wire::to_wire(*out, stamp));
        check_written("Housekeeping", fsw::wire::housekeeping(*out, stamp, inbox.foreign.load()));
        if (out->burn) check_written("ManeuverReport", fsw::wire::to_wire(*out->burn, stamp));
        check_written("Actuation", fsw::wire::actuation(*out, stamp));
        inbox.frames.drop_before(k + 1);
        ++k;
        if (inbox.dropped) return 0;  // safe mode, the node exits 3
        break;
      }
    }
  }
  return 0;
}
