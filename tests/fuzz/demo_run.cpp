#include "tests/fuzz/demo_run.hpp"

#include <cstdio>
#include <cstdlib>

#include <spdlog/spdlog.h>

#include "ground/core/ground_core.hpp"
#include "ground/node/wire.hpp"
#include "services/world/core/world_core.hpp"
#include "services/world/node/wire.hpp"
#include "spacecraft/core/flight_core.hpp"
#include "spacecraft/wire/wire.hpp"

namespace ffsim::fuzz {
namespace {
[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "demo_run: %s\n", what.c_str());
  std::abort();
}

DemoRun run() {
  spdlog::set_level(spdlog::level::off);  // the targets' rejections are counted, not printed
  DemoRun d;
  auto loaded = scenario::load_scenario(FFSIM_SOURCE_DIR "/scenarios/demo.yaml");
  if (!loaded) fail(loaded.error().message);
  d.s = *loaded;
  auto world = world::WorldCore::create(d.s);
  if (!world) fail(world.error().message);
  world::WorldCore& w = **world;
  d.ids = w.ids();
  auto ground = ground::GroundCore::create(d.s);
  if (!ground) fail(ground.error().message);
  const auto initial = ground->initial();
  if (initial.chief.empty()) fail("no initial chief");
  d.chief = ground::to_wire(initial.chief.back());
  for (const auto& g : initial.guidance) d.guidance[g.sc_id] = ground::to_wire(g);

  std::map<std::uint32_t, std::unique_ptr<fsw::FlightCore>> cores;
  for (auto id : d.ids) {
    auto part = scenario::flight_software_part(d.s, id);
    if (!part) fail(part.error().message);
    cores[id] = std::make_unique<fsw::FlightCore>(*part);
  }
  for (std::uint64_t k = 0; k < DemoRun::kSteps; ++k) {
    const double t = w.t_s();
    d.frames.emplace_back();
    d.navs.emplace_back();
    d.hks.emplace_back();
    d.actuations.emplace_back();
    ffsim::TruthFrame tf;
    tf.step(k);
    tf.t(t);
    for (auto id : d.ids) {
      const auto gv = d.guidance.count(id) ? d.guidance[id].version() : 0u;
      const world::wire::FrameStamp stamp{k, t, d.chief.chief_id(), d.chief.epoch(), gv};
      d.frames[k][id] = world::wire::to_wire(w.sensors(id, d.ids), stamp, d.ids);
      tf.spacecraft().push_back(world::wire::to_wire(w.truth(id), k, t));
    }
    d.truths.push_back(tf);
    std::map<std::uint32_t, world::ThrustCommand> commands;
    for (auto id : d.ids) {
      const ffsim::SensorFrame& f = d.frames[k][id];
      std::optional<ffsim::FormationGuidance> g;
      if (d.guidance.count(id)) g = d.guidance[id];
      fsw::StepInputs in;
      in.chief = fsw::wire::from_wire(f, d.chief);
      const std::uint32_t chief_id = fsw::resolve_chief(in.chief);
      std::vector<fsw::PeerReport> reports;
      if (k > 0)
        for (auto peer : cores[id]->peers_to_wait_for(f.live_ids(), chief_id))
          reports.push_back(fsw::wire::from_wire(d.navs[k - 1].at(peer)));
      in.k = k;
      in.t_s = f.t();
      in.own = fsw::wire::from_wire(f);
      in.peers = reports;
      if (g) in.guidance = fsw::wire::from_wire(*g);
      auto out = cores[id]->step(in);
      if (!out) fail(out.error().message);
      const fsw::wire::Stamp stamp{id, k, f.t()};
      d.navs[k][id] = fsw::wire::to_wire(*out, stamp);
      d.hks[k][id] = fsw::wire::housekeeping(*out, stamp, 0);
      d.actuations[k][id] = fsw::wire::actuation(*out, stamp);
      if (out->burn && d.maneuver.sc_id() == 0) d.maneuver = fsw::wire::to_wire(*out->burn, stamp);
      commands[id] = world::wire::from_wire(d.actuations[k][id]);
    }
    if (auto r = w.advance(commands, d.ids); !r) fail(r.error().message);
    ffsim::StepStatus st;
    st.step(k);
    st.t(t);
    st.live_ids(d.ids);
    st.ground_present(true);
    st.deterministic(true);
    d.statuses.push_back(st);
  }
  if (d.maneuver.sc_id() == 0) {
    fsw::Burn b;
    b.maneuver_id = 1;
    b.dv_lvlh_mps = astro::Vec3(0.001, -0.002, 0.0);
    b.fuel_used_kg = 1e-4;
    b.fuel_left_kg = 4.9999;
    d.maneuver = fsw::wire::to_wire(b, fsw::wire::Stamp{2, 3, 3.0 * d.s.dt_s});
  }
  fsw::CommandAck a;
  a.cmd_id = 1;
  a.step = 2;
  a.status = fsw::AckStatus::accepted;
  a.text = "mode 2 standby";
  d.ack = fsw::wire::to_wire(a, 2);
  return d;
}
}  // namespace

const DemoRun& demo_run() {
  static const DemoRun d = run();
  return d;
}

}  // namespace ffsim::fuzz
